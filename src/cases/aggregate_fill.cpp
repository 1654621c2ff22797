#include "cases/aggregate_fill.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "aggregate/packing.hpp"
#include "cases/segregation_velocity.hpp"
#include "solvers/rigid_clusters.hpp"

namespace freshflow {
namespace {

/// The packing's numbers, and SD of the fill's bottom, middle and top thirds as it moves.
template <int D>
class AggregateProbe final : public Probe<D> {
 public:
  AggregateProbe(const aggregate::Packing<D>& packing, double bottom, double top, double spacing)
      : packing_(packing), bottom_(bottom), top_(top), spacing_(spacing) {
    for (const auto& c : packing_.clusters) body_class_.push_back(c.size_class);
    segregation_.assign(packing_.classes.size(), Vec<D>::Zero());
  }

  void start(const StepView<D>& view) override { measure(view); }
  void after_step(const StepView<D>& view) override { measure(view); }

  /// SD of the thirds; per size class k (from 1) the segregation velocity's horizontal (x) and
  /// vertical components (upward and rightward positive, as the thesis's Fig. 4.26).
  std::vector<std::string> columns() const override {
    std::vector<std::string> out{"sd_bottom", "sd_middle", "sd_top"};
    for (std::size_t k = 1; k <= segregation_.size(); ++k) {
      out.push_back("segregation_velocity_x_class" + std::to_string(k) + "_m_s");
      out.push_back("segregation_velocity_vertical_class" + std::to_string(k) + "_m_s");
    }
    return out;
  }
  std::vector<double> values() const override {
    std::vector<double> out{sd_[0], sd_[1], sd_[2]};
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
    s["segregation_degree_thirds"] = {sd_[0], sd_[1], sd_[2]};
  }

  void save(io::ByteWriter& out) const override {
    for (double v : sd_) out.put(v);
    out.put(segregation_);
  }
  void restore(io::ByteReader& in) override {
    for (double& v : sd_) in.get(v);
    in.get(segregation_);
  }

 private:
  /// (4.21) by lattice counts: phi_zone = members / fluid particles in the zone, over the
  /// fill's initial thirds in height.
  void measure(const StepView<D>& view) {
    const auto& p = view.particles;
    std::array<double, 3> members{}, all{};
    double members_total = 0.0, all_total = 0.0;
    const double third = (top_ - bottom_) / 3.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.type[i] != ParticleType::Fluid) continue;
      const int zone = std::clamp(static_cast<int>((p.position[i][D - 1] - bottom_) / third), 0, 2);
      const double member = p.body[i] >= 0 ? 1.0 : 0.0;
      members[zone] += member, all[zone] += 1.0, members_total += member, all_total += 1.0;
    }
    const double mean = members_total / all_total;
    for (int z = 0; z < 3; ++z)
      sd_[z] = all[z] > 0.0 && mean > 0.0 ? members[z] / all[z] / mean
                                          : std::numeric_limits<double>::quiet_NaN();
    segregation_ =
        segregation_velocity(p, body_class_, static_cast<int>(segregation_.size()), spacing_);
  }

  aggregate::Packing<D> packing_;
  double bottom_, top_, spacing_;
  std::vector<int> body_class_;  ///< each cluster's size class
  std::array<double, 3> sd_{};
  std::vector<Vec<D>> segregation_;  ///< per size class (segregation_velocity.hpp)
};

}  // namespace

template <int D>
std::unique_ptr<Probe<D>> fill_with_aggregate(CaseParticles<D>& built,
                                              const aggregate::AggregateParams& params,
                                              double aggregate_density, double spacing) {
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
  return std::make_unique<AggregateProbe<D>>(packing, bottom, top, spacing);
}

template std::unique_ptr<Probe<2>> fill_with_aggregate(CaseParticles<2>&,
                                                       const aggregate::AggregateParams&, double,
                                                       double);
template std::unique_ptr<Probe<3>> fill_with_aggregate(CaseParticles<3>&,
                                                       const aggregate::AggregateParams&, double,
                                                       double);

}  // namespace freshflow
