#pragma once
// Newtonian fluid: tau = mu gamma_dot, a viscosity independent of the shear rate.

#include "io/parameter_schema.hpp"
#include "models/rheology/rheology_point.hpp"

namespace freshflow {

struct Newtonian {
  static constexpr const char* name = "newtonian";
  struct Params {
    double viscosity = 1e-3;  ///< Pa s (`material.plastic_viscosity`)
    bool operator==(const Params&) const = default;
  };
  Params p;
  bool operator==(const Newtonian&) const = default;

  /// `material.plastic_viscosity` (Pa s, > 0).
  static io::Schema schema();
  static Newtonian from_values(const std::vector<double>& values) { return {{values.at(0)}}; }
  std::vector<double> values() const { return {p.viscosity}; }

  double viscosity(double /*shear_rate*/) const { return p.viscosity; }
  double viscosity(const RheologyPoint&) const { return p.viscosity; }
  double stress(double shear_rate) const { return p.viscosity * shear_rate; }
  double plastic_viscosity() const { return p.viscosity; }
  /// No yield stress: the fluid flows under any load.
  double unloaded_yield_stress() const { return 0.0; }
  /// No regularized threshold (beta of (3.17) is meaningless without one).
  double regularization() const { return 0.0; }
  /// The same law with unloaded yield stress 0 (a Newtonian fluid has none to change).
  Newtonian without_yield_stress() const { return *this; }
};

}  // namespace freshflow
