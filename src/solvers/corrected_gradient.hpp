#pragma once
// The corrected (renormalised) velocity gradient and the shear rate, shared by both methods and
// by the probes that measure a stress:
//   G_i = [sum_j w_ij (u_j - u_i) r_ij^T / r_ij^2] M_i^-1,   M_i = sum_j w_ij r_ij r_ij^T / r_ij^2,
// exact for a linear velocity field whatever the neighbourhood (walls and free surface
// included), where the plain d/n0 form is exact only inside a full lattice; and the shear rate
// of thesis (3.16), gamma_dot = sqrt(2 D:D) with D = (G + G^T) / 2. The weight w(r) is the
// method's kernel; particles marked in `excluded` (slipping walls, whose velocity is not the
// fluid's at the wall) are left out.

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace freshflow {

template <int D>
using Matrix = Eigen::Matrix<double, D, D>;

/// gamma_dot = sqrt(2 D:D), D the symmetric part of grad u; thesis (3.16).
template <int D>
double shear_rate(const Matrix<D>& grad_u) {
  const Matrix<D> rate = 0.5 * (grad_u + grad_u.transpose());
  return std::sqrt(2.0 * (rate.array() * rate.array()).sum());
}

/// G_i with the weight `weight(r)`. A neighbourhood too thin to invert (a lone particle, a line
/// of particles: det M below 1e-6 (tr M / d)^d) falls back to the plain operator, whose moment
/// matrix on a full lattice is n0/d times the identity: G = F `plain_coefficient` (d/n0).
template <int D, class Range, class Weight>
Matrix<D> corrected_velocity_gradient(std::size_t i, const std::vector<Vec<D>>& x,
                                      const std::vector<Vec<D>>& u, const Range& nbrs,
                                      const Weight& weight, double plain_coefficient,
                                      const std::vector<std::uint8_t>* excluded = nullptr) {
  Matrix<D> moment = Matrix<D>::Zero(), flux = Matrix<D>::Zero();
  for (auto j : nbrs) {
    if (excluded && !excluded->empty() && (*excluded)[j]) continue;
    const Vec<D> r = x[j] - x[i];
    const double r2 = r.squaredNorm();
    const double w = weight(std::sqrt(r2));
    if (w == 0.0) continue;
    moment += (w / r2) * r * r.transpose();
    flux += (w / r2) * (u[j] - u[i]) * r.transpose();
  }
  const double scale = moment.trace();
  if (scale <= 0.0) return Matrix<D>::Zero();
  if (std::abs(moment.determinant()) < 1e-6 * std::pow(scale / D, D))
    return flux * plain_coefficient;
  return flux * moment.inverse();
}

}  // namespace freshflow
