// Flows on a no-slip floor against their exact references (slow label: 16 s of flow each,
// minutes of wall time; docs/dam_break.md has the measurements). The short runs of the same
// cases, with the references' plumbing, are tests/cases/dam_break_references_test.cpp.

#include <gtest/gtest.h>

#include <cmath>

#include "support/cli.hpp"
#include "support/timeseries.hpp"

namespace freshflow {
namespace {

nlohmann::json run_case(const std::string& file, const testing::ScratchDir& scratch) {
  const auto result = testing::run_freshflow(
      "run " + testing::source_path(file) + " --out " + (scratch / "run").string() + " --threads 1",
      scratch);
  EXPECT_EQ(result.code, 0) << result.err;
  return testing::read_json(scratch / "run" / "summary.json");
}

TEST(FloorFlowsSlow, ViscousCurrentFollowsHuppertOnceLongAndThin) {
  // Huppert's similarity solution holds for a long, thin current: at the two latest output
  // times (every run.output_interval = 1 s) where the aspect ratio (mean height over length) is
  // below 0.15, the front must be within 5 % of x_N.
  testing::ScratchDir scratch("gravity_current");
  const auto s = run_case("cases/verification/gravity_current.toml", scratch);
  ASSERT_EQ(s["status"], "finished");
  const auto csv = scratch / "run" / "timeseries.csv";
  const auto front = testing::read_series(csv, "front_position_m");
  const auto theory = testing::read_series(csv, "theory_front_position_m");
  const auto aspect = testing::read_series(csv, "aspect_ratio");
  int compared = 0;
  for (std::size_t k = front.size(); k-- > 0 && compared < 2;) {
    const double t = front[k].first;
    if (std::abs(t - std::round(t)) > 1e-6 || aspect[k].second >= 0.15) continue;
    EXPECT_NEAR(front[k].second / theory[k].second, 1.0, 0.05) << "t = " << t;
    ++compared;
  }
  EXPECT_EQ(compared, 2) << "the current did not become long and thin enough";
}

/// The deposit's criteria: after about 10 viscous times mu_b x_f^2 / (rho g h(0)^3), the run-out
/// within 15 % of x_f and never beyond it by more than half a spacing (the slow approach comes
/// from below), the height at the back wall within 10 % of h(0), and the flow stopped by the
/// stop rule.
void expect_the_deposit(const nlohmann::json& s) {
  ASSERT_EQ(s["status"], "finished");
  const double runout = s["theory"]["runout_m"].get<double>();
  const double front = s["front_position_m"].get<double>();
  EXPECT_GT(s["simulated_time_s"].get<double>(), 9.5 * s["theory"]["viscous_time_s"].get<double>());
  EXPECT_NEAR(front / runout, 1.0, 0.15);
  EXPECT_LE(front, runout + 0.5 * 0.004);
  EXPECT_NEAR(s["back_height_m"].get<double>() / s["theory"]["back_height_m"].get<double>(), 1.0,
              0.10);
  EXPECT_FALSE(s["stop_time_s"].is_null());
  EXPECT_FALSE(s["reached_end"].get<bool>());
}

TEST(FloorFlowsSlow, BinghamCollapseStopsAtTheShallowDeposit) {
  testing::ScratchDir scratch("bingham_collapse");  // 2D, 16 s: 10 viscous times
  expect_the_deposit(run_case("cases/verification/bingham_collapse.toml", scratch));
}

TEST(FloorFlowsSlow, BinghamCollapseInAChannelStopsAtTheChannelsDeposit) {
  // 3D, between no-slip side walls 0.04 m apart: the channel's deposit (the LCPC box's shallow
  // theory) after about 20 of its viscous times (measured: front 0.2047 m against 0.2195 m,
  // -6.8 %; back height 0.0491 m against 0.0483 m, +1.7 %; stopped at 6.67 s).
  testing::ScratchDir scratch("bingham_collapse_channel");
  expect_the_deposit(run_case("cases/verification/bingham_collapse_channel.toml", scratch));
}

}  // namespace
}  // namespace freshflow
