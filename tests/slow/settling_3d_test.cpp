// One rigid aggregate settling on the axis of a vertical tube of Newtonian mortar
// (cases/verification/settling.toml in 3D, `settling.container = "tube"`; slow label, about
// 7 minutes on one thread), over its first second. The theory is Haberman & Sayre's
// wall-corrected Stokes drag for the tube's lattice radius. What this holds is the coupling of a
// rigid stone's surface to the mortar: with the mortar's own viscosity in the stone its surface
// carries half a rigid surface's stress and the first second's speed is 133 % of the theory;
// with the case's stone, 101 % at 8.1 spacings across (docs/dpmp.md, "In 3D"). It is not the
// issue's settling criterion: the model's speed falls after its first second (77 % of the
// theory over 1.5-3 s at 6 spacings across), where a sphere's would be steady.

#include <gtest/gtest.h>

#include "support/cli.hpp"

namespace freshflow {
namespace {

TEST(Settling3dSlow, ARigidStoneInATubeStartsAtTheWallCorrectedStokesSpeed) {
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
