// The dam break's probe (dam_break_probe.hpp; docs/dam_break.md).
#include "cases/dam_break/dam_break_probe.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "analysis/bingham_deposit_theory.hpp"
#include "analysis/gravity_current_theory.hpp"
#include "analysis/stop_rule.hpp"
#include "core/neighbor_search.hpp"

namespace freshflow {
namespace {

/// Disjoint sets with path halving and union by size (Tarjan 1975).
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a), b = find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }
  std::size_t size_of(std::size_t i) { return size_[find(i)]; }

 private:
  std::vector<std::size_t> parent_;
  std::vector<std::size_t> size_;
};

template <int D>
class DamBreakProbe final : public Probe<D> {
 public:
  DamBreakProbe(const DamBreakParams& p, const DamBreakMaterial& m, double spacing)
      : params_(p),
        material_(m),
        stop_(stop_speed_threshold(p.stop_reference_time, m.yield_stress, m.density, spacing)) {
    // In 3D the tank's side walls, `depth` apart, hold the deposit too (the channel deposit).
    const double width = D == 3 ? p.depth : std::numeric_limits<double>::infinity();
    if (has_yield_stress())
      deposit_ = bingham_deposit_channel(area(), m.yield_stress, m.density, m.gravity, width);
  }

  void start(const StepView<D>& view) override { measure(view); }
  void after_step(const StepView<D>& view) override {
    measure(view);
    stop_.observe(view.time, speed_p95_);
  }

  std::vector<std::string> columns() const override {
    std::vector<std::string> names{"front_position_m", "stray_fluid_particles", "back_height_m",
                                   "aspect_ratio", "speed_p95_m_s"};
    if (!has_yield_stress()) names.push_back("theory_front_position_m");
    return names;
  }
  std::vector<double> values() const override {
    std::vector<double> v{front_.front_m, static_cast<double>(front_.stray_particles),
                          front_.back_height_m, aspect_ratio(), speed_p95_};
    if (!has_yield_stress()) v.push_back(current().front_m);
    return v;
  }

  void summarize(nlohmann::json& summary) const override {
    summary["front_position_m"] = front_.front_m;
    summary["front_position_over_column_width"] = front_.front_m / params_.column_width;
    summary["stray_fluid_particles"] = front_.stray_particles;
    summary["back_height_m"] = front_.back_height_m;
    summary["aspect_ratio"] = aspect_ratio();
    summary["speed_p95_m_s"] = speed_p95_;
    summary["stop_time_s"] = stop_.stopped() ? nlohmann::json(stop_.stop_time()) : nlohmann::json();
    summary["stop_speed_threshold_m_s"] = stop_.threshold();
    summary["reached_end"] = reached_end_;
    auto& theory = summary["theory"];
    if (has_yield_stress()) {
      theory["runout_m"] = deposit_.runout_m;
      theory["back_height_m"] = deposit_.back_height_m;
      theory["viscous_time_s"] = viscous_time();
    } else {
      theory["front_position_m"] = current().front_m;
      theory["back_height_m"] = current().back_height_m;
    }
  }

  std::vector<std::string> warnings() const override {
    std::vector<std::string> out;
    if (has_yield_stress() && deposit_.runout_m > params_.tank_length)
      out.push_back(fmt::format(
          "dam_break: the Bingham deposit's run-out theory.runout_m = {:.3g} m is beyond the "
          "tank's end wall ({:.3g} m): the material cannot stop in this tank",
          deposit_.runout_m, params_.tank_length));
    if (has_yield_stress() && finished_run_ && !stop_.stopped())
      out.push_back(fmt::format(
          "dam_break: the flow had not stopped by run.end_time (95th-percentile speed {:.3g} "
          "m/s, stop threshold {:.3g} m/s)",
          speed_p95_, stop_.threshold()));
    return out;
  }

  void save(io::ByteWriter& out) const override {
    out.put(front_.front_m), out.put(front_.back_height_m), out.put(front_.stray_particles);
    out.put(speed_p95_), out.put(time_), out.put(reached_end_), out.put(finished_run_);
    stop_.save(out);
  }
  void restore(io::ByteReader& in) override {
    in.get(front_.front_m), in.get(front_.back_height_m), in.get(front_.stray_particles);
    in.get(speed_p95_), in.get(time_), in.get(reached_end_), in.get(finished_run_);
    stop_.restore(in);
  }

 private:
  void measure(const StepView<D>& view) {
    front_ = main_body_front(view.particles, view.spacing);
    speed_p95_ = fluid_speed_quantile(view.particles, StopRule::kQuantile);
    time_ = view.time;
    reached_end_ = reached_end_ || front_.front_m >= params_.tank_length - 0.5 * view.spacing;
    finished_run_ = view.time >= view.end_time - 1e-9 * view.end_time;
  }

  bool has_yield_stress() const { return material_.yield_stress > 0.0; }
  /// The column's area per unit width: the current's or the deposit's A.
  double area() const { return params_.column_width * params_.column_height; }
  /// The current's mean height over its length, (A / x_front) / x_front: its thinness as
  /// Huppert's lubrication theory asks it, read from the front alone (the height at the back
  /// wall is raised by the fluid the no-slip wall holds, docs/dam_break.md).
  double aspect_ratio() const {
    return front_.front_m > 0.0 ? area() / (front_.front_m * front_.front_m) : 0.0;
  }
  ViscousCurrent current() const {
    return huppert_current_2d(area(), material_.plastic_viscosity / material_.density,
                              material_.gravity, time_);
  }
  /// The lubrication time scale of the deposit, mu_b x_f^2 / (rho g h(0)^3): its length over
  /// the speed rho g h^3 / (mu_b x_f) a viscous layer of that shape spreads at.
  double viscous_time() const {
    const double h = deposit_.back_height_m;
    return material_.plastic_viscosity * deposit_.runout_m * deposit_.runout_m /
           (material_.density * material_.gravity * h * h * h);
  }

  DamBreakParams params_;
  DamBreakMaterial material_;
  BinghamDeposit deposit_;
  StopRule stop_;
  BodyFront front_;
  double speed_p95_ = 0.0, time_ = 0.0;
  bool reached_end_ = false, finished_run_ = false;
};

}  // namespace

template <int D>
BodyFront main_body_front(const Particles<D>& particles, double spacing) {
  std::vector<Vec<D>> fluid;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.type[i] == ParticleType::Fluid) fluid.push_back(particles.position[i]);
  if (fluid.empty()) return {};

  Box<D> box{fluid.front(), fluid.front()};
  for (const auto& x : fluid) box.lo = box.lo.cwiseMin(x), box.hi = box.hi.cwiseMax(x);
  box.lo.array() -= spacing, box.hi.array() += spacing;
  NeighborSearch<D> search(box, kBodyLinkSpacings * spacing);
  search.build(fluid, std::vector<std::uint8_t>(fluid.size(), 1));

  DisjointSets sets(fluid.size());
  for (std::size_t i = 0; i < fluid.size(); ++i)
    for (auto j : search.neighbors(i)) sets.unite(i, static_cast<std::size_t>(j));

  std::size_t largest = 0;
  for (std::size_t i = 1; i < fluid.size(); ++i)
    if (sets.size_of(i) > sets.size_of(largest)) largest = i;
  const std::size_t body = sets.find(largest);

  BodyFront out;
  out.front_m = -std::numeric_limits<double>::infinity();
  double back_top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    if (sets.find(i) != body) {
      ++out.stray_particles;
      continue;
    }
    out.front_m = std::max(out.front_m, fluid[i][0]);
    if (fluid[i][0] < spacing) back_top = std::max(back_top, fluid[i][D - 1]);
  }
  out.front_m += 0.5 * spacing;
  out.back_height_m = std::isinf(back_top) ? 0.0 : back_top + 0.5 * spacing;
  return out;
}

template <int D>
std::unique_ptr<Probe<D>> make_dam_break_probe(const DamBreakParams& p,
                                               const DamBreakMaterial& material, double spacing) {
  return std::make_unique<DamBreakProbe<D>>(p, material, spacing);
}

template BodyFront main_body_front(const Particles<2>&, double);
template BodyFront main_body_front(const Particles<3>&, double);
template std::unique_ptr<Probe<2>> make_dam_break_probe(const DamBreakParams&,
                                                        const DamBreakMaterial&, double);
template std::unique_ptr<Probe<3>> make_dam_break_probe(const DamBreakParams&,
                                                        const DamBreakMaterial&, double);

}  // namespace freshflow
