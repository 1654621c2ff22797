// The projected viscous operator (projected_viscosity.hpp) on regular lattices in 2D and 3D:
// what div(2 mu D) gives for polynomial fields, that a rigid rotation carries no stress, and
// that the implicit solve satisfies the equation it assembles.
//
// Tolerances: round-off (1e-9) where the form is exact on the lattice: a rigid rotation (zero
// pair by pair) and, with the lattice coefficient C_V, the quadratic shear u = (y^2, 0). A
// shear across a viscosity gradient carries the harmonic mean's cubic term, below 1e-3 here.
// Fields that see the fourth moments' small anisotropy are held to 3 % (the lattice gives
// -1.5 % and -0.8 % in 2D, +0.5 % and +0.2 % in 3D for the two below).

#include "solvers/mps/projected_viscosity.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/lattice.hpp"

namespace freshflow {
namespace {

using testing::kSpacing;
using testing::Lattice;

constexpr double kDensity = 2000.0;

template <int D>
struct Fixture {
  MpsOperators<D> ops{kSpacing, 2.1 * kSpacing, 4.1 * kSpacing};
  Lattice<D> lattice{6, ops.max_radius()};
  Particles<D> particles;
  std::vector<double> viscosity;
  std::vector<double> density;

  /// All fluid, viscosity mu(x) relative to the centre.
  template <class Mu>
  explicit Fixture(Mu mu) {
    for (const auto& x : lattice.x) {
      particles.add(ParticleSeed<D>{x});
      viscosity.push_back(mu(x - centre()));
      density.push_back(kDensity);
    }
  }
  Vec<D> centre() const { return lattice.x[lattice.centre]; }
  ViscosityProblem<D> problem(double dt) const {
    return ViscosityProblem<D>{lattice.x, viscosity, density, lattice.search, dt};
  }
  template <class Field>
  std::vector<Vec<D>> field(Field u) const {
    std::vector<Vec<D>> out;
    for (const auto& x : lattice.x) out.push_back(u(x - centre()));
    return out;
  }
  Vec<D> acceleration_at_centre(const std::vector<Vec<D>>& u) const {
    return projected_viscous_acceleration(problem(1e-3), ops, particles, lattice.centre, u);
  }
};

template <class T>
class ProjectedViscosityTest : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(ProjectedViscosityTest, Dimensions);

TYPED_TEST(ProjectedViscosityTest, RigidRotationCarriesNoStressWhateverTheViscosity) {
  constexpr int D = TypeParam::value;
  int k = 0;
  const Fixture<D> f([&](const Vec<D>&) { return 50.0 * (1.0 + 0.9 * std::sin(17.0 * ++k)); });
  const auto u = f.field([](const Vec<D>& r) {
    Vec<D> v = Vec<D>::Zero();
    v[0] = -2.0 * r[1];
    v[1] = 2.0 * r[0];
    if constexpr (D == 3) v += Vec<D>(0.5 * r[2], 0.0, -0.5 * r[0]);  // a second axis
    return v;
  });
  // The scale of one pair's term: (d + 2) C mu/rho w u ~ 1e2 m/s2 here.
  const Vec<D> a = f.acceleration_at_centre(u);
  EXPECT_LT(a.norm(), 1e-9) << a.transpose();
}

TYPED_TEST(ProjectedViscosityTest, DivergenceFreeQuadraticGivesTheLaplacian) {
  constexpr int D = TypeParam::value;
  const double mu = 80.0;
  const Fixture<D> f([&](const Vec<D>&) { return mu; });
  // u = (y^2, 0): lap u = (2, 0), div u = 0.
  const auto u = f.field([](const Vec<D>& r) {
    Vec<D> v = Vec<D>::Zero();
    v[0] = r[1] * r[1];
    return v;
  });
  const Vec<D> a = f.acceleration_at_centre(u);
  const double expected = 2.0 * mu / kDensity;
  EXPECT_NEAR(a[0] / expected, 1.0, 1e-9);
  for (int c = 1; c < D; ++c) EXPECT_NEAR(a[c] / expected, 0.0, 1e-9);
}

TYPED_TEST(ProjectedViscosityTest, QuadraticFieldsOfEveryOrientationGiveTheLaplacian) {
  // Divergence-free quadratics along and across the lattice and at 45 degrees to it; with the
  // Laplacian weight instead of the projected one the last two would be off by 48 % and 24 %
  // in 2D.
  constexpr int D = TypeParam::value;
  const double mu = 80.0;
  const Fixture<D> f([&](const Vec<D>&) { return mu; });
  const double s2 = std::sqrt(0.5);
  const auto along = f.field([](const Vec<D>& r) {  // (x^2, -2xy): lap u = (2, 0)
    Vec<D> v = Vec<D>::Zero();
    v[0] = r[0] * r[0];
    v[1] = -2.0 * r[0] * r[1];
    return v;
  });
  const auto diagonal = f.field([&](const Vec<D>& r) {  // s^2 t, s = (x - y)/sqrt 2: lap = 2 t
    Vec<D> v = Vec<D>::Zero();
    const double s = s2 * (r[0] - r[1]);
    v[0] = s2 * s * s;
    v[1] = s2 * s * s;
    return v;
  });
  const double scale = 2.0 * mu / kDensity;
  const Vec<D> a = f.acceleration_at_centre(along);
  EXPECT_NEAR(a[0] / scale, 1.0, 0.03);
  const Vec<D> b = f.acceleration_at_centre(diagonal);
  EXPECT_NEAR(b[0] / scale, s2, 0.03);
  EXPECT_NEAR(b[1] / scale, s2, 0.03);
}

TYPED_TEST(ProjectedViscosityTest, ShearAcrossAViscosityGradientFeelsTheStressDivergence) {
  // u = (y, 0), mu = mu0 (1 + x/L): div(2 mu D) = (0, mu0/L), which the Laplacian form
  // div(mu grad u) = (0, 0) of (3.8) misses.
  constexpr int D = TypeParam::value;
  const double mu0 = 100.0;
  const double length = 1.0;
  const Fixture<D> f([&](const Vec<D>& r) { return mu0 * (1.0 + r[0] / length); });
  const auto u = f.field([](const Vec<D>& r) {
    Vec<D> v = Vec<D>::Zero();
    v[0] = r[1];
    return v;
  });
  const Vec<D> a = f.acceleration_at_centre(u);
  const double expected = mu0 / length / kDensity;
  EXPECT_NEAR(a[1] / expected, 1.0, 1e-3);
  EXPECT_NEAR(a[0] / expected, 0.0, 1e-9);
}

TYPED_TEST(ProjectedViscosityTest, ImplicitSolveSatisfiesItsEquation) {
  // Walls (the lattice's outer 4 layers, moving) around fluid; after the solve
  // u** - dt a(u**) = u* at every fluid particle, a the operator above.
  constexpr int D = TypeParam::value;
  Fixture<D> f([](const Vec<D>& r) { return 60.0 + 4000.0 * r.squaredNorm(); });
  for (std::size_t i = 0; i < f.particles.size(); ++i) {
    const Vec<D> r = f.lattice.x[i] - f.centre();
    if (r.cwiseAbs().maxCoeff() > 2.5 * kSpacing) f.particles.type[i] = ParticleType::Wall;
  }
  auto u = f.field([](const Vec<D>& r) {
    Vec<D> v = Vec<D>::Constant(0.01);
    v[0] += 3.0 * r[1] * r[1] - r[0];
    v[1] += 2.0 * r[0] * r[1];
    return v;
  });
  const auto u_star = u;
  const double dt = 5e-4;
  const auto problem = f.problem(dt);
  linalg::SparseSolverParams params;
  params.method = linalg::KrylovMethod::ConjugateGradient;
  params.tolerance = 1e-12;
  ProjectedViscosity<D> solver;
  const auto report = solver.solve(problem, f.ops, params, f.particles, u);
  ASSERT_TRUE(report.converged);
  double worst = 0.0;
  for (std::size_t i = 0; i < f.particles.size(); ++i) {
    if (f.particles.type[i] != ParticleType::Fluid) {
      EXPECT_EQ(u[i], u_star[i]);  // walls keep their velocity
      continue;
    }
    const Vec<D> a = projected_viscous_acceleration(problem, f.ops, f.particles, i, u);
    worst = std::max(worst, (u[i] - dt * a - u_star[i]).norm());
    EXPECT_GT((u[i] - u_star[i]).norm(), 1e-6);  // the viscosity did act
  }
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace freshflow
