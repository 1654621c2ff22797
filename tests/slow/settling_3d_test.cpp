// One rigid aggregate settling on the axis of a vertical tube of Newtonian mortar
// (cases/verification/settling.toml in 3D, `settling.container = "tube"`; slow label, about
// 7 minutes on one thread). The theory is Haberman & Sayre's wall-corrected Stokes drag for the
// tube's lattice radius, exact for this geometry up to the floor 2.5 diameters below and the
// free surface 2 above, which would slow a real sphere by a few per cent. Criterion: within 15 %
// at 8 spacings across the aggregate (2.5 mm: 8.1). Measured (docs/dpmp.md, "In 3D"): 117 % at
// 6.0 spacings across, 101 % at 8.1.

#include <gtest/gtest.h>

#include "support/cli.hpp"

namespace freshflow {
namespace {

TEST(Settling3dSlow, ARigidStoneInATubeSettlesAtTheWallCorrectedStokesSpeed) {
  testing::ScratchDir scratch("settling_3d_tube");
  const auto result = testing::run_freshflow(
      "run " + testing::source_path("cases/verification/settling.toml") + " --out " +
          (scratch / "run").string() +
          " --threads 1 --set run.dimension=3 --set run.spacing=0.0025"
          " --set settling.container=tube --set settling.box_width=0.05"
          " --set settling.box_height=0.09 --set settling.release_height=0.05"
          " --set run.end_time=1.0",
      scratch);
  ASSERT_EQ(result.code, 0) << result.err;
  const auto s = testing::read_json(scratch / "run" / "summary.json");
  EXPECT_LT(s["ca_reynolds_number"].get<double>(), 0.1);
  const double ratio = s["ca_settling_velocity_m_s"].get<double>() /
                       s["theory"]["ca_settling_velocity_m_s"].get<double>();
  EXPECT_NEAR(ratio, 1.0, 0.15);
}

}  // namespace
}  // namespace freshflow
