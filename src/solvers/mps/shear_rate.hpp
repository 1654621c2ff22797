#pragma once
// Shear rate from the deformation-rate tensor, thesis (3.16):
//   gamma_dot = sqrt(2 D:D),  D = (grad u + grad u^T)/2,
// with grad u from the corrected (renormalised) MPS gradient
//   G_i = [sum_j w (u_j - u_i) r_ij^T / r^2] [sum_j w r_ij r_ij^T / r^2]^-1,
// which is exact for a linear velocity field whatever the neighbourhood (walls included, free
// surface too), where the plain d/n0 form is exact only inside a full lattice. Particles marked
// in `excluded` (slipping walls, whose velocity is not the fluid's at the wall) are left out.

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <vector>

#include "solvers/mps/mps_operators.hpp"

namespace freshflow {

template <int D>
Eigen::Matrix<double, D, D> velocity_gradient(std::size_t i, const std::vector<Vec<D>>& x,
                                              const std::vector<Vec<D>>& u,
                                              const MpsOperators<D>& ops,
                                              typename MpsOperators<D>::Neighbors nbrs,
                                              const std::vector<std::uint8_t>* excluded = nullptr) {
  using Mat = Eigen::Matrix<double, D, D>;
  Mat moment = Mat::Zero(), flux = Mat::Zero();
  for (auto j : nbrs) {
    if (excluded && !excluded->empty() && (*excluded)[j]) continue;
    const Vec<D> r = x[j] - x[i];
    const double r2 = r.squaredNorm();
    const double w = ops.kernel().weight(std::sqrt(r2));
    if (w == 0.0) continue;
    moment += (w / r2) * r * r.transpose();
    flux += (w / r2) * (u[j] - u[i]) * r.transpose();
  }
  // A neighbourhood too thin to invert (a lone particle, a line of particles) falls back to the
  // plain operator, whose moment matrix is n0/d times the identity.
  const double scale = moment.trace();
  if (scale <= 0.0) return Mat::Zero();
  if (std::abs(moment.determinant()) < 1e-6 * std::pow(scale / D, D))
    return flux * ops.gradient_coefficient();
  return flux * moment.inverse();
}

template <int D>
double shear_rate(const Eigen::Matrix<double, D, D>& grad_u) {
  const Eigen::Matrix<double, D, D> rate = 0.5 * (grad_u + grad_u.transpose());
  return std::sqrt(2.0 * (rate.array() * rate.array()).sum());
}

}  // namespace freshflow
