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

TYPED_TEST(UnknownNumberingTest, KeepsItsNumberingWhileAKeptSetupServes) {
  constexpr int D = TypeParam::value;
  const double h = 0.01;
  const auto x = shuffled_lattice<D>(h);
  NeighborSearch<D> search(Box<D>{Vec<D>::Zero(), Vec<D>::Constant(0.3)}, 2.1 * h);
  ASSERT_FALSE(search.build(x, std::vector<std::uint8_t>(x.size(), 1)).has_value());
  const auto every = [](std::size_t) { return true; };
  linalg::SparseSolver solver;
  UnknownNumbering numbering;

  linalg::SparseSolverParams kept;
  kept.preconditioner = linalg::Preconditioner::TwoLevel;
  kept.amg_setup_interval = 3;
  EXPECT_TRUE(numbering.update(search, x.size(), every, kept, solver));
  EXPECT_FALSE(numbering.update(search, x.size(), every, kept, solver));
  EXPECT_FALSE(numbering.update(search, x.size(), every, kept, solver));
  EXPECT_TRUE(numbering.update(search, x.size(), every, kept, solver));  // the setup's 4th solve
  numbering.forget();
  EXPECT_TRUE(numbering.update(search, x.size(), every, kept, solver));
  // Other rows than those numbered: renumbered at once.
  EXPECT_TRUE(numbering.update(
      search, x.size(), [](std::size_t i) { return i > 0; }, kept, solver));

  // Jacobi keeps nothing: a fresh numbering every time.
  linalg::SparseSolverParams jacobi;
  jacobi.amg_setup_interval = 3;
  EXPECT_TRUE(numbering.update(search, x.size(), every, jacobi, solver));
  EXPECT_TRUE(numbering.update(search, x.size(), every, jacobi, solver));
}

}  // namespace
}  // namespace freshflow
