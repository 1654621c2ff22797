#include "analysis/applicability_probe.hpp"

#include <algorithm>

namespace freshflow {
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
