// Every MPS operator on a regular lattice against polynomial fields, in 2D and 3D.
// A wrong sign or normalisation moves these results by O(1), far outside the tolerances,
// which only allow for round-off (1e-9 relative).

#include "solvers/mps/mps_operators.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/lattice.hpp"

namespace freshflow {
namespace {

using testing::kSpacing;
using testing::Lattice;

template <class T>
class MpsOperatorsTest : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(MpsOperatorsTest, Dimensions);

TYPED_TEST(MpsOperatorsTest, NumberDensityInsideEqualsN0) {
  constexpr int D = TypeParam::value;
  MpsOperators<D> ops(kSpacing, 2.1 * kSpacing, 4.1 * kSpacing);
  Lattice<D> lattice(5, ops.max_radius());
  const double n =
      ops.number_density(lattice.centre, lattice.x, lattice.search.neighbors(lattice.centre));
  EXPECT_NEAR(n, ops.n0(), 1e-12 * ops.n0());
  // The classic values: 2D re = 2.1 l0 has 12 neighbours, 3D has 32 (6 + 12 + 8 + 6).
  const double expected_2d = 4 * (2.1 - 1) + 4 * (2.1 / std::sqrt(2.0) - 1) + 4 * (2.1 / 2 - 1);
  const double expected_3d = 6 * (2.1 - 1) + 12 * (2.1 / std::sqrt(2.0) - 1) +
                             8 * (2.1 / std::sqrt(3.0) - 1) + 6 * (2.1 / 2 - 1);
  EXPECT_NEAR(ops.n0(), D == 2 ? expected_2d : expected_3d, 1e-12);
}

TYPED_TEST(MpsOperatorsTest, GradientOfLinearFieldIsExact) {
  constexpr int D = TypeParam::value;
  MpsOperators<D> ops(kSpacing, 2.1 * kSpacing, 4.1 * kSpacing);
  Lattice<D> lattice(5, ops.max_radius());
  Vec<D> slope;
  for (int a = 0; a < D; ++a) slope[a] = 3.0 - 2.0 * a;  // (3, 1) or (3, 1, -1)
  std::vector<double> f;
  for (const auto& x : lattice.x) f.push_back(7.0 + slope.dot(x));
  const Vec<D> g =
      ops.gradient(lattice.centre, lattice.x, f, lattice.search.neighbors(lattice.centre));
  for (int a = 0; a < D; ++a) EXPECT_NEAR(g[a], slope[a], 1e-9) << "component " << a;
}

TYPED_TEST(MpsOperatorsTest, DivergenceOfLinearFieldIsExact) {
  constexpr int D = TypeParam::value;
  MpsOperators<D> ops(kSpacing, 2.1 * kSpacing, 4.1 * kSpacing);
  Lattice<D> lattice(5, ops.max_radius());
  Eigen::Matrix<double, D, D> a;
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) a(r, c) = 1.0 + r - 2.0 * c + (r == c ? 3.0 * r : 0.0);
  std::vector<Vec<D>> u;
  for (const auto& x : lattice.x) u.push_back(a * x + Vec<D>::Constant(0.5));
  const double div =
      ops.divergence(lattice.centre, lattice.x, u, lattice.search.neighbors(lattice.centre));
  EXPECT_NEAR(div, a.trace(), 1e-9);
}

TYPED_TEST(MpsOperatorsTest, LaplacianOfSquaredRadiusIsTwiceTheDimension) {
  constexpr int D = TypeParam::value;
  for (double radius : {2.1, 3.1, 4.1}) {
    MpsOperators<D> ops(kSpacing, 2.1 * kSpacing, radius * kSpacing);
    Lattice<D> lattice(6, ops.max_radius());
    const Vec<D> c = lattice.x[lattice.centre];
    std::vector<double> f;
    for (const auto& x : lattice.x) f.push_back((x - c).squaredNorm() + 5.0 * x[0]);
    const double lap =
        ops.laplacian(lattice.centre, lattice.x, f, lattice.search.neighbors(lattice.centre));
    EXPECT_NEAR(lap, 2.0 * D, 1e-8) << "re = " << radius << " l0";
  }
}

TYPED_TEST(MpsOperatorsTest, PressureLaplacianHasItsOwnRadiusAndCoefficient) {
  // `mps.pressure_laplacian_radius`: the pressure equation's (3.11) with re_P, the viscous
  // Laplacian keeping re_L; without its own radius it is the viscous one.
  constexpr int D = TypeParam::value;
  const MpsOperators<D> same(kSpacing, 2.1 * kSpacing, 4.1 * kSpacing);
  EXPECT_EQ(same.pressure_laplacian_kernel().re, same.laplacian_kernel().re);
  EXPECT_EQ(same.pressure_laplacian_coefficient(), same.laplacian_coefficient());
  const MpsOperators<D> split(kSpacing, 2.1 * kSpacing, 4.1 * kSpacing, 2.5 * kSpacing);
  const MpsOperators<D> narrow(kSpacing, 2.1 * kSpacing, 2.5 * kSpacing);
  EXPECT_EQ(split.laplacian_coefficient(), same.laplacian_coefficient());
  EXPECT_DOUBLE_EQ(split.pressure_laplacian_coefficient(), narrow.laplacian_coefficient());
  EXPECT_DOUBLE_EQ(split.max_radius(), 4.1 * kSpacing);
  EXPECT_DOUBLE_EQ(
      MpsOperators<D>(kSpacing, 2.1 * kSpacing, 3.1 * kSpacing, 4.5 * kSpacing).max_radius(),
      4.5 * kSpacing);
}

TYPED_TEST(MpsOperatorsTest, LaplacianIsExactForCubicsAndHarmonicQuadratics) {
  constexpr int D = TypeParam::value;
  MpsOperators<D> ops(kSpacing, 2.1 * kSpacing, 4.1 * kSpacing);
  Lattice<D> lattice(6, ops.max_radius());
  const auto nbrs = lattice.search.neighbors(lattice.centre);
  const Vec<D> x0 = lattice.x[lattice.centre];
  std::vector<double> cubic, harmonic;
  for (const auto& x : lattice.x) {
    cubic.push_back(x[0] * x[0] * x[0]);                          // lap = 6 x
    harmonic.push_back(x[0] * x[0] - x[1] * x[1] + x[0] * x[1]);  // lap = 0
  }
  EXPECT_NEAR(ops.laplacian(lattice.centre, lattice.x, cubic, nbrs), 6.0 * x0[0], 1e-8);
  EXPECT_NEAR(ops.laplacian(lattice.centre, lattice.x, harmonic, nbrs), 0.0, 1e-8);
}

TYPED_TEST(MpsOperatorsTest, ThesisPrintedLaplacianCoefficientFailsTheLatticeCheck) {
  // (3.11) prints (5 - d)/n0; on the lattice it does not give 2d, which is why we normalise.
  constexpr int D = TypeParam::value;
  MpsOperators<D> ops(kSpacing, 2.1 * kSpacing, 4.1 * kSpacing);
  const double printed = (5.0 - D) / ops.n0();
  EXPECT_GT(std::abs(printed / ops.laplacian_coefficient() - 1.0), 0.5);
}

}  // namespace
}  // namespace freshflow
