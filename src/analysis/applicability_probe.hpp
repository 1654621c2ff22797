#pragma once
// The WCSPH applicability probe: follows a run's largest fluid speed against the criterion of
// solvers/sph/applicability.hpp (thesis (3.34)) and warns when either estimate fails.

#include <memory>

#include "analysis/probe.hpp"
#include "solvers/sph/applicability.hpp"

namespace freshflow {

/// Follows the largest fluid speed and the step of a WCSPH run: timeseries columns
/// `time_step_s` and `mach_number`, summary block `wcsph` (sound speed, L, 0.1 c0, the (3.33)
/// estimate, the largest measured speed and Mach number, both criteria), and the warnings.
template <int D>
std::unique_ptr<Probe<D>> make_applicability_probe(const Applicability& a);

}  // namespace freshflow
