// Huppert's (1982) viscous gravity current (gravity_current_theory.hpp).
#include "analysis/gravity_current_theory.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace freshflow {

double huppert_front_constant() {
  // int_0^1 (1 - y^2)^(1/3) dy = B(1/2, 4/3) / 2 = sqrt(pi) Gamma(4/3) / (2 Gamma(11/6)).
  const double shape_integral =
      std::sqrt(std::numbers::pi) * std::tgamma(4.0 / 3.0) / (2.0 * std::tgamma(11.0 / 6.0));
  return std::pow(std::cbrt(0.3) * shape_integral, -3.0 / 5.0);
}

ViscousCurrent huppert_current_2d(double area, double nu, double gravity, double time) {
  if (time <= 0.0) return {0.0, std::numeric_limits<double>::infinity()};
  const double eta = huppert_front_constant();
  ViscousCurrent c;
  c.front_m = eta * std::pow(gravity * area * area * area * time / (3.0 * nu), 0.2);
  c.back_height_m = std::pow(eta, 2.0 / 3.0) *
                    std::pow(3.0 * nu * area * area / (gravity * time), 0.2) * std::cbrt(0.3);
  return c;
}

}  // namespace freshflow
