#pragma once
// When a run writes a snapshot, a checkpoint, and stops: by step count for a fixed step
// (I-MPS: every round(interval / dt) steps, the last at round(end_time / dt)), by time for an
// adaptive one (WCSPH: at every multiple of the interval and at end_time, which its steps land
// on exactly; `target()` is the event the next step must not pass). Everything is computed from
// the step index and the time alone, so a resumed run keeps the same schedule.

#include <algorithm>
#include <cmath>

#include "core/run_params.hpp"

namespace freshflow {

class RunSchedule {
 public:
  RunSchedule(const RunParams& run, bool adaptive)
      : run_(run),
        adaptive_(adaptive),
        total_steps_(std::lround(run.end_time / run.time_step)),
        output_every_(std::max(1L, std::lround(run.output_interval / run.time_step))),
        checkpoint_every_(std::max(1L, std::lround(run.checkpoint_interval / run.time_step))) {}

  bool done(long step, double time) const {
    return adaptive_ ? time >= run_.end_time : step >= total_steps_;
  }
  /// The time the next step must not pass: the next output, checkpoint or the end.
  double target(double time) const {
    return std::min({next_multiple(time, run_.output_interval),
                     next_multiple(time, run_.checkpoint_interval), run_.end_time});
  }
  bool output_due(long step, double time) const {
    return adaptive_ ? on_multiple(time, run_.output_interval) || done(step, time)
                     : step % output_every_ == 0 || step == total_steps_;
  }
  bool checkpoint_due(long step, double time) const {
    return adaptive_ ? on_multiple(time, run_.checkpoint_interval) || done(step, time)
                     : step % checkpoint_every_ == 0 || step == total_steps_;
  }

 private:
  static double next_multiple(double time, double interval) {
    return (std::floor(time / interval + 1e-9) + 1.0) * interval;
  }
  static bool on_multiple(double time, double interval) {
    return std::abs(time - std::round(time / interval) * interval) <= 1e-9 * interval;
  }

  RunParams run_;
  bool adaptive_;
  long total_steps_, output_every_, checkpoint_every_;
};

}  // namespace freshflow
