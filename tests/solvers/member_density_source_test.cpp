// The density source of an aggregate's members (solvers/mps/pressure_poisson.cpp): a member of
// a rigid body asks nothing for its own number density, since the rigid update puts it back
// into its body whatever the pressure moved it by, unless a member of another body is within re
// (contact, where no fluid row lies between the two). On a lattice block, 2D and 3D, with the
// outer shell as the free surface (P = 0) and every n* at n0 but one particle's, at 1.01 n0:
// as fluid that particle gets a positive pressure, as the member of a body of its neighbours
// none anywhere, and as the member beside another body's member the fluid's again.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solvers/mps/pressure_poisson.hpp"
#include "support/lattice.hpp"

namespace freshflow {
namespace {

using testing::kSpacing;

template <class T>
class MemberDensitySourceTest : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(MemberDensitySourceTest, Dimensions);

/// Fluid on the lattice of support/lattice.hpp, its outer shell the free surface. `body_of`
/// gives each particle's body (-1 for none) from its offset to the centre, in spacings.
template <int D, class BodyOf>
std::vector<double> solve_with_excess_at_centre(BodyOf body_of) {
  const MpsOperators<D> ops{kSpacing, 2.1 * kSpacing, 4.1 * kSpacing};
  const int half = D == 2 ? 8 : 5;
  testing::Lattice<D> lattice(half, ops.max_radius());
  Particles<D> particles;
  for (std::size_t i = 0; i < lattice.x.size(); ++i) {
    ParticleSeed<D> seed{lattice.x[i]};
    const Vec<D> k = (lattice.x[i] - lattice.x[lattice.centre]) / kSpacing;
    seed.body = body_of(k);
    particles.add(seed);
    particles.free_surface[i] = k.cwiseAbs().maxCoeff() > half - 0.5;
  }
  NeighborSearch<D> search(lattice.search.domain(), ops.max_radius(), ops.kernel().re);
  search.build(particles.position, std::vector<std::uint8_t>(particles.size(), 1));
  const std::size_t n = particles.size();
  std::vector<double> n_star(n, ops.n0());
  n_star[lattice.centre] = 1.01 * ops.n0();
  const std::vector<Vec<D>> velocity(n, Vec<D>::Zero());
  const std::vector<double> density(n, 2000.0), offset(n, 0.0);
  const PressureProblem<D> problem{
      particles.position, velocity, n_star, density, offset, search, 1e-3, 0.0, 1.0};
  linalg::SparseSolverParams params;
  params.tolerance = 1e-12;
  PressurePoisson<D> poisson;
  EXPECT_TRUE(poisson.solve(problem, ops, params, particles).converged);
  return particles.pressure;
}

double largest(const std::vector<double>& p) {
  double m = 0.0;
  for (double v : p) m = std::max(m, std::abs(v));
  return m;
}

TYPED_TEST(MemberDensitySourceTest, AMemberAsksNothingForItsOwnDensityUnlessItTouchesAnotherBody) {
  constexpr int D = TypeParam::value;
  const auto fluid = solve_with_excess_at_centre<D>([](const Vec<D>&) { return -1; });
  const double excess = largest(fluid);
  EXPECT_GT(excess, 1.0);  // Pa: the compressed particle is pushed apart

  // The centre and its neighbours within 1.5 spacings are one body: no source anywhere.
  const auto member =
      solve_with_excess_at_centre<D>([](const Vec<D>& k) { return k.norm() < 1.5 ? 0 : -1; });
  EXPECT_LT(largest(member), 1e-9 * excess);

  // The same body with another body's member one spacing beside the centre (it replaces one
  // of the first's members): the centre keeps its source, and its pressure is the fluid's.
  const auto contact = solve_with_excess_at_centre<D>([](const Vec<D>& k) {
    if ((k - Vec<D>::UnitX()).norm() < 1e-9) return 1;
    return k.norm() < 1.5 ? 0 : -1;
  });
  EXPECT_GT(largest(contact), 0.5 * excess);
}

}  // namespace
}  // namespace freshflow
