#pragma once
// BiCGSTAB (van der Vorst 1992) with Jacobi or no preconditioner, for the nonsymmetric systems
// of the pressure (dummy walls that share a source) and of the implicit no-slip ghosts.
//
// The floating-point operations are those of Eigen 3.4's BiCGSTAB, in the same order: the
// recurrences, its restart when r0 . r falls below eps^2 |r0|^2, and each inner product left
// to Eigen, whose vectorised reduction fixes the order of the additions. A solve therefore
// gives the same bits as Eigen's, on which the verification runs were measured (the late front
// of the water dam break moves by a spacing with the last bit of a solve: docs/performance.md).
// What changes is how the passes run: Eigen makes five vector updates a step on one thread
// beside its parallel products; here the updates are fused into three, and the products and
// (on large systems) the updates run in parallel, each row or element computed by one thread,
// so the result does not depend on the thread count. The five inner products a step stay
// Eigen's serial ones: an order of addition split over threads would change the bits. With the
// two-level preconditioner, which is not Eigen's arithmetic anyway, a product's row takes four
// partial sums instead of one running sum (4 % off the 2 mm pipe's pressure solve).

#include "linalg/sparse_solver.hpp"

namespace freshflow::linalg {

class TwoLevelPreconditioner;

/// Solves A x = b from the guess in x to |b - A x| / |b| <= params.tolerance within
/// params.max_iterations; params.preconditioner is Jacobi (1 / a_ii, 1 where a_ii is missing or
/// zero, as Eigen's DiagonalPreconditioner), TwoLevel (Jacobi and a coarse correction,
/// two_level.hpp; no longer Eigen's arithmetic) or None. b must not be zero (the caller returns
/// x = 0 for it).
/// `coarse`: the two-level preconditioner's setup, for params.preconditioner TwoLevel.
SolveReport jacobi_bicgstab(const SparseMatrix& a, const Vector& b, Vector& x,
                            const SparseSolverParams& params,
                            const TwoLevelPreconditioner* coarse = nullptr);

}  // namespace freshflow::linalg
