#pragma once
// What the implicit viscous steps of both methods share (I-MPS's Laplacian form (3.8) and its
// projected form, WCSPH's implicit (3.6)): the fluid particles' velocities are the unknowns,
// each fluid particle i gives the row(s)
//
//   (c_i + sum_j a_ij) u_i - sum_{j fluid} a_ij u_j = c_i u*_i + sum_{j wall} a_ij u_j,
//
// a_ij >= 0 the pair's coupling (a scalar, or a d x d block in the projected form) and c_i the
// row's scale (1, or m_i where WCSPH multiplies by the mass to make the matrix symmetric);
// walls are known and go to the right side. The rows are built in parallel, each one's
// (column, value) entries merged by column, and packed into one CSR matrix.

#include <Eigen/Dense>
#include <span>
#include <utility>
#include <vector>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "linalg/row_entries.hpp"
#include "linalg/stacked_solver.hpp"
#include "solvers/unknown_numbering.hpp"

namespace freshflow {

/// Numbers the fluid particles, the viscous steps' unknowns, in `search`'s cell order
/// (unknown_numbering.hpp).
template <int D>
void number_fluid_unknowns(UnknownNumbering& unknowns, const Particles<D>& particles,
                           const NeighborSearch<D>& search,
                           const linalg::SparseSolverParams& params, linalg::SparseSolver& solver) {
  unknowns.update(
      search, particles.size(),
      [&](std::size_t i) { return particles.type[i] == ParticleType::Fluid; }, params, solver);
}

using linalg::RowEntries;

/// Multiplies a row's assembled entries by c (viscous_pair.hpp's row scale).
inline void scale_entries(RowEntries& entries, double c) {
  for (auto& entry : entries) entry.second *= c;
}

/// One scalar row under assembly: c_i + sum_j a_ij on the diagonal, -a_ij on a fluid
/// neighbour's column, a_ij u_j of a known neighbour on the right side.
template <int D>
struct ScalarViscousRow {
  RowEntries& entries;
  double diagonal;  ///< c_i, then the couplings added
  Vec<D> known;     ///< c_i u*_i, then the known neighbours added

  void couple_unknown(int unknown, double a) {
    diagonal += a;
    entries.emplace_back(unknown, -a);
  }
  void couple_known(const Vec<D>& velocity, double a) {
    diagonal += a;
    known += a * velocity;
  }
  /// Multiplies the whole row, both sides, by c (viscous_pair.hpp's row scale).
  void scale(double c) {
    if (c == 1.0) return;
    scale_entries(entries, c);
    diagonal *= c;
    known *= c;
  }
  /// Puts the diagonal in column `unknown` (the row's own) and the right side in rhs row k.
  void finish(int unknown, linalg::ColumnBlock& rhs) const {
    entries.emplace_back(unknown, diagonal);
    rhs.row(static_cast<Eigen::Index>(unknown)) = known.transpose();
  }
};

/// Solves the d components side by side on the one matrix (linalg/stacked_solver.hpp) with
/// `solver` (which may keep a two-level setup), from the fluid velocities as first guess, and
/// writes the solution back into `velocity` when it converged.
template <int D>
linalg::SolveReport solve_viscous_components(const linalg::SparseMatrix& matrix,
                                             const linalg::ColumnBlock& rhs,
                                             linalg::ColumnBlock& solution,
                                             const UnknownNumbering& unknowns,
                                             const linalg::SparseSolverParams& params,
                                             linalg::SparseSolver& solver,
                                             std::vector<Vec<D>>& velocity) {
  const std::size_t rows = unknowns.size();
  solution.resize(static_cast<Eigen::Index>(rows), D);
  for (std::size_t k = 0; k < rows; ++k)
    solution.row(static_cast<Eigen::Index>(k)) = velocity[unknowns.particle_of[k]].transpose();
  const auto report = solver.solve_stacked(matrix, rhs, solution, params);
  if (!report.converged) return report;
  for_each_index(rows, [&](std::size_t k) {
    velocity[unknowns.particle_of[k]] = solution.row(static_cast<Eigen::Index>(k)).transpose();
  });
  return report;
}

}  // namespace freshflow
