#pragma once
// The Tait equation of state of weakly compressible SPH, thesis (3.9) (Monaghan 1994; Batchelor):
//   P = B [(rho/rho0)^gamma - 1],  B = rho0 c0^2 / gamma,
// gamma = 7 (`sph.gamma`), c0 the artificial speed of sound at rho0, by default thesis (3.31)
//   c0 = sqrt(200 g L),
// L the case's characteristic length (docs/wcsph.md says which, per geometry). The local sound
// speed is c = sqrt(dP/drho) = c0 (rho/rho0)^((gamma - 1)/2).

#include <cmath>

namespace freshflow {

struct TaitEos {
  double rho0;   ///< reference density (kg/m3)
  double c0;     ///< speed of sound at rho0 (m/s)
  double gamma;  ///< Tait exponent (7 for water-like fluids); must exceed 1

  double stiffness() const { return rho0 * c0 * c0 / gamma; }  ///< B (Pa)

  /// P(rho), thesis (3.9).
  double pressure(double rho) const { return stiffness() * (std::pow(rho / rho0, gamma) - 1.0); }

  /// rho(P), the inverse of (3.9): where a hydrostatic state starts.
  double density(double p) const { return rho0 * std::pow(1.0 + p / stiffness(), 1.0 / gamma); }

  /// c(rho) = sqrt(dP/drho).
  double sound_speed(double rho) const { return c0 * std::pow(rho / rho0, 0.5 * (gamma - 1.0)); }
};

/// Thesis (3.31): c0 = sqrt(200 g L), ten times the free-fall speed sqrt(2 g L) from height L.
inline double thesis_sound_speed(double gravity, double length) {
  return std::sqrt(200.0 * gravity * length);
}

}  // namespace freshflow
