#!/usr/bin/env python3
"""Steady Bingham Taylor-Couette flow (Table 4.1 cell, tau_y = 100 Pa, regularized law (3.17),
beta = 100 s) as the continuum limit of the two viscous terms (docs/taylor_couette.md):

  S: div(2 mu D)   -> (1/r^2) d/dr( r^3 mu d(u/r)/dr ) = 0           (the exact momentum balance)
  L: div(mu grad u) -> (1/r) d/dr( r mu du/dr ) - mu u / r^2 = 0       (thesis (3.8), Laplacian form)

both with mu = mu(gamma_dot), gamma_dot = |r d(u/r)/dr|, u(R1) = omega1 R1, u(R2) = 0.
Finite differences (400 intervals), Picard on mu. Prints the rel. L2 distance from the ideal
Bingham profile on the probe's bins (l0 = 10 and 5 mm) and the radius where u < 1 % of the wall's.
Pure Python (no numpy): python3 tools/couette_viscous_forms.py
"""
import math,sys
R1,R2,w1,mub,ty,beta=0.05,0.15,1.0,100.0,100.0,100.0
N=400; h=(R2-R1)/N; r=[R1+i*h for i in range(N+1)]
def mu_of(g):
    g=abs(g); x=beta*g
    f=1-0.5*x if x<1e-6 else -math.expm1(-x)/x
    return mub+ty*beta*f
def solve(form, iters=3000):
    u=[w1*R1*(R2-ri)/(R2-R1) for ri in r]
    muf=[mub]*N
    for it in range(iters):
        # face shear rates
        newmu=[]
        for i in range(N):
            rf=r[i]+0.5*h; uf=0.5*(u[i]+u[i+1]); du=(u[i+1]-u[i])/h
            newmu.append(mu_of(du-uf/rf))
        muf=[0.7*a+0.3*b for a,b in zip(muf,newmu)] if it else newmu
        a=[0]*(N+1);b=[0]*(N+1);c=[0]*(N+1);d=[0]*(N+1)
        b[0]=1;d[0]=w1*R1;b[N]=1;d[N]=0
        for i in range(1,N):
            rm=r[i]-0.5*h; rp=r[i]+0.5*h; mum=muf[i-1]; mup=muf[i]; mui=0.5*(mum+mup)
            if form=='L':
                a[i]=rm*mum/h**2/r[i]; c[i]=rp*mup/h**2/r[i]; b[i]=-(a[i]+c[i])-mui/r[i]**2
            else:
                # (1/r^2) d/dr( r^3 mu d(u/r)/dr ) = 0 in w=u/r: unknown u, w_i=u_i/r_i
                a[i]=rm**3*mum/r[i-1]; c[i]=rp**3*mup/r[i+1]; b[i]=-(rm**3*mum+rp**3*mup)/r[i]
        # thomas
        cp=[0]*(N+1);dp=[0]*(N+1)
        cp[0]=c[0]/b[0];dp[0]=d[0]/b[0]
        for i in range(1,N+1):
            m=b[i]-a[i]*cp[i-1]; cp[i]=c[i]/m; dp[i]=(d[i]-a[i]*dp[i-1])/m
        x=[0]*(N+1); x[N]=dp[N]
        for i in range(N-1,-1,-1): x[i]=dp[i]-cp[i]*x[i+1]
        ch=max(abs(p-q) for p,q in zip(x,u)); u=x
        if ch<1e-12 and it>10: break
    return u
def ideal(rr,T=7.076816792915407):
    c=min(math.sqrt(T/(2*math.pi*ty)),R2)
    if rr>=c: return 0
    return rr*(T/(4*math.pi)*(1/rr**2-1/c**2)-ty*math.log(c/rr))/mub
for form in ['S','L']:
    u=solve(form)
    for l0 in [0.01,0.005]:
        nb=round((R2-R1)/l0); num=den=0
        for k in range(nb):
            rr=R1+(k+0.5)*l0; i=round((rr-R1)/h); num+=(u[i]-ideal(rr))**2; den+=ideal(rr)**2
        print(form,l0,'relL2 vs ideal',math.sqrt(num/den))
    still=0.01*w1*R1; ry=next(ri for ri,ui in zip(r,u) if abs(ui)<still)
    print(form,'ry',ry,[(round(r[i],3),round(u[i],5)) for i in range(0,N+1,40)])
