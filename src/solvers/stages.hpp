#pragma once
// A time step as a list of named stages, run in order by one loop (StageList::run), and the
// hooks that code outside a method adds before or after a named stage: a rigid-body update
// after the fluid step, a probe that reads the mid-step state. Each method builds its list
// once (I-MPS and WCSPH: docs/stages.md lists their stages and the equations they apply);
// step() runs it, so a hook needs no edit of either step() function.

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/particles.hpp"

namespace freshflow {

enum class HookPoint { Before, After };

/// What a hook sees: the stage it runs at, the step being taken (counted from 1), its start
/// time t^n and its length dt (WCSPH: known from its `time_step` stage on, the last step's
/// before it), and the particles with the method's working fields at that point. `position` and
/// `velocity` are the fields the step is advancing, which are not always the particles' own:
/// I-MPS's temporary positions r* and its predicted velocity u** (stages "viscosity" to
/// "correct"); WCSPH advances the particles' fields themselves. A hook may change the
/// particles (a rigid body moving its member particles); it must leave their count alone.
template <int D>
struct StageContext {
  std::string_view stage;
  HookPoint point;
  long step;
  double time;
  double time_step;
  Particles<D>& particles;
  const std::vector<Vec<D>>& position;
  const std::vector<Vec<D>>& velocity;
};

template <int D>
using StageHook = std::function<void(const StageContext<D>&)>;

template <int D>
class StageList {
 public:
  /// Appends the stage `name`, which `run` carries out.
  void add(std::string name, std::function<void()> run) {
    stages_.push_back({std::move(name), std::move(run), {}, {}});
  }

  /// The stages' names in the order they run.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& s : stages_) out.push_back(s.name);
    return out;
  }

  /// Calls `hook` before or after every run of `stage`, after the hooks already there; throws
  /// std::invalid_argument, naming the stages there are, for a stage the list does not have.
  void add_hook(std::string_view stage, HookPoint point, StageHook<D> hook) {
    for (auto& s : stages_)
      if (s.name == stage) {
        (point == HookPoint::Before ? s.before : s.after).push_back(std::move(hook));
        return;
      }
    std::string known;
    for (const auto& s : stages_) known += (known.empty() ? "" : ", ") + s.name;
    throw std::invalid_argument("no stage \"" + std::string(stage) + "\" in this step (" + known +
                                ")");
  }

  /// Runs the stages in order with their hooks; context(stage, point) makes a hook's view,
  /// only where a hook is there to see it.
  template <class MakeContext>
  void run(const MakeContext& context) const {
    for (const auto& s : stages_) {
      for (const auto& hook : s.before) hook(context(s.name, HookPoint::Before));
      s.run();
      for (const auto& hook : s.after) hook(context(s.name, HookPoint::After));
    }
  }

 private:
  struct Stage {
    std::string name;
    std::function<void()> run;
    std::vector<StageHook<D>> before, after;
  };
  std::vector<Stage> stages_;
};

}  // namespace freshflow
