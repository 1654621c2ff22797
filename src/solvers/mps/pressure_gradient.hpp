#pragma once
// The I-MPS pressure-gradient acceleration, thesis (3.13) in its two-density form (4.9):
//
//   -(1/rho grad P)_i = -d/n0 sum_j [ 2 (P_j - P_i)/(rho_i + rho_j) + (P_i - P_min,i)/rho_i ]
//                                    r_ij / r_ij^2 w(r_ij)
//
// P_min,i is the smallest pressure among i and its neighbours within re (Koshizuka & Oka 1996):
// the second sum is the repulsive part that keeps the particle arrangement stable. With one
// density the bracket is (P_j - P_min,i)/rho, which is (3.13) divided by rho.
//
// `corrected` replaces d/n0 by the inverse of the particle's own moment matrix
// M_i = sum_j w r_ij r_ij^T / r^2 (the corrective matrix of Khayyer & Gotoh 2011), which makes
// the gradient of a linear pressure field exact in any arrangement, not only on the lattice:
// in a sheared, anisotropic arrangement d/n0 misjudges the gradient by a few per cent, and a
// vertical pipe's pressure gradient is 73 % hydrostatic, so its wall shear stress from the
// gradient is off three to four times as much (docs/pipe.md). A neighbourhood too thin to
// invert (a free surface) keeps d/n0, as velocity_gradient() does.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "solvers/corrected_gradient.hpp"
#include "solvers/mps/mps_operators.hpp"

namespace freshflow {

template <int D>
Vec<D> pressure_acceleration(std::size_t i, const std::vector<Vec<D>>& x,
                             const std::vector<double>& pressure,
                             const std::vector<double>& density, const MpsOperators<D>& ops,
                             typename MpsOperators<D>::Neighbors nbrs, bool corrected = false) {
  const double re = ops.kernel().re;
  double p_min = pressure[i];
  for (auto j : nbrs)
    if ((x[j] - x[i]).squaredNorm() < re * re) p_min = std::min(p_min, pressure[j]);
  Vec<D> sum = Vec<D>::Zero();
  Eigen::Matrix<double, D, D> moment = Eigen::Matrix<double, D, D>::Zero();
  for (auto j : nbrs) {
    const Vec<D> r = x[j] - x[i];
    const double r2 = r.squaredNorm();
    const double w = ops.kernel().weight(std::sqrt(r2));
    if (w == 0.0) continue;
    const double bracket = 2.0 * (pressure[j] - pressure[i]) / (density[i] + density[j]) +
                           (pressure[i] - p_min) / density[i];
    sum += bracket * w / r2 * r;
    if (corrected) moment += (w / r2) * r * r.transpose();
  }
  if (corrected && resolves_all_directions<D>(moment, 0.5)) return -(moment.inverse() * sum);
  return -ops.gradient_coefficient() * sum;
}

}  // namespace freshflow
