// The hull r(u) = R (1 + a p(u)): its bounds, its equal-volume diameter against a count of grid
// points, the direction quadrature against exact moments, and the overlap test against brute
// force.

#include "aggregate/hull.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace freshflow::aggregate {
namespace {

TEST(DirectionQuadrature, ReproducesMomentsOfTheUnitDirections) {
  // <u_x^2> = 1/D; <u_x^4> = 3/8 (circle) and 1/5 (sphere); <u_x^2 u_y^2> = 1/8 and 1/15.
  auto mean = [](const auto& nodes, auto f) {
    double m = 0.0;
    for (const auto& n : nodes) m += n.weight * f(n.unit);
    return m;
  };
  const auto& q2 = direction_quadrature<2>();
  EXPECT_NEAR(mean(q2, [](const Vec<2>& u) { return u.x() * u.x(); }), 0.5, 1e-14);
  EXPECT_NEAR(mean(q2, [](const Vec<2>& u) { return std::pow(u.x(), 4); }), 3.0 / 8.0, 1e-14);
  const auto& q3 = direction_quadrature<3>();
  EXPECT_NEAR(mean(q3, [](const Vec<3>& u) { return u.z() * u.z(); }), 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(mean(q3, [](const Vec<3>& u) { return std::pow(u.x(), 4); }), 0.2, 1e-14);
  EXPECT_NEAR(mean(q3, [](const Vec<3>& u) { return std::pow(u.x() * u.y(), 2); }), 1.0 / 15.0,
              1e-14);
  EXPECT_NEAR(mean(q3, [](const Vec<3>& u) { return std::pow(u.z(), 30); }), 1.0 / 31.0, 1e-13);
}

/// The volume of the hull counted on a grid of step h (error ~ surface h / volume, about 1 % at
/// R / h = 100 in 2D and 40 in 3D).
template <int D>
double counted_volume(const Hull<D>& hull, double h) {
  const int n = static_cast<int>(std::ceil(hull.max_radius() / h));
  IVec<D> k = IVec<D>::Constant(-n);
  long inside = 0;
  for (;;) {
    if (hull.contains((k.template cast<double>().array() + 0.5).matrix() * h)) ++inside;
    int a = 0;
    while (a < D && ++k[a] > n) k[a++] = -n;
    if (a == D) break;
  }
  return inside * std::pow(h, D);
}

template <int D>
double ball_volume(double d) {
  return D == 2 ? std::numbers::pi * d * d / 4 : std::numbers::pi * d * d * d / 6;
}

TEST(Hull, RoundIsTheDiscOrSphere) {
  const auto disc = Hull<2>::round(0.01);
  EXPECT_DOUBLE_EQ(disc.radius(Vec<2>(0.6, 0.8)), 0.005);
  EXPECT_TRUE(disc.contains(Vec<2>(0.005, 0.0)));
  EXPECT_FALSE(disc.contains(Vec<2>(0.0036, 0.0036)));  // |v| = 5.09 mm
  EXPECT_NEAR(disc.volume(), ball_volume<2>(0.01), 1e-18);
  EXPECT_NEAR(Hull<3>::round(0.01).volume(), ball_volume<3>(0.01), 1e-20);
}

TEST(Hull, RandomHullsHaveTheEqualVolumeDiameterAndStayInTheirBounds) {
  RandomStream random(5);
  for (int trial = 0; trial < 4; ++trial) {
    const double d = 0.02;
    const auto h2 = Hull<2>::random(d, 0.4, 6, random);
    EXPECT_NEAR(h2.volume(), ball_volume<2>(d), 1e-12 * ball_volume<2>(d));
    EXPECT_NEAR(counted_volume(h2, h2.max_radius() / 100), ball_volume<2>(d),
                0.01 * ball_volume<2>(d));
    const auto h3 = Hull<3>::random(d, 0.4, 6, random);
    EXPECT_NEAR(h3.volume(), ball_volume<3>(d), 1e-12 * ball_volume<3>(d));
    EXPECT_NEAR(counted_volume(h3, h3.max_radius() / 40), ball_volume<3>(d),
                0.02 * ball_volume<3>(d));
    double lo = 1e9, hi = 0.0;
    RandomStream directions(9);
    for (int s = 0; s < 2000; ++s) {
      const double r = h3.radius(directions.direction<3>());
      lo = std::min(lo, r), hi = std::max(hi, r);
    }
    EXPECT_GE(lo, h3.min_radius());
    EXPECT_LE(hi, h3.max_radius());
    EXPECT_GT(hi - lo, 0.1 * h3.max_radius());  // really irregular: a = 0.4
  }
}

TEST(Hull, ScaledKeepsTheShape) {
  RandomStream random(3);
  const auto h = Hull<2>::random(0.01, 0.3, 4, random);
  const auto g = h.scaled(1.5);
  EXPECT_NEAR(g.diameter(), 0.015, 1e-15);
  const Vec<2> u(0.6, -0.8);
  EXPECT_NEAR(g.radius(u), 1.5 * h.radius(u), 1e-15);
}

TEST(HullsOverlap, RoundHullsExactly) {
  const auto a = Hull<2>::round(0.01), b = Hull<2>::round(0.02);
  EXPECT_FALSE(hulls_overlap(a, Vec<2>(0, 0), b, Vec<2>(0.015, 0), 0.0));  // touching
  EXPECT_TRUE(hulls_overlap(a, Vec<2>(0, 0), b, Vec<2>(0.0149, 0), 0.0));
  EXPECT_TRUE(hulls_overlap(a, Vec<2>(0, 0), b, Vec<2>(0.0159, 0), 0.001));
  EXPECT_FALSE(hulls_overlap(a, Vec<2>(0, 0), b, Vec<2>(0.016, 0), 0.001));
}

/// Brute force: some point of a fine grid inside both hulls.
template <int D>
bool grid_overlap(const Hull<D>& a, const Vec<D>& ca, const Hull<D>& b, const Vec<D>& cb,
                  double h) {
  const int n = static_cast<int>(std::ceil(a.max_radius() / h));
  IVec<D> k = IVec<D>::Constant(-n);
  for (;;) {
    const Vec<D> v = k.template cast<double>() * h;
    if (a.contains(v) && b.contains(ca + v - cb)) return true;
    int i = 0;
    while (i < D && ++k[i] > n) k[i++] = -n;
    if (i == D) return false;
  }
}

template <int D>
void check_against_brute_force(int pairs, double grid_step) {
  RandomStream random(21);
  int both = 0, conservative = 0;
  for (int t = 0; t < pairs; ++t) {
    const auto a = Hull<D>::random(0.02, 0.4, 5, random);
    const auto b = Hull<D>::random(0.015, 0.4, 5, random);
    const Vec<D> ca = Vec<D>::Zero();
    const double distance =
        random.uniform(a.min_radius() + b.min_radius(), a.max_radius() + b.max_radius());
    const Vec<D> cb = distance * random.direction<D>();
    const bool fast = hulls_overlap(a, ca, b, cb, 0.0);
    const bool brute = grid_overlap(a, ca, b, cb, grid_step);
    if (brute) {
      EXPECT_TRUE(fast) << "pair " << t << ": missed overlap";
    }
    both += brute && fast;
    conservative += fast && !brute;
  }
  EXPECT_GT(both, pairs / 10);             // the test sees overlaps at all
  EXPECT_LT(conservative, pairs / 4 + 1);  // and is not wildly conservative
}

TEST(HullsOverlap, RandomHullsNeverMissAnOverlap2D) {
  check_against_brute_force<2>(200, 0.0002);
}

TEST(HullsOverlap, RandomHullsNeverMissAnOverlap3D) {
  check_against_brute_force<3>(60, 0.0008);
}

TEST(RandomStream, IsTheStandardEngineThroughOwnDistributions) {
  RandomStream random(123);
  std::mt19937_64 engine(123);
  EXPECT_EQ(random.uniform(), static_cast<double>(engine() >> 11) * 0x1.0p-53);
  for (int k = 0; k < 1000; ++k) {
    const auto i = random.below(7);
    EXPECT_LT(i, 7u);
    const double u = random.uniform(2.0, 3.0);
    EXPECT_GE(u, 2.0);
    EXPECT_LT(u, 3.0);
    EXPECT_NEAR(random.direction<3>().norm(), 1.0, 1e-15);
  }
  auto order = random.permutation(50);
  std::sort(order.begin(), order.end());
  for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(order[k], k);
}

}  // namespace
}  // namespace freshflow::aggregate
