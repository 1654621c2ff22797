#pragma once
// A two-level preconditioner for the particle systems (the viscosity's I + dt L_mu, the pressure
// Poisson equation): Jacobi on the fine level plus an exact solve on a coarse space of
// aggregates, added (an additive two-level Schwarz method, Toselli & Widlund 2005, ch. 2):
//
//   M^-1 r = D^-1 r + P A_c^-1 P^T r,   A_c = P^T A P,
//
// P the piecewise-constant prolongation of the aggregates (P_iI = 1 when row i belongs to
// aggregate I). Jacobi alone removes the error of one particle against its neighbours in a few
// iterations; what it takes long over is the smooth error, the mode that changes across the
// whole domain (a plug of a yield-stress fluid moving as one body, the pressure's hydrostatic
// part), which the coarse space of a few particles an aggregate holds and solves at once.
//
// The aggregates come from the matrix alone (the greedy aggregation of Vanek, Mandel & Brezina
// 1996): a row's strong couplings are those with |a_ij| >= theta max_k |a_ik| (off-diagonal);
// a row whose strong neighbours are all free starts an aggregate with them, the rows left join
// the aggregate of their strongest neighbour. A row with no coupling at all (a free-surface row
// P = 0) joins none: Jacobi solves it exactly. With the Laplacian's weight re/r^3 and theta =
// 0.25 the strong neighbours of a uniform row are those within 1.6 spacings (the 8 nearest on a
// square lattice): about 9 particles an aggregate in 2D (850 aggregates for the 7900 rows of
// the 2 mm pipe's pressure), about 28 in 3D.
//
// The coarse solve is the Cholesky (LDL^T) factorization of A_c's symmetric part, exact for a
// symmetric A. For the mildly nonsymmetric pressure system (dummy walls merged into their
// sources: |A - A^T| / |A| about 1e-2) it takes the same iterations of BiCGSTAB as an LU of A_c
// (14.4 a step on the 2 mm pipe) at about a third of the setup. Up to kSupernodalRows coarse
// rows (every 2D case) it is Eigen's simplicial LDL^T; above, CHOLMOD's supernodal LL^T with
// its fill-reducing ordering (Chen, Davis, Hager & Rajamanickam 2008). A 3D coarse matrix fills
// in heavily, and factoring the fill in dense blocks halved the step of the 3D column of 1e6
// fluid particles (docs/performance.md, "The two-level preconditioner"); the simplicial
// factors remain where the supernodal ones fail.
//
// The setup (the aggregates, A_c and its factorization) may serve several solves
// (SparseSolver, sparse_solver.hpp): the particles move a fraction of a spacing a step, so an
// earlier step's coarse space stays a good one, while the Jacobi part and the Krylov solver
// always take the current matrix.

#include <Eigen/Sparse>
#include <memory>
#include <vector>

#include "linalg/sparse_solver.hpp"

namespace freshflow::linalg {

class TwoLevelPreconditioner {
 public:
  /// The strength threshold theta of the aggregation (above).
  static constexpr double kStrongCoupling = 0.25;
  /// Coarse rows above which the supernodal factorization is taken (above).
  static constexpr std::size_t kSupernodalRows = 2000;

  TwoLevelPreconditioner();
  ~TwoLevelPreconditioner();
  TwoLevelPreconditioner(TwoLevelPreconditioner&&) noexcept;
  TwoLevelPreconditioner& operator=(TwoLevelPreconditioner&&) noexcept;

  /// Aggregates A's rows, forms A_c and factors its symmetric part. Returns false when a
  /// diagonal entry is zero (no Jacobi) or the factorization fails.
  bool setup(const SparseMatrix& a);

  /// The coarse correction of `columns` interleaved columns of r (r[k columns + c]): e =
  /// A_c^-1 P^T r, written to `e` (coarse_rows() x columns), and the returned r . P e, the
  /// correction's share of r . M^-1 r. Read-only: two threads may use one preconditioner.
  double solve_coarse(const double* r, int columns, Eigen::MatrixXd& e) const;

  /// Row k's aggregate (the row of e to add to its correction), -1 for a row in none.
  int aggregate(std::size_t k) const { return aggregate_[k]; }
  std::size_t rows() const { return aggregate_.size(); }
  /// Follows a renumbering of the rows: new row k was row old_row_of_new[k]. Only the
  /// aggregates name rows (A_c and its factors are the aggregates'), so the setup stays exact.
  void renumber(const std::vector<std::size_t>& old_row_of_new);
  std::size_t coarse_rows() const { return coarse_rows_; }
  /// Whether the coarse matrix's factors are the supernodal ones (above).
  bool supernodal() const;

 private:
  void aggregate_rows(const SparseMatrix& a);
  Eigen::SparseMatrix<double> coarse_matrix(const SparseMatrix& a) const;

  std::vector<int> aggregate_;
  std::size_t coarse_rows_ = 0;
  struct CoarseFactor;  // simplicial or supernodal (two_level.cpp)
  std::unique_ptr<CoarseFactor> coarse_;
};

}  // namespace freshflow::linalg
