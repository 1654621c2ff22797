#include "solvers/sph/applicability.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace freshflow {

double bingham_speed_estimate(const ApplicabilityInput& in) {
  const double driving = in.density * in.gravity * in.length - in.yield_stress;
  if (driving <= 0.0 || in.plastic_viscosity <= 0.0) return 0.0;
  return driving * driving / (2.0 * in.density * in.gravity * in.plastic_viscosity);
}

Applicability assess_applicability(const ApplicabilityInput& in) {
  Applicability a{in, 0.1 * in.sound_speed, std::nullopt};
  if (in.gravity > 0.0 && in.length > 0.0) a.estimate = bingham_speed_estimate(in);
  return a;
}

std::optional<std::string> estimate_warning(const Applicability& a) {
  if (a.estimate_within()) return std::nullopt;
  return fmt::format(
      "WCSPH is outside its range (thesis (3.34)): the largest speed of a gravity-driven flow "
      "from L = {:g} m, (rho g L - tau_b)^2 / (2 rho g mu_b) = {:.3g} m/s (3.33), exceeds "
      "0.1 c0 = {:.3g} m/s, so the Mach number may pass 0.1 and the fluid compress; the thesis "
      "recommends I-MPS (run.method = \"imps\") here",
      a.input.length, *a.estimate, a.limit_speed);
}

std::optional<std::string> measured_speed_warning(const Applicability& a, double max_speed) {
  if (max_speed <= a.limit_speed) return std::nullopt;
  return fmt::format(
      "WCSPH is outside its range (Mach number above 0.1): the largest fluid speed reached "
      "{:.3g} m/s, above 0.1 c0 = {:.3g} m/s (c0 = {:.3g} m/s, sph.sound_speed or thesis "
      "(3.31)); compression errors grow as the Mach number squared",
      max_speed, a.limit_speed, a.input.sound_speed);
}

}  // namespace freshflow
