#pragma once
// Conjugate gradients written here for Jacobi (or no) preconditioning, on raw interleaved
// storage (blocked_rows.hpp): every pass parallel over fixed blocks of rows, the partial sums
// added in block order, so a solve gives the same bits for any thread count. Eigen's
// ConjugateGradient does its vector updates and dot products on one thread. The callers
// (sparse_solver.cpp, stacked_solver.cpp) handle warm starts and zero right-hand sides; x holds
// the first guess on entry.

#include "linalg/sparse_solver.hpp"

namespace freshflow::linalg {

/// Conjugate gradients on (A (x) I_columns) x = b, A symmetric positive definite;
/// the stopping test on the whole stacked residual.
SolveReport blocked_conjugate_gradients(const SparseMatrix& a, const double* b, double* x,
                                        int columns, const SparseSolverParams& params);

}  // namespace freshflow::linalg
