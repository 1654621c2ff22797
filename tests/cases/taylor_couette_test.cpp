// Taylor-Couette flow against the exact solutions of analysis/couette_theory.hpp
// (docs/taylor_couette.md has the numbers and why these tolerances).
//
// Fast versions at 10 mm; the thesis's 5 mm runs are in tests/slow/taylor_couette_slow_test.cpp.
// At 10 mm (R1 = 5 l0) the Newtonian profile of Table 4.1 is uniformly 2-2.5 % slow (2.48 %
// measured at 0.4 s, 1.94 % at 0.5 s; 0.74 % at 5 mm), and the torque, taken from the fluid's
// shear stress, follows it (-2.8 % at 0.4 s): the tolerances are 3.5 % and 4 %. The thin gap
// (R1 = 50 l0) measures 0.10 % and +0.03 %: tolerances 0.5 % and 1 %.

#include <gtest/gtest.h>

#include <filesystem>

#include "support/cli.hpp"

namespace freshflow {
namespace {

using testing::ScratchDir;

nlohmann::json run_tc(const std::string& file, const std::string& extra,
                      const ScratchDir& scratch) {
  const auto result = testing::run_freshflow(
      "run " + testing::source_path(file) + " --out " + (scratch / "run").string() + " " + extra,
      scratch);
  EXPECT_EQ(result.code, 0) << result.err;
  return testing::read_json(scratch / "run" / "summary.json");
}

double torque_ratio(const nlohmann::json& s) {
  return s["torque_per_length_n_m"].get<double>() /
         s["theory"]["torque_per_length_n_m"].get<double>();
}

TEST(TaylorCouette, ThinGapIsPlaneCouetteFlow) {
  ScratchDir scratch("tc_thin_gap");
  const auto s =
      run_tc("cases/thesis/taylor_couette.toml",
             "--set run.spacing=0.01 --set taylor_couette.inner_radius=0.5 "
             "--set taylor_couette.outer_radius=0.56 --set taylor_couette.inner_omega=0.1 "
             "--set run.end_time=0.3",
             scratch);
  EXPECT_LT(s["velocity_profile_rel_l2_error"].get<double>(), 0.005);
  EXPECT_NEAR(torque_ratio(s), 1.0, 0.01);
  EXPECT_TRUE(std::filesystem::exists(scratch / "run/profiles/taylor_couette.csv"));
  EXPECT_TRUE(std::filesystem::exists(scratch / "run/profiles/taylor_couette_torque.csv"));
}

// Table 4.1 at 10 mm, and the same cell with half the viscosity: the profile of a Newtonian
// fluid does not depend on the viscosity, the torque is proportional to it. The torque is
// measured from the fluid's stress (mu_eff times the measured strain rate), so this checks that
// it sees the viscosity and not only the kinematics.
TEST(TaylorCouette, ThesisCellAtTenMillimetresAndTheTorqueScalesWithTheViscosity) {
  ScratchDir full("tc_table_4_1"), half("tc_table_4_1_half_mu");
  const std::string common = "--set run.spacing=0.01 --set run.end_time=0.4";
  const auto s = run_tc("cases/thesis/taylor_couette.toml", common, full);
  const auto h = run_tc("cases/thesis/taylor_couette.toml",
                        common + " --set material.plastic_viscosity=50", half);
  EXPECT_LT(s["velocity_profile_rel_l2_error"].get<double>(), 0.035);
  EXPECT_NEAR(torque_ratio(s), 1.0, 0.04);
  EXPECT_LT(h["velocity_profile_rel_l2_error"].get<double>(), 0.035);
  EXPECT_NEAR(torque_ratio(h), 1.0, 0.04);
  // measured 1.7178 / 3.4338 = 0.5002
  EXPECT_NEAR(h["torque_per_length_n_m"].get<double>() / s["torque_per_length_n_m"].get<double>(),
              0.5, 0.01);
}

// The Bingham cell at 10 mm (the acceptance at 5 mm is tests/slow/taylor_couette_slow_test.cpp):
// with the projected viscous form and implicit ghosts of the case file, measured 8.98 % from the
// ideal profile and 7.11 % from the regularized law's exact solution, r_y 0.125 m, wall-reaction
// torque 7.32 N m/m (0.3 s); the Laplacian form (3.8) gave 29.7 % and a plug creeping to the
// outer wall (r_y = 0.15 m, the last bin). The summary carries the regularized law's exact
// solution: 2.07 % from the ideal profile on these bins, r_y 0.1064 m by the probe's criterion.
TEST(TaylorCouette, BinghamCellAtTenMillimetres) {
  ScratchDir scratch("tc_bingham_10mm");
  const auto s = run_tc("cases/verification/taylor_couette_bingham.toml",
                        "--set run.spacing=0.01 --set run.end_time=0.3", scratch);
  EXPECT_LT(s["velocity_profile_rel_l2_error"].get<double>(), 0.12);
  EXPECT_LT(s["velocity_profile_rel_l2_error_vs_regularized"].get<double>(), 0.10);
  EXPECT_LT(s["yield_radius_m"].get<double>(), 0.14);  // the plug holds still
  EXPECT_NEAR(s["wall_reaction_torque_per_length_n_m"].get<double>() / 7.0555, 1.0, 0.06);
  const auto& reg = s["theory"]["regularized"];
  EXPECT_NEAR(reg["velocity_profile_rel_l2_error"].get<double>(), 0.0207, 0.001);
  EXPECT_NEAR(reg["yield_radius_m"].get<double>(), 0.1064, 0.0005);
  EXPECT_NEAR(reg["torque_per_length_n_m"].get<double>(), 7.0555, 0.005);
}

// The 3D cell: rings stacked between free-slip lids (cases/verification/taylor_couette_3d.toml;
// its 10 mm acceptance is in the slow tests). Here only the layout: 4 levels of the 2D cell's
// rings at 20 mm, 157 fluid particles each, and the height's check.
TEST(TaylorCouette, ThreeDimensionalCellStacksTheRingsBetweenLids) {
  ScratchDir scratch("tc_3d_layout");
  const auto s = run_tc("cases/verification/taylor_couette_3d.toml",
                        "--set run.spacing=0.02 --set taylor_couette.height=0.08 "
                        "--set run.end_time=0.002",
                        scratch);
  EXPECT_EQ(s["status"], "finished");
  EXPECT_EQ(s["fluid_particles"].get<int>(), 4 * 157);
  ScratchDir bad("tc_3d_bad_height");
  const auto result = testing::run_freshflow(
      "run " + testing::source_path("cases/verification/taylor_couette_3d.toml") +
          " --set taylor_couette.height=0.095 --out " + (bad / "run").string(),
      bad);
  EXPECT_EQ(result.code, 2);
  EXPECT_NE(result.err.find("taylor_couette.height"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(bad / "run"));
}

TEST(TaylorCouette, BadGapIsRejected) {
  ScratchDir scratch("tc_bad_gap");
  const auto result = testing::run_freshflow(
      "run " + testing::source_path("cases/thesis/taylor_couette.toml") +
          " --set taylor_couette.outer_radius=0.1525 --out " + (scratch / "run").string(),
      scratch);
  EXPECT_EQ(result.code, 2);
  EXPECT_NE(result.err.find("taylor_couette.outer_radius"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace freshflow
