#include "linalg/sparse_solver.hpp"

#include <Eigen/IterativeLinearSolvers>

#include "linalg/amg_solver.hpp"
#include "linalg/bicgstab.hpp"
#include "linalg/stacked_solver.hpp"

namespace freshflow::linalg {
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
  }
  return {};
}

template <class M, class P>
using Cg = Eigen::ConjugateGradient<M, Eigen::Lower | Eigen::Upper, P>;
template <class M, class P>
using BiCg = Eigen::BiCGSTAB<M, P>;

SolveReport solve_keeping(const SparseMatrix& a, const Vector& b, Vector& x,
                          const SparseSolverParams& params, AmgSolver& amg) {
  if (!params.warm_start || x.size() != b.size() || !x.allFinite()) x = Vector::Zero(b.size());
  if (b.size() == 0 || b.squaredNorm() == 0.0) {
    x.setZero();
    return {0, 0.0, true};
  }
  // Jacobi or none: the Krylov solvers written here, parallel in their passes: conjugate
  // gradients (stacked_solver.hpp), BiCGSTAB with Eigen's arithmetic (bicgstab.hpp).
  if (params.preconditioner == Preconditioner::Jacobi ||
      params.preconditioner == Preconditioner::None)
    return params.method == KrylovMethod::ConjugateGradient
               ? blocked_conjugate_gradients(a, b.data(), x.data(), 1, params)
               : jacobi_bicgstab(a, b, x, params);
  return params.method == KrylovMethod::ConjugateGradient
             ? with_preconditioner<Cg>(a, b, x, params, amg)
             : with_preconditioner<BiCg>(a, b, x, params, amg);
}

}  // namespace

SolveReport solve(const SparseMatrix& a, const Vector& b, Vector& x,
                  const SparseSolverParams& params) {
  AmgSolver amg;
  return solve_keeping(a, b, x, params, amg);
}

SparseSolver::SparseSolver() : amg_(std::make_unique<AmgSolver>()) {}
SparseSolver::~SparseSolver() = default;
SparseSolver::SparseSolver(SparseSolver&&) noexcept = default;
SparseSolver& SparseSolver::operator=(SparseSolver&&) noexcept = default;

SolveReport SparseSolver::solve(const SparseMatrix& a, const Vector& b, Vector& x,
                                const SparseSolverParams& params) {
  return solve_keeping(a, b, x, params, *amg_);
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
    case Preconditioner::None:
      return "none";
  }
  return "";
}

}  // namespace freshflow::linalg
