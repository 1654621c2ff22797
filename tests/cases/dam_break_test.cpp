// The dam break (geometry `dam_break`, docs/dam_break.md): the main-body front, the geometry, the
// water surge front against Martin & Moyce (1952), the fresh-concrete collapse at the thesis's
// time step, and bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "cases/dam_break/dam_break_probe.hpp"
#include "support/cli.hpp"
#include "support/timeseries.hpp"

namespace freshflow {
namespace {

using testing::ScratchDir;

/// Martin & Moyce's points (T, Z) of cases/reference/martin_moyce_1952.csv for one series.
std::vector<std::pair<double, double>> martin_moyce(const std::string& series) {
  std::ifstream in(testing::source_path("cases/reference/martin_moyce_1952.csv"));
  std::vector<std::pair<double, double>> out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(series + ",", 0) != 0) continue;
    std::stringstream s(line.substr(series.size() + 1));
    double t, z;
    char comma;
    s >> t >> comma >> z;
    out.emplace_back(t, z);
  }
  return out;
}

nlohmann::json run_case(const std::string& file, const std::string& extra,
                        const ScratchDir& scratch) {
  return testing::run_case_summary(file, extra, scratch);
}

TEST(DamBreakFront, IgnoresStrayParticlesAndWalls) {
  const double l0 = 0.01;
  Particles<2> p;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 4; ++j) p.add({Vec<2>((i + 0.5) * l0, (j + 0.5) * l0)});
  ParticleSeed<2> wall{Vec<2>(0.5, 0.0)};
  wall.type = ParticleType::Wall;
  p.add(wall);                                // walls are not fluid
  p.add({Vec<2>(0.0655 + 1.5 * l0, 0.005)});  // a droplet 1.5 l0 past the last centre
  p.add({Vec<2>(0.3, 0.005)});                // and two far ahead, touching each other
  p.add({Vec<2>(0.3 + l0, 0.005)});
  const auto front = main_body_front(p, l0);
  EXPECT_NEAR(front.front_m, 0.06, 1e-12);  // last centre 0.055 + l0/2
  EXPECT_EQ(front.stray_particles, 3);
}

TEST(DamBreakFront, BackHeightIsTheTopOfTheMainBodyAtTheBackWall) {
  // A wedge against the wall x = 0: column i (centres at (i + 1/2) l0) is 8 - i particles high.
  // The back height is the top of column 0 plus l0/2, 8 l0; a droplet above it does not count.
  const double l0 = 0.01;
  Particles<2> p;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8 - i; ++j) p.add({Vec<2>((i + 0.5) * l0, (j + 0.5) * l0)});
  p.add({Vec<2>(0.5 * l0, 12.5 * l0)});  // 4.5 l0 above the top: a separate cluster
  const auto front = main_body_front(p, l0);
  EXPECT_NEAR(front.back_height_m, 8 * l0, 1e-12);
  EXPECT_NEAR(front.front_m, 8 * l0, 1e-12);
  EXPECT_EQ(front.stray_particles, 1);
  Particles<2> away;  // nothing within one spacing of the wall: no height there
  away.add({Vec<2>(0.3, 0.005)});
  EXPECT_EQ(main_body_front(away, l0).back_height_m, 0.0);
}

TEST(DamBreakFront, FollowsATouchingTongue) {
  const double l0 = 0.01;
  Particles<3> p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) p.add({Vec<3>((i + 0.5) * l0, (j + 0.5) * l0, (k + 0.5) * l0)});
  for (int i = 4; i < 10; ++i) p.add({Vec<3>((i + 0.5) * l0 + 0.2 * l0 * (i - 3), 0.005, 0.005)});
  const auto front = main_body_front(p, l0);  // gaps 1.2 l0 < 1.5 l0: one body
  EXPECT_NEAR(front.front_m, 0.095 + 1.2 * l0 + 0.005, 1e-12);
  EXPECT_EQ(front.stray_particles, 0);
}

TEST(DamBreakGeometry, ColumnAgainstTheLeftWallOfAnOpenTank) {
  const DamBreakParams params{0.1, 0.2, 0.5, 0.3, 0.05};
  const double l0 = 0.01;
  const auto built = build_dam_break<2>(params, l0, 3);
  const auto& p = built.particles;
  EXPECT_EQ(p.count(ParticleType::Fluid), 10u * 20u);
  // Wall layer 0: the floor (50 + 2 corners) and two sides of 30; dummies: 2 deeper rings.
  EXPECT_EQ(p.count(ParticleType::Wall), 52u + 60u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_TRUE(built.domain.contains(p.position[i]));
    if (p.type[i] != ParticleType::Fluid) continue;
    EXPECT_GT(p.position[i][0], 0.0);
    EXPECT_LT(p.position[i][0], params.column_width);
    EXPECT_LT(p.position[i][1], params.column_height);
  }
  const auto built3 = build_dam_break<3>(params, l0, 3);
  EXPECT_EQ(built3.particles.count(ParticleType::Fluid), 10u * 5u * 20u);
}

TEST(DamBreak, WaterFrontFollowsMartinAndMoyce) {
  // 2D, l0 = 5 mm = a/20. Measured (docs/dam_break.md): the front leads the experiment by
  // 0.14-0.28 a for T <= 1.6 (the experiment's release lag), by 0.1-0.3 a later on.
  ScratchDir scratch("dam_break_water");
  const auto summary = run_case("cases/verification/dam_break_water.toml", "", scratch);
  ASSERT_EQ(summary["status"], "finished");
  const double a = 0.1, time_scale = std::sqrt(2.0 * 9.81 / a);
  const auto front = testing::read_series(scratch / "run" / "timeseries.csv", "front_position_m");
  for (const auto& series : {"a_1.125in", "a_2.25in"})
    for (const auto& [big_t, z] : martin_moyce(series)) {
      if (big_t > 3.4) continue;
      const double z_sim = testing::at_time(front, big_t / time_scale) / a;
      EXPECT_GE(z_sim, z - 0.1) << series << " T = " << big_t;
      EXPECT_LE(z_sim, z + 0.4) << series << " T = " << big_t;
    }
  EXPECT_LE(summary["stray_fluid_particles"].get<long>(), 10);
}

TEST(DamBreak, ViscousConcreteIsStableAtTheThesisStepAndSlowerThanWater) {
  // 2D, l0 = 4 mm, dt = 1e-3 s (the thesis's scale), 0.3 s, against a water column of the same
  // base a = 0.2 m as Martin & Moyce measured it (their Z(T) scaled to a): a simulated water run
  // in this tank is not stable at 4-5 mm (docs/dam_break.md), the measurement is the better
  // reference anyway.
  ScratchDir concrete("dam_break_viscous");
  const std::string file = "cases/verification/dam_break_viscous.toml";
  const auto summary = run_case(file, "--set run.end_time=0.3", concrete);
  ASSERT_EQ(summary["status"], "finished");
  EXPECT_NEAR(summary["time_step_s"].get<double>(), 1e-3, 1e-12);
  const auto slow = testing::read_series(concrete / "run" / "timeseries.csv", "front_position_m");
  const auto water = martin_moyce("a_2.25in");
  const double a = 0.2, scale = std::sqrt(2.0 * 9.81 / a);
  EXPECT_GT(slow.back().second, 0.2 + 0.01) << "the concrete front did not advance";
  for (double t : {0.1, 0.2, 0.3}) {
    double z = std::nan("");  // Martin & Moyce's Z at T = t sqrt(2g/a), linearly interpolated
    for (std::size_t k = 0; k + 1 < water.size(); ++k)
      if (water[k].first <= t * scale && t * scale <= water[k + 1].first)
        z = water[k].second + (water[k + 1].second - water[k].second) *
                                  (t * scale - water[k].first) /
                                  (water[k + 1].first - water[k].first);
    ASSERT_FALSE(std::isnan(z)) << "t = " << t << " is outside the measured range";
    EXPECT_LT(testing::at_time(slow, t), z * a) << "t = " << t;
  }
  EXPECT_EQ(summary["stray_fluid_particles"].get<long>(), 0);
}

TEST(DamBreak, ImplicitGhostsHoldTheViscousCollapseAtTwiceTheThesisStep) {
  // 4 mm at dt = 2e-3 s: dt mu / (rho l0^2) = 21, the stiffness of the thesis's 2 mm / 5e-4 s
  // case at a quarter of its particles. With lagged ghosts (`--set mps.no_slip_ghosts=lagged`)
  // the bottom row slides off the floor and the run blows up at t = 0.176 s (measured,
  // docs/dam_break.md); with the ghosts inside the solve the collapse stays as slow as at 1e-3 s
  // (largest speed 0.32 m/s at 0.1 s there). As the front thins over the floor the mirrors'
  // stencils stay bounded (WallGhosts::kStencilBound), and with them the viscosity's BiCGSTAB:
  // 13-15 iterations a step to 0.8 s, where unbounded stencils took 39-65 a step after 0.3 s.
  ScratchDir scratch("dam_break_stiff");
  const auto summary = run_case("cases/verification/dam_break_viscous.toml",
                                "--set run.time_step=0.002 --set run.end_time=0.8", scratch);
  ASSERT_EQ(summary["status"], "finished");
  const auto speed = testing::read_series(scratch / "run" / "timeseries.csv", "max_speed_m_s");
  for (const auto& [t, v] : speed) ASSERT_LT(v, 0.6) << "t = " << t;
  const auto iterations =
      testing::read_series(scratch / "run" / "timeseries.csv", "viscosity_iterations");
  for (const auto& [t, n] : iterations) EXPECT_LE(n, 25) << "t = " << t;
  const auto front = testing::read_series(scratch / "run" / "timeseries.csv", "front_position_m");
  EXPECT_GT(front.back().second, 0.2 + 0.01);
  EXPECT_EQ(summary["stray_fluid_particles"].get<long>(), 0);
}

struct BadDamBreak {
  const char* name;
  const char* assignment;
  const char* key;
};

class DamBreakBadInput : public ::testing::TestWithParam<BadDamBreak> {};

TEST_P(DamBreakBadInput, ExitsTwoNamingTheKey) {
  const auto& bad = GetParam();
  ScratchDir scratch(std::string("dam_break_bad_") + bad.name);
  const auto out = scratch / "run";
  const auto result = testing::run_freshflow(
      "run " + testing::source_path("cases/verification/dam_break_water.toml") + " --set '" +
          bad.assignment + "' --out " + out.string(),
      scratch);
  EXPECT_EQ(result.code, 2) << result.err;
  EXPECT_NE(result.err.find(bad.key), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, DamBreakBadInput,
    ::testing::Values(
        BadDamBreak{"wider_than_tank", "dam_break.column_width=0.6", "dam_break.column_width"},
        BadDamBreak{"taller_than_tank", "dam_break.column_height=0.35", "dam_break.column_height"},
        BadDamBreak{"too_few_spacings", "dam_break.column_width=0.015", "dam_break.column_width"},
        BadDamBreak{"not_whole_spacings", "dam_break.tank_length=0.6012", "dam_break.tank_length"},
        BadDamBreak{"unknown_key", "dam_break.width=0.1", "dam_break.width"},
        BadDamBreak{"no_stop_reference_time", "dam_break.stop_reference_time=0",
                    "dam_break.stop_reference_time"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace freshflow
