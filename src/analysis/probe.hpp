#pragma once
// Probes measure a run as it goes: they attach to the end of each step,
// add columns to timeseries.csv and headline numbers (with their theory) to summary.json.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "core/particles.hpp"
#include "io/byte_stream.hpp"
#include "models/walls/wall_reaction.hpp"
#include "solvers/step_stats.hpp"

namespace freshflow {

/// What a probe may look at after a step.
template <int D>
struct StepView {
  const Particles<D>& particles;
  double time;
  long step;
  double time_step;
  double end_time;
  double spacing;
  const StepStats& stats;
  std::span<const WallReaction<D>> wall_reactions;  ///< per wall motion, from the last step
};

template <int D>
class Probe {
 public:
  virtual ~Probe() = default;
  /// Called once before the first step, with the initial state.
  virtual void start(const StepView<D>& /*view*/) {}
  /// Called after every step.
  virtual void after_step(const StepView<D>& view) = 0;
  /// Names of this probe's timeseries.csv columns, and their current values.
  virtual std::vector<std::string> columns() const { return {}; }
  virtual std::vector<double> values() const { return {}; }
  /// Adds the headline numbers to summary.json, with the theory under summary["theory"].
  virtual void summarize(nlohmann::json& summary) const = 0;
  /// Writes this probe's profiles (CSV) into `dir` at the end of the run.
  virtual void write_profiles(const std::filesystem::path& /*dir*/) const {}
  /// True once the probe has seen what it measures to its end (the L-flow has stopped): the
  /// run then ends before run.end_time, as the thesis's runs do (Section 3.6.2).
  virtual bool finished() const { return false; }
  /// What the user should be warned of, as the run stands (summary.json `warnings`, log.txt).
  virtual std::vector<std::string> warnings() const { return {}; }
  /// Writes everything the next after_step() reads (averaging windows, reference positions,
  /// the current values) for a checkpoint; restore() reads it back in the same order, so a
  /// resumed run continues as if it had never stopped (docs/checkpoints.md).
  virtual void save(io::ByteWriter& out) const = 0;
  virtual void restore(io::ByteReader& in) = 0;
};

}  // namespace freshflow
