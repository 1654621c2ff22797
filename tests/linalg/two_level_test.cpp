// The two-level preconditioner (linalg/two_level.hpp) on the kind of system it is for: the
// implicit viscosity step I + c L_mu on a 2D grid with a viscosity that jumps by 1000 across a
// plug, as a yield-stress fluid's does, solved to a known solution. Its aggregates, its
// iteration count against Jacobi's as the grid is refined, BiCGSTAB on a nonsymmetric system,
// and the setup kept over several solves.

#include "linalg/two_level.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "linalg/stacked_solver.hpp"

namespace freshflow::linalg {
namespace {

/// I + c L_mu on an m x m grid of (0,1)^2 (5-point stencil, zero boundary values), the face
/// viscosity the harmonic mean of its cells'; mu = 1000 inside the plug |y - 1/2| < 1/4 and 1
/// outside; c = 1 / h^2 makes the viscous part dominate, as in the pipe (mu dt / (rho l0^2) of
/// 20 to 2e4). `convection` adds an upwind c_x du/dx (nonsymmetric).
SparseMatrix viscous_operator(int m, double convection = 0.0) {
  const double h = 1.0 / (m + 1);
  const auto mu = [&](int, int j) { return std::abs((j + 1) * h - 0.5) < 0.25 ? 1000.0 : 1.0; };
  const auto face = [](double a, double b) { return 2.0 * a * b / (a + b); };
  std::vector<Eigen::Triplet<double>> t;
  const auto id = [m](int i, int j) { return i * m + j; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      double diagonal = 1.0;
      const int ni[4] = {i - 1, i + 1, i, i};
      const int nj[4] = {j, j, j - 1, j + 1};
      for (int k = 0; k < 4; ++k) {
        const bool inside = ni[k] >= 0 && ni[k] < m && nj[k] >= 0 && nj[k] < m;
        const double a =
            face(mu(i, j), inside ? mu(ni[k], nj[k]) : mu(i, j)) + (k == 0 ? convection * h : 0.0);
        diagonal += a;
        if (inside) t.emplace_back(id(i, j), id(ni[k], nj[k]), -a);
      }
      t.emplace_back(id(i, j), id(i, j), diagonal);
    }
  SparseMatrix a(m * m, m * m);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

/// A smooth field on the grid, the solution the tests ask for.
Vector smooth_field(int m) {
  const double h = 1.0 / (m + 1);
  Vector u(m * m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const double x = (i + 1) * h, y = (j + 1) * h;
      u[i * m + j] = x * (1 - x) * (1 + y * y);
    }
  return u;
}

TEST(TwoLevel, AggregatesCoverEveryCoupledRowOnceAndLeaveUncoupledRowsOut) {
  const int m = 20;
  SparseMatrix a = viscous_operator(m);
  // rows 0..m-1 made uncoupled identity rows (as a free-surface row P = 0 is)
  for (int k = 0; k < a.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(a, k); it; ++it)
      if ((k < m || it.index() < m) && it.index() != k) it.valueRef() = 0.0;
  a.prune(0.0);
  TwoLevelPreconditioner p;
  ASSERT_TRUE(p.setup(a));
  EXPECT_FALSE(p.supernodal());  // a small coarse matrix keeps the simplicial factors
  std::vector<int> members(p.coarse_rows(), 0);
  for (std::size_t k = 0; k < p.rows(); ++k) {
    if (k < static_cast<std::size_t>(m)) {
      EXPECT_EQ(p.aggregate(k), -1) << k;
      continue;
    }
    ASSERT_GE(p.aggregate(k), 0) << k;
    ASSERT_LT(p.aggregate(k), static_cast<int>(p.coarse_rows())) << k;
    ++members[static_cast<std::size_t>(p.aggregate(k))];
  }
  // a 5-point stencil's aggregates: a seed and its 4 neighbours, some joined by a neighbour more
  for (int n : members) {
    EXPECT_GE(n, 1);
    EXPECT_LE(n, 12);
  }
  EXPECT_LT(p.coarse_rows(), static_cast<std::size_t>(m * (m - 1)) / 3);
}

TEST(TwoLevel, CgIterationsStayFlatAcrossAViscosityJumpWhileJacobisGrow) {
  std::vector<int> two_level, jacobi;
  for (int m : {32, 64, 128}) {
    const SparseMatrix a = viscous_operator(m);
    const Vector exact = smooth_field(m);
    const Vector b = a * exact;
    for (auto pre : {Preconditioner::TwoLevel, Preconditioner::Jacobi}) {
      Vector u;
      const auto r = solve(a, b, u, {KrylovMethod::ConjugateGradient, pre, 1e-10, 20000, false});
      ASSERT_TRUE(r.converged) << m << " " << to_string(pre);
      // |u - exact| <= |A^-1| |r| <= |r| since A >= I: 1e-10 of |b| and better
      EXPECT_LT((u - exact).norm(), 1e-10 * b.norm()) << m << " " << to_string(pre);
      (pre == Preconditioner::TwoLevel ? two_level : jacobi).push_back(r.iterations);
    }
  }
  // Jacobi's count grows about as 1/h; the exact coarse solve on aggregates of a fixed number
  // of rows bounds the two-level count whatever the grid (it grows only by the plug's edges).
  EXPECT_GT(jacobi[2], 3 * jacobi[0]);
  EXPECT_LE(two_level[2], two_level[0] + two_level[0] / 2);
  EXPECT_LT(3 * two_level[2], jacobi[2]);
}

/// Above kSupernodalRows coarse rows the coarse matrix is factored by CHOLMOD's supernodal
/// Cholesky: its correction e solves A_c e = P^T r (A_c = P^T A P formed here from the
/// aggregates) to round-off, and CG with it takes at most 1.5 times the iterations of a 32^2 grid.
TEST(TwoLevel, SupernodalCoarseSolveAboveItsThresholdIsExact) {
  const int m = 160;  // 25 600 rows, aggregates of about 5: several thousand coarse rows
  const SparseMatrix a = viscous_operator(m);
  TwoLevelPreconditioner p;
  ASSERT_TRUE(p.setup(a));
  const std::size_t nc = p.coarse_rows();
  ASSERT_GT(nc, TwoLevelPreconditioner::kSupernodalRows);
  ASSERT_TRUE(p.supernodal());
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < a.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(a, k); it; ++it)
      t.emplace_back(p.aggregate(static_cast<std::size_t>(k)),
                     p.aggregate(static_cast<std::size_t>(it.index())), it.value());
  Eigen::SparseMatrix<double> coarse(static_cast<Eigen::Index>(nc), static_cast<Eigen::Index>(nc));
  coarse.setFromTriplets(t.begin(), t.end());
  const Vector r = smooth_field(m);
  Eigen::MatrixXd e;
  p.solve_coarse(r.data(), 1, e);
  Eigen::VectorXd restricted = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nc));
  for (std::size_t k = 0; k < p.rows(); ++k) restricted[p.aggregate(k)] += r[k];
  EXPECT_LT((coarse * e.col(0) - restricted).norm(), 1e-10 * restricted.norm());

  const Vector exact = smooth_field(m);
  const Vector b = a * exact;
  Vector u;
  const auto report = solve(
      a, b, u, {KrylovMethod::ConjugateGradient, Preconditioner::TwoLevel, 1e-10, 2000, false});
  ASSERT_TRUE(report.converged);
  EXPECT_LT((u - exact).norm(), 1e-10 * b.norm());
  Vector small_u;
  const SparseMatrix small = viscous_operator(32);
  const auto small_report =
      solve(small, small * smooth_field(32), small_u,
            {KrylovMethod::ConjugateGradient, Preconditioner::TwoLevel, 1e-10, 2000, false});
  EXPECT_LE(report.iterations, small_report.iterations + small_report.iterations / 2);
}

TEST(TwoLevel, BiCgStabSolvesANonsymmetricSystem) {
  const int m = 48;
  const SparseMatrix a = viscous_operator(m, 200.0);
  const Vector exact = smooth_field(m);
  const Vector b = a * exact;
  Vector u, jacobi;
  const auto r = solve(a, b, u, {KrylovMethod::BiCgStab, Preconditioner::TwoLevel, 1e-11, 2000});
  const auto rj =
      solve(a, b, jacobi, {KrylovMethod::BiCgStab, Preconditioner::Jacobi, 1e-11, 5000});
  ASSERT_TRUE(r.converged);
  ASSERT_TRUE(rj.converged);
  EXPECT_LT((a * u - b).norm() / b.norm(), 1e-11);
  EXPECT_LT((u - exact).norm(), 1e-10 * b.norm());
  EXPECT_LT(2 * r.iterations, rj.iterations);
}

TEST(TwoLevel, KeptSetupServesLaterMatricesAndTheStackedSolve) {
  // The plug's viscosity drifts step by step: a setup kept for 4 solves converges on each, and
  // the stacked solve of two columns gives each column's own answer.
  SparseSolver solver;
  const int m = 40;
  SparseSolverParams p{
      KrylovMethod::ConjugateGradient, Preconditioner::TwoLevel, 1e-10, 2000, false, 4};
  for (int step = 0; step < 9; ++step) {
    SparseMatrix a = viscous_operator(m);
    a *= 1.0 + 0.05 * step;
    a += SparseMatrix(Eigen::VectorXd::Constant(m * m, -0.05 * step).asDiagonal());
    const Vector exact = smooth_field(m);
    ColumnBlock b(m * m, 2), x;
    b.col(0) = a * exact;
    b.col(1) = a * Vector(exact.cwiseProduct(exact));
    const auto r = solver.solve_stacked(a, b, x, p);
    ASSERT_TRUE(r.converged) << step;
    EXPECT_LT((x.col(0) - exact).norm(), 1e-10 * b.norm()) << step;
    Vector one;
    ASSERT_TRUE(solve(a, Vector(b.col(1)), one, p).converged);
    EXPECT_LT((x.col(1) - one).norm(), 2e-10 * b.norm()) << step;
  }
}

}  // namespace
}  // namespace freshflow::linalg
