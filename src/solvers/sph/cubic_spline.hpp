#pragma once
// The cubic spline kernel of Monaghan & Lattanzio (1985), thesis (3.2) with its normalisation
// corrected (docs/wcsph.md): with q = r/h and support 2h,
//   W(r, h) = sigma_d (1 - 3/2 q^2 + 3/4 q^3)   0 <= q < 1
//           = sigma_d (2 - q)^3 / 4              1 <= q < 2
//           = 0                                  q >= 2
// sigma_2 = 10/(7 pi h^2) (the thesis's Table 3.1; (3.2) prints 1/(4 pi h^2), a misprint) and
// sigma_3 = 1/(pi h^3), so that the kernel integrates to 1 in d dimensions.

#include <cmath>
#include <numbers>

#include "core/vec.hpp"

namespace freshflow {

template <int D>
struct CubicSpline {
  static_assert(D == 2 || D == 3);
  double h;                     ///< smoothing length (m)
  double gradient_scale = 1.0;  ///< 1 / lattice_gradient_moment() when normalised, else 1

  explicit CubicSpline(double smoothing_length) : h(smoothing_length) {}

  double support() const { return 2.0 * h; }

  double sigma() const {
    if constexpr (D == 2)
      return 10.0 / (7.0 * std::numbers::pi * h * h);
    else
      return 1.0 / (std::numbers::pi * h * h * h);
  }

  /// W(r, h), thesis (3.2) with sigma_d.
  double value(double r) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    if (q >= 1.0) return sigma() * 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
    return sigma() * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  }

  /// dW/dr (<= 0).
  double derivative(double r) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    if (q >= 1.0) return -sigma() * 0.75 * (2.0 - q) * (2.0 - q) / h;
    return sigma() * (-3.0 * q + 2.25 * q * q) / h;
  }

  /// grad_i W(|r_ij|, h) with r_ij = x_i - x_j: dW/dr r_ij / |r_ij| (zero at r = 0).
  Vec<D> gradient(const Vec<D>& r_ij) const {
    const double r = r_ij.norm();
    if (r <= 0.0) return Vec<D>::Zero();
    return (gradient_scale * derivative(r) / r) * r_ij;
  }
};

/// m = (1/d) sum_k V (-dW/dr)(|s_k|) |s_k| over the lattice offsets s_k = k l0 (k != 0) within
/// the support, V = l0^d: the SPH gradient sum_j V (f_j - f_i) grad_i W_ij of a linear field f
/// on the full lattice is m grad f (1 in the continuum; 0.9908 in 2D and 0.9817 in 3D at
/// h = 1.2 l0). Dividing grad W by it makes the pressure gradient, the continuity equation and
/// the viscous Laplacian exact on the lattice the particles start on (docs/wcsph.md).
template <int D>
double lattice_gradient_moment(const CubicSpline<D>& kernel, double spacing) {
  const int reach = static_cast<int>(std::ceil(kernel.support() / spacing));
  const double volume = std::pow(spacing, D);
  double sum = 0.0;
  IVec<D> k = IVec<D>::Constant(-reach);
  while (true) {
    const double r = (k.template cast<double>() * spacing).norm();
    if (r > 0.0) sum -= volume * kernel.derivative(r) * r;
    int a = 0;
    while (a < D && ++k[a] > reach) k[a++] = -reach;
    if (a == D) break;
  }
  return sum / D;
}

}  // namespace freshflow
