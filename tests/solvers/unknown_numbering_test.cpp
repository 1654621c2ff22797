// The unknowns numbered in the neighbour search's cell order: every neighbour list, read as
// unknowns, rises; and a numbering a kept preconditioner was set up on is kept while it serves.

#include "solvers/unknown_numbering.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace freshflow {
namespace {

template <class T>
class UnknownNumberingTest : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(UnknownNumberingTest, Dimensions);

/// A lattice of spacing h, 24^2 in 2D and 10^3 in 3D, its points in a shuffled index order
/// (particles that have flowed: index order says nothing about place).
template <int D>
std::vector<Vec<D>> shuffled_lattice(double h) {
  const int side = D == 2 ? 24 : 10;
  std::vector<Vec<D>> x;
  IVec<D> k = IVec<D>::Zero();
  while (true) {
    x.push_back((k.template cast<double>().array() + 0.5).matrix() * h);
    int a = 0;
    while (a < D && ++k[a] == side) k[a++] = 0;
    if (a == D) break;
  }
  std::mt19937 rng(3);
  std::shuffle(x.begin(), x.end(), rng);
  return x;
}

TYPED_TEST(UnknownNumberingTest, EveryNeighbourListRisesAsUnknowns) {
  constexpr int D = TypeParam::value;
  const double h = 0.01;
  const auto x = shuffled_lattice<D>(h);
  NeighborSearch<D> search(Box<D>{Vec<D>::Zero(), Vec<D>::Constant(0.3)}, 3.1 * h);
  ASSERT_FALSE(search.build(x, std::vector<std::uint8_t>(x.size(), 1)).has_value());
  // Every third particle has no row (a wall's dummy, say): the rows still rise.
  const auto has_row = [](std::size_t i) { return i % 3 != 0; };
  UnknownNumbering numbering;
  linalg::SparseSolver solver;
  ASSERT_TRUE(numbering.update(search, x.size(), has_row, {}, solver));

  std::size_t rows = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_EQ(numbering.is_unknown(i), has_row(i)) << "particle " << i;
    if (!has_row(i)) continue;
    ++rows;
    ASSERT_EQ(numbering.particle_of[static_cast<std::size_t>(numbering.unknown_of[i])], i);
    int last = -1;
    for (auto j : search.neighbors(i)) {
      const int column = numbering.unknown_of[static_cast<std::size_t>(j)];
      if (column < 0) continue;
      ASSERT_GT(column, last) << "particle " << i << "'s neighbour " << j;
      last = column;
    }
  }
  EXPECT_EQ(numbering.size(), rows);

  // By index, as the unknowns were numbered before, most of these lists would not rise: the
  // test above is not one a shuffled lattice passes by chance.
  std::size_t falling = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    falling += !std::is_sorted(search.neighbors(i).begin(), search.neighbors(i).end());
  EXPECT_GT(falling, x.size() / 2);
}

/// A two-level setup kept over solves follows the renumbering. The lattice moves as a whole by
/// half a spacing: its cell order changes, its pairs do not, so the system is the first one
/// renumbered, and the kept setup, renumbered with it, solves it in the first solve's
/// iterations to the same solution.
TYPED_TEST(UnknownNumberingTest, AKeptTwoLevelSetupFollowsTheNewNumbering) {
  constexpr int D = TypeParam::value;
  const double h = 0.01;
  auto x = shuffled_lattice<D>(h);
  NeighborSearch<D> search(Box<D>{Vec<D>::Zero(), Vec<D>::Constant(0.3)}, 3.1 * h);
  const std::vector<std::uint8_t> all(x.size(), 1);
  ASSERT_FALSE(search.build(x, all).has_value());
  const auto every = [](std::size_t) { return true; };
  linalg::SparseSolverParams params;
  params.method = linalg::KrylovMethod::ConjugateGradient;
  params.preconditioner = linalg::Preconditioner::TwoLevel;
  params.amg_setup_interval = 100;
  params.tolerance = 1e-10;

  // A graph Laplacian of the neighbour pairs, shifted by 1e-3 (a smooth error Jacobi is slow to
  // remove, which the coarse space holds), with b the particles' height.
  const auto solve = [&](UnknownNumbering& numbering, linalg::SparseSolver& solver) {
    numbering.update(search, x.size(), every, params, solver);
    const auto n = static_cast<Eigen::Index>(numbering.size());
    std::vector<Eigen::Triplet<double>> entries;
    linalg::Vector b(n), u = linalg::Vector::Zero(n);
    for (std::size_t k = 0; k < numbering.size(); ++k) {
      const std::size_t i = numbering.particle_of[k];
      double diagonal = 1e-3;
      for (auto j : search.neighbors(i)) {
        entries.emplace_back(k, numbering.unknown_of[static_cast<std::size_t>(j)], -1.0);
        diagonal += 1.0;
      }
      entries.emplace_back(k, k, diagonal);
      b[static_cast<Eigen::Index>(k)] = x[i][D - 1];
    }
    linalg::SparseMatrix a(n, n);
    a.setFromTriplets(entries.begin(), entries.end());
    const auto report = solver.solve(a, b, u, params);
    std::vector<double> by_particle(x.size());
    for (std::size_t k = 0; k < numbering.size(); ++k)
      by_particle[numbering.particle_of[k]] = u[static_cast<Eigen::Index>(k)];
    return std::pair{report, by_particle};
  };
  UnknownNumbering numbering;
  linalg::SparseSolver solver;
  const auto [first, u_first] = solve(numbering, solver);
  ASSERT_TRUE(first.converged);
  const auto order = numbering.particle_of;
  for (auto& p : x) p[0] += h / 2.0;
  ASSERT_FALSE(search.build(x, all).has_value());
  const auto [moved, u_moved] = solve(numbering, solver);
  ASSERT_NE(numbering.particle_of, order) << "the test needs a new cell order";
  ASSERT_TRUE(moved.converged);
  EXPECT_EQ(moved.iterations, first.iterations);
  for (std::size_t i = 0; i < x.size(); ++i) ASSERT_NEAR(u_moved[i], u_first[i], 1e-8) << i;
}

}  // namespace
}  // namespace freshflow
