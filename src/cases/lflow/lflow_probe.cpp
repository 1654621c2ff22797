// The L-flow's probe (cases/lflow/lflow.hpp; docs/lflow.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "cases/dam_break/dam_break_probe.hpp"
#include "cases/lflow/lflow.hpp"

namespace freshflow {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The stop is looked for after 0.5 s and must last 0.5 s (docs/lflow.md, "What is measured").
constexpr double kStopSearchStart = 0.5;
constexpr double kStopHold = 0.5;
/// Fig. 3.23's window: the bottom pressure's scatter over the first second.
constexpr double kPressureWindow = 1.0;

/// Standard deviation of y about its least-squares line in t (population, 1/n).
double detrended_std(const std::vector<double>& t, const std::vector<double>& y) {
  const auto n = static_cast<double>(t.size());
  if (t.size() < 3) return kNaN;
  double st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    st += t[k], sy += y[k], stt += t[k] * t[k], sty += t[k] * y[k];
  const double slope = (n * sty - st * sy) / (n * stt - st * st);
  const double intercept = (sy - slope * st) / n;
  double ss = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double r = y[k] - intercept - slope * t[k];
    ss += r * r;
  }
  return std::sqrt(ss / n);
}

template <int D>
class LFlowProbe final : public Probe<D> {
 public:
  LFlowProbe(const LFlowParams& p, double yield_stress, double density)
      : params_(p), yield_stress_(yield_stress), density_(density) {}

  void start(const StepView<D>& v) override { measure(v); }

  void after_step(const StepView<D>& v) override {
    measure(v);
    if (!std::isnan(stop_time_)) return;
    const double threshold = stop_threshold(v.spacing);
    if (v.time >= kStopSearchStart && v.stats.max_speed < threshold) {
      if (std::isnan(below_since_)) below_since_ = v.time;
      if (v.time - below_since_ >= kStopHold - 1e-9 * kStopHold) stop_time_ = below_since_;
    } else {
      below_since_ = kNaN;
    }
  }

  bool finished() const override { return !std::isnan(stop_time_); }

  std::vector<std::string> columns() const override {
    return {"flow_distance_m", "bottom_pressure_pa"};  // the run writes max_speed_m_s
  }
  std::vector<double> values() const override { return {distance_, bottom_pressure_}; }

  void summarize(nlohmann::json& s) const override {
    s["final_flow_distance_m"] = distance_;
    s["stop_time_s"] = std::isnan(stop_time_) ? nlohmann::json() : nlohmann::json(stop_time_);
    s["stop_speed_threshold_m_s"] = stop_threshold(spacing_);
    s["reached_end"] = reached_end_;
    s["bottom_pressure_detrended_std_pa"] = detrended_std(window_t_, window_p_);
    s["fill_height_m"] = params_.fill_height;
  }

  std::vector<std::string> warnings() const override {
    std::vector<std::string> out;
    if (finished_run_ && std::isnan(stop_time_))
      out.push_back(fmt::format(
          "lflow: the flow had not stopped by run.end_time (largest speed {:.3g} m/s, stop "
          "threshold {:.3g} m/s): final_flow_distance_m is where the front was, not a run-out",
          speed_, stop_threshold(spacing_)));
    if (reached_end_)
      out.push_back(
          "lflow: the mortar reached the end of the horizontal room: its run-out is "
          "longer than the room (as series 3 in the experiment)");
    return out;
  }

  void save(io::ByteWriter& out) const override {
    out.put(distance_), out.put(speed_), out.put(bottom_pressure_), out.put(below_since_);
    out.put(stop_time_), out.put(spacing_), out.put(reached_end_), out.put(finished_run_);
    out.put(window_t_), out.put(window_p_);
  }
  void restore(io::ByteReader& in) override {
    in.get(distance_), in.get(speed_), in.get(bottom_pressure_), in.get(below_since_);
    in.get(stop_time_), in.get(spacing_), in.get(reached_end_), in.get(finished_run_);
    in.get(window_t_), in.get(window_p_);
  }

 private:
  double stop_threshold(double spacing) const {
    return params_.stop_reference_time * yield_stress_ / (density_ * spacing);
  }

  void measure(const StepView<D>& v) {
    spacing_ = v.spacing;
    const double front = main_body_front(v.particles, v.spacing).front_m;
    distance_ = std::clamp(front - params_.gate_x(), 0.0, params_.horizontal_room_length);
    reached_end_ = reached_end_ || distance_ >= params_.horizontal_room_length - 0.5 * v.spacing;
    speed_ = v.stats.max_speed;
    bottom_pressure_ = centre_bottom_pressure(v);
    if (v.time <= kPressureWindow + 1e-9 && !std::isnan(bottom_pressure_))
      window_t_.push_back(v.time), window_p_.push_back(bottom_pressure_);
    finished_run_ = v.time >= v.end_time - 1e-9 * v.end_time;
  }

  /// Mean pressure of the lowest row's fluid particles within one spacing of the vertical
  /// room's centre line (2 in 2D, 4 in 3D on the initial lattice).
  double centre_bottom_pressure(const StepView<D>& v) const {
    const auto& x = v.particles.position;
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < v.particles.size(); ++i) {
      if (v.particles.type[i] != ParticleType::Fluid || x[i][D - 1] >= v.spacing) continue;
      if (std::abs(x[i][0] - 0.5 * params_.vertical_room_length) >= v.spacing) continue;
      if (D == 3 && std::abs(x[i][1] - 0.5 * params_.width) >= v.spacing) continue;
      sum += v.particles.pressure[i], ++n;
    }
    return n > 0 ? sum / n : kNaN;
  }

  LFlowParams params_;
  double yield_stress_, density_;
  double distance_ = 0.0, speed_ = 0.0, bottom_pressure_ = kNaN;
  double below_since_ = kNaN, stop_time_ = kNaN, spacing_ = 0.0;
  bool reached_end_ = false, finished_run_ = false;
  std::vector<double> window_t_, window_p_;
};

}  // namespace

template <int D>
std::unique_ptr<Probe<D>> make_lflow_probe(const LFlowParams& p, double yield_stress,
                                           double density) {
  return std::make_unique<LFlowProbe<D>>(p, yield_stress, density);
}

template std::unique_ptr<Probe<2>> make_lflow_probe(const LFlowParams&, double, double);
template std::unique_ptr<Probe<3>> make_lflow_probe(const LFlowParams&, double, double);

}  // namespace freshflow
