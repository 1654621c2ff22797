#pragma once
// The sparse linear solver wrapper: Eigen's Krylov solvers, or hypre's with algebraic
// multigrid (amg_solver.hpp), behind one call, configured by
// the case file (`solver.pressure.*`), with the outcome reported, never hidden.

#include <Eigen/Sparse>
#include <memory>
#include <string>
#include <vector>

namespace freshflow::linalg {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
using Vector = Eigen::VectorXd;
/// Columns of unknowns, one row per unknown: row-major, so a row's m values are adjacent.
using ColumnBlock = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

enum class KrylovMethod { BiCgStab, ConjugateGradient };
/// Amg: hypre's BoomerAMG with hypre's Krylov solvers (amg_solver.hpp). TwoLevel: Jacobi plus
/// a coarse correction on aggregates of the unknowns (two_level.hpp).
enum class Preconditioner { Jacobi, IncompleteLu, Amg, TwoLevel, None };

struct SparseSolverParams {
  KrylovMethod method = KrylovMethod::BiCgStab;
  Preconditioner preconditioner = Preconditioner::Jacobi;
  double tolerance = 1e-8;  ///< relative residual |b - A x| / |b|
  int max_iterations = 1000;
  bool warm_start = true;  ///< start from the previous solution instead of zero
  /// AMG and two-level: solves one multigrid hierarchy (amg_solver.hpp) or one two-level coarse
  /// space (two_level.hpp) serves, in a SparseSolver; 1 builds it for each solve.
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
struct KeptTwoLevel;

/// The same solve, keeping between calls what may be kept: the multigrid hierarchy or the
/// two-level coarse space (params.amg_setup_interval), set up again when the size changes, after
/// that many solves, and when a solve with the kept one does not converge (that solve is then
/// repeated from the same guess with a fresh one). One per system that is solved again each step.
class SparseSolver {
 public:
  SparseSolver();
  ~SparseSolver();
  SparseSolver(SparseSolver&&) noexcept;
  SparseSolver& operator=(SparseSolver&&) noexcept;
  SolveReport solve(const SparseMatrix& a, const Vector& b, Vector& x,
                    const SparseSolverParams& params);
  /// A X = B for the columns of B at once (linalg::solve_stacked, stacked_solver.hpp).
  SolveReport solve_stacked(const SparseMatrix& a, const ColumnBlock& b, ColumnBlock& x,
                            const SparseSolverParams& params);
  long amg_setups() const;  ///< multigrid hierarchies built so far
  /// The system's rows were renumbered (new row k was row old_row_of_new[k]): a kept two-level
  /// coarse space follows them; a kept hierarchy cannot, and is dropped.
  void renumber_rows(const std::vector<std::size_t>& old_row_of_new);
  /// Drops the kept hierarchy or coarse space: the next solve sets one up, as a solver made
  /// afresh (a resumed run's) does.
  void forget_kept_setups();

 private:
  std::unique_ptr<AmgSolver> amg_;
  std::unique_ptr<KeptTwoLevel> two_level_;
};

std::string to_string(KrylovMethod m);
std::string to_string(Preconditioner p);

}  // namespace freshflow::linalg
