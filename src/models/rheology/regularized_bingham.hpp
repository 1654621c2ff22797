#pragma once
// Regularized Bingham law of Papanastasiou (1987), thesis (3.17):
//   mu(gamma_dot) = mu_b + tau_b (1 - exp(-beta gamma_dot)) / gamma_dot
// tau = mu gamma_dot tends to the ideal Bingham law (3.14) tau_b + mu_b gamma_dot as beta grows,
// and to Newtonian mu_b when tau_b = 0. At gamma_dot -> 0 the viscosity is mu_b + tau_b beta.

#include <cmath>

#include "io/parameter_schema.hpp"
#include "models/rheology/rheology_point.hpp"

namespace freshflow {

struct RegularizedBingham {
  static constexpr const char* name = "bingham";
  struct Params {
    double plastic_viscosity = 1.0;  ///< mu_b, Pa s
    double yield_stress = 0.0;       ///< tau_b, Pa
    double regularization = 100.0;   ///< beta, s (`material.regularization`)
    bool operator==(const Params&) const = default;
  };
  Params p;
  bool operator==(const RegularizedBingham&) const = default;

  /// `material.plastic_viscosity` (mu_b, Pa s, > 0), `material.yield_stress` (tau_b, Pa, >= 0),
  /// `material.regularization` (beta, s, > 0, default 100).
  static io::Schema schema();
  static RegularizedBingham from_values(const std::vector<double>& v) {
    return {{v.at(0), v.at(1), v.at(2)}};
  }
  std::vector<double> values() const {
    return {p.plastic_viscosity, p.yield_stress, p.regularization};
  }

  double viscosity(double shear_rate) const {
    const double x = p.regularization * shear_rate;
    // (1 - e^-x)/gamma_dot = beta (1 - e^-x)/x, with its series where x is small.
    const double factor = x < 1e-6 ? 1.0 - 0.5 * x : -std::expm1(-x) / x;
    return p.plastic_viscosity + p.yield_stress * p.regularization * factor;
  }
  double viscosity(const RheologyPoint& at) const { return viscosity(at.shear_rate); }
  double stress(double shear_rate) const { return viscosity(shear_rate) * shear_rate; }
  double plastic_viscosity() const { return p.plastic_viscosity; }
  /// tau_b of (3.14): below it a material at rest stays at rest.
  double unloaded_yield_stress() const { return p.yield_stress; }
  /// beta of (3.17), s.
  double regularization() const { return p.regularization; }
  /// The same law with tau_b = 0: Newtonian mu_b.
  RegularizedBingham without_yield_stress() const {
    RegularizedBingham law = *this;
    law.p.yield_stress = 0.0;
    return law;
  }
};

}  // namespace freshflow
