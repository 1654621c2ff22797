#include "cases/dam_break/dam_break_probe.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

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
  explicit DamBreakProbe(const DamBreakParams& p) : params_(p) {}

  void start(const StepView<D>& view) override { measure(view); }
  void after_step(const StepView<D>& view) override { measure(view); }

  std::vector<std::string> columns() const override {
    return {"front_position_m", "stray_fluid_particles"};
  }
  std::vector<double> values() const override {
    return {front_.front_m, static_cast<double>(front_.stray_particles)};
  }

  void summarize(nlohmann::json& summary) const override {
    summary["front_position_m"] = front_.front_m;
    summary["front_position_over_column_width"] = front_.front_m / params_.column_width;
    summary["stray_fluid_particles"] = front_.stray_particles;
  }

  void save(io::ByteWriter& out) const override {
    out.put(front_.front_m), out.put(front_.stray_particles);
  }
  void restore(io::ByteReader& in) override {
    in.get(front_.front_m), in.get(front_.stray_particles);
  }

 private:
  void measure(const StepView<D>& view) { front_ = main_body_front(view.particles, view.spacing); }

  DamBreakParams params_;
  BodyFront front_;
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
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    if (sets.find(i) == body)
      out.front_m = std::max(out.front_m, fluid[i][0]);
    else
      ++out.stray_particles;
  }
  out.front_m += 0.5 * spacing;
  return out;
}

template <int D>
std::unique_ptr<Probe<D>> make_dam_break_probe(const DamBreakParams& p) {
  return std::make_unique<DamBreakProbe<D>>(p);
}

template BodyFront main_body_front(const Particles<2>&, double);
template BodyFront main_body_front(const Particles<3>&, double);
template std::unique_ptr<Probe<2>> make_dam_break_probe(const DamBreakParams&);
template std::unique_ptr<Probe<3>> make_dam_break_probe(const DamBreakParams&);

}  // namespace freshflow
