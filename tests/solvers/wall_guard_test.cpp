// The wall guard (solvers/wall_guard.hpp): no fluid centre behind a wall surface.
//
// On a hand-made box its action is exact: a particle in front of the surface is not touched, one
// behind it (between two wall columns, in a square lattice's hole) is put on it with its velocity
// into the wall removed and its velocity along the wall kept (in 3D, straight over a wall
// particle, 0.8 l0 from it), and a particle deep in a corner is left alone. In the solvers, fluid
// thrown at a slipping floor at the pipe's and the L-flow's conditions goes inside the wall with
// the guard off, and never past the surface with it on, by both methods, in 2D and 3D.

#include "solvers/wall_guard.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "cases/column/column.hpp"
#include "cases/container.hpp"
#include "solvers/mps/imps_solver.hpp"
#include "solvers/sph/wcsph_solver.hpp"

namespace freshflow {
namespace {

/// The column's box: the floor's surface is y = 0 (z = 0 in 3D), the side walls' x = 0 and
/// x = width; fluid centres at (k + 1/2) l0, the first wall layer at -l0/2.
template <int D>
CaseParticles<D> box(double l0, double width, double height, int layers) {
  return build_column<D>(ColumnParams{width, height, width}, l0, layers);
}

template <int D>
std::size_t lowest_fluid(const Particles<D>& p, double x) {
  std::size_t best = p.size();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == ParticleType::Fluid &&
        (best == p.size() || std::abs(p.position[i][0] - x) + p.position[i][D - 1] <
                                 std::abs(p.position[best][0] - x) + p.position[best][D - 1]))
      best = i;
  return best;
}

/// Runs the guard once with every pair within 2.1 l0 (a brute-force neighbour list).
template <int D>
WallGuardStep guard_step(Particles<D>& p, double l0) {
  const auto all = [&](std::size_t i) {
    std::vector<std::size_t> near;
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i && (p.position[i] - p.position[j]).norm() < 2.1 * l0) near.push_back(j);
    return near;
  };
  WallNormals<D> normals;
  normals.update(p, l0, all);
  return guard_walls(p, p.position, p.velocity, normals, l0, all);
}

template <int D>
std::size_t guard_once(Particles<D>& p, double l0) {  // how many it moved
  return guard_step(p, l0).moved;
}

/// How far a fluid centre got behind the box's surfaces (the floor y = 0, the side walls x = 0
/// and x = width, in 3D also z = 0 and z = width) over a run: 0 when none crossed.
template <int D>
double deepest_behind(const Particles<D>& p, double width) {
  double deepest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] != ParticleType::Fluid) continue;
    const auto& x = p.position[i];
    deepest = std::max({deepest, -x[D - 1], -x[0], x[0] - width});
    if constexpr (D == 3) deepest = std::max({deepest, -x[1], x[1] - width});
  }
  return deepest;
}

TEST(WallGuard, LeavesTheLatticeAloneAndPutsAParticleBehindTheFloorOnItsSurface) {
  const double l0 = 0.01;
  auto built = box<2>(l0, 0.08, 0.05, 4);
  auto& p = built.particles;
  const auto start = p.position;
  EXPECT_EQ(guard_once(p, l0), 0u);  // every fluid particle is l0/2 in front of a surface
  EXPECT_EQ(p.position, start);

  const std::size_t i = lowest_fluid(p, 0.04);  // at (0.045, 0.005)
  p.position[i] = Vec<2>(0.04, -0.3 * l0);      // between two first-layer columns, behind
  p.velocity[i] = Vec<2>(0.2, -1.0);            // sliding and thrown at the floor
  {
    auto q = p;
    const auto step = guard_step(q, l0);
    EXPECT_EQ(step.moved, 1u);
    EXPECT_NEAR(step.deepest, 0.3, 1e-12);  // spacings behind the surface
  }
  EXPECT_EQ(guard_once(p, l0), 1u);
  // Straight up onto the surface, l0/sqrt(2) from the two wall particles l0/2 to either side.
  EXPECT_NEAR(p.position[i][1], 0.0, 1e-12);
  EXPECT_NEAR(p.position[i][0], 0.04, 1e-12);
  EXPECT_NEAR(p.velocity[i][1], 0.0, 1e-12);  // no speed into the wall
  EXPECT_NEAR(p.velocity[i][0], 0.2, 1e-12);  // the sliding kept
  p.velocity[i] = Vec<2>(0.0, 0.5);           // leaving the wall: not touched
  p.position[i][1] = -0.1 * l0;
  EXPECT_EQ(guard_once(p, l0), 1u);
  EXPECT_DOUBLE_EQ(p.velocity[i][1], 0.5);
}

TEST(WallGuard, LeavesACornerParticleInFrontOfBothWallsAlone) {
  const double l0 = 0.01;
  auto built = box<2>(l0, 0.08, 0.05, 4);
  auto& p = built.particles;
  const std::size_t i = lowest_fluid(p, 0.0);  // at (l0/2, l0/2), in the corner
  p.position[i] = Vec<2>(0.3 * l0, 0.3 * l0);  // pressed into the corner, in front of both
  EXPECT_EQ(guard_once(p, l0), 0u);
  p.position[i] = Vec<2>(-0.2 * l0, 0.4 * l0);  // behind the side wall
  EXPECT_EQ(guard_once(p, l0), 1u);
  EXPECT_GE(p.position[i][0], -1e-12);
}

TEST(WallGuard, PutsAParticleInASquareLatticesHoleBackOnTheSurface) {
  const double l0 = 0.01;
  auto built = box<3>(l0, 0.06, 0.03, 4);
  auto& p = built.particles;
  EXPECT_EQ(guard_once(p, l0), 0u);
  const std::size_t i = lowest_fluid(p, 0.03);
  // The middle of a hole of the floor's first layer, 0.71 l0 from four wall particles.
  p.position[i] = Vec<3>(0.03, 0.03, -0.5 * l0);
  EXPECT_EQ(guard_once(p, l0), 1u);
  EXPECT_NEAR(p.position[i][2], 0.0, 1e-12);
  EXPECT_NEAR(p.position[i][0], 0.03, 1e-12);
  EXPECT_NEAR(p.position[i][1], 0.03, 1e-12);
  // Straight over a wall particle, 0.2 l0 behind the surface: out to 0.8 l0 from it, not onto
  // the surface l0/2 from it (kWallParticleClearance3d).
  p.position[i] = Vec<3>(0.035, 0.035, -0.2 * l0);
  EXPECT_EQ(guard_once(p, l0), 1u);
  EXPECT_NEAR(p.position[i][2], 0.3 * l0, 1e-12);
}

/// A column at rest: no warning. One of its particles moved past the floor's first layer: the
/// guard puts it back and says so; with `wall.guard = false` the run warns that it is inside.
TEST(WallGuard, ImpsSaysWhatTheGuardDidOrWhoWentInsideAWall) {
  const double l0 = 0.01;
  for (const bool guard : {true, false}) {
    ImpsConfig config;
    config.run.spacing = l0;
    config.run.wall_guard = guard;
    config.materials = {Material{1000.0, Newtonian{{10.0}}}};
    config.viscosity_solver.method = linalg::KrylovMethod::ConjugateGradient;
    const int layers = wall_layers_for(
        std::max(config.mps.laplacian_radius, config.mps.pressure_laplacian_radius));
    ImpsSolver<2> solver(config, box<2>(l0, 0.06, 0.06, layers));
    solver.step();
    EXPECT_TRUE(solver.warnings().empty());
    auto state = solver.state();
    const std::size_t corner = lowest_fluid(state.particles, 0.0);
    // To (l0, -l0): between two first-layer particles and 0.71 l0 from the dummies below.
    state.particles.position[corner] = Vec<2>(l0, -l0);
    solver.restore(std::move(state));
    solver.step();
    const auto warnings = solver.warnings();
    ASSERT_EQ(warnings.size(), 1u) << guard;
    EXPECT_NE(warnings[0].find(guard ? "wall guard" : "inside a wall"), std::string::npos)
        << warnings[0];
    EXPECT_EQ(deepest_behind(solver.particles(), 0.06) < 1e-12, guard);
  }
}

/// The conditions of a slipping wall: the 2D pipe's (tribological, 2 mm, 0.5 ms) and the
/// L-flow's (Murata, 10 mm, 1 ms), with their materials.
struct SlipCase {
  const char* name;
  double spacing, time_step, density, plastic_viscosity, yield_stress;
  WallSlip slip;
};

const SlipCase kPipe{
    "pipe", 0.002, 5e-4, 2354.0, 397.0, 190.0, WallSlip{WallSlip::Law::Tribological, 893.0, 251.0}};
const SlipCase kLFlow{
    "lflow", 0.01, 1e-3, 2065.0, 85.7, 296.1, WallSlip{WallSlip::Law::Murata, 1218.5, 6.1}};

/// Lone particles thrown at a slipping floor, as at a splashing or thinning front: a block of
/// 4 x 2 spacings (3D: 4 x 4 x 2) in the corner of a tank 24 spacings long (3D: and wide), its
/// top row taken out and put 1.5 spacings above the floor, 3 spacings apart from x = 8 l0 on,
/// sliding along x and falling at `throw_spacings` spacings a step, then gravity, for `steps`
/// steps. Returns how deep a fluid centre got behind a wall surface; a particle that leaves
/// the domain (the run fails, exit 3) counts as infinitely deep.
template <int D>
double thrown_at_the_floor(const std::string& method, const SlipCase& c, bool guard,
                           double throw_spacings, int steps) {
  const double l0 = c.spacing, width = 24 * l0;
  RunParams run;
  run.spacing = l0;
  run.time_step = c.time_step;
  run.wall_guard = guard;
  const std::vector<Material> materials{
      {c.density, RegularizedBingham{{c.plastic_viscosity, c.yield_stress, 100.0}}}};
  const double speed = throw_spacings * l0 / c.time_step;
  const auto thrown = [&](int layers) {
    Vec<D> block = Vec<D>::Constant(4 * l0), tank = Vec<D>::Constant(width);
    block[D - 1] = 2 * l0, tank[D - 1] = 10 * l0;
    auto built = build_block_in_open_tank<D>(block, tank, l0, layers, 10 * l0);
    auto& p = built.particles;
    int k = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.type[i] == ParticleType::Fluid && p.position[i][D - 1] > l0) {
        p.position[i] = Vec<D>::Constant(0.5 * l0 + (k % 4) * l0);
        p.position[i][0] = (8.5 + 3 * (k / (D == 2 ? 1 : 4))) * l0;
        p.position[i][D - 1] = 1.5 * l0;
        p.velocity[i] = Vec<D>::Zero();
        p.velocity[i][0] = speed, p.velocity[i][D - 1] = -speed;
        ++k;
      }
    return built;
  };
  double deepest = 0.0;
  try {
    if (method == "imps") {
      ImpsConfig config;
      config.run = run;
      config.materials = materials;
      config.wall_slip = c.slip;
      config.viscosity_solver.method = linalg::KrylovMethod::ConjugateGradient;
      const int layers = wall_layers_for(
          std::max(config.mps.laplacian_radius, config.mps.pressure_laplacian_radius));
      ImpsSolver<D> solver(config, thrown(layers));
      for (int s = 0; s < steps; ++s) {
        solver.step();
        deepest = std::max(deepest, deepest_behind(solver.particles(), width));
      }
    } else {
      WcsphConfig config;
      config.run = run;
      config.materials = materials;
      config.wall_slip = c.slip;
      config.sound_speed = 10.0 * speed;
      WcsphSolver<D> solver(config, thrown(1));
      for (int s = 0; s < steps; ++s) {
        solver.step(std::numeric_limits<double>::infinity());
        deepest = std::max(deepest, deepest_behind(solver.particles(), width));
      }
    }
  } catch (const std::exception& e) {
    std::cout << c.name << ", " << method << ", guard " << guard << ": " << e.what() << "\n";
    return std::numeric_limits<double>::infinity();
  }
  return deepest;
}

/// At the pipe's throw (0.1 l0 a step) and the L-flow's (0.03 l0), `steps` steps of I-MPS: with
/// the guard off a particle gets at least `entered` spacings behind the floor's surface, with it
/// on none crosses.
template <int D>
void expect_entered_without_and_held_with(int steps, double entered) {
  for (const auto& [c, throw_spacings] : {std::pair{kPipe, 0.1}, std::pair{kLFlow, 0.03}}) {
    EXPECT_GT(thrown_at_the_floor<D>("imps", c, false, throw_spacings, steps), entered * c.spacing)
        << c.name;
    EXPECT_LT(thrown_at_the_floor<D>("imps", c, true, throw_spacings, steps), 1e-12 * c.spacing)
        << c.name;
  }
}

// With the guard off the lone particles end up behind the floor's surface (2D: 0.08 l0 at both
// throws; 3D: 0.48 l0 at the pipe's, 0.25 l0 at the L-flow's, nearly at the first layer).
TEST(WallGuard, LoneParticlesThrownAtASlippingFloorStayInFrontOfItUnderImps) {
  expect_entered_without_and_held_with<2>(60, 0.05);
}

TEST(WallGuard, LoneParticlesSlidingOverASquareLatticeStayOutOfItsHolesIn3D) {
  expect_entered_without_and_held_with<3>(40, 0.2);
}

// WCSPH's repulsive wall force holds the same throws by itself; the guard is its backstop.
TEST(WallGuard, LoneParticlesThrownAtASlippingFloorStayInFrontOfItUnderWcsph) {
  for (const auto& c : {kPipe, kLFlow})
    for (const double throw_spacings : {0.1, 0.3})
      EXPECT_LT(thrown_at_the_floor<2>("wcsph", c, true, throw_spacings, 200), 1e-12 * c.spacing)
          << c.name << " " << throw_spacings;
}

}  // namespace
}  // namespace freshflow
