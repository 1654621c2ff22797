// The rigid-body table (core/rigid_body.hpp): a body measured from members that move rigidly,
// u_i = u_g + omega x s_i, gives back u_g and omega (thesis (4.16)-(4.18)), with the mass, centre
// and inertia of its members; and the table travels with the particle store through a
// checkpoint (driver/checkpoint.hpp) and into the VTK output (io/vtk_writer.hpp).

#include "core/rigid_body.hpp"

#include <gtest/gtest.h>

#include "core/particles.hpp"
#include "driver/checkpoint.hpp"
#include "io/vtk_writer.hpp"

namespace freshflow {
namespace {

/// An L-shaped, non-symmetric 3D cluster of 7 members of unequal masses (kg).
struct Cluster {
  std::vector<Vec<3>> position{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0},
                               {0, 2, 0}, {0, 0, 1}, {1, 1, 1}};
  std::vector<double> mass{1.0, 2.0, 0.5, 1.5, 1.0, 3.0, 0.7};
  std::vector<std::int32_t> body = std::vector<std::int32_t>(7, 0);
};

TEST(RigidBody, MeasuresARigidMotionOfANonSymmetricCluster3D) {
  Cluster c;
  c.position.push_back({5, 5, 5});  // a particle of no body: left out
  c.mass.push_back(100.0);
  c.body.push_back(-1);
  const Eigen::Vector3d u_g(0.3, -0.2, 0.1), omega(0.5, -1.25, 2.0);
  double m = 0.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < 7; ++i) m += c.mass[i], centre += c.mass[i] * c.position[i];
  centre /= m;
  std::vector<Vec<3>> velocity;
  for (const auto& x : c.position) velocity.push_back(u_g + omega.cross(x - centre));
  const RigidBody b = measure_body<3>(0, c.position, velocity, c.body, c.mass);
  EXPECT_DOUBLE_EQ(b.mass, 9.7);
  EXPECT_LT((b.centre - centre).norm(), 1e-14);
  EXPECT_LT((b.velocity - u_g).norm(), 1e-13);
  EXPECT_LT((b.angular_velocity - omega).norm(), 1e-12);
  // I_g = sum m (|s|^2 1 - s s^T): symmetric, and its xy entry is -sum m s_x s_y.
  double ixy = 0.0;
  for (std::size_t i = 0; i < 7; ++i) {
    const Eigen::Vector3d s = c.position[i] - centre;
    ixy -= c.mass[i] * s.x() * s.y();
  }
  EXPECT_NEAR(b.inertia(0, 1), ixy, 1e-13);
  EXPECT_LT((b.inertia - b.inertia.transpose()).norm(), 1e-14);
  EXPECT_TRUE(b.orientation.isApprox(Eigen::Quaterniond::Identity()));
}

TEST(RigidBody, MeasuresARigidMotionIn2DAboutZ) {
  const std::vector<Vec<2>> x{{0, 0}, {1, 0}, {0, 2}, {3, 1}};
  const std::vector<double> mass{1.0, 2.0, 1.0, 0.5};
  const std::vector<std::int32_t> body{1, 1, 1, 1};
  const Vec<2> u_g(1.0, -0.5);
  const double omega = -0.75;
  Vec<2> centre = Vec<2>::Zero();
  for (std::size_t i = 0; i < 4; ++i) centre += mass[i] * x[i];
  centre /= 4.5;
  std::vector<Vec<2>> u;
  for (const auto& p : x) u.push_back(u_g + omega * Vec<2>(-(p - centre).y(), (p - centre).x()));
  const RigidBody b = measure_body<2>(1, x, u, body, mass);
  EXPECT_NEAR(b.angular_velocity.z(), omega, 1e-13);
  EXPECT_EQ(b.angular_velocity.x(), 0.0);
  EXPECT_NEAR(b.velocity.x(), 1.0, 1e-14);
  EXPECT_EQ(b.centre.z(), 0.0);
}

TEST(RigidBody, ABodyWithoutMembersIsAnError) {
  const std::vector<Vec<2>> x{{0, 0}};
  EXPECT_THROW(measure_body<2>(3, x, x, {0}, {1.0}), std::invalid_argument);
}

Particles<3> particles_with_a_body() {
  Particles<3> p;
  Cluster c;
  for (std::size_t i = 0; i < c.position.size(); ++i) {
    ParticleSeed<3> s;
    s.position = c.position[i];
    s.type = ParticleType::Fluid;
    s.material = 1;
    s.body = 0;
    p.add(s);
  }
  p.add(ParticleSeed<3>{});  // a fluid particle of phase 0
  std::vector<Vec<3>> u(p.size(), Vec<3>(0.1, 0.0, 0.0));
  p.bodies.push_back(measure_body<3>(0, p.position, u, p.body, std::vector<double>(8, 2.0)));
  p.bodies[0].orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  p.bodies[0].angular_velocity = {0.1, 0.2, 0.3};
  return p;
}

TEST(RigidBody, TheTableRoundTripsThroughACheckpoint) {
  Checkpoint<3> c;
  c.solver.particles = particles_with_a_body();
  c.solver.own = ImpsOwnState{std::vector<double>(c.solver.particles.size(), 0.0)};
  const auto back = decode_checkpoint<3>(encode_checkpoint(c));
  ASSERT_EQ(back.solver.particles.bodies.size(), 1u);
  const auto &a = c.solver.particles.bodies[0], &b = back.solver.particles.bodies[0];
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.centre, b.centre);
  EXPECT_EQ(a.orientation.coeffs(), b.orientation.coeffs());
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.angular_velocity, b.angular_velocity);
  EXPECT_EQ(a.inertia, b.inertia);
  EXPECT_EQ(back.solver.particles.body, c.solver.particles.body);
  EXPECT_EQ(back.solver.particles.material, c.solver.particles.material);
}

TEST(RigidBody, ACheckpointWhoseParticlesNameAMissingBodyIsRefused) {
  Checkpoint<3> c;
  c.solver.particles = particles_with_a_body();
  c.solver.particles.bodies.clear();
  c.solver.own = ImpsOwnState{std::vector<double>(c.solver.particles.size(), 0.0)};
  EXPECT_THROW(decode_checkpoint<3>(encode_checkpoint(c)), std::runtime_error);
}

TEST(RigidBody, TheVtkOutputCarriesPhaseAndBody) {
  const auto doc = io::vtu_document(particles_with_a_body());
  EXPECT_NE(doc.find("Name=\"phase\""), std::string::npos);
  EXPECT_NE(doc.find("Name=\"body\""), std::string::npos);
}

}  // namespace
}  // namespace freshflow
