// The L-flow's probe (cases/lflow/lflow.hpp; docs/lflow.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "analysis/stop_rule.hpp"
#include "cases/dam_break/dam_break_probe.hpp"
#include "cases/lflow/lflow.hpp"

namespace freshflow {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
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
  LFlowProbe(const LFlowParams& p, double yield_stress, double density, double spacing,
             std::optional<BinghamDeposit> deposit)
      : params_(p),
        stop_(stop_speed_threshold(p.stop_reference_time, yield_stress, density, spacing)),
        deposit_(deposit) {}

  void start(const StepView<D>& v) override { measure(v); }

  void after_step(const StepView<D>& v) override {
    measure(v);
    // The flow's clock starts when the gate opens (at once without a gate).
    if (v.time >= params_.gate_open_time)
      stop_.observe(v.time - params_.gate_open_time, speed_p95_);
  }

  bool finished() const override { return stop_.stopped(); }

  std::vector<std::string> columns() const override {
    return {"flow_distance_m", "bottom_pressure_pa", "speed_p95_m_s"};
  }
  std::vector<double> values() const override { return {distance_, bottom_pressure_, speed_p95_}; }

  void summarize(nlohmann::json& s) const override {
    s["final_flow_distance_m"] = distance_;
    s["stop_time_s"] = stop_.stopped() ? nlohmann::json(stop_.stop_time()) : nlohmann::json();
    s["stop_speed_threshold_m_s"] = stop_.threshold();
    s["speed_p95_m_s"] = speed_p95_;
    s["reached_end"] = reached_end_;
    s["bottom_pressure_detrended_std_pa"] = detrended_std(window_t_, window_p_);
    s["fill_height_m"] = params_.fill_height;
    if (params_.gate_open_time > 0.0) s["gate_open_time_s"] = params_.gate_open_time;
    if (deposit_) {
      auto& theory = s["theory"];
      theory["final_flow_distance_m"] = deposit_runout();
      theory["back_height_m"] = deposit_->back_height_m;
      theory["reached_end"] = deposit_runout() > params_.horizontal_room_length;
    }
  }

  std::vector<std::string> warnings() const override {
    std::vector<std::string> out;
    if (finished_run_ && !stop_.stopped())
      out.push_back(fmt::format(
          "lflow: the flow had not stopped by run.end_time (95th-percentile speed {:.3g} m/s, "
          "stop threshold {:.3g} m/s): final_flow_distance_m is where the front was, not a "
          "run-out",
          speed_p95_, stop_.threshold()));
    if (reached_end_)
      out.push_back(
          "lflow: the mortar reached the end of the horizontal room: its run-out is "
          "longer than the room (as series 3 in the experiment)");
    if (deposit_ && deposit_runout() > params_.horizontal_room_length)
      out.push_back(fmt::format(
          "lflow: the Bingham deposit's run-out theory.final_flow_distance_m = {:.3g} m is "
          "beyond the horizontal room's end wall ({:.3g} m from the gate): the material cannot "
          "stop before it",
          deposit_runout(), params_.horizontal_room_length));
    return out;
  }

  void save(io::ByteWriter& out) const override {
    out.put(distance_), out.put(speed_p95_), out.put(bottom_pressure_);
    out.put(reached_end_), out.put(finished_run_);
    out.put(window_t_), out.put(window_p_);
    stop_.save(out);
  }
  void restore(io::ByteReader& in) override {
    in.get(distance_), in.get(speed_p95_), in.get(bottom_pressure_);
    in.get(reached_end_), in.get(finished_run_);
    in.get(window_t_), in.get(window_p_);
    stop_.restore(in);
  }

 private:
  void measure(const StepView<D>& v) {
    const double front = main_body_front(v.particles, v.spacing).front_m;
    distance_ = std::clamp(front - params_.gate_x(), 0.0, params_.horizontal_room_length);
    reached_end_ = reached_end_ || distance_ >= params_.horizontal_room_length - 0.5 * v.spacing;
    speed_p95_ = fluid_speed_quantile(v.particles, StopRule::kQuantile);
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

  /// The deposit's run-out from the gate face (the theory's x_f is from the back wall).
  double deposit_runout() const { return deposit_->runout_m - params_.gate_x(); }

  LFlowParams params_;
  StopRule stop_;
  std::optional<BinghamDeposit> deposit_;
  double distance_ = 0.0, speed_p95_ = 0.0, bottom_pressure_ = kNaN;
  bool reached_end_ = false, finished_run_ = false;
  std::vector<double> window_t_, window_p_;
};

}  // namespace

template <int D>
std::unique_ptr<Probe<D>> make_lflow_probe(const LFlowParams& p, double yield_stress,
                                           double density, double spacing,
                                           std::optional<BinghamDeposit> deposit) {
  return std::make_unique<LFlowProbe<D>>(p, yield_stress, density, spacing, deposit);
}

/// The fill's area per unit width, fill_height x vertical_room_length, spread from the vertical
/// room's back wall (the theory's symmetry plane) over the floor, under the vertical room's front
/// wall.
template <int D>
std::optional<BinghamDeposit> lflow_deposit_theory(const LFlowParams& p, const CaseContext& c) {
  const auto& law = c.material.rheology;
  if (!std::holds_alternative<RegularizedBingham>(law) || unloaded_yield_stress(law) <= 0.0 ||
      c.wall.active() || c.aggregate_fill)
    return std::nullopt;
  const double width = D == 3 ? p.width : std::numeric_limits<double>::infinity();
  const auto deposit =
      bingham_deposit_channel(p.fill_height * p.vertical_room_length, unloaded_yield_stress(law),
                              c.material.density, c.run.gravity, width);
  // A deposit higher than the opening under the vertical room's front wall leans on that wall,
  // which the theory does not have (the mortars of the L-flow between no-slip walls).
  if (deposit.back_height_m >= p.horizontal_room_height) return std::nullopt;
  return deposit;
}

template std::unique_ptr<Probe<2>> make_lflow_probe(const LFlowParams&, double, double, double,
                                                    std::optional<BinghamDeposit>);
template std::unique_ptr<Probe<3>> make_lflow_probe(const LFlowParams&, double, double, double,
                                                    std::optional<BinghamDeposit>);
template std::optional<BinghamDeposit> lflow_deposit_theory<2>(const LFlowParams&,
                                                               const CaseContext&);
template std::optional<BinghamDeposit> lflow_deposit_theory<3>(const LFlowParams&,
                                                               const CaseContext&);

}  // namespace freshflow
