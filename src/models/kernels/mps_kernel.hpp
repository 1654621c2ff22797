#pragma once
// The MPS weight function of Koshizuka & Oka (1996), thesis (3.3): w(r) = re/r - 1 for r < re.

namespace freshflow {

struct MpsKernel {
  double re;  ///< radius of the influence area (m)

  /// w(r) = re/r - 1 for 0 < r < re, else 0; thesis (3.3).
  double weight(double r) const { return (r > 0.0 && r < re) ? re / r - 1.0 : 0.0; }

  /// The Laplacian weight re/r^3 of the higher-order Laplacian, thesis (3.7)/(3.11); it is
  /// w'' + (d-1)/r w' of w with the (d-1) dropped, normalised separately (docs/operators.md).
  double laplacian_weight(double r) const { return (r > 0.0 && r < re) ? re / (r * r * r) : 0.0; }

  /// The weight of the projected viscous form (solvers/mps/projected_viscosity.hpp),
  /// (r/re)(1 - r/re)^2: its fourth moments on a cubic lattice are nearly isotropic
  /// (sum w x^4 / (3 sum w x^2 y^2) = 0.995 in 2D, 1.002 in 3D at re = 4.1 l0, against 1.16 and
  /// 1.05 for the Laplacian weight), which the form needs (docs/taylor_couette.md).
  double projected_weight(double r) const {
    if (r <= 0.0 || r >= re) return 0.0;
    const double q = r / re;
    return q * (1.0 - q) * (1.0 - q);
  }
};

}  // namespace freshflow
