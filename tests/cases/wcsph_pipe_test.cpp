// The vertical pipe under WCSPH (docs/wcsph.md, "Wall slip"): concrete No.1 at
// 1500 cm3/s, 10 mm, 1.5 s, sliding on the tribological slip law (5.1), against the exact
// plane-channel theory with slip (tau_w 415.9 Pa, V_s 0.1847 m/s). The viscosity cap of
// 1000 Pa s keeps the viscous step at 4e-5 s; by the exact capped profile it moves tau_w by
// -0.3 % and V_s by -0.8 % (docs/wcsph.md).
//
// Measured (docs/wcsph.md): tau_w -3 %, V_s -1 %, piston +3 % over the last 0.75 s. The
// tolerances, 8 % on tau_w and 2.5 % on V_s, sit well outside that and well inside what a
// wrong traction gives: a traction on twice (or 0.85 times) the wall area moves tau_w by
// +100 % (-15 %), a frictionless wall slides at U (V_s +3.4 %), a no-slip or wrongly signed
// one does not come near V_s at all. The piston pressure's scatter over the window (1-3 %
// measured) must stay under 5 %: a row of repulsive particles drove the fill's acoustic mode to
// +-50 % before the slipping wall's repulsion was made smooth.

#include <gtest/gtest.h>

#include <cmath>

#include "support/cli.hpp"
#include "support/timeseries.hpp"

namespace freshflow {
namespace {

using testing::ScratchDir;

TEST(WcsphPipe, WallShearStressAndSlipVelocityFollowTheSlipLaw) {
  ScratchDir scratch("wcsph_pipe");
  const auto result = testing::run_freshflow(
      "run " + testing::source_path("cases/thesis/pipe_no1.toml") +
          " --set run.method=wcsph --set run.spacing=0.01 --set run.end_time=1.5"
          " --set sph.viscosity_cap=1000 --threads 1 --out " +
          (scratch / "run").string(),
      scratch);
  ASSERT_EQ(result.code, 0) << result.err;
  const auto s = testing::read_json(scratch / "run" / "summary.json");
  ASSERT_EQ(s["status"], "finished");
  const auto& theory = s["theory"];
  EXPECT_NEAR(theory["wall_shear_stress_pa"].get<double>(), 415.9, 0.1);
  EXPECT_NEAR(s["wall_shear_stress_pa"].get<double>(), theory["wall_shear_stress_pa"].get<double>(),
              0.08 * theory["wall_shear_stress_pa"].get<double>());
  EXPECT_NEAR(s["slip_velocity_m_s"].get<double>(), theory["slip_velocity_m_s"].get<double>(),
              0.025 * theory["slip_velocity_m_s"].get<double>());
  EXPECT_NEAR(s["piston_pressure_pa"].get<double>() / theory["piston_pressure_pa"].get<double>(),
              1.0, 0.10);
  // The wall slips: the fluid next to it moves at nearly the plug's speed, not at zero.
  EXPECT_GT(s["slip_velocity_m_s"].get<double>(), 0.9 * s["piston_speed_m_s"].get<double>());
  const auto piston =
      testing::read_series(scratch / "run" / "timeseries.csv", "piston_pressure_pa");
  double sum = 0.0, squares = 0.0, count = 0.0;
  for (const auto& [t, p] : piston)
    if (t > 0.75) sum += p, squares += p * p, count += 1.0;
  ASSERT_GT(count, 100.0);
  const double mean = sum / count;
  EXPECT_LT(std::sqrt(std::max(0.0, squares / count - mean * mean)), 0.05 * mean);
}

}  // namespace
}  // namespace freshflow
