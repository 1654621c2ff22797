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

/// Wall layers a method's geometry is built with: I-MPS enough to cover its largest radius
/// (thesis 3.3), WCSPH one layer of repulsive particles.
int wall_layers_for_method(const config::CaseConfig& config);

/// The characteristic length L of (3.31)/(3.34) for the case's geometry: the fluid height of a
/// column, the column height of a dam break; 0 for a Taylor-Couette cell (no gravity in its
/// plane: c0 is then ten times the fastest wall's speed). docs/wcsph.md.
double characteristic_length(const config::CaseConfig& config);

/// The WCSPH sound speed c0: `sph.sound_speed`, else sqrt(200 g L) (3.31), else (no gravity)
/// ten times the fastest wall's speed, so that the wall's Mach number is 0.1.
double wcsph_sound_speed(const config::CaseConfig& config, double gravity);

/// The stepper for `run.method`; for WCSPH it appends its applicability probe to `probes`.
template <int D>
std::unique_ptr<Stepper<D>> make_stepper(const config::CaseConfig& config, const RunParams& run,
                                         CaseParticles<D> particles,
                                         std::vector<std::unique_ptr<Probe<D>>>& probes);

}  // namespace freshflow
