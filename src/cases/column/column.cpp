#include "cases/column/column.hpp"

#include <cmath>

namespace freshflow {
namespace {

template <int D>
class ColumnProbe final : public Probe<D> {
 public:
  ColumnProbe(const ColumnParams& p, double density, double gravity)
      : params_(p), density_(density), gravity_(gravity) {}

  void start(const StepView<D>& view) override {
    initial_ = view.particles.position;
    measure(view);
  }

  void after_step(const StepView<D>& view) override {
    measure(view);
    for (std::size_t i = 0; i < initial_.size(); ++i)
      if (view.particles.type[i] == ParticleType::Fluid)
        max_drift_ = std::max(max_drift_, (view.particles.position[i] - initial_[i]).norm());
    if (view.time >= 0.8 * view.end_time - 0.5 * view.time_step) {
      pressure_sum_ += bottom_pressure_;
      ++pressure_samples_;
    }
  }

  std::vector<std::string> columns() const override {
    return {"bottom_pressure_pa", "max_drift_m"};
  }
  std::vector<double> values() const override { return {bottom_pressure_, max_drift_}; }

  void summarize(nlohmann::json& summary) const override {
    const double spacing = spacing_;
    summary["bottom_pressure_pa"] = pressure_samples_ ? pressure_sum_ / pressure_samples_ : 0.0;
    summary["max_drift_m"] = max_drift_;
    summary["max_drift_spacings"] = max_drift_ / spacing;
    summary["theory"]["bottom_pressure_pa"] =
        density_ * gravity_ * (params_.height - 0.5 * spacing);
  }

  void save(io::ByteWriter& out) const override {
    out.put(spacing_), out.put(initial_), out.put(bottom_pressure_), out.put(max_drift_);
    out.put(pressure_sum_), out.put(pressure_samples_);
  }
  void restore(io::ByteReader& in) override {
    in.get(spacing_), in.get(initial_), in.get(bottom_pressure_), in.get(max_drift_);
    in.get(pressure_sum_), in.get(pressure_samples_);
  }

 private:
  void measure(const StepView<D>& view) {
    spacing_ = view.spacing;
    double sum = 0.0;
    int count = 0;
    const auto& p = view.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.type[i] == ParticleType::Fluid && p.position[i][D - 1] < view.spacing) {
        sum += p.pressure[i];
        ++count;
      }
    bottom_pressure_ = count ? sum / count : 0.0;
  }

  ColumnParams params_;
  double density_, gravity_;
  double spacing_ = 0.0;
  std::vector<Vec<D>> initial_;
  double bottom_pressure_ = 0.0;
  double max_drift_ = 0.0;
  double pressure_sum_ = 0.0;
  long pressure_samples_ = 0;
};

}  // namespace

template <int D>
CaseParticles<D> build_column(const ColumnParams& p, double spacing, int layers) {
  Vec<D> block = Vec<D>::Constant(p.width);
  if constexpr (D == 3) block[1] = p.depth;
  block[D - 1] = p.height;
  Vec<D> tank = block;
  tank[D - 1] += layers * spacing;  // the walls rise `layers` spacings above the fluid
  return build_block_in_open_tank<D>(block, tank, spacing, layers, p.height);
}

template <int D>
std::unique_ptr<Probe<D>> make_column_probe(const ColumnParams& p, double density, double gravity) {
  return std::make_unique<ColumnProbe<D>>(p, density, gravity);
}

template CaseParticles<2> build_column(const ColumnParams&, double, int);
template CaseParticles<3> build_column(const ColumnParams&, double, int);
template std::unique_ptr<Probe<2>> make_column_probe(const ColumnParams&, double, double);
template std::unique_ptr<Probe<3>> make_column_probe(const ColumnParams&, double, double);

}  // namespace freshflow
