#pragma once
// Where WCSPH applies, thesis (3.31)-(3.34). A gravity-driven flow of a Bingham fluid from a
// height L reaches at most (3.33)
//   u_max = (rho g L - tau_b)^2 / (2 rho g mu_b)      (rho g L > tau_b; else no flow, 0),
// and WCSPH is accurate while the Mach number u/c0 stays below 0.1 (Monaghan 1994), which with
// c0 = sqrt(200 g L) (3.31) is the criterion (3.34): u_max <= sqrt(2 g L). A Newtonian fluid
// is the case tau_b = 0, mu_b = mu. Every WCSPH run checks the estimate before it starts and the
// largest fluid speed it measured as it goes, against 0.1 c0 (with the c0 actually used), and
// warns in log.txt and summary.json when either is out of range.

#include <optional>
#include <string>

namespace freshflow {

struct ApplicabilityInput {
  double density = 0.0;            ///< rho (kg/m3)
  double gravity = 0.0;            ///< g (m/s2); 0: no gravity-driven flow, no (3.33) estimate
  double length = 0.0;             ///< L (m), the case's characteristic length
  double plastic_viscosity = 0.0;  ///< mu_b (Pa s)
  double yield_stress = 0.0;       ///< tau_b (Pa)
  double sound_speed = 0.0;        ///< c0 (m/s) as used
};

struct Applicability {
  ApplicabilityInput input;
  double limit_speed = 0.0;  ///< 0.1 c0 (m/s): sqrt(2 g L) with (3.31)'s c0
  /// (3.33)'s u_max (m/s), when gravity drives the flow.
  std::optional<double> estimate;
  bool estimate_within() const { return !estimate || *estimate <= limit_speed; }
};

/// (3.33) for the input: 0 when rho g L <= tau_b.
double bingham_speed_estimate(const ApplicabilityInput& in);

Applicability assess_applicability(const ApplicabilityInput& in);

/// The warning for (3.34), if the estimate breaks it.
std::optional<std::string> estimate_warning(const Applicability& a);
/// The warning for a measured largest fluid speed above 0.1 c0, if it is.
std::optional<std::string> measured_speed_warning(const Applicability& a, double max_speed);

}  // namespace freshflow
