#include "driver/make_stepper.hpp"

#include "analysis/applicability_probe.hpp"
#include "core/errors.hpp"
#include "solvers/mps/imps_stepper.hpp"
#include "solvers/sph/tait_eos.hpp"
#include "solvers/sph/wcsph_solver.hpp"

namespace freshflow {

double wcsph_sound_speed(const config::CaseConfig& config, double gravity) {
  if (config.sph.sound_speed > 0.0) return config.sph.sound_speed;
  const double length = config.geometry->characteristic_length();
  if (gravity > 0.0 && length > 0.0) return thesis_sound_speed(gravity, length);
  const double wall_speed = config.geometry->characteristic_speed();
  if (wall_speed > 0.0) return 10.0 * wall_speed;
  throw InputError("sph.sound_speed",
                   "this case has neither gravity nor a moving wall to set the speed of sound "
                   "from: give it (m/s)");
}

template <int D>
std::unique_ptr<Stepper<D>> make_stepper(const config::CaseConfig& config, const RunParams& run,
                                         CaseParticles<D> particles,
                                         std::vector<std::unique_ptr<Probe<D>>>& probes) {
  if (config.run.method != "wcsph")
    return std::make_unique<ImpsStepper<D>>(
        ImpsConfig{run, config.mps, config.materials(), config.viscosity_solver,
                   config.pressure_solver, config.wall},
        std::move(particles));
  const double c0 = wcsph_sound_speed(config, run.gravity);
  ApplicabilityInput in;
  in.density = config.material.density;
  in.gravity = run.gravity;
  in.length = config.geometry->characteristic_length();
  in.plastic_viscosity = plastic_viscosity(config.material.rheology);
  in.yield_stress = unloaded_yield_stress(config.material.rheology);
  in.sound_speed = c0;
  probes.push_back(make_applicability_probe<D>(assess_applicability(in)));
  return std::make_unique<WcsphSolver<D>>(
      WcsphConfig{run, config.sph, config.materials(), c0, config.wall, config.viscosity_solver},
      std::move(particles));
}

template std::unique_ptr<Stepper<2>> make_stepper(const config::CaseConfig&, const RunParams&,
                                                  CaseParticles<2>,
                                                  std::vector<std::unique_ptr<Probe<2>>>&);
template std::unique_ptr<Stepper<3>> make_stepper(const config::CaseConfig&, const RunParams&,
                                                  CaseParticles<3>,
                                                  std::vector<std::unique_ptr<Probe<3>>>&);

}  // namespace freshflow
