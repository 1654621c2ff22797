// WCSPH's implicit viscosity (solvers/sph/implicit_viscous_step.hpp) on a lattice: fluid rows
// over one no-slip wall row, as WCSPH builds its walls. The solution must satisfy its equation
// u - dt sum_j k_ij (u - u_j) = u* (the explicit term's coefficients), leave a uniform flow
// without walls alone, and obey the maximum principle of a diffusion step at a step a thousand
// times the explicit limit.

#include "solvers/sph/implicit_viscous_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solvers/sph/sph_operators.hpp"

namespace freshflow {
namespace {

constexpr double kSpacing = 0.01, kRho = 2000.0;

struct Block {
  Particles<2> particles;
  NeighborSearch<2> search;
  CubicSpline<2> kernel{1.2 * kSpacing};
  std::vector<double> mass, density, viscosity;
  std::vector<std::uint8_t> slipping;

  explicit Block(bool wall) {
    for (int i = 0; i < 12; ++i)
      for (int j = wall ? -1 : 0; j < 8; ++j) {
        ParticleSeed<2> seed;
        seed.position = Vec<2>((i + 0.5) * kSpacing, (j + 0.5) * kSpacing);
        if (j < 0) seed.type = ParticleType::Wall, seed.wall_layer = 0;
        particles.add(seed);
      }
    const std::size_t n = particles.size();
    mass.assign(n, kRho * kSpacing * kSpacing);
    density.assign(n, kRho);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> mu(100.0, 30000.0);  // a Bingham plateau's spread
    viscosity.resize(n);
    for (auto& m : viscosity) m = mu(random);
    search = NeighborSearch<2>({Vec<2>(-0.03, -0.03), Vec<2>(0.15, 0.11)}, kernel.support());
    search.build(particles.position, std::vector<std::uint8_t>(n, 1));
  }
  SphViscousInputs inputs() const { return {mass, density, viscosity, slipping}; }
};

TEST(SphImplicitViscosity, SolvesItsEquationWithTheExplicitTermsCoefficients) {
  Block b(true);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> speed(-0.1, 0.1);
  for (std::size_t i = 0; i < b.particles.size(); ++i)
    if (b.particles.type[i] == ParticleType::Fluid)
      b.particles.velocity[i] = Vec<2>(speed(random), speed(random));
  const auto start = b.particles.velocity;
  const double dt = 5e-5;  // the L-flow's CFL step; the explicit limit is 30 times shorter here
  linalg::SparseSolverParams params;
  params.tolerance = 1e-12;
  SphImplicitViscosity<2> step;
  auto u = start;
  ASSERT_TRUE(step.solve(b.particles, b.search, b.kernel, b.inputs(), dt, params, u, u).converged);
  double worst = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (b.particles.type[i] != ParticleType::Fluid) {
      EXPECT_EQ(u[i], start[i]);  // the wall keeps its velocity
      continue;
    }
    Vec<2> a = Vec<2>::Zero();
    for (auto j : b.search.neighbors(i)) {
      const Vec<2> r = b.particles.position[i] - b.particles.position[j];
      const double mu_j =
          b.particles.type[j] == ParticleType::Fluid ? b.viscosity[j] : b.viscosity[i];
      a += sph::viscous_term<2>(b.mass[j], b.viscosity[i], kRho, mu_j, kRho, r, u[i] - u[j],
                                b.kernel.gradient(r), b.kernel.h);
    }
    worst = std::max(worst, (u[i] - dt * a - start[i]).norm());
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(SphImplicitViscosity, UniformFlowStaysAndAHugeStepKeepsTheMaximumPrinciple) {
  Block free(false);
  for (auto& v : free.particles.velocity) v = Vec<2>(0.3, -0.2);
  auto u = free.particles.velocity;
  SphImplicitViscosity<2> step;
  linalg::SparseSolverParams params;
  params.tolerance = 1e-12;
  step.solve(free.particles, free.search, free.kernel, free.inputs(), 1e-3, params, u, u);
  for (const auto& v : u) EXPECT_NEAR((v - Vec<2>(0.3, -0.2)).norm(), 0.0, 1e-9);

  // A random field over a wall at rest, dt = 1 s (the explicit limit is below 1e-5 s): a
  // backward-Euler diffusion step neither overshoots the largest speed nor lets the fluid
  // outrun it, and the wall has pulled the fluid toward rest.
  Block b(true);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> speed(-0.1, 0.1);
  double largest = 0.0, before = 0.0;
  for (std::size_t i = 0; i < b.particles.size(); ++i)
    if (b.particles.type[i] == ParticleType::Fluid) {
      b.particles.velocity[i] = Vec<2>(0.2 + speed(random), speed(random));
      largest = std::max(largest, b.particles.velocity[i].cwiseAbs().maxCoeff());
      before += b.particles.velocity[i][0];
    }
  u = b.particles.velocity;
  ASSERT_TRUE(step.solve(b.particles, b.search, b.kernel, b.inputs(), 1.0, params, u, u).converged);
  double after = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    EXPECT_LE(u[i].cwiseAbs().maxCoeff(), largest + 1e-12);
    if (b.particles.type[i] == ParticleType::Fluid) after += u[i][0];
  }
  EXPECT_LT(after, before);
}

}  // namespace
}  // namespace freshflow
