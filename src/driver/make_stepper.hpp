#pragma once
// The driver's choice of method (`run.method`): the case's particles go to I-MPS or WCSPH
// behind one Stepper interface; WCSPH also gets its applicability probe (thesis (3.34)).

#include <memory>
#include <vector>

#include "analysis/probe.hpp"
#include "config/case_config.hpp"
#include "solvers/case_particles.hpp"
#include "solvers/stepper.hpp"

namespace freshflow {

/// The WCSPH sound speed c0: `sph.sound_speed`, else sqrt(200 g L) (3.31) with the geometry's
/// characteristic length L, else (no gravity) ten times the geometry's fastest wall speed, so
/// that the wall's Mach number is 0.1 (docs/wcsph.md).
double wcsph_sound_speed(const config::CaseConfig& config, double gravity);

/// The stepper for `run.method`; for WCSPH it appends its applicability probe to `probes`.
template <int D>
std::unique_ptr<Stepper<D>> make_stepper(const config::CaseConfig& config, const RunParams& run,
                                         CaseParticles<D> particles,
                                         std::vector<std::unique_ptr<Probe<D>>>& probes);

}  // namespace freshflow
