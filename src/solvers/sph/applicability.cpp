#include "solvers/sph/applicability.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace freshflow {

double bingham_speed_estimate(const ApplicabilityInput& in) {
  const double driving = in.density * in.gravity * in.length - in.yield_stress;
  if (driving <= 0.0 || in.plastic_viscosity <= 0.0) return 0.0;
  return driving * driving / (2.0 * in.density * in.gravity * in.plastic_viscosity);
}

Applicability assess_applicability(const ApplicabilityInput& in) {
  Applicability a{in, 0.1 * in.sound_speed, std::nullopt};
  if (in.gravity > 0.0 && in.length > 0.0) a.estimate = bingham_speed_estimate(in);
  return a;
}

std::optional<std::string> estimate_warning(const Applicability& a) {
  if (a.estimate_within()) return std::nullopt;
  return fmt::format(
      "WCSPH is outside its range (thesis (3.34)): the largest speed of a gravity-driven flow "
      "from L = {:g} m, (rho g L - tau_b)^2 / (2 rho g mu_b) = {:.3g} m/s (3.33), exceeds "
      "0.1 c0 = {:.3g} m/s, so the Mach number may pass 0.1 and the fluid compress; the thesis "
      "recommends I-MPS (run.method = \"imps\") here",
      a.input.length, *a.estimate, a.limit_speed);
}

std::optional<std::string> measured_speed_warning(const Applicability& a, double max_speed) {
  if (max_speed <= a.limit_speed) return std::nullopt;
  return fmt::format(
      "WCSPH is outside its range (Mach number above 0.1): the largest fluid speed reached "
      "{:.3g} m/s, above 0.1 c0 = {:.3g} m/s (c0 = {:.3g} m/s, sph.sound_speed or thesis "
      "(3.31)); compression errors grow as the Mach number squared",
      max_speed, a.limit_speed, a.input.sound_speed);
}

namespace {

template <int D>
class ApplicabilityProbe final : public Probe<D> {
 public:
  explicit ApplicabilityProbe(const Applicability& a) : a_(a) {}

  void after_step(const StepView<D>& view) override {
    time_step_ = view.time_step;
    speed_ = view.stats.max_speed;
    max_speed_ = std::max(max_speed_, speed_);
  }
  std::vector<std::string> columns() const override { return {"time_step_s", "mach_number"}; }
  std::vector<double> values() const override {
    return {time_step_, a_.input.sound_speed > 0.0 ? speed_ / a_.input.sound_speed : 0.0};
  }
  void summarize(nlohmann::json& s) const override {
    auto& w = s["wcsph"];
    w["sound_speed_m_s"] = a_.input.sound_speed;
    w["characteristic_length_m"] = a_.input.length;
    w["mach_limit_speed_m_s"] = a_.limit_speed;
    if (a_.estimate) w["u_max_estimate_m_s"] = *a_.estimate;
    w["criterion_3_34_satisfied"] = a_.estimate_within();
    w["max_speed_m_s"] = max_speed_;
    w["max_mach_number"] = a_.input.sound_speed > 0.0 ? max_speed_ / a_.input.sound_speed : 0.0;
    w["max_speed_within_limit"] = max_speed_ <= a_.limit_speed;
  }
  std::vector<std::string> warnings() const override {
    std::vector<std::string> out;
    if (auto w = estimate_warning(a_)) out.push_back(*w);
    if (auto w = measured_speed_warning(a_, max_speed_)) out.push_back(*w);
    return out;
  }
  void save(io::ByteWriter& out) const override {
    out.put(time_step_), out.put(speed_), out.put(max_speed_);
  }
  void restore(io::ByteReader& in) override {
    in.get(time_step_), in.get(speed_), in.get(max_speed_);
  }

 private:
  Applicability a_;
  double time_step_ = 0.0, speed_ = 0.0, max_speed_ = 0.0;
};

}  // namespace

template <int D>
std::unique_ptr<Probe<D>> make_applicability_probe(const Applicability& a) {
  return std::make_unique<ApplicabilityProbe<D>>(a);
}

template std::unique_ptr<Probe<2>> make_applicability_probe(const Applicability&);
template std::unique_ptr<Probe<3>> make_applicability_probe(const Applicability&);

}  // namespace freshflow
