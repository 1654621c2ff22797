#include "analysis/couette_theory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace freshflow {

CouetteTheory::CouetteTheory(const CouetteCell& cell) : cell_(cell) {
  const double r1 = cell.inner_radius, r2 = cell.outer_radius;
  if (cell.yield_stress <= 0.0) {
    const double b =
        (cell.inner_omega - cell.outer_omega) * r1 * r1 * r2 * r2 / (r2 * r2 - r1 * r1);
    torque_ = 4.0 * std::numbers::pi * cell.plastic_viscosity * b;
    yield_radius_ = r2;
    return;
  }
  // w(R1) grows with T: bisect between the yield torque at R1 and a torque that overshoots.
  double lo = 2.0 * std::numbers::pi * r1 * r1 * cell.yield_stress, hi = 2.0 * lo;
  while (bingham_omega(r1, hi) < cell.inner_omega) hi *= 2.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (bingham_omega(r1, mid) < cell.inner_omega ? lo : hi) = mid;
  }
  torque_ = 0.5 * (lo + hi);
  yield_radius_ = std::min(std::sqrt(torque_ / (2.0 * std::numbers::pi * cell.yield_stress)), r2);
}

double CouetteTheory::bingham_omega(double r, double torque) const {
  const double c = std::min(std::sqrt(torque / (2.0 * std::numbers::pi * cell_.yield_stress)),
                            cell_.outer_radius);
  if (r >= c) return 0.0;
  return (torque / (4.0 * std::numbers::pi) * (1.0 / (r * r) - 1.0 / (c * c)) -
          cell_.yield_stress * std::log(c / r)) /
         cell_.plastic_viscosity;
}

double CouetteTheory::velocity(double r) const {
  if (cell_.yield_stress > 0.0) return r * bingham_omega(r, torque_);
  const double r1 = cell_.inner_radius, r2 = cell_.outer_radius;
  const double a =
      (cell_.outer_omega * r2 * r2 - cell_.inner_omega * r1 * r1) / (r2 * r2 - r1 * r1);
  const double b =
      (cell_.inner_omega - cell_.outer_omega) * r1 * r1 * r2 * r2 / (r2 * r2 - r1 * r1);
  return a * r + b / r;
}

RegularizedCouetteTheory::RegularizedCouetteTheory(const CouetteCell& cell, int intervals)
    : cell_(cell), intervals_(intervals) {
  // w(R1) grows with T: bisect between 0 and a torque that overshoots.
  double lo = 0.0, hi = 1.0;
  for (tabulate(hi); omega_.front() < cell.inner_omega; tabulate(hi)) hi *= 2.0;
  for (int k = 0; k < 45; ++k) {
    const double mid = 0.5 * (lo + hi);
    tabulate(mid);
    (omega_.front() < cell.inner_omega ? lo : hi) = mid;
  }
  torque_ = 0.5 * (lo + hi);
  tabulate(torque_);
}

void RegularizedCouetteTheory::tabulate(double torque) {
  const double r1 = cell_.inner_radius, r2 = cell_.outer_radius;
  const double mu = cell_.plastic_viscosity, ty = cell_.yield_stress, beta = cell_.regularization;
  const auto stress = [&](double g) {
    return mu * g + (beta > 0.0 ? -ty * std::expm1(-beta * g) : (g > 0.0 ? ty : 0.0));
  };
  const auto rate = [&](double tau) {  // tau(g) = tau, tau(g) >= mu g
    double lo = 0.0, hi = tau / mu;
    for (int k = 0; k < 50; ++k) {
      const double mid = 0.5 * (lo + hi);
      (stress(mid) < tau ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const double h = (r2 - r1) / intervals_;
  omega_.assign(static_cast<std::size_t>(intervals_) + 1, 0.0);
  for (int k = intervals_ - 1; k >= 0; --k) {  // midpoint rule from R2 inwards
    const double r = r1 + (k + 0.5) * h;
    omega_[static_cast<std::size_t>(k)] = omega_[static_cast<std::size_t>(k) + 1] +
                                          h * rate(torque / (2.0 * std::numbers::pi * r * r)) / r;
  }
}

double RegularizedCouetteTheory::velocity(double r) const {
  const double r1 = cell_.inner_radius, r2 = cell_.outer_radius;
  const double x = std::clamp((r - r1) / (r2 - r1), 0.0, 1.0) * intervals_;
  const auto k = std::min(static_cast<std::size_t>(x), static_cast<std::size_t>(intervals_) - 1);
  const double f = x - static_cast<double>(k);
  return r * ((1.0 - f) * omega_[k] + f * omega_[k + 1]);
}

double RegularizedCouetteTheory::still_radius(double fraction) const {
  const double r1 = cell_.inner_radius, r2 = cell_.outer_radius;
  const double still = fraction * cell_.inner_omega * r1;
  const double h = (r2 - r1) / intervals_;
  for (int k = 0; k <= intervals_; ++k)
    if (std::abs(velocity(r1 + k * h)) < still) return r1 + k * h;
  return r2;
}

}  // namespace freshflow
