// Contact of coarse-aggregate clusters (docs/dpmp.md, "Contact"): the two-phase model has no
// contact force of its own. Every member is a particle of the pressure equation, so the
// incompressibility that keeps any two fluid particles about a spacing apart also keeps a
// cluster off a wall and off another cluster. These tests drop clusters onto the floor and
// onto each other through a thin mortar and check that they come to rest there without
// overlapping (no member nearer than half a spacing to a wall particle or to another body's
// member: half a spacing is where the particles' volumes would overlap) and without blowing up.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cases/container.hpp"
#include "cases/settling/settling.hpp"
#include "solvers/mps/imps_solver.hpp"
#include "solvers/rigid_clusters.hpp"

namespace freshflow {
namespace {

constexpr double kSpacing = 0.004;
constexpr double kMortarDensity = 2215.0, kAggregateDensity = 2730.0;

ImpsConfig contact_config() {
  ImpsConfig config;
  config.run.spacing = kSpacing;
  config.run.time_step = 1e-3;
  // A thin mortar (0.5 Pa s): a 20 mm aggregate sinks at several cm/s and reaches the floor
  // within a tenth of a second.
  const Newtonian mortar{{0.5}};
  config.materials = {Material{kMortarDensity, mortar}, Material{kAggregateDensity, mortar}};
  config.viscosity_solver.method = linalg::KrylovMethod::ConjugateGradient;
  config.pressure_solver.preconditioner = linalg::Preconditioner::Amg;
  config.mps.corrected_pressure_gradient = true;  // what a case with aggregate gets ("auto")
  return config;
}

int layers_for(const ImpsConfig& config) {
  return wall_layers_for(
      std::max(config.mps.laplacian_radius, config.mps.pressure_laplacian_radius));
}

/// The nearest approach, over the particles, of a member to a wall particle and to a member of
/// another body.
struct Gaps {
  double to_wall = std::numeric_limits<double>::infinity();
  double to_other_body = std::numeric_limits<double>::infinity();
};

Gaps gaps(const Particles<2>& q) {
  Gaps g;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.body[i] < 0) continue;
    for (std::size_t j = 0; j < q.size(); ++j) {
      const double r = (q.position[i] - q.position[j]).norm();
      if (is_wall(q.type[j])) g.to_wall = std::min(g.to_wall, r);
      if (q.body[j] >= 0 && q.body[j] != q.body[i]) g.to_other_body = std::min(g.to_other_body, r);
    }
  }
  return g;
}

/// The nearest approaches over a run, the bodies' largest speed, and how far each body's
/// centre ranged (largest minus smallest height) over the run's second half.
struct ContactRun {
  Gaps nearest;
  double peak_speed = 0.0;
  std::vector<double> late_range;
};

ContactRun run(ImpsSolver<2>& solver, double seconds) {
  ContactRun out;
  const auto steps = static_cast<long>(std::lround(seconds / 1e-3));
  const std::size_t bodies = solver.particles().bodies.size();
  std::vector<double> lo(bodies, std::numeric_limits<double>::infinity()), hi(bodies, -lo[0]);
  for (long s = 0; s < steps; ++s) {
    solver.step();
    const auto& q = solver.particles();
    const Gaps g = gaps(q);
    out.nearest.to_wall = std::min(out.nearest.to_wall, g.to_wall);
    out.nearest.to_other_body = std::min(out.nearest.to_other_body, g.to_other_body);
    double speed = 0.0;
    for (const auto& b : q.bodies) speed = std::max(speed, b.velocity.norm());
    EXPECT_TRUE(std::isfinite(speed)) << "step " << s;
    out.peak_speed = std::max(out.peak_speed, speed);
    if (s >= steps / 2)
      for (std::size_t b = 0; b < bodies; ++b) {
        lo[b] = std::min(lo[b], q.bodies[b].centre[1]);
        hi[b] = std::max(hi[b], q.bodies[b].centre[1]);
      }
  }
  for (std::size_t b = 0; b < bodies; ++b) out.late_range.push_back(hi[b] - lo[b]);
  return out;
}

// A 20 mm aggregate released one spacing above the floor sinks onto it and stays: it never
// comes within half a spacing of the floor's particles, ends up with one row of mortar
// particles under it (lubrication keeps a film; on the lattice it is one particle thick) and
// moves by less than a quarter spacing over the second half of the run.
TEST(ClusterContact, AnAggregateLandsOnTheFloorWithoutEnteringIt) {
  const auto config = contact_config();
  SettlingParams p;
  p.box_width = 0.06, p.box_height = 0.06, p.release_height = 0.01 + kSpacing;
  ImpsSolver<2> solver(config,
                       build_settling<2>(p, kAggregateDensity, kSpacing, layers_for(config)));
  const double start = solver.particles().bodies[0].centre[1];
  const auto r = run(solver, 0.6);
  EXPECT_GT(r.nearest.to_wall, 0.5 * kSpacing);
  EXPECT_GT(r.peak_speed, 1e-3);  // it did sink
  const double end = solver.particles().bodies[0].centre[1];
  EXPECT_LT(end, start - 0.1 * kSpacing);
  EXPECT_LT(gaps(solver.particles()).to_wall, 2.0 * kSpacing);  // on the floor, one row between
  EXPECT_LT(r.late_range[0], 0.25 * kSpacing);
}

// A second aggregate released one spacing above the first lands on it: the two bodies never
// come within half a spacing of each other or of a wall, and the upper one stays on the lower.
// (A round body on a round one is an unstable equilibrium: with the two-phase defaults the upper
// one starts to slide off, at 0.8 s 1 mm off the lower one's axis and moving at 14 mm/s, so
// neither is asked to be at rest.)
TEST(ClusterContact, AnAggregateLandsOnAnotherWithoutOverlapping) {
  const auto config = contact_config();
  SettlingParams p;
  p.box_width = 0.06, p.box_height = 0.08, p.release_height = 0.01 + kSpacing;
  auto built = build_settling<2>(p, kAggregateDensity, kSpacing, layers_for(config));
  auto& q = built.particles;
  const Vec<2> upper(0.5 * p.box_width, p.release_height + 0.02 + kSpacing);
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.type[i] == ParticleType::Fluid && (q.position[i] - upper).norm() <= 0.01)
      q.material[i] = 1, q.body[i] = 1;
  attach_bodies(q, kAggregateDensity * kSpacing * kSpacing);
  ASSERT_EQ(q.bodies.size(), 2u);
  ImpsSolver<2> solver(config, std::move(built));
  const auto r = run(solver, 0.8);
  EXPECT_GT(r.nearest.to_other_body, 0.5 * kSpacing);
  EXPECT_GT(r.nearest.to_wall, 0.5 * kSpacing);
  EXPECT_LT(gaps(solver.particles()).to_other_body, 2.0 * kSpacing);  // on it, one film apart
  const auto& bodies = solver.particles().bodies;
  EXPECT_GT(bodies[1].centre[1], bodies[0].centre[1] + 0.01);  // still above it
}

}  // namespace
}  // namespace freshflow
