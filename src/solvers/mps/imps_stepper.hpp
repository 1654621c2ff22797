#pragma once
// I-MPS behind the driver's Stepper interface (solvers/stepper.hpp): a fixed step of
// `run.time_step`, everything forwarded to ImpsSolver.

#include <fmt/format.h>

#include "solvers/mps/imps_solver.hpp"
#include "solvers/stepper.hpp"

namespace freshflow {

template <int D>
class ImpsStepper final : public Stepper<D> {
 public:
  ImpsStepper(ImpsConfig config, CaseParticles<D> geometry)
      : solver_(std::move(config), std::move(geometry)) {}

  void step(double /*until*/) override { solver_.step(); }
  std::vector<std::string> stage_names() const override { return solver_.stage_names(); }
  void add_hook(std::string_view stage, HookPoint point, StageHook<D> hook) override {
    solver_.add_hook(stage, point, std::move(hook));
  }
  bool adaptive() const override { return false; }
  const Particles<D>& particles() const override { return solver_.particles(); }
  double time() const override { return solver_.time(); }
  long step_index() const override { return solver_.step_index(); }
  double time_step() const override { return solver_.time_step(); }
  const StepStats& stats() const override { return solver_.stats(); }
  std::span<const WallReaction<D>> wall_reactions() const override {
    return solver_.wall_reactions();
  }
  SolverState<D> state() const override { return solver_.state(); }
  void restore(SolverState<D> state) override { solver_.restore(std::move(state)); }
  void forget_kept_setups() override { solver_.forget_kept_setups(); }
  std::vector<std::string> warnings() const override { return solver_.warnings(); }
  std::string describe() const override {
    return fmt::format("n0 {:.6g}", solver_.operators().n0());
  }

  const ImpsSolver<D>& solver() const { return solver_; }

 private:
  ImpsSolver<D> solver_;
};

}  // namespace freshflow
