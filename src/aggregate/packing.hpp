#pragma once
// The coarse-aggregate generator: which lattice points of a fill region become the elementary
// particles of which rigid cluster (thesis Chapter 4, the DPMP model: a CA is a rigid cluster of
// particles on the mortar's lattice).
//
// Volumes are counted on the lattice: a cluster's volume is its member count times l0^D and the
// achieved fraction is members / points, as the thesis counts (2D L-box: 6774 elementary
// particles of 21850 = 31.0 %). Per class, from the largest: diameters are drawn uniform in
// [d_min, d_max) until the class holds its share f_c phi N of the N points (the last one shrunk
// towards the points left, not below d_min, and left out where it would overshoot by more than
// it fills); each is placed by random sequential addition (RSA) on the lattice points, then,
// where 64 random tries fail, at the first feasible point of a scan in lattice order (the
// vertical axis slowest) from a random start; where no point takes it, it is shrunk halfway to
// d_min (up to 3 times), then to d_min. docs/aggregate.md.

#include <cstdint>
#include <vector>

#include "aggregate/aggregate_params.hpp"
#include "aggregate/hull.hpp"
#include "core/vec.hpp"

namespace freshflow::aggregate {

/// The largest aggregate.volume_fraction the placement reaches for the thesis grading, measured
/// (docs/aggregate.md, "Limits"); above it pack_aggregate refuses the target.
inline constexpr double kPlacementLimit2D = 0.50;
inline constexpr double kPlacementLimit3D = 0.40;

template <int D>
struct Cluster {
  int size_class;   ///< index into AggregateParams::size_classes_m
  double diameter;  ///< drawn: of the equal-volume disc / sphere of the hull, m
  Vec<D> centre;    ///< the hull's centre: a lattice point, itself a member
  Hull<D> hull;
  int members;  ///< lattice points in the hull (its volume is members l0^D)
};

struct ClassResult {
  int clusters = 0;
  long members = 0;
  double volume_fraction = 0.0;  ///< members / points
  double share = 0.0;            ///< of all CA members: compares with class_fractions
};

template <int D>
struct Packing {
  std::vector<int> body;  ///< per candidate point: its cluster's index, or -1 (mortar)
  std::vector<Cluster<D>> clusters;
  std::vector<ClassResult> classes;  ///< per size class, as achieved
  double volume_fraction = 0.0;      ///< CA members / points
  double fineness_modulus = 0.0;     ///< of the drawn diameters and the achieved volumes
  int scanned = 0;                   ///< clusters that needed the full scan after RSA failed
  int shrunk = 0;  ///< clusters placed smaller than drawn, no point taking the drawn size
};

/// Marks which of `points` (the lattice centres of the fill region, spacing l0, filling N l0^D)
/// become members of which cluster; the same seed gives the same packing. A hull lies inside
/// the region (every lattice point within r(u) + l0/2 of its centre is a candidate), and no two
/// hulls, grown by min_gap / 2 each, overlap (hulls_overlap), so no point has two clusters.
/// Throws InputError naming aggregate.size_classes_m for a class larger than the region's
/// smallest extent, aggregate.volume_fraction above the placement limit or where the placement
/// jams before reaching it.
template <int D>
Packing<D> pack_aggregate(const std::vector<Vec<D>>& points, double spacing,
                          const AggregateParams& params, std::uint64_t seed);

}  // namespace freshflow::aggregate
