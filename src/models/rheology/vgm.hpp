#pragma once
// Simplified VGM (viscous granular material) law of Li, thesis (3.18)-(3.19), Fig. 3.2:
//
//   tau_f = sigma_n tan(theta + phi) + C_w1,   theta = theta_f exp(-kappa gamma_dot (t - t_f))
//   mu    = tau_f / gamma_dot_f                        gamma_dot <  gamma_dot_f  (before yield)
//   mu    = mu0 / cos(theta) + tau_f / gamma_dot       gamma_dot >= gamma_dot_f  (shear failure)
//
// sigma_n is the normal stress, taken as the particle's pressure (negative
// pressures count as 0: a granular skeleton carries no tension), and t - t_f the particle's
// shearing time: how long it has been in shear failure (Particles::shearing_time, advanced by
// advance_shearing_time(): it starts when gamma_dot first reaches gamma_dot_f and resets to 0
// when the particle falls back below it, i.e. the contact structure rebuilds at once).
//
// The pre-yield branch is a straight line through the origin: it is VGM's own regularization, so
// `material.regularization` plays no part. With `pressure_dependence` off, sigma_n = 0: above
// gamma_dot_f the law is then Bingham's tau = C_w1 + (mu0 / cos theta) gamma_dot, exactly.

#include <algorithm>
#include <cmath>

#include "io/parameter_schema.hpp"
#include "models/rheology/rheology_point.hpp"

namespace freshflow {

struct Vgm {
  static constexpr const char* name = "vgm";
  struct Params {
    double mu0 = 1.0;                 ///< basic viscosity, Pa s
    double gamma_dot_f = 0.2;         ///< shear rate at the shear-failure point, 1/s
    double kappa = 0.0;               ///< shearing-time dependence (dimensionless, per (3.18))
    double theta_f = 0.0;             ///< mean particle contact angle, rad
    double phi = 0.0;                 ///< mean inter-particle friction angle, rad
    double c_w1 = 0.0;                ///< shear resistance from the water's surface tension, Pa
    bool pressure_dependence = true;  ///< sigma_n = the local pressure (else 0)
    bool operator==(const Params&) const = default;
  };
  Params p;
  bool operator==(const Vgm&) const = default;

  /// `material.vgm.*` with Table 3.3's names: mu0 (Pa s, > 0), gamma_dot_f (1/s, > 0), kappa
  /// (>= 0), theta_f and phi (rad, in [0, pi/2]), c_w1 (Pa, >= 0), pressure_dependence
  /// (boolean, default true).
  static io::Schema schema();
  /// Reads the schema and checks theta_f + phi < pi/2, so that tan(theta + phi) is finite.
  static Vgm read(io::CaseReader& reader);
  static Vgm from_values(const std::vector<double>& v) {
    return {{v.at(0), v.at(1), v.at(2), v.at(3), v.at(4), v.at(5), v.at(6) != 0.0}};
  }
  std::vector<double> values() const {
    return {
        p.mu0, p.gamma_dot_f, p.kappa, p.theta_f, p.phi, p.c_w1, p.pressure_dependence ? 1.0 : 0.0};
  }

  /// The contact angle theta after `shearing_time` s in shear failure at `shear_rate`.
  double contact_angle(double shear_rate, double shearing_time) const {
    return p.theta_f * std::exp(-p.kappa * shear_rate * shearing_time);
  }
  /// tau_f of (3.19) under the normal stress `pressure` (Pa).
  double failure_stress(double pressure, double theta) const {
    const double sigma_n = p.pressure_dependence ? std::max(pressure, 0.0) : 0.0;
    return sigma_n * std::tan(theta + p.phi) + p.c_w1;
  }
  /// mu of (3.18).
  double viscosity(double shear_rate, double pressure, double shearing_time) const {
    if (shear_rate < p.gamma_dot_f) return failure_stress(pressure, p.theta_f) / p.gamma_dot_f;
    const double theta = contact_angle(shear_rate, shearing_time);
    return p.mu0 / std::cos(theta) + failure_stress(pressure, theta) / shear_rate;
  }
  double stress(double shear_rate, double pressure, double shearing_time) const {
    return viscosity(shear_rate, pressure, shearing_time) * shear_rate;
  }
  double viscosity(const RheologyPoint& at) const {
    return viscosity(at.shear_rate, at.pressure, at.shearing_time);
  }
  /// mu0: the viscosity's high-shear part, mu0 / cos(theta) -> mu0 as the contact angle decays.
  double plastic_viscosity() const { return p.mu0; }
  /// tau_f of (3.19) at zero normal stress: C_w1.
  double unloaded_yield_stress() const { return p.c_w1; }
  /// VGM regularizes its threshold by its own pre-yield branch, not by beta of (3.17).
  double regularization() const { return 0.0; }
  /// The same law with C_w1 = 0.
  Vgm without_yield_stress() const {
    Vgm law = *this;
    law.p.c_w1 = 0.0;
    return law;
  }
  /// Whether a particle at `shear_rate` is in shear failure (its shearing clock runs).
  bool fails(double shear_rate) const { return shear_rate >= p.gamma_dot_f; }
};

}  // namespace freshflow
