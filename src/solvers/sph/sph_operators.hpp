#pragma once
// The WCSPH pair terms of thesis 3.2, each the contribution of neighbour j to particle i, with
// r_ij = x_i - x_j, u_ij = u_i - u_j and grad W = grad_i W(r_ij, h) (cubic_spline.hpp).

#include "core/vec.hpp"

namespace freshflow::sph {

/// Continuity equation (3.4): d rho_i / dt = sum_j m_j u_ij . grad_i W_ij.
template <int D>
double continuity_term(double m_j, const Vec<D>& u_ij, const Vec<D>& grad_w) {
  return m_j * u_ij.dot(grad_w);
}

/// Symmetric pressure gradient (3.12): (-grad P / rho)_i = -sum_j m_j (P_i/rho_i^2 +
/// P_j/rho_j^2) grad_i W_ij. It conserves momentum pairwise.
template <int D>
Vec<D> pressure_term(double m_j, double p_i, double rho_i, double p_j, double rho_j,
                     const Vec<D>& grad_w) {
  return -m_j * (p_i / (rho_i * rho_i) + p_j / (rho_j * rho_j)) * grad_w;
}

/// Viscous term (3.6), in the form of Morris, Fox & Zhu (1997) / Shao & Lo (2003) with the
/// harmonic mean of the pair's viscosities:
///   <(1/rho) div(mu grad u)>_i = sum_j m_j 16 mu_i mu_j / ((mu_i + mu_j)(rho_i + rho_j)^2)
///                                 (r_ij . grad_i W_ij) / (r_ij^2 + eta^2) u_ij,
/// eta^2 = 0.01 h^2 keeping the denominator away from zero. For one fluid this is
/// 2 mu/rho^2 sum_j m_j (r.grad W / r^2) u_ij, the Laplacian's second-moment form, exact for a
/// quadratic field on a full lattice. (3.6) as printed carries 4 mu_i mu_j/((mu_i + mu_j)
/// (rho_i + rho_j)) and lacks the factor 4/(rho_i + rho_j): its units are not an acceleration's.
/// Its coefficient k_ij (<= 0, 1/s), the term being k_ij u_ij; k_ij / m_j is symmetric in i, j.
template <int D>
double viscous_coefficient(double m_j, double mu_i, double rho_i, double mu_j, double rho_j,
                           const Vec<D>& r_ij, const Vec<D>& grad_w, double h) {
  const double mu_sum = mu_i + mu_j;
  if (mu_sum <= 0.0) return 0.0;
  const double rho_sum = rho_i + rho_j;
  const double coefficient = 16.0 * mu_i * mu_j / (mu_sum * rho_sum * rho_sum);
  return m_j * coefficient * r_ij.dot(grad_w) / (r_ij.squaredNorm() + 0.01 * h * h);
}

template <int D>
Vec<D> viscous_term(double m_j, double mu_i, double rho_i, double mu_j, double rho_j,
                    const Vec<D>& r_ij, const Vec<D>& u_ij, const Vec<D>& grad_w, double h) {
  return viscous_coefficient<D>(m_j, mu_i, rho_i, mu_j, rho_j, r_ij, grad_w, h) * u_ij;
}

}  // namespace freshflow::sph
