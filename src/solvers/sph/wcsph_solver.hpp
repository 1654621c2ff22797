#pragma once
// The weakly compressible SPH time step (thesis 3.2; docs/stages.md), as named stages:
//   1. moving walls take their velocity; neighbours of x^n within 2h;
//   2. every `sph.shepard_interval` steps the Shepard filter resets rho (thesis 3.3);
//   3. pressure from the Tait EOS (3.9);
//   4. velocity gradient, shear rate (3.16) and effective viscosity from the rheology law;
//      density rate by the continuity equation (3.4) over the fluid neighbours;
//   5. acceleration: gravity, symmetric pressure gradient (3.12) among fluid particles, viscous
//      term (3.6) with fluid and no-slip wall particles, Monaghan's wall repulsion; a slipping
//      wall's traction from the slip law (slip_wall.hpp, semi-implicit in stage 7);
//   6. the step: (3.26)-(3.28) with the viscous limit and `run.time_step` as upper bound,
//      clipped to land on the driver's next event;
//   7. symplectic Euler: u += dt a (with `sph.viscous_integration = "implicit"` the viscous
//      term is left out of stage 5 and solved here, implicit_viscous_step.hpp), the slip walls'
//      drag on u, x += dt u, rho += dt drho/dt; walls follow their motion; wall particles take
//      a pressure for the outputs.
// The stages' names (docs/stages.md): wall_velocities, neighbors, shepard_filter, pressure,
// rates, slip_walls, accelerations, time_step, advance, check.
// Walls are one layer of repulsive particles (the builders' first layer; the method builds
// no dummy layers). docs/wcsph.md has the choices and the results.

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/neighbor_search.hpp"
#include "core/run_params.hpp"
#include "linalg/sparse_solver.hpp"
#include "models/material.hpp"
#include "models/walls/wall_slip.hpp"
#include "solvers/case_particles.hpp"
#include "solvers/solver_core.hpp"
#include "solvers/sph/cubic_spline.hpp"
#include "solvers/sph/implicit_viscous_step.hpp"
#include "solvers/sph/repulsive_wall.hpp"
#include "solvers/sph/slip_wall.hpp"
#include "solvers/sph/sph_params.hpp"
#include "solvers/sph/tait_eos.hpp"
#include "solvers/sph/time_step.hpp"
#include "solvers/sph/wcsph_particles.hpp"
#include "solvers/step_failure.hpp"
#include "solvers/stepper.hpp"
#include "solvers/wall_guard.hpp"

namespace freshflow {

struct WcsphConfig {
  RunParams run;
  SphParams sph;
  std::vector<Material> materials;
  double sound_speed = 0.0;  ///< c0 (m/s), resolved (sph.sound_speed or thesis (3.31))
  WallSlip wall_slip;        ///< the fixed walls' slip law (`wall.*`)
  linalg::SparseSolverParams viscosity_solver;  ///< `solver.viscosity.*`, implicit viscosity only
};

template <int D>
class WcsphSolver final : public Stepper<D>, private SolverCore<D> {
 public:
  WcsphSolver(WcsphConfig config, CaseParticles<D> geometry);
  WcsphSolver(const WcsphSolver&) = delete;  // the stages point into it
  WcsphSolver& operator=(const WcsphSolver&) = delete;

  void step(double until) override;
  std::vector<std::string> stage_names() const override { return stages_.names(); }
  void add_hook(std::string_view stage, HookPoint point, StageHook<D> hook) override {
    stages_.add_hook(stage, point, std::move(hook));
  }
  bool adaptive() const override { return true; }
  const Particles<D>& particles() const override { return particles_; }
  double time() const override { return time_; }
  long step_index() const override { return step_; }
  double time_step() const override { return dt_; }
  const StepStats& stats() const override { return stats_; }
  std::span<const WallReaction<D>> wall_reactions() const override { return reactions_; }
  SolverState<D> state() const override;
  void restore(SolverState<D> state) override;
  void forget_kept_setups() override { implicit_viscosity_.forget_kept_setups(); }
  std::string describe() const override;
  std::vector<std::string> warnings() const override;

  const std::vector<double>& density() const { return density_; }
  const std::vector<double>& viscosity() const { return particles_.viscosity; }
  const SphSlipWall<D>& slip_wall() const { return slip_; }
  double smoothing_length() const { return kernel_.h; }
  double sound_speed() const { return config_.sound_speed; }

 private:
  void find_neighbors();
  /// Whether a particle of this type enters the fluid's sums: fluid, the first wall layer, and
  /// every wall layer when the walls are extrapolated.
  bool takes_part(ParticleType t) const {
    return is_fluid(t) || is_repulsive_wall(t) ||
           (config_.sph.extrapolated_walls && t == ParticleType::DummyWall);
  }
  void shepard_filter();         // stage 2
  void update_pressure();        // stage 3 (and after stage 7, for the outputs)
  void update_wall_pressure();   // stage 3 with slipping or extrapolated walls, and after 7
  void rates();                  // stage 4
  void accelerations();          // stage 5
  double adaptive_step() const;  // stage 6, before clipping
  void measure_wall_reactions();
  void advance(double dt);          // stage 7
  void solve_viscosity(double dt);  // stage 7, sph.viscous_integration = "implicit"
  void check_state() const;
  void set_particle_constants();
  void build_stages();
  /// The step being taken, its end time once the step is chosen (step_failure.hpp).
  StepWindow window() const { return {step_ + 1, time_, step_end_}; }
  [[noreturn]] void fail(const std::string& what, std::size_t particle) const {
    fail_step(what, window(), particles_, particle);
  }

  using Core = SolverCore<D>;
  using Core::gravity_;
  using Core::motions_;
  using Core::particles_;
  using Core::set_motions_at;

  WcsphConfig config_;
  CubicSpline<D> kernel_;
  RepulsiveWall wall_;
  SphSlipWall<D> slip_;
  SphImplicitViscosity<D> implicit_viscosity_;
  NeighborSearch<D> search_;
  std::vector<TaitEos> eos_;     // per material
  std::vector<double> rho0_;     // rest density of each particle
  std::vector<double> mass_;     // rho0 l0^d
  std::vector<double> density_;  // rho, advanced by (3.4)
  std::vector<double> density_rate_;
  std::vector<Eigen::Matrix<double, D, D>> velocity_gradient_;
  std::vector<Vec<D>> acceleration_;
  std::vector<double> courant_term_;  // max_j |h u_ij.r_ij / r_ij^2| of (3.28)
  /// What a fluid particle's viscous term and velocity gradient see of each wall particle: its
  /// own velocity, or, extrapolated, the no-slip ghost 2 v_w - (the fluid's velocity there).
  std::vector<Vec<D>> wall_ghost_velocity_;
  const Vec<D>& seen_velocity(std::size_t j) const {
    return config_.sph.extrapolated_walls && is_wall(particles_.type[j]) ? wall_ghost_velocity_[j]
                                                                         : particles_.velocity[j];
  }
  std::vector<std::uint8_t> needs_neighbors_;
  double dt_ = 0.0;
  StageList<D> stages_;
  double until_ = 0.0;  // the driver's next event, for stage "time_step"
  ClippedStep clipped_{};
  double step_end_ = std::numeric_limits<double>::quiet_NaN();  // t^n + dt once chosen
  std::vector<WallReaction<D>> reactions_;
  WallGuardRecord walls_;  // what the wall guard did (solvers/wall_guard.hpp)
  WallNormals<D> wall_normals_;
  void update_wall_normals();  // from a search of the walls alone: they have no lists here
  void guard_walls();
  double time_ = 0.0;
  long step_ = 0;
  StepStats stats_;
};

}  // namespace freshflow
