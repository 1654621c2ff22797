#include "cases/aggregate_fill.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aggregate/packing.hpp"
#include "cases/segregation_velocity.hpp"
#include "solvers/rigid_clusters.hpp"

namespace freshflow {
namespace {

/// The packing's numbers, SD of its zone sets as the concrete moves, and each size class's
/// segregation velocity.
template <int D>
class AggregateProbe final : public Probe<D> {
 public:
  AggregateProbe(const aggregate::Packing<D>& packing, std::vector<ZoneSet<D>> zones,
                 double spacing)
      : packing_(packing), zones_(std::move(zones)), spacing_(spacing) {
    for (const auto& c : packing_.clusters) body_class_.push_back(c.size_class);
    segregation_.assign(packing_.classes.size(), Vec<D>::Zero());
    sd_.resize(zones_.size());
  }

  void start(const StepView<D>& view) override { measure(view); }
  void after_step(const StepView<D>& view) override { measure(view); }

  /// SD of the zones that have columns; per size class k (from 1) the segregation velocity's
  /// horizontal (x) and vertical components (upward and rightward positive, as the thesis's
  /// Fig. 4.26).
  std::vector<std::string> columns() const override {
    std::vector<std::string> out;
    for (const auto& z : zones_) out.insert(out.end(), z.columns.begin(), z.columns.end());
    for (std::size_t k = 1; k <= segregation_.size(); ++k) {
      out.push_back("segregation_velocity_x_class" + std::to_string(k) + "_m_s");
      out.push_back("segregation_velocity_vertical_class" + std::to_string(k) + "_m_s");
    }
    return out;
  }
  std::vector<double> values() const override {
    std::vector<double> out;
    for (std::size_t s = 0; s < zones_.size(); ++s)
      if (!zones_[s].columns.empty()) out.insert(out.end(), sd_[s].begin(), sd_[s].end());
    for (const auto& v : segregation_) out.push_back(v[0]), out.push_back(v[D - 1]);
    return out;
  }

  void summarize(nlohmann::json& s) const override {
    s["ca_count"] = packing_.clusters.size();
    s["ca_volume_fraction_achieved"] = packing_.volume_fraction;
    s["ca_fineness_modulus"] = packing_.fineness_modulus;
    auto counts = nlohmann::json::array(), fractions = nlohmann::json::array();
    for (const auto& c : packing_.classes)
      counts.push_back(c.clusters), fractions.push_back(c.volume_fraction);
    s["ca_count_per_class"] = counts;
    s["ca_volume_fraction_per_class"] = fractions;
    for (std::size_t z = 0; z < zones_.size(); ++z) {
      auto list = nlohmann::json::array();
      for (double v : sd_[z]) list.push_back(std::isnan(v) ? nlohmann::json() : nlohmann::json(v));
      s[zones_[z].summary_key] = list;
    }
  }

  void save(io::ByteWriter& out) const override {
    for (const auto& z : sd_) out.put(z);
    out.put(segregation_);
  }
  void restore(io::ByteReader& in) override {
    for (auto& z : sd_) in.get(z);
    in.get(segregation_);
  }

 private:
  void measure(const StepView<D>& view) {
    for (std::size_t z = 0; z < zones_.size(); ++z)
      sd_[z] = segregation_degrees(view.particles, zones_[z].boxes);
    segregation_ = segregation_velocity(view.particles, body_class_,
                                        static_cast<int>(segregation_.size()), spacing_);
  }

  aggregate::Packing<D> packing_;
  std::vector<ZoneSet<D>> zones_;
  double spacing_;
  std::vector<int> body_class_;          ///< each cluster's size class
  std::vector<std::vector<double>> sd_;  ///< per zone set, per box
  std::vector<Vec<D>> segregation_;      ///< per size class (segregation_velocity.hpp)
};

}  // namespace

template <int D>
std::unique_ptr<Probe<D>> fill_with_aggregate(CaseParticles<D>& built,
                                              const aggregate::AggregateParams& params,
                                              double aggregate_density, double spacing,
                                              std::optional<std::vector<ZoneSet<D>>> zones,
                                              std::vector<int>* body_classes) {
  auto& particles = built.particles;
  std::vector<std::size_t> fluid;
  std::vector<Vec<D>> points;
  double bottom = std::numeric_limits<double>::infinity(), top = -bottom;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.type[i] == ParticleType::Fluid) {
      fluid.push_back(i), points.push_back(particles.position[i]);
      bottom = std::min(bottom, particles.position[i][D - 1] - 0.5 * spacing);
      top = std::max(top, particles.position[i][D - 1] + 0.5 * spacing);
    }
  const auto packing = aggregate::pack_aggregate<D>(points, spacing, params, params.seed);
  for (std::size_t k = 0; k < fluid.size(); ++k)
    if (packing.body[k] >= 0) {
      particles.material[fluid[k]] = 1;
      particles.body[fluid[k]] = packing.body[k];
    }
  attach_bodies(particles, aggregate_density * std::pow(spacing, D));
  if (body_classes)
    for (const auto& c : packing.clusters) body_classes->push_back(c.size_class);
  if (!zones)
    zones = std::vector<ZoneSet<D>>{{"segregation_degree_thirds",
                                     {"sd_bottom", "sd_middle", "sd_top"},
                                     height_thirds<D>(bottom, top, height_band<D>(bottom, top))}};
  return std::make_unique<AggregateProbe<D>>(packing, std::move(*zones), spacing);
}

template std::unique_ptr<Probe<2>> fill_with_aggregate(CaseParticles<2>&,
                                                       const aggregate::AggregateParams&, double,
                                                       double,
                                                       std::optional<std::vector<ZoneSet<2>>>,
                                                       std::vector<int>*);
template std::unique_ptr<Probe<3>> fill_with_aggregate(CaseParticles<3>&,
                                                       const aggregate::AggregateParams&, double,
                                                       double,
                                                       std::optional<std::vector<ZoneSet<3>>>,
                                                       std::vector<int>*);

}  // namespace freshflow
