// One aggregate in a Bingham mortar (cases/verification/settling.toml with a yield stress given
// to the mortar and the CA system alike; slow label: two 2 s runs of about 1.5 minutes each).
// The static criterion of a rough cylinder, Y_c = tau_y / (drho g D) = pi / (4 N), N = 4 sqrt(2)
// + 2 pi (Randolph & Houlsby 1984): at three times Y_c the aggregate must stay (below 1 % of the
// Newtonian theory with the plastic viscosity), at a third of it sink at more than 20 times that.
// Measured with the defaults and the case's rigid stone (docs/dpmp.md, "In a Bingham mortar"):
// 0.68 % and 22.2 %.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/cli.hpp"

namespace freshflow {
namespace {

/// The settling speed over the Newtonian theory's, for a yield number `times` Y_c.
double settling_share(double times, const testing::ScratchDir& scratch) {
  // drho g D of the case's 20 mm aggregate, 2730 in 2215 kg/m3 (the lattice body's diameter
  // is within 1 % of it; the summary's ca_yield_number is checked against the same)
  const double load = (2730.0 - 2215.0) * 9.81 * 0.02;
  const double critical =
      std::numbers::pi / (4.0 * (4.0 * std::sqrt(2.0) + 2.0 * std::numbers::pi));
  const std::string tau = std::to_string(times * critical * load);
  const auto result =
      testing::run_freshflow("run " + testing::source_path("cases/verification/settling.toml") +
                                 " --out " + (scratch / "run").string() +
                                 " --threads 1 --set run.end_time=2 --set material.rheology=bingham"
                                 " --set material.yield_stress=" +
                                 tau + " --set aggregate.yield_stress=" + tau,
                             scratch);
  EXPECT_EQ(result.code, 0) << result.err;
  const auto s = testing::read_json(scratch / "run" / "summary.json");
  EXPECT_NEAR(s["ca_yield_number"].get<double>() / (times * critical), 1.0, 0.02);
  return s["ca_settling_velocity_m_s"].get<double>() /
         s["theory"]["ca_settling_velocity_m_s"].get<double>();
}

TEST(BinghamSettlingSlow, AnAggregateStaysAtThreeTimesTheStaticCriterion) {
  testing::ScratchDir scratch("bingham_settling_stays");
  EXPECT_LT(settling_share(3.0, scratch), 0.01);
}

TEST(BinghamSettlingSlow, AnAggregateSinksAtAThirdOfTheStaticCriterion) {
  testing::ScratchDir scratch("bingham_settling_sinks");
  EXPECT_GT(settling_share(1.0 / 3.0, scratch), 0.20);
}

}  // namespace
}  // namespace freshflow
