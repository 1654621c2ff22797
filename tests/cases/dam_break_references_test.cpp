// The exact references of the dam break on a no-slip floor (docs/dam_break.md), in short runs
// that check their plumbing and a physical bound: Huppert's (1982) viscous current
// (cases/verification/gravity_current.toml) and the Bingham deposit of shallow-layer theory
// (cases/verification/bingham_collapse.toml), and a material that cannot stop in its tank. The
// long runs that compare the flows with the references are tests/slow/floor_flows_test.cpp.

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/bingham_deposit_theory.hpp"
#include "analysis/gravity_current_theory.hpp"
#include "support/cli.hpp"
#include "support/timeseries.hpp"

namespace freshflow {
namespace {

using testing::ScratchDir;

constexpr double kRho = 2354.0, kG = 9.81, kSpacing = 0.004;

nlohmann::json run_case(const std::string& file, const std::string& extra,
                        const ScratchDir& scratch) {
  return testing::run_case_summary(file, extra, scratch);
}

TEST(GravityCurrent, ReportsHuppertsFrontBesideTheMeasuredOne) {
  // The first second: the column (0.2 x 0.1 m) is still collapsing, far from the similarity
  // regime, so only the plumbing is checked: the theory column is Huppert's x_N of the case's
  // A, nu and g at each time, the summary's is its value at the end time, and the aspect ratio
  // is the mean height A / front over the front. The physical bound: the collapse spreads the
  // column (front out, back down) and leaves no particle behind.
  ScratchDir scratch("gravity_current_short");
  const auto s =
      run_case("cases/verification/gravity_current.toml", "--set run.end_time=1", scratch);
  ASSERT_EQ(s["status"], "finished");
  const double area = 0.2 * 0.1, nu = 397.0 / kRho;
  const auto theory = huppert_current_2d(area, nu, kG, s["simulated_time_s"].get<double>());
  EXPECT_NEAR(s["theory"]["front_position_m"].get<double>(), theory.front_m, 1e-12);
  EXPECT_NEAR(s["theory"]["back_height_m"].get<double>(), theory.back_height_m, 1e-12);
  const auto csv = scratch / "run" / "timeseries.csv";
  for (const auto& [t, x] : testing::read_series(csv, "theory_front_position_m"))
    EXPECT_NEAR(x, huppert_current_2d(area, nu, kG, t).front_m, 1e-9) << "t = " << t;
  EXPECT_NEAR(s["aspect_ratio"].get<double>(),
              area / std::pow(s["front_position_m"].get<double>(), 2), 1e-12);
  // After the first step the column is still H / W = 0.5 (within its first creep).
  EXPECT_NEAR(testing::read_series(csv, "aspect_ratio").front().second, 0.5, 1e-3);
  EXPECT_GT(s["front_position_m"].get<double>(), 0.2 + kSpacing);
  // The no-slip back wall holds its fluid up (0.096 m at 1 s, measured): it may only sink.
  EXPECT_LT(s["back_height_m"].get<double>(), 0.1);
  EXPECT_LT(s["aspect_ratio"].get<double>(), 0.4);
  EXPECT_TRUE(s["stop_time_s"].is_null());  // no yield stress: no stop
  EXPECT_EQ(s["stray_fluid_particles"].get<long>(), 0);
  EXPECT_FALSE(s["reached_end"].get<bool>());
}

TEST(BinghamCollapse, ReportsTheDepositAndStaysBehindIt) {
  // The first 2 s of the collapse: the theory entries are the deposit of the case's A, tau_0,
  // rho, g; the physical bounds are those of the slow approach to it (Balmforth et al. 2006):
  // the front never passes x_f (by more than half a spacing, the lattice's resolution of a
  // front) and the back never sinks below h(0) (by more than a spacing, with the same margin
  // for the height at the wall).
  ScratchDir scratch("bingham_collapse_short");
  const auto s =
      run_case("cases/verification/bingham_collapse.toml", "--set run.end_time=2", scratch);
  ASSERT_EQ(s["status"], "finished");
  const auto deposit = bingham_deposit_2d(0.08 * 0.08, 50.0, kRho, kG);
  EXPECT_NEAR(s["theory"]["runout_m"].get<double>(), deposit.runout_m, 1e-12);
  EXPECT_NEAR(s["theory"]["back_height_m"].get<double>(), deposit.back_height_m, 1e-12);
  EXPECT_NEAR(s["stop_speed_threshold_m_s"].get<double>(), 1e-3 * 50.0 / (kRho * kSpacing), 1e-15);
  const auto csv = scratch / "run" / "timeseries.csv";
  for (const auto& [t, x] : testing::read_series(csv, "front_position_m"))
    ASSERT_LE(x, deposit.runout_m + 0.5 * kSpacing) << "t = " << t;
  for (const auto& [t, h] : testing::read_series(csv, "back_height_m"))
    ASSERT_GE(h, deposit.back_height_m - kSpacing) << "t = " << t;
  EXPECT_GT(s["front_position_m"].get<double>(), 0.08 + 0.02);  // it has collapsed
  EXPECT_FALSE(s["reached_end"].get<bool>());
}

TEST(BinghamCollapse, AMaterialThatCannotStopInItsTankRunsToTheEndWall) {
  // The same column in a tank of 0.16 m, shorter than x_f = 0.277 m: not an error; the run
  // finishes, says the front reached the end wall, and warns that the deposit does not fit.
  ScratchDir scratch("bingham_collapse_short_tank");
  const auto s = run_case("cases/verification/bingham_collapse.toml",
                          "--set run.end_time=1.5 --set dam_break.tank_length=0.16", scratch);
  ASSERT_EQ(s["status"], "finished");
  EXPECT_TRUE(s["reached_end"].get<bool>());
  bool warned = false;
  for (const auto& w : s["warnings"])
    warned = warned || w.get<std::string>().find("cannot stop") != std::string::npos;
  EXPECT_TRUE(warned) << s["warnings"].dump();
}

}  // namespace
}  // namespace freshflow
