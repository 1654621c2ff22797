// The WCSPH column at rest in 3D (slow label: 5584 particles, about 84 000 steps, 5 minutes on
// two threads), with the extrapolated walls and lattice-normalised gradient "auto" takes: every
// step from 0.5 s to 5 s within 2 % of rho g (H - l0/2) (measured +1.04 .. +1.19 %, rising about
// 0.034 % a second; docs/wcsph.md, "Extrapolated walls").

#include <gtest/gtest.h>

#include "support/cli.hpp"
#include "support/timeseries.hpp"

namespace freshflow {
namespace {

TEST(WcsphColumnSlow, ThreeDimensionalColumnHoldsItsBottomPressureToFiveSeconds) {
  testing::ScratchDir scratch("wcsph_column_3d");
  const auto s = testing::run_case_summary(
      "cases/verification/hydrostatic_column.toml",
      "--set run.method=wcsph --set run.dimension=3 --set run.end_time=5 --set column.width=0.1 "
      "--set column.depth=0.08 --set column.height=0.2",
      scratch);
  ASSERT_EQ(s["status"], "finished");
  const double theory = s["theory"]["bottom_pressure_pa"];
  const auto range = testing::range_from(
      testing::read_series(scratch / "run" / "timeseries.csv", "bottom_pressure_pa"), 0.5);
  EXPECT_NEAR(range.min, theory, 0.02 * theory);
  EXPECT_NEAR(range.max, theory, 0.02 * theory);
  EXPECT_GT(range.rows, 50000);
  EXPECT_LT(s["max_drift_spacings"].get<double>(), 1.0);
}

}  // namespace
}  // namespace freshflow
