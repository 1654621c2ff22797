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
#include <Eigen/Eigenvalues>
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

/// The thin-neighbourhood test of a moment matrix M = sum_j w r r^T / r^2 (symmetric, positive
/// semi-definite): whether it resolves every direction well enough to be inverted, tr M > 0 and
/// |det M| >= ratio (tr M / d)^d. det M / (tr M / d)^d is the product of the eigenvalues over
/// that of their mean: 1 on a full lattice, 0 for a lone particle or a line of particles. Each
/// use names its own ratio: 1e-6 where a gradient is corrected (velocity, viscosity, the
/// no-slip ghosts' mirror), 0.5 in I-MPS's corrected pressure gradient (pressure_gradient.hpp).
template <int D>
bool resolves_all_directions(const Matrix<D>& moment, double ratio) {
  const double scale = moment.trace();
  return scale > 0.0 && std::abs(moment.determinant()) >= ratio * std::pow(scale / D, D);
}

/// The inverse of a symmetric moment matrix M = sum_k lambda_k e_k e_k^T, taken on the
/// directions the neighbours resolve, lambda_k > `ratio` lambda_max, and zero on the others:
/// the thin-neighbourhood treatment of WCSPH's corrected gradient (ratio 1e-2). A particle
/// whose neighbours lie in one row (a strand of fluid along a slipping wall) has a lambda near
/// zero across the row; inverting it turned a velocity difference of 0.03 m/s along the strand
/// into a shear rate of 3800 1/s, and the slip law's extrapolation of that gradient fed the
/// particle's own velocity back 1.4-fold a step (docs/lflow.md). Where M has full rank,
/// G = F M^-1 is exact for a linear field.
template <int D>
Matrix<D> resolved_inverse(const Matrix<D>& moment, double ratio) {
  const Eigen::SelfAdjointEigenSolver<Matrix<D>> eigen(0.5 * (moment + moment.transpose()));
  const auto& lambda = eigen.eigenvalues();
  const double largest = lambda[D - 1];
  Matrix<D> inverse = Matrix<D>::Zero();
  if (!(largest > 0.0)) return inverse;
  for (int k = 0; k < D; ++k)
    if (lambda[k] > ratio * largest)
      inverse += eigen.eigenvectors().col(k) * eigen.eigenvectors().col(k).transpose() / lambda[k];
  return inverse;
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
  if (moment.trace() <= 0.0) return Matrix<D>::Zero();
  if (!resolves_all_directions<D>(moment, 1e-6)) return flux * plain_coefficient;
  return flux * moment.inverse();
}

}  // namespace freshflow
