// The implicit viscous step where two phases of different densities meet (an aggregate's
// members, 2630 kg/m3, in mortar, 2200 kg/m3): the pair's viscous force acts on both particles
// equal and opposite, so the step changes no momentum sum_i rho_i u_i, whatever the densities,
// the viscosities and the velocities (viscous_pair.hpp). With the thesis's pair-mean density
// (4.7) the two particles get equal and opposite accelerations instead, and a member beside
// mortar gains 9 % more than the mortar loses: here the step then changes the momentum by 2-4 %,
// which the tolerance below would see 1e8 times over.
//
// Tolerance: the solves run to 1e-13 of the right side; the momentum is conserved to that
// relative accuracy times the matrix's condition (about 1e2 here), so 1e-10 of the momentum the
// step moves between particles.

#include <gtest/gtest.h>

#include <cmath>

#include "solvers/mps/implicit_viscosity.hpp"
#include "solvers/mps/projected_viscosity.hpp"
#include "support/lattice.hpp"

namespace freshflow {
namespace {

using testing::kSpacing;
using testing::Lattice;

template <class T>
class TwoPhaseViscosityTest : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(TwoPhaseViscosityTest, Dimensions);

template <int D, class Operator>
void expect_momentum_conserved(Operator& viscous) {
  MpsOperators<D> ops{kSpacing, 2.1 * kSpacing, 4.1 * kSpacing};
  Lattice<D> lattice{5, ops.max_radius()};
  Particles<D> particles;
  std::vector<double> viscosity, density;
  std::vector<Vec<D>> u;
  const Vec<D> centre = lattice.x[lattice.centre];
  int k = 0;
  for (const auto& x : lattice.x) {
    particles.add(ParticleSeed<D>{x});
    const bool member = (x - centre).norm() < 2.6 * kSpacing;  // a round aggregate in mortar
    density.push_back(member ? 2630.0 : 2200.0);
    viscosity.push_back(member ? 1800.0 : 40.0 * (1.0 + 0.5 * std::sin(3.0 * ++k)));
    Vec<D> v;
    for (int a = 0; a < D; ++a) v[a] = 0.1 * std::sin(1.7 * k + a) + (member ? -0.05 : 0.0);
    u.push_back(v);
  }
  const std::vector<Vec<D>> u_star = u;
  const ViscosityProblem<D> problem{lattice.x, viscosity, density, lattice.search, 1e-3};
  linalg::SparseSolverParams params;
  params.method = linalg::KrylovMethod::ConjugateGradient;
  params.tolerance = 1e-13;
  ASSERT_TRUE(viscous.solve(problem, ops, params, particles, u).converged);

  Vec<D> before = Vec<D>::Zero(), after = Vec<D>::Zero();
  double exchanged = 0.0, carried = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    before += density[i] * u_star[i];
    after += density[i] * u[i];
    exchanged += density[i] * (u[i] - u_star[i]).norm();
    carried += density[i] * u_star[i].norm();
  }
  ASSERT_GT(exchanged, 0.1 * carried);  // the viscosity did act
  EXPECT_LT((after - before).norm(), 1e-10 * exchanged)
      << "momentum " << before.transpose() << " -> " << after.transpose();
}

TYPED_TEST(TwoPhaseViscosityTest, LaplacianFormConservesMomentumAcrossDensities) {
  ImplicitViscosity<TypeParam::value> viscous;
  expect_momentum_conserved<TypeParam::value>(viscous);
}

TYPED_TEST(TwoPhaseViscosityTest, ProjectedFormConservesMomentumAcrossDensities) {
  ProjectedViscosity<TypeParam::value> viscous;
  expect_momentum_conserved<TypeParam::value>(viscous);
}

}  // namespace
}  // namespace freshflow
