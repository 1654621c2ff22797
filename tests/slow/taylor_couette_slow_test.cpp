// Issue 3's Taylor-Couette acceptance at the thesis's 5 mm (slow label: about 3771 particles,
// 1000 steps). Measured (docs/taylor_couette.md): profile 0.74 %, torque 0.991 of 4 pi mu B; the
// tolerances (2 %) keep a factor two over those and stay inside the 5 %.

#include <gtest/gtest.h>

#include "support/cli.hpp"

namespace freshflow {
namespace {

nlohmann::json run_case(const std::string& file, const std::string& extra,
                        const testing::ScratchDir& scratch) {
  const auto result = testing::run_freshflow("run " + testing::source_path(file) + " --out " +
                                                 (scratch / "run").string() + " " + extra,
                                             scratch);
  EXPECT_EQ(result.code, 0) << result.err;
  return testing::read_json(scratch / "run" / "summary.json");
}

TEST(TaylorCouetteSlow, Table41AtFiveMillimetres) {
  testing::ScratchDir scratch("tc_table_4_1_5mm");
  const auto s = run_case("cases/thesis/taylor_couette.toml", "", scratch);
  EXPECT_LT(s["velocity_profile_rel_l2_error"].get<double>(), 0.02);
  EXPECT_NEAR(s["torque_per_length_n_m"].get<double>() /
                  s["theory"]["torque_per_length_n_m"].get<double>(),
              1.0, 0.02);
}

// The Bingham cell's open criterion (fails today, docs/taylor_couette.md): the profile within
// what the regularization (beta = 100 s) alone moves it from the ideal Bingham solution (2.0 %,
// theory.regularized in summary.json) plus the Newtonian error at 5 mm (0.74 %), i.e. 3 %; the
// yield radius (first 5 mm bin under 1 % of the wall speed) within one bin plus the
// regularization's shift of that criterion (0.1064 against 0.1061 m). The Laplacian form (3.8)
// of the viscous term alone is 18 % off in the continuum limit (tools/couette_viscous_forms.py).
TEST(TaylorCouetteSlow, BinghamAtFiveMillimetres) {
  testing::ScratchDir scratch("tc_bingham_5mm");
  const auto s = run_case("cases/verification/taylor_couette_bingham.toml", "", scratch);
  EXPECT_LT(s["velocity_profile_rel_l2_error"].get<double>(), 0.03);
  EXPECT_NEAR(s["yield_radius_m"].get<double>(), s["theory"]["yield_radius_m"].get<double>(),
              0.005 + 0.0003);
}

}  // namespace
}  // namespace freshflow
