#pragma once
// The time step of a particle method, as the driver sees it: I-MPS and WCSPH share
// the particles, neighbours, rheology, walls, geometries, probes, outputs and checkpoints, and
// differ only behind this interface. The driver picks one by `run.method`.

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/particles.hpp"
#include "models/walls/wall_reaction.hpp"
#include "solvers/solver_state.hpp"
#include "solvers/stages.hpp"
#include "solvers/step_stats.hpp"

namespace freshflow {

template <int D>
class Stepper {
 public:
  virtual ~Stepper() = default;

  /// Advances one time step that does not pass `until` (an output, checkpoint or end time).
  /// A fixed-step method ignores it (the driver counts its steps); an adaptive one clips its
  /// step so that the run lands on `until` exactly. Throws RunError when the step fails.
  virtual void step(double until) = 0;
  /// The names of the step's stages, in the order step() runs them (docs/stages.md).
  virtual std::vector<std::string> stage_names() const = 0;
  /// Calls `hook` before or after every run of the named stage (stages.hpp); throws
  /// std::invalid_argument for a stage this method's step does not have.
  virtual void add_hook(std::string_view stage, HookPoint point, StageHook<D> hook) = 0;
  /// Whether the step is adaptive (WCSPH) or fixed at `run.time_step` (I-MPS).
  virtual bool adaptive() const = 0;

  virtual const Particles<D>& particles() const = 0;
  virtual double time() const = 0;
  virtual long step_index() const = 0;
  /// The last step's dt (before the first step: the fixed or initial step).
  virtual double time_step() const = 0;
  virtual const StepStats& stats() const = 0;
  /// Force and torque of the fluid on each wall motion, from the last step.
  virtual std::span<const WallReaction<D>> wall_reactions() const = 0;

  /// The state to checkpoint, and the way back to it (same case, same particle count).
  virtual SolverState<D> state() const = 0;
  virtual void restore(SolverState<D> state) = 0;
  /// Drops what the solves keep from step to step beyond the state (a multigrid hierarchy, a
  /// two-level coarse space, `solver.*.amg_setup_interval`), so that the next step sets them up
  /// as a solver restored from a checkpoint does: called when a checkpoint is written, it makes
  /// the run and one resumed from that checkpoint continue bit-identically.
  virtual void forget_kept_setups() {}

  /// The method's own numbers for the run's log line (n0; h, c0, ...).
  virtual std::string describe() const = 0;
  /// Warnings that follow from the configuration alone (a capped viscosity, ...).
  virtual std::vector<std::string> warnings() const { return {}; }
};

}  // namespace freshflow
