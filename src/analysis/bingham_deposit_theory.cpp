// The Bingham deposit on a horizontal floor, plane and in a channel (bingham_deposit_theory.hpp).
#include "analysis/bingham_deposit_theory.hpp"

#include <algorithm>
#include <cmath>

#include "pumping/adaptive_quadrature.hpp"
#include "pumping/root_find.hpp"

namespace freshflow {

BinghamDeposit bingham_deposit_2d(double area, double yield_stress, double density,
                                  double gravity) {
  const double rho_g = density * gravity;
  BinghamDeposit d;
  d.runout_m = std::pow(1.5 * area, 2.0 / 3.0) * std::cbrt(rho_g / (2.0 * yield_stress));
  d.back_height_m = std::sqrt(2.0 * yield_stress * d.runout_m / rho_g);
  return d;
}

double bingham_deposit_height_2d(double x, double runout, double yield_stress, double density,
                                 double gravity) {
  return std::sqrt(2.0 * yield_stress * std::max(runout - x, 0.0) / (density * gravity));
}

double bingham_channel_distance_from_front(double height, double yield_stress, double density,
                                           double gravity, double width) {
  const double k = yield_stress / (density * gravity);
  const auto integrand = [&](double s) { return s / (1.0 + 2.0 * s / width); };
  return pumping::integrate_adaptive(integrand, 0.0, height) / k;
}

BinghamDeposit bingham_deposit_channel(double area, double yield_stress, double density,
                                       double gravity, double width) {
  if (std::isinf(width)) return bingham_deposit_2d(area, yield_stress, density, gravity);
  const double k = yield_stress / (density * gravity);
  const auto area_behind = [&](double back_height) {
    const auto integrand = [&](double s) { return s * s / (1.0 + 2.0 * s / width); };
    return pumping::integrate_adaptive(integrand, 0.0, back_height) / k;
  };
  // The area behind grows with the back height from 0: bracketed from the plane deposit's up.
  const double plane = bingham_deposit_2d(area, yield_stress, density, gravity).back_height_m;
  BinghamDeposit d;
  d.back_height_m = pumping::solve_increasing(area_behind, area, 0.0, 2.0 * plane);
  d.runout_m =
      bingham_channel_distance_from_front(d.back_height_m, yield_stress, density, gravity, width);
  return d;
}

}  // namespace freshflow
