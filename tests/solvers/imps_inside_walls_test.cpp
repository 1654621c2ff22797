// I-MPS says when a fluid particle has gone inside a wall (solvers/mps/imps_solver.hpp,
// count_fluid_inside_walls): in the 3D L-flow a few particles at the front slid into the
// floor's lattice and kept the stop rule from ever firing (docs/lflow.md). A column at rest
// gives no warning; the same column with one particle put past the floor's first layer does.

#include <gtest/gtest.h>

#include <algorithm>

#include "cases/column/column.hpp"
#include "cases/container.hpp"
#include "solvers/mps/imps_solver.hpp"

namespace freshflow {
namespace {

TEST(ImpsInsideWalls, AColumnAtRestHasNoneAndAParticlePastTheFloorIsReported) {
  const double l0 = 0.01;
  ImpsConfig config;
  config.run.spacing = l0;
  config.materials = {Material{1000.0, Newtonian{{10.0}}}};
  config.viscosity_solver.method = linalg::KrylovMethod::ConjugateGradient;
  const int layers =
      wall_layers_for(std::max(config.mps.laplacian_radius, config.mps.pressure_laplacian_radius));
  ImpsSolver<2> solver(config, build_column<2>(ColumnParams{0.06, 0.06, 0.06}, l0, layers));
  solver.step();
  EXPECT_TRUE(solver.warnings().empty());

  auto state = solver.state();
  auto& q = state.particles;
  std::size_t corner = q.size();  // the lowest, leftmost fluid particle, at (l0/2, l0/2)
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.type[i] == ParticleType::Fluid &&
        (corner == q.size() || q.position[i].sum() < q.position[corner].sum()))
      corner = i;
  ASSERT_LT(corner, q.size());
  // Moved to (l0, -l0): between two first-layer particles and 0.71 l0 from the dummies below.
  q.position[corner] = Vec<2>(l0, -l0);
  solver.restore(std::move(state));
  solver.step();
  const auto warnings = solver.warnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("inside a wall"), std::string::npos) << warnings[0];
}

}  // namespace
}  // namespace freshflow
