// The sparse solver wrapper on 1D and 2D Poisson problems with known solutions, its failure
// report, the multigrid path's resolution-independent iteration count and its kept hierarchy,
// and the stacked solve of several right sides.

#include "linalg/sparse_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/IterativeLinearSolvers>
#include <cmath>
#include <vector>

#include "core/parallel.hpp"
#include "linalg/stacked_solver.hpp"

namespace freshflow::linalg {
namespace {

/// -u'' = 2 on (0, 1), u(0) = u(1) = 0: u = x (1 - x), exact for the 3-point stencil.
SparseMatrix poisson(int n) {
  SparseMatrix a(n, n);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0);
    if (i > 0) t.emplace_back(i, i - 1, -1.0);
    if (i + 1 < n) t.emplace_back(i, i + 1, -1.0);
  }
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

TEST(SparseSolver, EveryMethodAndPreconditionerSolvesThePoissonProblem) {
  const int n = 200;
  const double h = 1.0 / (n + 1);
  const SparseMatrix a = poisson(n);
  const Vector b = Vector::Constant(n, 2.0 * h * h);
  for (auto method : {KrylovMethod::BiCgStab, KrylovMethod::ConjugateGradient})
    for (auto pre : {Preconditioner::Jacobi, Preconditioner::IncompleteLu, Preconditioner::Amg,
                     Preconditioner::TwoLevel, Preconditioner::None}) {
      SparseSolverParams p{method, pre, 1e-12, 5000, false};
      Vector x;
      const auto report = solve(a, b, x, p);
      ASSERT_TRUE(report.converged) << to_string(method) << "+" << to_string(pre);
      for (int i = 0; i < n; i += 37) {
        const double xi = (i + 1) * h;
        EXPECT_NEAR(x[i], xi * (1 - xi), 1e-8) << to_string(method) << "+" << to_string(pre);
      }
    }
}

TEST(SparseSolver, ReportsNonConvergence) {
  const SparseMatrix a = poisson(500);
  const Vector b = Vector::Ones(500);
  for (auto pre : {Preconditioner::None, Preconditioner::Amg}) {
    Vector x;
    const auto report = solve(a, b, x, {KrylovMethod::ConjugateGradient, pre, 1e-14, 1, false});
    EXPECT_FALSE(report.converged) << to_string(pre);
    EXPECT_EQ(report.iterations, 1) << to_string(pre);
  }
}

/// The 5-point Laplacian on an m x m grid of (0,1)^2 with u = 0 on the boundary, plus a first-
/// order upwind convection c du/dx (c > 0 makes it nonsymmetric), scaled by h^2.
SparseMatrix grid_operator(int m, double c) {
  const double h = 1.0 / (m + 1);
  std::vector<Eigen::Triplet<double>> t;
  const auto id = [m](int i, int j) { return i * m + j; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      t.emplace_back(id(i, j), id(i, j), 4.0 + c * h);
      if (i > 0) t.emplace_back(id(i, j), id(i - 1, j), -1.0 - c * h);
      if (i + 1 < m) t.emplace_back(id(i, j), id(i + 1, j), -1.0);
      if (j > 0) t.emplace_back(id(i, j), id(i, j - 1), -1.0);
      if (j + 1 < m) t.emplace_back(id(i, j), id(i, j + 1), -1.0);
    }
  SparseMatrix a(m * m, m * m);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

/// What solve() returns on 1 and on 2 threads, which must be the same to the last bit (rows in
/// parallel, sums in a fixed order).
template <class Solve>
auto same_on_one_and_two_threads(Solve solve) {
  std::vector<decltype(solve())> answers;
  for (int threads : {1, 2}) {
    set_thread_count(threads);
    answers.push_back(solve());
  }
  set_thread_count(1);
  EXPECT_EQ((answers[0] - answers[1]).cwiseAbs().maxCoeff(), 0.0);
  return answers[0];
}

TEST(SparseSolver, MultigridIterationsDoNotGrowWithTheGridWhileJacobiDoes) {
  // -lap u = 2 (x(1-x) + y(1-y)) has u = x(1-x) y(1-y), which the 5-point stencil differentiates
  // exactly (quadratic in each direction), so the discrete solution is the exact one.
  std::vector<int> amg_iterations, jacobi_iterations;
  for (int m : {32, 64, 128}) {
    const double h = 1.0 / (m + 1);
    const SparseMatrix a = grid_operator(m, 0.0);
    Vector b(m * m), exact(m * m);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        const double x = (i + 1) * h, y = (j + 1) * h;
        b[i * m + j] = 2.0 * (x * (1 - x) + y * (1 - y)) * h * h;
        exact[i * m + j] = x * (1 - x) * y * (1 - y);
      }
    for (auto pre : {Preconditioner::Amg, Preconditioner::Jacobi}) {
      Vector u;
      const auto r = solve(a, b, u, {KrylovMethod::BiCgStab, pre, 1e-10, 5000, false});
      ASSERT_TRUE(r.converged) << m << " " << to_string(pre);
      EXPECT_LT((u - exact).cwiseAbs().maxCoeff(), 1e-9) << m << " " << to_string(pre);
      (pre == Preconditioner::Amg ? amg_iterations : jacobi_iterations).push_back(r.iterations);
    }
  }
  // Jacobi's count grows about as 1/h (twice per refinement); one V-cycle a step keeps AMG's flat.
  EXPECT_GT(jacobi_iterations[2], 3 * jacobi_iterations[0]);
  EXPECT_LE(amg_iterations[2], amg_iterations[0] + 3);
  EXPECT_LE(amg_iterations[2], 12);
}

TEST(SparseSolver, MultigridBiCgStabSolvesANonsymmetricSystemLikeEigens) {
  const int m = 40;
  const SparseMatrix a = grid_operator(m, 20.0);
  Vector b(m * m);
  for (int k = 0; k < m * m; ++k) b[k] = std::sin(0.1 * k) + 1.0;
  Vector with_amg, with_jacobi;
  ASSERT_TRUE(
      solve(a, b, with_amg, {KrylovMethod::BiCgStab, Preconditioner::Amg, 1e-11, 500, false})
          .converged);
  ASSERT_TRUE(
      solve(a, b, with_jacobi, {KrylovMethod::BiCgStab, Preconditioner::Jacobi, 1e-11, 5000, false})
          .converged);
  EXPECT_LT((a * with_amg - b).norm() / b.norm(), 1e-11);
  EXPECT_LT((with_amg - with_jacobi).norm() / with_jacobi.norm(), 1e-8);
}

TEST(SparseSolver, JacobiCgIsEigensAnswerWithTheSameBitsOnAnyThreadCount) {
  // Ours runs every pass in parallel over fixed blocks of rows (stacked_solver.hpp): on the
  // 5-point Laplacian of 3600 rows (8 blocks) it reaches the tolerance in the true residual,
  // agrees with Eigen's conjugate gradients (the same method, one thread) to a small multiple
  // of the tolerance, and gives the same bits on 1 and 2 threads.
  const int m = 60;
  const SparseMatrix a = grid_operator(m, 0.0);
  Vector b(m * m);
  for (int k = 0; k < m * m; ++k) b[k] = std::sin(0.1 * k) + 1.0;
  const SparseSolverParams p{KrylovMethod::ConjugateGradient, Preconditioner::Jacobi, 1e-11, 5000,
                             false};
  const Vector x = same_on_one_and_two_threads([&] {
    Vector solution;
    const auto report = solve(a, b, solution, p);
    EXPECT_TRUE(report.converged);
    EXPECT_GT(report.iterations, 50);
    // the recursive residual is 1e-11; its drift from the true one stays below 10x
    EXPECT_LT((a * solution - b).norm() / b.norm(), 1e-10);
    return solution;
  });
  Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper,
                           Eigen::DiagonalPreconditioner<double>>
      eigen;
  eigen.setTolerance(1e-11);
  eigen.compute(a);
  const Vector reference = eigen.solve(b);
  EXPECT_LT((x - reference).norm() / reference.norm(), 1e-8);
}

TEST(SparseSolver, JacobiBiCgStabGivesEigensBitsOnAnyThreadCount) {
  // Ours does Eigen's operations in Eigen's order (bicgstab.hpp): on the convection-diffusion
  // operator of 6400 rows (32 000 entries, above the size where the passes run in parallel),
  // from a nonzero guess, with Jacobi and with no preconditioner, the solution, the iterations
  // and the residual are Eigen's to the last bit, on 1 and on 2 threads.
  const int m = 80;
  const SparseMatrix a = grid_operator(m, 20.0);
  ASSERT_GT(a.nonZeros(), 20000);
  Vector b(m * m), guess(m * m);
  for (int k = 0; k < m * m; ++k) {
    b[k] = std::sin(0.1 * k) + 1.0;
    guess[k] = 0.01 * std::cos(0.3 * k);
  }
  for (auto pre : {Preconditioner::Jacobi, Preconditioner::None}) {
    const SparseSolverParams p{KrylovMethod::BiCgStab, pre, 1e-10, 5000, true};
    SolveReport ours;
    const Vector x = same_on_one_and_two_threads([&] {
      Vector solution = guess;
      ours = solve(a, b, solution, p);
      EXPECT_TRUE(ours.converged) << to_string(pre);
      EXPECT_GT(ours.iterations, 20) << to_string(pre);
      return solution;
    });
    Vector reference;
    int iterations = 0;
    double error = 0.0;
    const auto eigen_solve = [&](auto& eigen) {
      eigen.setTolerance(1e-10);
      eigen.setMaxIterations(5000);
      eigen.compute(a);
      reference = eigen.solveWithGuess(b, guess);
      iterations = static_cast<int>(eigen.iterations());
      error = eigen.error();
    };
    if (pre == Preconditioner::Jacobi) {
      Eigen::BiCGSTAB<SparseMatrix, Eigen::DiagonalPreconditioner<double>> eigen;
      eigen_solve(eigen);
    } else {
      Eigen::BiCGSTAB<SparseMatrix, Eigen::IdentityPreconditioner> eigen;
      eigen_solve(eigen);
    }
    EXPECT_EQ(ours.iterations, iterations) << to_string(pre);
    EXPECT_EQ(ours.relative_residual, error) << to_string(pre);
    for (int k = 0; k < m * m; ++k) ASSERT_EQ(x[k], reference[k]) << to_string(pre) << " row " << k;
  }
}

// hypre's PCG takes its first step before it tests the residual: at most one iteration.
TEST(SparseSolver, WarmStartFromTheSolutionNeedsNoIteration) {
  const SparseMatrix a = poisson(50);
  const Vector b = Vector::Ones(50);
  Vector x;
  solve(a, b, x, {KrylovMethod::ConjugateGradient, Preconditioner::Jacobi, 1e-12, 1000, false});
  for (auto pre : {Preconditioner::Jacobi, Preconditioner::Amg}) {
    Vector warm = x;
    const auto again = solve(a, b, warm, {KrylovMethod::ConjugateGradient, pre, 1e-10, 1000, true});
    EXPECT_TRUE(again.converged) << to_string(pre);
    EXPECT_LE(again.iterations, pre == Preconditioner::Amg ? 1 : 0) << to_string(pre);
  }
}

TEST(StackedSolver, SolvesEachColumnAsItsOwnSystemWould) {
  // -lap u = f on a 48 x 48 grid for three right sides at once: each column's answer is the
  // single-column solve's, to the tolerance, the residual test is on the whole block, and the
  // result is the same on one thread and on two (rows in parallel, sums in a fixed order).
  const int m = 48;
  const SparseMatrix a = grid_operator(m, 0.0);
  ColumnBlock b(m * m, 3);
  for (int k = 0; k < m * m; ++k) b.row(k) << 1.0, std::sin(0.05 * k), 1e-3 * std::cos(0.2 * k);
  const SparseSolverParams p{KrylovMethod::ConjugateGradient, Preconditioner::Jacobi, 1e-10, 5000,
                             false};
  ColumnBlock x = same_on_one_and_two_threads([&] {
    ColumnBlock solution;
    EXPECT_TRUE(solve_stacked(a, b, solution, p).converged);
    EXPECT_LE((b - ColumnBlock(a * solution)).norm() / b.norm(), 1e-10);
    return solution;
  });
  for (int c = 0; c < 3; ++c) {
    Vector alone;
    const Vector bc = b.col(c);
    ASSERT_TRUE(solve(a, bc, alone, p).converged);
    // The block test bounds each column's residual by 1e-10 |B|: the small third column is
    // as accurate in absolute terms as the others.
    EXPECT_LT((Vector(x.col(c)) - alone).norm(), 1e-7 * b.norm()) << c;
  }
  EXPECT_THROW(
      solve_stacked(a, b, x, {KrylovMethod::BiCgStab, Preconditioner::Jacobi, 1e-10, 100, false}),
      std::invalid_argument);
}

TEST(SparseSolver, KeptMultigridHierarchyServesLaterMatricesOfTheSameSize) {
  // A sequence of slowly changing operators (the convection grows step by step, as a particle
  // system's matrix drifts): a hierarchy kept for 5 solves converges as the fresh ones do, is
  // rebuilt every 5th solve, and at once when the size changes.
  SparseSolver solver;
  const SparseSolverParams p{KrylovMethod::BiCgStab, Preconditioner::Amg, 1e-10, 200, false, 5};
  for (int step = 0; step < 12; ++step) {
    const SparseMatrix a = grid_operator(40, 0.5 * step);
    const Vector b = Vector::Ones(a.rows());
    Vector kept, fresh;
    const auto r = solver.solve(a, b, kept, p);
    const auto r_fresh = solve(a, b, fresh, {p.method, p.preconditioner, p.tolerance, 200, false});
    ASSERT_TRUE(r.converged) << step;
    EXPECT_LT((a * kept - b).norm() / b.norm(), 1e-10) << step;
    EXPECT_LE(r.iterations, r_fresh.iterations + 2) << step;
  }
  EXPECT_EQ(solver.amg_setups(), 3);  // solves 1, 6 and 11
  const SparseMatrix other = grid_operator(30, 0.0);
  Vector x;
  ASSERT_TRUE(solver.solve(other, Vector::Ones(other.rows()), x, p).converged);
  EXPECT_EQ(solver.amg_setups(), 4);
}

}  // namespace
}  // namespace freshflow::linalg
