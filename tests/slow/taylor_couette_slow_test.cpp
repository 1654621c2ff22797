// The Taylor-Couette acceptance at the thesis's 5 mm (slow label: about 3771 particles,
// 1000 steps). Measured (docs/taylor_couette.md): profile 0.74 %, torque 0.991 of 4 pi mu B; the
// tolerances (2 %) keep a factor two over those and stay inside the 5 %.

#include <gtest/gtest.h>

#include <cmath>

#include "support/cli.hpp"

namespace freshflow {
namespace {

nlohmann::json run_case(const std::string& file, const std::string& extra,
                        const testing::ScratchDir& scratch) {
  const auto result = testing::run_freshflow(
      "run " + testing::source_path(file) + " --out " + (scratch / "run").string() + " " + extra,
      scratch);
  EXPECT_EQ(result.code, 0) << result.err;
  return testing::read_json(scratch / "run" / "summary.json");
}

TEST(TaylorCouetteSlow, Table41AtFiveMillimetres) {
  testing::ScratchDir scratch("tc_table_4_1_5mm");
  const auto s = run_case("cases/thesis/taylor_couette.toml", "", scratch);
  EXPECT_LT(s["velocity_profile_rel_l2_error"].get<double>(), 0.02);
  EXPECT_NEAR(
      s["torque_per_length_n_m"].get<double>() / s["theory"]["torque_per_length_n_m"].get<double>(),
      1.0, 0.02);
}

// The 3D cell at 10 mm (free-slip lids, 10 levels, 25 140 particles, about 2 minutes on 2
// cores): measured profile 2.91 % and torque 0.969 of 4 pi mu B at 0.5 s (2D at 10 mm: 1.94 %,
// 0.979); held to the 5 %.
TEST(TaylorCouetteSlow, ThreeDimensionalCellAtTenMillimetres) {
  testing::ScratchDir scratch("tc_3d_10mm");
  const auto s = run_case("cases/verification/taylor_couette_3d.toml", "", scratch);
  EXPECT_LT(s["velocity_profile_rel_l2_error"].get<double>(), 0.05);
  EXPECT_NEAR(
      s["torque_per_length_n_m"].get<double>() / s["theory"]["torque_per_length_n_m"].get<double>(),
      1.0, 0.05);
}

// The Bingham cell (projected viscous form, implicit no-slip ghosts: the case file). The error
// has two parts: the regularization (beta = 100 s) moves the exact profile 2.0 % from the ideal
// Bingham one (theory.regularized), and the discretization moves the run from that regularized
// exact solution; that share is held to 3 % (measured 2.59 %): the sheared zone, R1 to r_y =
// 56 mm, is 11 spacings wide at 5 mm, as many as the whole Newtonian gap at 10 mm, where the
// Newtonian profile is 1.9-2.5 % off (tests/cases/taylor_couette_test.cpp). So 5 % from the ideal
// profile (measured 4.45 %). The yield radius (the first 5 mm bin under 1 % of the wall speed)
// within one bin of where the regularized exact solution falls under it (0.1064 m, the bin centred
// at 0.1075 m). The Laplacian form (3.8) alone is 16 % off (18 % in the continuum limit,
// tools/couette_viscous_forms.py).
TEST(TaylorCouetteSlow, BinghamAtFiveMillimetres) {
  testing::ScratchDir scratch("tc_bingham_5mm");
  const auto s = run_case("cases/verification/taylor_couette_bingham.toml", "", scratch);
  EXPECT_LT(s["velocity_profile_rel_l2_error_vs_regularized"].get<double>(), 0.03);
  EXPECT_LT(s["velocity_profile_rel_l2_error"].get<double>(), 0.05);
  const double bin = 0.005, first_bin = 0.05 + 0.5 * bin;
  const double regularized = s["theory"]["regularized"]["yield_radius_m"].get<double>();
  const double regularized_bin = first_bin + std::ceil((regularized - first_bin) / bin) * bin;
  // (the probe reports a bin's mean particle radius, a few micrometres off its centre)
  EXPECT_NEAR(s["yield_radius_m"].get<double>(), regularized_bin, bin + 1e-4);
  EXPECT_NEAR(s["wall_reaction_torque_per_length_n_m"].get<double>() /
                  s["theory"]["regularized"]["torque_per_length_n_m"].get<double>(),
              1.0, 0.02);
}

// The thesis's cell with a Bingham fluid and nothing else set but the law: the program chooses
// the projected viscous form and the implicit no-slip ghosts itself (mps.viscous_stress and
// mps.no_slip_ghosts "auto") and says so in the log. At beta = 1000 s the ideal and the
// regularized solutions differ by well under 1 %: measured 3.26 % from the ideal profile, the
// yield radius 0.1075 m against 0.1061 m (within one 5 mm bin).
TEST(TaylorCouetteSlow, ThesisCellAsBinghamGetsTheVerifiedViscousFormByItself) {
  testing::ScratchDir scratch("tc_thesis_bingham");
  const auto s = run_case("cases/thesis/taylor_couette.toml",
                          "--set material.rheology=bingham --set material.yield_stress=100 "
                          "--set material.regularization=1000",
                          scratch);
  EXPECT_LT(s["velocity_profile_rel_l2_error"].get<double>(), 0.05);
  EXPECT_NEAR(s["yield_radius_m"].get<double>(), s["theory"]["yield_radius_m"].get<double>(),
              0.005);
  const auto log = testing::slurp(scratch / "run/log.txt");
  EXPECT_NE(log.find("viscous term: projected"), std::string::npos);
  EXPECT_NE(log.find("no-slip ghosts: implicit"), std::string::npos);
}

}  // namespace
}  // namespace freshflow
