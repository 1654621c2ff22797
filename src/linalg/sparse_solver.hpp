#pragma once
// The sparse linear solver wrapper: Eigen's Krylov solvers, or hypre's with algebraic
// multigrid (amg_solver.hpp), behind one call, configured by
// the case file (`solver.pressure.*`), with the outcome reported, never hidden.

#include <Eigen/Sparse>
#include <memory>
#include <string>

namespace freshflow::linalg {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
using Vector = Eigen::VectorXd;

enum class KrylovMethod { BiCgStab, ConjugateGradient };
/// Amg: hypre's BoomerAMG with hypre's Krylov solvers (amg_solver.hpp).
enum class Preconditioner { Jacobi, IncompleteLu, Amg, None };

struct SparseSolverParams {
  KrylovMethod method = KrylovMethod::BiCgStab;
  Preconditioner preconditioner = Preconditioner::Jacobi;
  double tolerance = 1e-8;  ///< relative residual |b - A x| / |b|
  int max_iterations = 1000;
  bool warm_start = true;  ///< start from the previous solution instead of zero
  /// AMG only: solves one multigrid hierarchy serves (amg_solver.hpp); 1 builds it each solve.
  int amg_setup_interval = 1;
};

struct SolveReport {
  int iterations = 0;
  double relative_residual = 0.0;
  bool converged = false;
};

/// Solves A x = b. On entry x is the initial guess (used when params.warm_start, else zeroed).
/// A system with b = 0 returns x = 0 at once. Conjugate gradients need a symmetric A.
SolveReport solve(const SparseMatrix& a, const Vector& b, Vector& x,
                  const SparseSolverParams& params);

class AmgSolver;

/// The same solve, keeping between calls what may be kept: the multigrid hierarchy
/// (params.amg_setup_interval). One per system that is solved again each step.
class SparseSolver {
 public:
  SparseSolver();
  ~SparseSolver();
  SparseSolver(SparseSolver&&) noexcept;
  SparseSolver& operator=(SparseSolver&&) noexcept;
  SolveReport solve(const SparseMatrix& a, const Vector& b, Vector& x,
                    const SparseSolverParams& params);
  long amg_setups() const;  ///< multigrid hierarchies built so far

 private:
  std::unique_ptr<AmgSolver> amg_;
};

std::string to_string(KrylovMethod m);
std::string to_string(Preconditioner p);

}  // namespace freshflow::linalg
