// The segregation velocity (cases/segregation_velocity.hpp) on hand-made particles.

#include "cases/segregation_velocity.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "solvers/rigid_clusters.hpp"

namespace freshflow {
namespace {

// Two bodies of classes 0 and 1 on a 1 cm lattice, sinking at 2 and 5 mm/s through mortar
// moving up at 1 mm/s near the first and at rest near the second; one far mortar particle
// (3 spacings from every member) moving fast must not count.
TEST(SegregationVelocity, IsTheCentreMinusTheMortarWithinTwoSpacingsOfTheSurface) {
  const double l0 = 0.01;
  Particles<2> p;
  auto add = [&](double x, double y, int body, double vy) {
    ParticleSeed<2> s;
    s.position = Vec<2>(x * l0, y * l0);
    s.body = body;
    s.material = body >= 0 ? 1 : 0;
    p.add(s);
    p.velocity.back() = Vec<2>(0.0, vy);
  };
  add(0, 0, 0, -0.002), add(1, 0, 0, -0.002);    // body 0, class 0
  add(0, 1, -1, 0.001), add(1, -1, -1, 0.001);   // mortar beside it
  add(20, 0, 1, -0.005), add(20, 1, 1, -0.005);  // body 1, class 1
  add(21, 0, -1, 0.0);                           // mortar beside it
  add(10, 0, -1, 0.3);                           // far from both: not counted
  attach_bodies(p, 1.0);
  p.bodies[0].velocity = Eigen::Vector3d(0.0, -0.002, 0.0);
  p.bodies[1].velocity = Eigen::Vector3d(0.0, -0.005, 0.0);
  const auto v = segregation_velocity(p, {0, 1}, 3, l0);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_NEAR(v[0][1], -0.002 - 0.001, 1e-15);
  EXPECT_NEAR(v[1][1], -0.005, 1e-15);
  EXPECT_NEAR(v[0][0], 0.0, 1e-15);
  EXPECT_TRUE(std::isnan(v[2][1]));  // a class without clusters
}

}  // namespace
}  // namespace freshflow
