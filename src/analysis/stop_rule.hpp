#pragma once
// When a yield-stress flow has stopped (L-flow, dam break; docs/lflow.md, "What is measured").
//
// The thesis's criterion (Section 3.6.2) calls a particle stopped when its speed is below
//   u_stop = dt_ref tau_y / (rho l0),
// with dt_ref its I-MPS step (1 ms), tau_y the yield stress, rho the density and l0 the spacing.
// The flow counts as stopped at the first time t_s >= 0.5 s from which the 95th percentile of the
// fluid particles' speeds stays below u_stop for 0.5 s (t_s is reported; the run may end at
// t_s + 0.5 s). The percentile, not the largest speed, so that a few particles spiking (a
// splash, a particle caught in a wall's lattice) do not keep a stopped body "moving": up to 5 %
// of the particles may move without delaying the stop.

#include <cmath>
#include <limits>
#include <string>

#include "core/particles.hpp"
#include "io/byte_stream.hpp"
#include "io/case_reader.hpp"

namespace freshflow {

/// dt_ref of the thesis's stop criterion (Section 3.6.2): its I-MPS step, 1 ms.
inline constexpr double kStopReferenceTime = 1e-3;

/// u_stop = reference_time * yield_stress / (density * spacing), m/s; 0 without a yield stress
/// (such a flow never stops by this rule).
double stop_speed_threshold(double reference_time, double yield_stress, double density,
                            double spacing);

/// Reads dt_ref from `key` (s, > 0, default kStopReferenceTime).
double read_stop_reference_time(io::CaseReader& reader, const std::string& key);

/// The `fraction` quantile of the fluid particles' speeds by nearest rank: the smallest speed
/// that at least `fraction` of them do not exceed (0 with no fluid particle). fraction in (0, 1].
template <int D>
double fluid_speed_quantile(const Particles<D>& particles, double fraction);

/// The stop rule's state, fed one (time, 95th-percentile speed) pair a step.
class StopRule {
 public:
  static constexpr double kSearchStart = 0.5;  ///< s: no stop is looked for before
  static constexpr double kHold = 0.5;         ///< s the speed must stay below the threshold
  static constexpr double kQuantile = 0.95;    ///< of the fluid particles' speeds

  StopRule() = default;
  explicit StopRule(double threshold) : threshold_(threshold) {}

  /// The speed quantile at `time` (after a step); times must increase.
  void observe(double time, double speed_quantile);

  bool stopped() const { return !std::isnan(stop_time_); }
  /// t_s, or NaN while not stopped.
  double stop_time() const { return stop_time_; }
  double threshold() const { return threshold_; }

  void save(io::ByteWriter& out) const;
  void restore(io::ByteReader& in);

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double threshold_ = 0.0;
  double below_since_ = kNaN;
  double stop_time_ = kNaN;
};

}  // namespace freshflow
