#pragma once
// Algebraic multigrid for the per-step sparse systems: hypre's BoomerAMG as the preconditioner
// of hypre's own Krylov solvers (`solver.*.preconditioner = "amg"`).
//
// Why: the pressure equation's stencil (the 4.1 l0 Laplacian, about 50 entries a row in 2D)
// and its Dirichlet nodes only at the free surface make Jacobi-BiCGSTAB take 150 iterations at
// 2 mm in the pipe, growing about as 1/l0; one V-cycle per Krylov iteration makes the count
// nearly independent of the resolution (4-6 at 2 mm). Measured in docs/performance.md.
//
// The particles move, so the matrix and its pattern change every step; the hierarchy is set
// up anew for each solve unless `solver.*.amg_setup_interval` > 1 keeps one for that many
// solves of the same size (AmgSolver): its coarse levels are then an earlier step's, a
// preconditioner of the new matrix that is a little weaker and costs no setup. Settings (hypre's
// guidance for 2D/3D diffusion problems):
//   HMIS coarsening, extended+i interpolation with at most 4 entries a row, strength threshold
//   0.25 (2D-like) or 0.5 (dense 3D stencils); aggressive coarsening on the first level when
//   the hierarchy serves one solve (its setup is paid every step), none when it is kept (a
//   setup 8x dearer for 2/3 of the iterations); one sweep of hybrid Gauss-Seidel down and up,
//   symmetric for conjugate gradients, forward for BiCGSTAB; one V-cycle per application.
// hypre is built with MPI in Debian: the program runs as a single process (a singleton MPI
// world), initialised on the first solve and finalised at exit.

#include <memory>

#include "linalg/sparse_solver.hpp"

namespace freshflow::linalg {

/// Solves A x = b with BoomerAMG-preconditioned BiCGSTAB (params.method bicgstab) or conjugate
/// gradients (cg; A must be symmetric positive definite), from the initial guess in x, to
/// |b - A x| / |b| <= params.tolerance within params.max_iterations. Call it from the main
/// thread only, one solve at a time (MPI is initialised MPI_THREAD_FUNNELED).
/// Keeps its hierarchy between calls: set up again when the size changes,
/// after params.amg_setup_interval solves, and when a solve with the kept one does not
/// converge (that solve is then repeated from the same guess with a fresh one).
class AmgSolver {
 public:
  AmgSolver();
  ~AmgSolver();
  AmgSolver(AmgSolver&&) noexcept;
  AmgSolver& operator=(AmgSolver&&) noexcept;

  SolveReport solve(const SparseMatrix& a, const Vector& b, Vector& x,
                    const SparseSolverParams& params);
  long setups() const { return setups_; }  ///< hierarchies built so far
  /// Drops the kept hierarchy: the next solve sets one up.
  void forget_setup();

 private:
  struct Hierarchy;
  SolveReport solve_once(const SparseMatrix& a, const Vector& b, Vector& x,
                         const SparseSolverParams& params, bool fresh_setup);
  std::unique_ptr<Hierarchy> hierarchy_;
  long setups_ = 0;
};

}  // namespace freshflow::linalg
