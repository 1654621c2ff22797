// One rigid aggregate settling on the axis of a vertical tube of Newtonian mortar
// (cases/verification/settling.toml in 3D, `settling.container = "tube"`; slow label: about
// 4 minutes on one thread). The theory is Haberman & Sayre's wall-corrected Stokes drag for the
// tube's lattice radius, exact for this geometry up to the floor 2.5 diameters below and the
// free surface 2 above, which would slow a real sphere by a few per cent. The criterion:
// within 15 % at a resolution of 6 spacings or more across the aggregate. Measured (docs/dpmp.md,
// "In 3D"): 6.0 spacings across, 3.33 mm, the speed is within a few per cent of the theory.

#include <gtest/gtest.h>

#include "support/cli.hpp"

namespace freshflow {
namespace {

TEST(Settling3dSlow, ARigidStoneInATubeSettlesAtTheWallCorrectedStokesSpeed) {
  testing::ScratchDir scratch("settling_3d_tube");
  const auto result = testing::run_freshflow(
      "run " + testing::source_path("cases/verification/settling.toml") + " --out " +
          (scratch / "run").string() +
          " --threads 1 --set run.dimension=3 --set run.spacing=0.003333333333"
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
