// The rigid update of aggregate clusters (solvers/rigid_clusters.hpp) in vacuum: the "fluid
// step" is a free flight x += dt u, so every departure from rigid motion, and every change of
// momentum or angular momentum, is the update's own error.

#include "solvers/rigid_clusters.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace freshflow {
namespace {

template <int D>
Eigen::Vector3d momentum(const Particles<D>& p, double m) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) out += m * as_3d<D>(p.velocity[i]);
  return out;
}

/// About the body's centre of mass (all members of equal mass m).
template <int D>
Eigen::Vector3d angular_momentum(const Particles<D>& p, double m) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& x : p.position) centre += as_3d<D>(x) / static_cast<double>(p.size());
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    out += m * (as_3d<D>(p.position[i]) - centre).cross(as_3d<D>(p.velocity[i]));
  return out;
}

template <int D>
std::vector<double> distances(const Particles<D>& p) {
  std::vector<double> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      out.push_back((p.position[i] - p.position[j]).norm());
  return out;
}

template <int D>
void free_flight(Particles<D>& p, double dt) {
  for (std::size_t i = 0; i < p.size(); ++i) p.position[i] += dt * p.velocity[i];
}

/// An L-shaped, lopsided cluster on a 1 cm lattice: no symmetry axis, three distinct
/// principal moments.
Particles<3> lopsided_cluster() {
  Particles<3> p;
  const std::vector<Vec<3>> cells{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {0, 1, 0},
                                  {0, 2, 0}, {0, 0, 1}, {1, 1, 1}, {2, 0, 1}};
  for (const auto& c : cells) {
    ParticleSeed<3> s;
    s.position = 0.01 * c + Vec<3>(0.3, 0.2, 0.1);
    s.material = 1;
    s.body = 0;
    p.add(s);
  }
  return p;
}

TEST(RigidClusters, AttachMeasuresMassCentreAndOffsets) {
  auto p = lopsided_cluster();
  attach_bodies(p, 2.0);
  ASSERT_EQ(p.bodies.size(), 1u);
  EXPECT_DOUBLE_EQ(p.bodies[0].mass, 18.0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& s : p.body_offset) sum += s;
  EXPECT_LT(sum.norm(), 1e-15);  // offsets from the centre of mass add to zero
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_LT((p.bodies[0].centre + p.body_offset[i] - p.position[i]).norm(), 1e-15);
}

// A tumbling asymmetric body in vacuum over 1e5 steps: shape to 1e-12, momentum and angular
// momentum to 1e-10 relative (round-off of 1e5 updates, each exact in exact arithmetic).
TEST(RigidClusters, ATumblingBodyInVacuumStaysRigidAndConservesMomenta) {
  auto p = lopsided_cluster();
  const double m = 2.0, dt = 1e-4;
  attach_bodies(p, m);
  const Eigen::Vector3d u_g(0.3, -0.1, 0.2), omega(4.0, -7.0, 11.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    p.velocity[i] = u_g + omega.cross(p.position[i] - p.bodies[0].centre);
  const auto d0 = distances(p);
  const auto p0 = momentum(p, m), l0 = angular_momentum(p, m);
  const Eigen::Vector3d c0 = p.bodies[0].centre;
  const long steps = 100000;
  for (long k = 0; k < steps; ++k) {
    free_flight(p, dt);
    move_rigid_bodies(p, dt);
  }
  const auto d1 = distances(p);
  for (std::size_t k = 0; k < d0.size(); ++k) EXPECT_NEAR(d1[k] / d0[k], 1.0, 1e-12);
  EXPECT_LT((momentum(p, m) - p0).norm(), 1e-10 * p0.norm());
  EXPECT_LT((angular_momentum(p, m) - l0).norm(), 1e-10 * l0.norm());
  EXPECT_LT((p.bodies[0].centre - (c0 + steps * dt * u_g)).norm(), 1e-10);
  // The body really turned: omega is not along a principal axis, so it precesses.
  EXPECT_GT((p.bodies[0].angular_velocity - omega).norm(), 0.1 * omega.norm());
}

// 2D: I_zz does not turn, so a spinning disc of members turns by omega t exactly.
TEST(RigidClusters, A2DBodyTurnsByOmegaTimesTime) {
  Particles<2> p;
  for (int x = -2; x <= 2; ++x)
    for (int y = -1; y <= 1; ++y) {
      ParticleSeed<2> s;
      s.position = Vec<2>(0.01 * x, 0.01 * y);
      s.body = 0;
      p.add(s);
    }
  attach_bodies(p, 1.0);
  const double w = 3.0, dt = 1e-3;
  for (std::size_t i = 0; i < p.size(); ++i)
    p.velocity[i] = w * Vec<2>(-p.position[i][1], p.position[i][0]);
  const auto first = p.position[0];
  for (int k = 0; k < 1000; ++k) {
    free_flight(p, dt);
    move_rigid_bodies(p, dt);
  }
  const double angle = w * 1000 * dt;
  const Vec<2> expected(std::cos(angle) * first[0] - std::sin(angle) * first[1],
                        std::sin(angle) * first[0] + std::cos(angle) * first[1]);
  EXPECT_LT((p.position[0] - expected).norm(), 1e-12);
  EXPECT_NEAR(p.bodies[0].angular_velocity[2], w, 1e-12);
}

// Members pushed unequally by the fluid step (a shear across the body): the update keeps the
// mean velocity and turns the body with the angular momentum the push gave, never deforming it.
TEST(RigidClusters, AnUnevenPushBecomesTranslationAndRotation) {
  Particles<2> p;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y) {
      ParticleSeed<2> s;
      s.position = Vec<2>(0.01 * x, 0.01 * y);
      s.body = 0;
      p.add(s);
    }
  attach_bodies(p, 1.0);
  const auto d0 = distances(p);
  for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] = Vec<2>(p.position[i][1], 0.0);
  const Eigen::Vector3d l = angular_momentum(p, 1.0);
  free_flight(p, 1e-3);
  move_rigid_bodies(p, 1e-3);
  const auto d1 = distances(p);
  for (std::size_t k = 0; k < d0.size(); ++k) EXPECT_NEAR(d1[k], d0[k], 1e-14);
  EXPECT_NEAR(p.bodies[0].velocity[0], 0.015, 1e-15);  // the mean of y
  EXPECT_LT((angular_momentum(p, 1.0) - l).norm(), 1e-15);
  EXPECT_LT(p.bodies[0].angular_velocity[2], 0.0);  // u = y: clockwise
}

TEST(RigidClusters, ABodyIdWithoutMembersIsRefused) {
  Particles<2> p;
  ParticleSeed<2> s;
  s.body = 1;  // body 0 has no member
  p.add(s);
  EXPECT_THROW(attach_bodies(p, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace freshflow
