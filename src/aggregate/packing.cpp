// The coarse-aggregate generator: grading, random sequential addition on the lattice, the scan
// where it fails (packing.hpp, docs/aggregate.md).

#include "aggregate/packing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "aggregate/fineness_modulus.hpp"
#include "aggregate/lattice_index.hpp"
#include "core/errors.hpp"

namespace freshflow::aggregate {
namespace {

constexpr int kRandomTries = 64;  // RSA tries per cluster before the full scan
constexpr int kShrinks = 3;       // smaller sizes tried for a grain no point takes

/// Calls f(o) for every integer offset o in [-n, n]^D.
template <int D, class F>
void for_each_offset(int n, F&& f) {
  IVec<D> o = IVec<D>::Constant(-n);
  for (;;) {
    f(o);
    int a = 0;
    while (a < D && o[a] == n) o[a++] = -n;
    if (a == D) return;
    ++o[a];
  }
}

/// A hull to be placed with its lattice offsets: the members (points within r(u)) and the reach
/// (points within r(u) + l0/2, all of which must be candidate points: the hull lies inside).
template <int D>
struct Candidate {
  Hull<D> hull;
  std::vector<IVec<D>> members, reach;
};

template <int D>
Candidate<D> candidate_of(const Hull<D>& hull, double l0) {
  Candidate<D> c{hull, {}, {}};
  const double tolerance = 1e-9 * l0;  // lattice points exactly on r count as inside
  const int n = static_cast<int>(std::ceil((hull.max_radius() + 0.5 * l0) / l0));
  for_each_offset<D>(n, [&](const IVec<D>& o) {
    const Vec<D> v = o.template cast<double>() * l0;
    if (hull.contains(v, tolerance)) c.members.push_back(o);
    if (hull.contains(v, 0.5 * l0 - tolerance)) c.reach.push_back(o);  // strictly within
  });
  return c;
}

double equal_volume_diameter(double volume, int dimension) {
  return dimension == 2 ? 2.0 * std::sqrt(volume / std::numbers::pi)
                        : 2.0 * std::cbrt(0.75 * volume / std::numbers::pi);
}

/// The placed clusters by the buckets (cubes of side `cell`) their bounding discs / spheres
/// touch: a hull of bounding radius r at x can meet only the clusters listed in the buckets its
/// own bounding box [x - r, x + r] touches.
template <int D>
class ClusterGrid {
 public:
  ClusterGrid(const Vec<D>& lo, const Vec<D>& extent, double cell) : lo_(lo), cell_(cell) {
    std::size_t size = 1;
    for (int a = 0; a < D; ++a) {
      dims_[a] = static_cast<int>(std::ceil(extent[a] / cell)) + 1;
      size *= static_cast<std::size_t>(dims_[a]);
    }
    buckets_.resize(size);
  }
  void add(int id, const Vec<D>& x, double radius) {
    for_each_bucket(x, radius, [&](std::vector<int>& bucket) {
      bucket.push_back(id);
      return false;
    });
    stamps_.push_back(0);
  }
  /// True when f(id) holds for some cluster listed about x within `radius`; each cluster is
  /// asked once.
  template <class F>
  bool any_near(const Vec<D>& x, double radius, F&& f) {
    ++query_;
    return for_each_bucket(x, radius, [&](const std::vector<int>& bucket) {
      for (int id : bucket) {
        auto& stamp = stamps_[static_cast<std::size_t>(id)];
        if (stamp == query_) continue;
        stamp = query_;
        if (f(id)) return true;
      }
      return false;
    });
  }

 private:
  /// Calls g(bucket) for the buckets the box [x - r, x + r] touches until g returns true.
  template <class G>
  bool for_each_bucket(const Vec<D>& x, double r, G&& g) {
    IVec<D> lo, hi;
    for (int a = 0; a < D; ++a) {
      lo[a] = index_along(a, x[a] - r);
      hi[a] = index_along(a, x[a] + r);
    }
    IVec<D> b = lo;
    for (;;) {
      std::size_t flat = 0;
      for (int a = D - 1; a >= 0; --a) flat = flat * static_cast<std::size_t>(dims_[a]) + b[a];
      if (g(buckets_[flat])) return true;
      int a = 0;
      while (a < D && b[a] == hi[a]) {
        b[a] = lo[a];
        ++a;
      }
      if (a == D) return false;
      ++b[a];
    }
  }
  int index_along(int a, double x) const {
    return std::clamp(static_cast<int>(std::floor((x - lo_[a]) / cell_)), 0, dims_[a] - 1);
  }
  Vec<D> lo_;
  double cell_;
  IVec<D> dims_;
  std::vector<std::vector<int>> buckets_;
  std::vector<long> stamps_;  ///< per cluster: the last query that asked it
  long query_ = 0;
};

}  // namespace

template <int D>
Packing<D> pack_aggregate(const std::vector<Vec<D>>& points, double spacing,
                          const AggregateParams& params, std::uint64_t seed) {
  check_aggregate_params(params, spacing);
  const double limit = D == 2 ? kPlacementLimit2D : kPlacementLimit3D;
  if (params.volume_fraction > limit)
    throw InputError("aggregate.volume_fraction",
                     fmt::format("{:g} is above {:g}, the largest fraction the placement reaches "
                                 "in {}D (docs/aggregate.md): use at most {:g}",
                                 params.volume_fraction, limit, D, limit));
  const auto& classes = params.size_classes_m;
  const LatticeIndex<D> lattice(points, spacing);
  const double smallest_extent = lattice.extent().minCoeff();
  for (std::size_t c = 0; c < classes.size(); ++c)
    if (classes[c][1] > smallest_extent)
      throw InputError(
          "aggregate.size_classes_m",
          fmt::format("class {} [{:g}, {:g}] m does not fit the fill region, whose "
                      "smallest extent is {:g} m: use sizes up to {:g} m",
                      c + 1, classes[c][0], classes[c][1], smallest_extent, smallest_extent));

  const std::size_t n = points.size();
  const double cell_volume = std::pow(spacing, D);
  const bool random_shape = params.shape == Shape::Random && params.shape_roughness > 0.0;
  const double a = random_shape ? params.shape_roughness : 0.0;
  Vec<D> lo = points.front();
  for (const auto& p : points) lo = lo.cwiseMin(p);
  ClusterGrid<D> grid(lo, lattice.extent(), 2.0 * spacing);

  Packing<D> out;
  out.body.assign(n, -1);
  out.classes.resize(classes.size());
  RandomStream random(seed);
  long placed_members = 0;

  // The points in lattice order, the last axis slowest (layer by layer from the bottom).
  std::vector<std::size_t> scan_order(n);
  for (std::size_t i = 0; i < n; ++i) scan_order[i] = i;
  std::sort(scan_order.begin(), scan_order.end(), [&](std::size_t i, std::size_t j) {
    const IVec<D>&ki = lattice.cell(i), &kj = lattice.cell(j);
    for (int a = D - 1; a >= 0; --a)
      if (ki[a] != kj[a]) return ki[a] < kj[a];
    return false;
  });

  const auto feasible = [&](const Candidate<D>& cand, std::size_t i) {
    if (out.body[i] != -1) return false;
    const IVec<D>& k = lattice.cell(i);
    for (const auto& o : cand.members) {
      const long j = lattice.find(k + o);
      if (j < 0 || out.body[static_cast<std::size_t>(j)] != -1) return false;
    }
    for (const auto& o : cand.reach)
      if (lattice.find(k + o) < 0) return false;
    const Vec<D>& x = points[i];
    return !grid.any_near(x, cand.hull.max_radius() + params.min_gap_m, [&](int id) {
      const auto& other = out.clusters[static_cast<std::size_t>(id)];
      return hulls_overlap(cand.hull, x, other.hull, other.centre, params.min_gap_m);
    });
  };
  const auto place = [&](const Candidate<D>& cand, int size_class) {
    std::size_t chosen = n;
    for (int t = 0; t < kRandomTries && chosen == n; ++t) {
      const auto i = static_cast<std::size_t>(random.below(n));
      if (feasible(cand, i)) chosen = i;
    }
    if (chosen == n) {
      ++out.scanned;
      const auto start = static_cast<std::size_t>(random.below(n));
      for (std::size_t s = 0; s < n && chosen == n; ++s) {
        const std::size_t i = scan_order[(start + s) % n];
        if (feasible(cand, i)) chosen = i;
      }
    }
    if (chosen == n) return false;
    const int id = static_cast<int>(out.clusters.size());
    for (const auto& o : cand.members)
      out.body[static_cast<std::size_t>(lattice.find(lattice.cell(chosen) + o))] = id;
    out.clusters.push_back({size_class, cand.hull.diameter(), points[chosen], cand.hull,
                            static_cast<int>(cand.members.size())});
    grid.add(id, points[chosen], cand.hull.max_radius());
    return true;
  };

  for (int c = static_cast<int>(classes.size()) - 1; c >= 0; --c) {
    const auto [d_min, d_max] = classes[static_cast<std::size_t>(c)];
    const double target =
        params.class_fractions[static_cast<std::size_t>(c)] * params.volume_fraction * n;
    auto& result = out.classes[static_cast<std::size_t>(c)];
    double no_room = std::numeric_limits<double>::infinity();  // the least size no point took
    while (result.members < target) {
      const double remaining = target - result.members;
      const double d = random.uniform(d_min, d_max);
      const Hull<D> hull =
          random_shape ? Hull<D>::random(d, a, params.shape_modes, random) : Hull<D>::round(d);
      auto cand = candidate_of(hull, spacing);
      if (cand.members.size() > remaining) {  // the class's last cluster
        const double fit = std::max(d_min, equal_volume_diameter(remaining * cell_volume, D));
        if (fit < d) cand = candidate_of(hull.scaled(fit / d), spacing);
        if (cand.members.size() >= 2.0 * remaining) break;  // it would overshoot by more
      }
      // Where no point takes a grain, the same grain smaller: halfway to d_min (at most
      // kShrinks times), then d_min. A size no point took is not tried again in this class:
      // placements only add obstacles, and a smaller copy of a hull lies inside it.
      const double drawn = cand.hull.diameter();
      bool placed = false;
      for (int attempt = 1;; ++attempt) {
        const double size = cand.hull.diameter();
        if (size < no_room) {
          placed = place(cand, c);
          if (!placed) no_room = size;
        }
        if (placed || size <= d_min) break;
        const double next =
            attempt >= kShrinks ? d_min : d_min + 0.5 * (std::min(size, no_room) - d_min);
        cand = candidate_of(cand.hull.scaled(next / size), spacing);
      }
      out.shrunk += placed && cand.hull.diameter() < drawn;
      if (!placed)
        throw InputError(
            "aggregate.volume_fraction",
            fmt::format("the placement jammed at {:.4f} of the target {:g}: no room left for a "
                        "{:.4g} m particle of class {}; lower the fraction, use smaller sizes or "
                        "a larger region",
                        static_cast<double>(placed_members) / n, params.volume_fraction,
                        cand.hull.diameter(), c + 1));
      ++result.clusters;
      result.members += static_cast<long>(cand.members.size());
      placed_members += static_cast<long>(cand.members.size());
    }
  }

  std::vector<GradedVolume> grains;
  for (const auto& cl : out.clusters) grains.push_back({cl.diameter, cl.members * cell_volume});
  out.fineness_modulus = fineness_modulus(grains);
  out.volume_fraction = static_cast<double>(placed_members) / n;
  for (auto& r : out.classes) {
    r.volume_fraction = static_cast<double>(r.members) / n;
    r.share = placed_members > 0 ? static_cast<double>(r.members) / placed_members : 0.0;
  }
  return out;
}

template Packing<2> pack_aggregate<2>(const std::vector<Vec<2>>&, double, const AggregateParams&,
                                      std::uint64_t);
template Packing<3> pack_aggregate<3>(const std::vector<Vec<3>>&, double, const AggregateParams&,
                                      std::uint64_t);

}  // namespace freshflow::aggregate
