// The aggregate generator at thesis-like settings: achieved fractions against the targets, no
// shared points, no overlapping hulls (checked apart from the generator's own test), hulls inside
// the region, reproducibility, and the refusals of pack_aggregate.

#include "aggregate/packing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "aggregate/fill_region.hpp"
#include "core/errors.hpp"
#include "support/input_error.hpp"

namespace freshflow::aggregate {
namespace {

using testing::box_points;

/// The thesis grading (5-10/10-15/15-20 mm at 28/36/36 %) at a CA fraction.
AggregateParams thesis_grading(double fraction, Shape shape = Shape::Round) {
  AggregateParams p;
  p.volume_fraction = fraction;
  p.shape = shape;
  return p;
}

/// Tolerances of the brief: the whole fraction within 0.01 of its target, each class's share
/// of the CA within 0.02 of its grading share. The generator stops a class within half of its
/// smallest cluster (a 15 mm disc at 5 mm spacing: 9 points of ~1400), so both are generous.
template <int D>
void expect_targets_met(const Packing<D>& packing, const AggregateParams& p) {
  // The numbers docs/aggregate.md tabulates.
  std::printf(
      "achieved %.4f of %.2f; class shares %.3f %.3f %.3f; FM %.3f; %zu clusters, %d "
      "scanned, %d shrunk\n",
      packing.volume_fraction, p.volume_fraction, packing.classes[0].share,
      packing.classes[1].share, packing.classes[2].share, packing.fineness_modulus,
      packing.clusters.size(), packing.scanned, packing.shrunk);
  EXPECT_NEAR(packing.volume_fraction, p.volume_fraction, 0.01);
  ASSERT_EQ(packing.classes.size(), p.class_fractions.size());
  for (std::size_t c = 0; c < p.class_fractions.size(); ++c) {
    EXPECT_NEAR(packing.classes[c].share, p.class_fractions[c], 0.02) << "class " << c + 1;
    EXPECT_GT(packing.classes[c].clusters, 0);
  }
}

/// Every point belongs to at most one hull, and to the one `body` names: recomputed from the
/// hulls with the lattice tolerance, not from the generator's bookkeeping.
template <int D>
void expect_members_consistent(const std::vector<Vec<D>>& points, double l0,
                               const Packing<D>& packing) {
  std::vector<int> count(packing.clusters.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    int inside = 0;
    for (std::size_t k = 0; k < packing.clusters.size(); ++k) {
      const auto& cl = packing.clusters[k];
      if ((points[i] - cl.centre).norm() > cl.hull.max_radius() + l0) continue;
      if (cl.hull.contains(points[i] - cl.centre, 1e-9 * l0)) {
        ++inside;
        EXPECT_EQ(packing.body[i], static_cast<int>(k)) << "point " << i;
      }
    }
    ASSERT_LE(inside, 1) << "point " << i << " lies in two hulls";
    if (packing.body[i] >= 0) {
      EXPECT_EQ(inside, 1) << "point " << i << " is a member outside its hull";
      ++count[static_cast<std::size_t>(packing.body[i])];
    }
  }
  for (std::size_t k = 0; k < packing.clusters.size(); ++k) {
    EXPECT_EQ(count[k], packing.clusters[k].members) << "cluster " << k;
    EXPECT_GE(count[k], 1);
  }
}

/// No two hulls (grown by gap/2 each) overlap: round ones by their centres' distance; others by
/// a grid of sample points of step R_min/10 over the box both bounding spheres share, none of
/// which may lie in both.
template <int D>
void expect_hulls_apart(const Packing<D>& packing, double gap) {
  const auto& cls = packing.clusters;
  for (std::size_t i = 0; i < cls.size(); ++i)
    for (std::size_t j = i + 1; j < cls.size(); ++j) {
      const auto &a = cls[i], &b = cls[j];
      const double distance = (a.centre - b.centre).norm();
      if (distance >= a.hull.max_radius() + b.hull.max_radius() + gap) continue;
      if (a.hull.is_round() && b.hull.is_round()) {
        EXPECT_GE(distance, a.hull.max_radius() + b.hull.max_radius() + gap * (1 - 1e-9))
            << "clusters " << i << " and " << j;
        continue;
      }
      const Vec<D> ra = Vec<D>::Constant(a.hull.max_radius() + gap / 2);
      const Vec<D> rb = Vec<D>::Constant(b.hull.max_radius() + gap / 2);
      const Vec<D> lo = (a.centre - ra).cwiseMax(b.centre - rb);
      const Vec<D> hi = (a.centre + ra).cwiseMin(b.centre + rb);
      const double step = std::min(a.hull.min_radius(), b.hull.min_radius()) / 10;
      IVec<D> n;
      for (int d = 0; d < D; ++d) n[d] = static_cast<int>((hi[d] - lo[d]) / step) + 1;
      IVec<D> k = IVec<D>::Zero();
      bool overlap = false;
      for (bool more = true; more && !overlap;) {
        const Vec<D> x = lo + k.template cast<double>() * step;
        overlap = a.hull.contains(x - a.centre, gap / 2) && b.hull.contains(x - b.centre, gap / 2);
        int d = 0;
        while (d < D && ++k[d] > n[d]) k[d++] = 0;
        more = d < D;
      }
      EXPECT_FALSE(overlap) << "clusters " << i << " and " << j;
    }
}

/// Each hull lies in the box [0, L]^D: exactly for round hulls (the reach rule of packing.hpp
/// keeps r <= the centre's distance to every wall), within l0/2 for others (the rule looks at
/// lattice points only), checked on 360 / ~1000 boundary directions.
template <int D>
void expect_inside_box(const Packing<D>& packing, const Vec<D>& size, double l0) {
  for (const auto& cl : packing.clusters) {
    if (cl.hull.is_round()) {
      for (int d = 0; d < D; ++d) {
        EXPECT_GE(cl.centre[d] - cl.hull.max_radius(), -1e-12);
        EXPECT_LE(cl.centre[d] + cl.hull.max_radius(), size[d] + 1e-12);
      }
      continue;
    }
    RandomStream directions(7);
    for (int s = 0; s < (D == 2 ? 360 : 1000); ++s) {
      const Vec<D> u = directions.direction<D>();
      const Vec<D> x = cl.centre + cl.hull.radius(u) * u;
      for (int d = 0; d < D; ++d) {
        EXPECT_GE(x[d], -0.5 * l0);
        EXPECT_LE(x[d], size[d] + 0.5 * l0);
      }
    }
  }
}

TEST(PackAggregate, ThesisLBox2DAt5mmMeetsTheGrading) {
  const double l0 = 0.005;
  const Vec<2> size(0.40, 0.30);
  const auto points = box_points<2>(size, l0);
  const auto p = thesis_grading(0.31);
  const auto packing = pack_aggregate<2>(points, l0, p, 1);
  expect_targets_met(packing, p);
  expect_members_consistent(points, l0, packing);
  expect_hulls_apart(packing, 0.0);
  expect_inside_box(packing, size, l0);
  // FM of the drawn diameters: 6.72 for the exact shares; each share within 0.02 moves it by
  // at most 0.02 per sieve it changes (10 mm only, the others hold all or none): 0.05.
  EXPECT_NEAR(packing.fineness_modulus, 6.72, 0.05);
}

TEST(PackAggregate, Region2DAt2mmMeetsTheGrading) {
  const double l0 = 0.002;
  const Vec<2> size(0.40, 0.30);
  const auto points = box_points<2>(size, l0);
  const auto p = thesis_grading(0.31);
  const auto packing = pack_aggregate<2>(points, l0, p, 3);
  expect_targets_met(packing, p);
  expect_hulls_apart(packing, 0.0);
  expect_inside_box(packing, size, l0);
}

TEST(PackAggregate, Box3DAt5mmMeetsTheGrading) {
  const double l0 = 0.005;
  const Vec<3> size(0.12, 0.12, 0.12);
  const auto points = box_points<3>(size, l0);
  const auto p = thesis_grading(0.30);
  const auto packing = pack_aggregate<3>(points, l0, p, 5);
  expect_targets_met(packing, p);
  expect_members_consistent(points, l0, packing);
  expect_hulls_apart(packing, 0.0);
  expect_inside_box(packing, size, l0);
}

TEST(PackAggregate, RandomShapes2DMeetTheGradingWithoutOverlap) {
  const double l0 = 0.005;
  const Vec<2> size(0.40, 0.30);
  const auto points = box_points<2>(size, l0);
  auto p = thesis_grading(0.31, Shape::Random);
  p.shape_roughness = 0.3;
  const auto packing = pack_aggregate<2>(points, l0, p, 11);
  expect_targets_met(packing, p);
  expect_members_consistent(points, l0, packing);
  expect_hulls_apart(packing, 0.0);
  expect_inside_box(packing, size, l0);
}

TEST(PackAggregate, RandomShapes3DMeetTheGradingWithoutOverlap) {
  const double l0 = 0.005;
  const Vec<3> size(0.10, 0.10, 0.10);
  const auto points = box_points<3>(size, l0);
  const auto p = thesis_grading(0.30, Shape::Random);
  const auto packing = pack_aggregate<3>(points, l0, p, 13);
  expect_targets_met(packing, p);
  expect_members_consistent(points, l0, packing);
  expect_hulls_apart(packing, 0.0);
  expect_inside_box(packing, size, l0);
}

TEST(PackAggregate, KeepsTheMinimumGap) {
  const double l0 = 0.005;
  const auto points = box_points<2>(Vec<2>(0.40, 0.30), l0);
  auto p = thesis_grading(0.25);
  p.min_gap_m = 0.004;
  const auto packing = pack_aggregate<2>(points, l0, p, 17);
  expect_targets_met(packing, p);
  expect_hulls_apart(packing, p.min_gap_m);
}

TEST(PackAggregate, SameSeedSamePackingOtherSeedAnother) {
  const double l0 = 0.005;
  const auto points = box_points<2>(Vec<2>(0.20, 0.15), l0);
  const auto p = thesis_grading(0.31, Shape::Random);
  const auto first = pack_aggregate<2>(points, l0, p, 42);
  const auto again = pack_aggregate<2>(points, l0, p, 42);
  const auto other = pack_aggregate<2>(points, l0, p, 43);
  EXPECT_EQ(first.body, again.body);
  ASSERT_EQ(first.clusters.size(), again.clusters.size());
  for (std::size_t k = 0; k < first.clusters.size(); ++k) {
    EXPECT_EQ(first.clusters[k].centre, again.clusters[k].centre);
    EXPECT_EQ(first.clusters[k].diameter, again.clusters[k].diameter);
  }
  EXPECT_NE(first.body, other.body);
}

using freshflow::testing::message_of;

TEST(PackAggregate, RefusesAFractionAboveThePlacementLimit) {
  const double l0 = 0.005;
  const auto points = box_points<2>(Vec<2>(0.20, 0.15), l0);
  const auto message = message_of(
      [&] { pack_aggregate<2>(points, l0, thesis_grading(kPlacementLimit2D + 0.01), 1); });
  EXPECT_NE(message.find("aggregate.volume_fraction"), std::string::npos) << message;
  EXPECT_NE(message.find("above 0.5,"), std::string::npos) << message;
  const auto points3 = box_points<3>(Vec<3>(0.06, 0.06, 0.06), l0);
  const auto message3 = message_of(
      [&] { pack_aggregate<3>(points3, l0, thesis_grading(kPlacementLimit3D + 0.01), 1); });
  EXPECT_NE(message3.find("aggregate.volume_fraction"), std::string::npos) << message3;
}

TEST(PackAggregate, RefusesAClassLargerThanTheRegion) {
  const double l0 = 0.005;
  const auto points = box_points<2>(Vec<2>(0.20, 0.015), l0);  // 15 mm high: no 15-20 mm grain
  const auto message = message_of([&] { pack_aggregate<2>(points, l0, thesis_grading(0.2), 1); });
  EXPECT_NE(message.find("aggregate.size_classes_m"), std::string::npos) << message;
  EXPECT_NE(message.find("class 3"), std::string::npos) << message;
}

TEST(PackAggregate, SaysWhereThePlacementJams) {
  // A 20 mm channel at 5 mm spacing: its points sit 2.5, 7.5, 12.5 and 17.5 mm from a wall,
  // so a disc of 16-20 mm (r > 7.5 mm) fits at none of them, not even shrunk to 16 mm.
  const double l0 = 0.005;
  const auto points = box_points<2>(Vec<2>(0.30, 0.020), l0);
  AggregateParams p;
  p.size_classes_m = {{0.016, 0.020}};
  p.class_fractions = {1.0};
  p.volume_fraction = 0.40;
  const auto message = message_of([&] { pack_aggregate<2>(points, l0, p, 1); });
  EXPECT_NE(message.find("aggregate.volume_fraction"), std::string::npos) << message;
  EXPECT_NE(message.find("jammed"), std::string::npos) << message;
}

TEST(PackAggregate, ZeroFractionPlacesNothing) {
  const double l0 = 0.005;
  const auto points = box_points<2>(Vec<2>(0.10, 0.10), l0);
  const auto packing = pack_aggregate<2>(points, l0, thesis_grading(0.0), 1);
  EXPECT_TRUE(packing.clusters.empty());
  EXPECT_TRUE(std::all_of(packing.body.begin(), packing.body.end(), [](int b) { return b < 0; }));
}

}  // namespace
}  // namespace freshflow::aggregate
