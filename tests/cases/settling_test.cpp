// The settling geometry (geometry `settling`, docs/dpmp.md): the aggregate as a rigid body on
// the lattice, the wall-corrected Stokes theory beside it, a short run under I-MPS, bad input.

#include "cases/settling/settling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mixture/bounded_settling.hpp"
#include "support/cli.hpp"

namespace freshflow {
namespace {

using testing::ScratchDir;

// Faxen's bracket at a/l = 0.2 by hand: ln 5 - 0.9157 + 1.7244 (0.04) - 1.7302 (0.0016)
// + 2.4056 (6.4e-5) - 4.5913 (2.56e-6) = 1.609438 - 0.9157 + 0.068976 - 0.002768 + 0.000154
// - 0.000012 = 0.760088.
TEST(BoundedSettling, FaxensCylinderBetweenWallsByHand) {
  EXPECT_NEAR(mixture::faxen_cylinder_mobility(0.01, 0.05), 0.760088, 1e-6);
  // U = drho g a^2 bracket / (4 mu)
  EXPECT_NEAR(mixture::cylinder_between_walls_speed(515.0, 0.01, 0.05, 10.0, 9.81),
              515.0 * 9.81 * 1e-4 * 0.760088 / 40.0, 1e-8);
}

// Haberman & Sayre's factor: 1 far from the tube wall (a/R = 1e-6: 1 + 2e-6); at a/R = 0.1 by hand
// (1 - 7.5857e-6) / (1 - 0.2105 + 2.0865e-3 - 1.7068e-5 + 7.2603e-7) = 1.26330; Stokes's law
// in the limit.
TEST(BoundedSettling, HabermanSayreFactorAndTheStokesLimit) {
  EXPECT_NEAR(mixture::haberman_sayre_factor(1e-6, 1.0), 1.0, 1e-5);
  EXPECT_NEAR(mixture::haberman_sayre_factor(0.1, 1.0), 1.26330, 1e-5);
  const double stokes = 2.0 * 500.0 * 9.81 * 1e-4 / (9.0 * 10.0);  // a = 0.01 m
  EXPECT_NEAR(mixture::sphere_in_tube_speed(500.0, 0.01, 1e4, 10.0, 9.81), stokes, 1e-5 * stokes);
}

// A 20 mm round aggregate at 2 mm: the lattice points within 10 mm of a centre on a cell
// corner, 80 of them (20 spacings of pi 5^2 = 78.5 cells), one rigid body of that mass.
TEST(SettlingGeometry, TheAggregateIsOneBodyOfLatticeMembers) {
  SettlingParams p;
  const auto built = build_settling<2>(p, 2730.0, 0.002, 3);
  const auto& particles = built.particles;
  long members = 0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.body[i] == 0) {
      ++members;
      EXPECT_EQ(particles.material[i], 1);
      EXPECT_EQ(particles.type[i], ParticleType::Fluid);
    }
  EXPECT_EQ(members, 80);
  ASSERT_EQ(particles.bodies.size(), 1u);
  EXPECT_NEAR(particles.bodies[0].mass, 80 * 2730.0 * 4e-6, 1e-12);
  EXPECT_NEAR(particles.bodies[0].centre[0], 0.05, 1e-12);
  EXPECT_NEAR(particles.bodies[0].centre[1], 0.06, 1e-12);
}

// The random shape: a star-shaped hull of the same equal-volume diameter, so about as many
// members as the round one (a lattice count of about 79 cells: within 10 %, the lattice's
// rounding of a rough boundary), not all within the round one's radius, reproducible from the
// seed and different for another seed.
TEST(SettlingGeometry, ARandomAggregateKeepsItsVolumeButNotTheDisc) {
  SettlingParams p;
  p.random_shape = true;
  p.shape_roughness = 0.3;
  auto members = [&](long seed) {
    p.seed = seed;
    const auto built = build_settling<2>(p, 2730.0, 0.002, 3);
    std::vector<Vec<2>> out;
    for (std::size_t i = 0; i < built.particles.size(); ++i)
      if (built.particles.body[i] == 0) out.push_back(built.particles.position[i]);
    return out;
  };
  const auto a = members(1);
  EXPECT_NEAR(static_cast<double>(a.size()), 78.5, 7.9);
  const Vec<2> centre(0.05, 0.06);
  double farthest = 0.0;
  for (const auto& x : a) farthest = std::max(farthest, (x - centre).norm());
  EXPECT_GT(farthest, 0.0105);  // beyond the disc's 10 mm (and its last lattice ring)
  EXPECT_EQ(members(1), a);
  EXPECT_NE(members(2), a);
}

// The 3D tube: the mortar is the lattice points within the tube's radius of the axis and
// above the floor; every first-layer wall point is less than a spacing behind the circle or
// the floor; the theory's radius is that of the circle of the mortar's cross-section area
// (20 spacings across: 316 cells, 25.08 mm for 25 mm).
TEST(SettlingGeometry, TheTubeIsTheLatticeCircleWithItsWallsAndFloor) {
  SettlingParams p;
  p.tube = true;
  p.box_width = 0.05, p.box_height = 0.02, p.release_height = 0.01, p.aggregate_diameter = 0.01;
  const double l0 = 0.0025, radius = 0.025;
  const auto built = build_settling<3>(p, 2730.0, l0, 3);
  const auto& particles = built.particles;
  long fluid = 0, members = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto& x = particles.position[i];
    const double r = std::hypot(x[0] - radius, x[1] - radius);
    if (particles.type[i] == ParticleType::Fluid) {
      ++fluid, members += particles.body[i] == 0;
      EXPECT_LT(r, radius);
      EXPECT_GT(x[2], 0.0);
      EXPECT_LT(x[2], p.box_height);
    } else {
      EXPECT_TRUE(r >= radius || x[2] < 0.0);
      if (particles.wall_layer[i] == 0) {
        const bool side = (r >= radius) && (r < radius + l0);
        const bool floor = x[2] > -l0;
        EXPECT_TRUE(side || floor) << r << " " << x[2];
      }
      EXPECT_LT(particles.wall_layer[i], 3);
    }
  }
  EXPECT_EQ(fluid, 316 * 8);  // 8 rows of the lattice circle
  EXPECT_GT(members, 0);
  const double r_lattice = std::sqrt(316.0 / std::numbers::pi) * l0;
  EXPECT_NEAR(settling_wall_radius(p, l0), r_lattice, 1e-12);
  EXPECT_NEAR(r_lattice, 0.02508, 1e-5);
  p.tube = false;
  EXPECT_DOUBLE_EQ(settling_wall_radius(p, l0), radius);
}

// A short run of the verification case: the aggregate sinks from rest, stays one rigid body,
// and the summary carries the theory for its equivalent diameter.
TEST(SettlingRun, TheAggregateSinksAndTheSummaryHasItsTheory) {
  ScratchDir scratch("settling_run");
  const auto result = testing::run_freshflow(
      "run " + testing::source_path("cases/verification/settling.toml") + " --out " +
          (scratch / "run").string() + " --threads 1 --set run.end_time=0.2",
      scratch);
  ASSERT_EQ(result.code, 0) << result.err;
  const auto s = testing::read_json(scratch / "run" / "summary.json");
  EXPECT_EQ(s["ca_elementary_particles"], 80);
  const double d = s["ca_equivalent_diameter_m"];
  EXPECT_NEAR(d, 2.0 * std::sqrt(80 * 4e-6 / std::numbers::pi), 1e-12);
  EXPECT_NEAR(s["theory"]["ca_settling_velocity_m_s"].get<double>(),
              mixture::cylinder_between_walls_speed(515.0, 0.5 * d, 0.05, 10.0), 1e-12);
  EXPECT_GT(s["ca_settling_velocity_m_s"].get<double>(), 0.0);  // downward
  EXPECT_LT(s["ca_reynolds_number"].get<double>(), 0.1);
}

TEST(SettlingInput, AnAggregateThatDoesNotFitIsRefusedNamingTheKey) {
  ScratchDir scratch("settling_input");
  const std::string base = "run " + testing::source_path("cases/verification/settling.toml") +
                           " --out " + (scratch / "run").string() + " --set ";
  for (const auto& [set, key] : std::vector<std::pair<std::string, std::string>>{
           {"settling.aggregate_diameter=0.1", "settling.aggregate_diameter"},
           {"settling.release_height=0.095", "settling.release_height"},
           {"aggregate.density=2000", "aggregate.density"},
           {"run.method=wcsph", "run.method"},
           {"settling.container=tube", "settling.container"}}) {  // a 3D container
    const auto result = testing::run_freshflow(base + set, scratch);
    EXPECT_EQ(result.code, 2) << set;
    EXPECT_NE(result.err.find(key), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(scratch / "run" / "summary.json"));
  }
}

}  // namespace
}  // namespace freshflow
