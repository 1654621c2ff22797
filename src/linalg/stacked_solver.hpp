#pragma once
// One Krylov solve for several right-hand sides that share a matrix: A X = B with X, B of m
// columns is solved as the stacked system (A (x) I_m) x = b, x holding the columns interleaved
// (x[k m + c] = X(k, c)). Each iteration reads A once for all m columns, in parallel over rows
// (core/parallel.hpp), where m separate solves read it m times. The I-MPS viscosity (3.8) is
// this system with one column a velocity component.
//
// The stopping test is on the whole stacked residual, |B - A X|_F / |B|_F <= tolerance: a
// component with a small right side (the radial velocity of a pipe) is then solved to the same
// absolute accuracy as the others, not to the same relative one.
//
// The method is preconditioned conjugate gradients with Jacobi, so A must be symmetric positive
// definite (with the two-level preconditioner of two_level.hpp as an option). It is written here,
// not taken from Eigen, because Eigen's ConjugateGradient does its vector updates and dot products
// on one thread: on the pipe's viscosity system (7500 rows x 2, 53 entries a row) they were a third
// of an iteration next to the parallel product. Here every pass is split over fixed blocks of rows
// and the partial sums are added in block order, so the result is the same for any thread count.
// Not BiCGSTAB: Eigen's, run on the stacked system of the viscous dam break's implicit ghosts,
// broke down where each column alone converges (implicit_viscosity.cpp); nor AMG (hypre solves one
// right side at a time).

#include "linalg/sparse_solver.hpp"

namespace freshflow::linalg {

class TwoLevelPreconditioner;

/// Solves A X = B. On entry X is the initial guess (used when params.warm_start and of B's
/// shape, else zeroed). params.method must be cg and the preconditioner Jacobi, two-level or
/// none (std::invalid_argument otherwise). SparseSolver::solve_stacked is the same solve
/// keeping a two-level setup between calls.
SolveReport solve_stacked(const SparseMatrix& a, const ColumnBlock& b, ColumnBlock& x,
                          const SparseSolverParams& params);

/// The same conjugate gradients on raw interleaved storage, x[k columns + c] (the first guess on
/// entry): the caller has handled warm starts and zero right-hand sides, and gives the
/// two-level preconditioner's setup as `coarse` (nullptr: Jacobi or none alone). linalg::solve
/// takes its one-column CG from here.
SolveReport blocked_conjugate_gradients(const SparseMatrix& a, const double* b, double* x,
                                        int columns, const SparseSolverParams& params,
                                        const TwoLevelPreconditioner* coarse = nullptr);

}  // namespace freshflow::linalg
