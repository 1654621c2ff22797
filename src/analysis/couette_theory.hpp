#pragma once
// Exact steady Couette flow between coaxial cylinders (inner R1 turning at omega1, outer R2 at
// omega2), per unit length, for the Newtonian and the ideal Bingham fluid.
//
// Newtonian, thesis (4.2): u(r) = A r + B/r, A = (omega2 R2^2 - omega1 R1^2)/(R2^2 - R1^2),
// B = (omega1 - omega2) R1^2 R2^2/(R2^2 - R1^2); torque to drive the inner cylinder 4 pi mu B.
//
// Bingham, outer cylinder at rest, inner turning: the shear stress is T/(2 pi r^2) (torque
// balance), the fluid yields where it exceeds tau_y, i.e. inside r_y = sqrt(T/(2 pi tau_y)), and
// the angular velocity w = u/r obeys r dw/dr = -(T/(2 pi r^2) - tau_y)/mu_p there, so
//   w(r) = [T/(4 pi)(1/r^2 - 1/c^2) - tau_y ln(c/r)]/mu_p,  c = min(r_y, R2),
// rigid (at rest) outside c. T follows from w(R1) = omega1 (bisection).

#include <vector>

namespace freshflow {

struct CouetteCell {
  double inner_radius, outer_radius;  ///< R1 < R2 (m)
  double inner_omega, outer_omega;    ///< rad/s
  double plastic_viscosity;           ///< Pa s (the Newtonian viscosity when yield_stress = 0)
  double yield_stress = 0.0;          ///< Pa; > 0 needs outer_omega = 0
  double regularization = 0.0;        ///< beta of (3.17), s; used by RegularizedCouetteTheory
};

class CouetteTheory {
 public:
  explicit CouetteTheory(const CouetteCell& cell);
  /// Circumferential velocity at radius r (m/s).
  double velocity(double r) const;
  /// Torque per unit length that drives the inner cylinder (N m/m).
  double torque() const { return torque_; }
  /// Radius where the fluid stops yielding; the outer radius when it yields everywhere.
  double yield_radius() const { return yield_radius_; }

 private:
  double bingham_omega(double r, double torque) const;
  CouetteCell cell_;
  double torque_ = 0.0;
  double yield_radius_ = 0.0;
};

/// Steady Couette flow of the regularized Bingham law (3.17), tau = mu_b g + tau_b (1 - e^{-beta
/// g}), what the simulation solves (the ideal law is its beta -> infinity limit): the shear stress
/// is again T/(2 pi r^2); g(r) solves tau(g) = T/(2 pi r^2) (monotone, bisection), and w(r) =
/// integral_r^R2 g(s)/s ds (outer cylinder at rest), T from w(R1) = omega1. No plug: the fluid
/// outside r_y creeps at g ~ tau/(mu_b + tau_b beta). Tabulated on a fine radial grid.
class RegularizedCouetteTheory {
 public:
  explicit RegularizedCouetteTheory(const CouetteCell& cell, int intervals = 4000);
  double velocity(double r) const;
  double torque() const { return torque_; }
  /// The smallest radius past which the speed stays under `fraction` of the inner wall's.
  double still_radius(double fraction) const;

 private:
  void tabulate(double torque);
  CouetteCell cell_;
  int intervals_;
  double torque_ = 0.0;
  std::vector<double> omega_;  ///< w at R1 + k (R2 - R1)/intervals
};

}  // namespace freshflow
