#include "linalg/sparse_solver.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <stdexcept>

#include "linalg/amg_solver.hpp"
#include "linalg/bicgstab.hpp"
#include "linalg/stacked_solver.hpp"
#include "linalg/two_level.hpp"

namespace freshflow::linalg {

/// A two-level setup kept over solves of the same size (SparseSolver).
struct KeptTwoLevel {
  TwoLevelPreconditioner preconditioner;
  bool ready = false;
  int age = 0;  // solves since the setup

  /// Runs solve(coarse) with the kept setup, or a fresh one when there is none for a's size or
  /// it has served `interval` solves; a kept one that fails is replaced and the solve repeated
  /// from `restart()`. Where no setup can be made (a zero diagonal, a coarse matrix that
  /// cannot be factored) the solve runs with Jacobi alone, solve(nullptr).
  template <class Solve, class Restart>
  SolveReport run(const SparseMatrix& a, int interval, Solve&& solve, Restart&& restart) {
    const bool kept =
        ready && preconditioner.rows() == static_cast<std::size_t>(a.rows()) && age < interval;
    if (!kept && !set_up(a)) return solve(nullptr);
    ++age;
    SolveReport report = solve(&preconditioner);
    if (!report.converged && kept) {
      restart();
      if (!set_up(a)) return solve(nullptr);
      ++age;
      report = solve(&preconditioner);
    }
    return report;
  }

  /// Drops the kept setup: the next run sets one up.
  void forget() { ready = false; }
  /// Renumbers the kept setup's rows (SparseSolver::renumber_rows).
  void renumber(const std::vector<std::size_t>& old_row_of_new) {
    if (!ready) return;
    if (preconditioner.rows() == old_row_of_new.size())
      preconditioner.renumber(old_row_of_new);
    else
      forget();
  }

 private:
  bool set_up(const SparseMatrix& a) {
    age = 0;
    ready = preconditioner.setup(a);
    return ready;
  }
};

namespace {

template <class Solver>
SolveReport run(Solver& solver, const SparseMatrix& a, const Vector& b, Vector& x,
                const SparseSolverParams& params) {
  solver.setTolerance(params.tolerance);
  solver.setMaxIterations(params.max_iterations);
  solver.compute(a);
  SolveReport report;
  if (solver.info() != Eigen::Success) return report;  // the preconditioner failed to build
  x = solver.solveWithGuess(b, x);
  report.iterations = static_cast<int>(solver.iterations());
  report.relative_residual = solver.error();
  report.converged = solver.info() == Eigen::Success && x.allFinite();
  return report;
}

template <template <class, class> class Krylov>
SolveReport with_preconditioner(const SparseMatrix& a, const Vector& b, Vector& x,
                                const SparseSolverParams& params, AmgSolver& amg) {
  switch (params.preconditioner) {
    case Preconditioner::Jacobi: {
      Krylov<SparseMatrix, Eigen::DiagonalPreconditioner<double>> solver;
      return run(solver, a, b, x, params);
    }
    case Preconditioner::IncompleteLu: {
      Krylov<SparseMatrix, Eigen::IncompleteLUT<double>> solver;
      return run(solver, a, b, x, params);
    }
    case Preconditioner::None: {
      Krylov<SparseMatrix, Eigen::IdentityPreconditioner> solver;
      return run(solver, a, b, x, params);
    }
    case Preconditioner::Amg:
      return amg.solve(a, b, x, params);
    case Preconditioner::TwoLevel:  // solve_keeping takes it to the solvers written here
      break;
  }
  return {};
}

template <class M, class P>
using Cg = Eigen::ConjugateGradient<M, Eigen::Lower | Eigen::Upper, P>;
template <class M, class P>
using BiCg = Eigen::BiCGSTAB<M, P>;

SolveReport solve_keeping(const SparseMatrix& a, const Vector& b, Vector& x,
                          const SparseSolverParams& params, AmgSolver& amg,
                          KeptTwoLevel& two_level) {
  if (!params.warm_start || x.size() != b.size() || !x.allFinite()) x = Vector::Zero(b.size());
  if (b.size() == 0 || b.squaredNorm() == 0.0) {
    x.setZero();
    return {0, 0.0, true};
  }
  // Jacobi, two-level or none: the Krylov solvers written here, parallel in their passes:
  // conjugate gradients (stacked_solver.hpp), BiCGSTAB (bicgstab.hpp).
  const auto krylov = [&](const TwoLevelPreconditioner* coarse) {
    return params.method == KrylovMethod::ConjugateGradient
               ? blocked_conjugate_gradients(a, b.data(), x.data(), 1, params, coarse)
               : jacobi_bicgstab(a, b, x, params, coarse);
  };
  if (params.preconditioner == Preconditioner::TwoLevel) {
    const Vector guess = x;
    return two_level.run(a, params.amg_setup_interval, krylov, [&] { x = guess; });
  }
  if (params.preconditioner == Preconditioner::Jacobi ||
      params.preconditioner == Preconditioner::None)
    return krylov(nullptr);
  return params.method == KrylovMethod::ConjugateGradient
             ? with_preconditioner<Cg>(a, b, x, params, amg)
             : with_preconditioner<BiCg>(a, b, x, params, amg);
}

}  // namespace

SolveReport solve(const SparseMatrix& a, const Vector& b, Vector& x,
                  const SparseSolverParams& params) {
  SparseSolver solver;
  return solver.solve(a, b, x, params);
}

SparseSolver::SparseSolver()
    : amg_(std::make_unique<AmgSolver>()), two_level_(std::make_unique<KeptTwoLevel>()) {}
SparseSolver::~SparseSolver() = default;
SparseSolver::SparseSolver(SparseSolver&&) noexcept = default;
SparseSolver& SparseSolver::operator=(SparseSolver&&) noexcept = default;

SolveReport SparseSolver::solve(const SparseMatrix& a, const Vector& b, Vector& x,
                                const SparseSolverParams& params) {
  return solve_keeping(a, b, x, params, *amg_, *two_level_);
}

SolveReport SparseSolver::solve_stacked(const SparseMatrix& a, const ColumnBlock& b, ColumnBlock& x,
                                        const SparseSolverParams& params) {
  if (params.method != KrylovMethod::ConjugateGradient ||
      (params.preconditioner != Preconditioner::Jacobi &&
       params.preconditioner != Preconditioner::TwoLevel &&
       params.preconditioner != Preconditioner::None))
    throw std::invalid_argument(
        "solve_stacked: conjugate gradients, Jacobi, two-level or no preconditioner");
  if (!params.warm_start || x.rows() != b.rows() || x.cols() != b.cols() || !x.allFinite())
    x = ColumnBlock::Zero(b.rows(), b.cols());
  if (b.size() == 0 || b.squaredNorm() == 0.0) {
    x.setZero();
    return {0, 0.0, true};
  }
  const auto columns = static_cast<int>(b.cols());
  const auto krylov = [&](const TwoLevelPreconditioner* coarse) {
    return blocked_conjugate_gradients(a, b.data(), x.data(), columns, params, coarse);
  };
  if (params.preconditioner != Preconditioner::TwoLevel) return krylov(nullptr);
  const ColumnBlock guess = x;
  return two_level_->run(a, params.amg_setup_interval, krylov, [&] { x = guess; });
}

void SparseSolver::forget_kept_setups() {
  amg_->forget_setup();
  two_level_->forget();
}

void SparseSolver::renumber_rows(const std::vector<std::size_t>& old_row_of_new) {
  amg_->forget_setup();
  two_level_->renumber(old_row_of_new);
}

long SparseSolver::amg_setups() const {
  return amg_->setups();
}

std::string to_string(KrylovMethod m) {
  return m == KrylovMethod::ConjugateGradient ? "cg" : "bicgstab";
}

std::string to_string(Preconditioner p) {
  switch (p) {
    case Preconditioner::Jacobi:
      return "jacobi";
    case Preconditioner::IncompleteLu:
      return "ilut";
    case Preconditioner::Amg:
      return "amg";
    case Preconditioner::TwoLevel:
      return "two_level";
    case Preconditioner::None:
      return "none";
  }
  return "";
}

}  // namespace freshflow::linalg
