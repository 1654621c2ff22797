#include "driver/make_stepper.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/applicability_probe.hpp"
#include "cases/container.hpp"
#include "core/errors.hpp"
#include "solvers/mps/imps_stepper.hpp"
#include "solvers/sph/tait_eos.hpp"
#include "solvers/sph/wcsph_solver.hpp"

namespace freshflow {

int wall_layers_for_method(const config::CaseConfig& config) {
  if (config.run.method == "wcsph") return 1;
  return wall_layers_for(std::max({config.mps.number_density_radius, config.mps.laplacian_radius,
                                   config.mps.pressure_laplacian_radius}));
}

double characteristic_length(const config::CaseConfig& config) {
  if (const auto* column = std::get_if<ColumnParams>(&config.geometry)) return column->height;
  if (const auto* dam = std::get_if<DamBreakParams>(&config.geometry)) return dam->column_height;
  if (const auto* pipe = std::get_if<PipeParams>(&config.geometry)) return pipe->fill_length;
  if (const auto* lflow = std::get_if<LFlowParams>(&config.geometry)) return lflow->fill_height;
  return 0.0;
}

double wcsph_sound_speed(const config::CaseConfig& config, double gravity) {
  if (config.sph.sound_speed > 0.0) return config.sph.sound_speed;
  const double length = characteristic_length(config);
  if (gravity > 0.0 && length > 0.0) return thesis_sound_speed(gravity, length);
  if (const auto* tc = std::get_if<TaylorCouetteParams>(&config.geometry)) {
    const double wall_speed = std::max(std::abs(tc->inner_omega) * tc->inner_radius,
                                       std::abs(tc->outer_omega) * tc->outer_radius);
    if (wall_speed > 0.0) return 10.0 * wall_speed;
  }
  throw InputError("sph.sound_speed",
                   "this case has neither gravity nor a moving wall to set the speed of sound "
                   "from: give it (m/s)");
}

template <int D>
std::unique_ptr<Stepper<D>> make_stepper(const config::CaseConfig& config, const RunParams& run,
                                         CaseParticles<D> particles,
                                         std::vector<std::unique_ptr<Probe<D>>>& probes) {
  if (config.run.method != "wcsph")
    return std::make_unique<ImpsStepper<D>>(ImpsConfig{run,
                                                       config.mps,
                                                       {config.material},
                                                       config.viscosity_solver,
                                                       config.pressure_solver,
                                                       config.wall},
                                            std::move(particles));
  const double c0 = wcsph_sound_speed(config, run.gravity);
  ApplicabilityInput in;
  in.density = config.material.density;
  in.gravity = run.gravity;
  in.length = characteristic_length(config);
  in.plastic_viscosity = plastic_viscosity(config.material.rheology);
  in.yield_stress = unloaded_yield_stress(config.material.rheology);
  in.sound_speed = c0;
  probes.push_back(make_applicability_probe<D>(assess_applicability(in)));
  return std::make_unique<WcsphSolver<D>>(
      WcsphConfig{run, config.sph, {config.material}, c0, config.wall, config.viscosity_solver},
      std::move(particles));
}

template std::unique_ptr<Stepper<2>> make_stepper(const config::CaseConfig&, const RunParams&,
                                                  CaseParticles<2>,
                                                  std::vector<std::unique_ptr<Probe<2>>>&);
template std::unique_ptr<Stepper<3>> make_stepper(const config::CaseConfig&, const RunParams&,
                                                  CaseParticles<3>,
                                                  std::vector<std::unique_ptr<Probe<3>>>&);

}  // namespace freshflow
