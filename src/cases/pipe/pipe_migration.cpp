#include "cases/pipe/pipe_migration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "cases/pipe/pipe.hpp"

namespace freshflow {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Members over fluid particles, NaN where there is no fluid.
double fraction(long members, long fluid) {
  return fluid > 0 ? static_cast<double>(members) / static_cast<double>(fluid) : kNaN;
}

template <int D>
class PipeMigrationProbe final : public Probe<D> {
 public:
  PipeMigrationProbe(double radius, std::vector<int> body_class, int classes, double spacing)
      : radius_(radius),
        inner_radius_(D == 2 ? 0.5 * radius : radius / std::sqrt(2.0)),
        body_class_(std::move(body_class)),
        classes_(classes),
        spacing_(spacing),
        mean_radius_(static_cast<std::size_t>(classes), kNaN) {}

  void start(const StepView<D>& view) override { measure(view); }
  void after_step(const StepView<D>& view) override {
    measure(view);
    if (view.time >= view.end_time - 1.0 - 1e-9 && std::isfinite(wall_layer_))
      layer_sum_ += wall_layer_, ++layer_samples_;
  }

  std::vector<std::string> columns() const override {
    std::vector<std::string> out{"ca_fraction_inner", "ca_fraction_outer", "ca_fraction_upper",
                                 "ca_fraction_lower"};
    for (int k = 1; k <= classes_; ++k) out.push_back(fmt::format("ca_mean_radius_class{}_m", k));
    out.push_back("wall_layer_thickness_m");
    return out;
  }
  std::vector<double> values() const override {
    std::vector<double> out{inner_, outer_, upper_, lower_};
    out.insert(out.end(), mean_radius_.begin(), mean_radius_.end());
    out.push_back(wall_layer_);
    return out;
  }

  void summarize(nlohmann::json& s) const override {
    s["wall_layer_thickness_m"] =
        layer_samples_ > 0 ? nlohmann::json(layer_sum_ / static_cast<double>(layer_samples_))
                           : nlohmann::json(nullptr);
  }

  void save(io::ByteWriter& out) const override {
    out.put(layer_sum_);
    out.put(layer_samples_);
  }
  void restore(io::ByteReader& in) override {
    in.get(layer_sum_);
    in.get(layer_samples_);
  }

 private:
  void measure(const StepView<D>& view) {
    const auto& p = view.particles;
    double bottom = std::numeric_limits<double>::infinity(), top = -bottom;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.type[i] == ParticleType::Fluid) {
        bottom = std::min(bottom, p.position[i][D - 1]);
        top = std::max(top, p.position[i][D - 1]);
      }
    const double middle = 0.5 * (bottom + top);
    const auto bins = static_cast<std::size_t>(std::max(1.0, std::floor(radius_ / spacing_)));
    std::vector<long> bin_fluid(bins, 0), bin_members(bins, 0);
    long fluid[4] = {0, 0, 0, 0}, members[4] = {0, 0, 0, 0};  // inner, outer, upper, lower
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.type[i] != ParticleType::Fluid) continue;
      const bool member = p.body[i] >= 0;
      const double r = axis_distance<D>(p.position[i]);
      const int radial = r < inner_radius_ ? 0 : 1;
      const int vertical = p.position[i][D - 1] >= middle ? 2 : 3;
      for (int region : {radial, vertical}) ++fluid[region], members[region] += member;
      const auto bin =
          std::min(bins - 1, static_cast<std::size_t>(std::max(0.0, (radius_ - r) / spacing_)));
      ++bin_fluid[bin], bin_members[bin] += member;
    }
    inner_ = fraction(members[0], fluid[0]);
    outer_ = fraction(members[1], fluid[1]);
    upper_ = fraction(members[2], fluid[2]);
    lower_ = fraction(members[3], fluid[3]);
    // the wall layer: from the wall inwards, the bins below half the column's mean fraction
    const double half_mean = 0.5 * fraction(members[0] + members[1], fluid[0] + fluid[1]);
    wall_layer_ = kNaN;
    for (std::size_t k = 0; k < bins; ++k)
      if (bin_fluid[k] > 0 && fraction(bin_members[k], bin_fluid[k]) >= half_mean) {
        wall_layer_ = static_cast<double>(k) * spacing_;
        break;
      }
    std::vector<double> sum(static_cast<std::size_t>(classes_), 0.0);
    std::vector<int> count(static_cast<std::size_t>(classes_), 0);
    for (std::size_t b = 0; b < p.bodies.size() && b < body_class_.size(); ++b) {
      Vec<D> centre;
      for (int a = 0; a < D; ++a) centre[a] = p.bodies[b].centre[a];
      const auto k = static_cast<std::size_t>(body_class_[b]);
      sum[k] += axis_distance<D>(centre), ++count[k];
    }
    for (std::size_t k = 0; k < sum.size(); ++k)
      mean_radius_[k] = count[k] > 0 ? sum[k] / count[k] : kNaN;
  }

  double radius_, inner_radius_;
  std::vector<int> body_class_;
  int classes_;
  double spacing_;
  double inner_ = kNaN, outer_ = kNaN, upper_ = kNaN, lower_ = kNaN, wall_layer_ = kNaN;
  std::vector<double> mean_radius_;
  double layer_sum_ = 0.0;
  long layer_samples_ = 0;
};

}  // namespace

template <int D>
std::unique_ptr<Probe<D>> make_pipe_migration_probe(double radius, std::vector<int> body_class,
                                                    int classes, double spacing) {
  return std::make_unique<PipeMigrationProbe<D>>(radius, std::move(body_class), classes, spacing);
}

template std::unique_ptr<Probe<2>> make_pipe_migration_probe<2>(double, std::vector<int>, int,
                                                                double);
template std::unique_ptr<Probe<3>> make_pipe_migration_probe<3>(double, std::vector<int>, int,
                                                                double);

}  // namespace freshflow
