#pragma once
// How the unknowns of the particles' linear systems are numbered: in the order in which the
// neighbour search reads the particles (by cell, the cells row by row). A row assembled from a
// neighbour list then has its columns in rising order, and the merge by column
// (linalg/row_entries.hpp) has only the entries of dummy walls and ghost stencils left to sort.
// Numbered by particle index instead, a row of the pipe had half of its entries out of order
// once the column had moved a few cells (docs/performance.md, "Unknowns in cell order").
//
// The numbering is renewed at every update, and a two-level coarse space kept over solves
// (`amg_setup_interval`, sparse_solver.hpp) is renumbered with it; a kept multigrid hierarchy
// cannot be, so with one the first numbering stays.

#include <cstddef>
#include <vector>

#include "core/neighbor_search.hpp"
#include "linalg/sparse_solver.hpp"

namespace freshflow {

class UnknownNumbering {
 public:
  std::vector<int> unknown_of;           ///< particle -> unknown, -1 for none
  std::vector<std::size_t> particle_of;  ///< unknown -> particle

  /// Numbers the particles i < `particles` with has_row(i) in `search`'s cell order, and tells
  /// `solver` how its rows moved. Returns whether it renumbered.
  template <int D, class HasRow>
  bool update(const NeighborSearch<D>& search, std::size_t particles, HasRow&& has_row,
              const linalg::SparseSolverParams& params, linalg::SparseSolver& solver) {
    const bool same_rows =
        unknown_of.size() == particles && rows(particles, has_row) == particle_of.size();
    const bool kept_hierarchy =
        params.preconditioner == linalg::Preconditioner::Amg && params.amg_setup_interval > 1;
    if (same_rows && kept_hierarchy) return false;
    previous_.swap(unknown_of);
    unknown_of.assign(particles, -1);
    particle_of.clear();
    const auto& order = search.particles_in_cell_order();
    const bool searched = order.size() == particles;  // else (no search yet) by index
    for (std::size_t s = 0; s < particles; ++s) {
      const std::size_t i = searched ? static_cast<std::size_t>(order[s]) : s;
      if (!has_row(i)) continue;
      unknown_of[i] = static_cast<int>(particle_of.size());
      particle_of.push_back(i);
    }
    if (!same_rows) {  // other rows: nothing kept can follow them
      solver.forget_kept_setups();
      return true;
    }
    old_row_of_new_.resize(particle_of.size());
    for (std::size_t k = 0; k < particle_of.size(); ++k) {
      const int old = previous_[particle_of[k]];
      if (old < 0) {  // as many rows, but not the same particles'
        solver.forget_kept_setups();
        return true;
      }
      old_row_of_new_[k] = static_cast<std::size_t>(old);
    }
    solver.renumber_rows(old_row_of_new_);
    return true;
  }
  std::size_t size() const { return particle_of.size(); }
  bool is_unknown(std::size_t j) const { return unknown_of[j] >= 0; }

 private:
  template <class HasRow>
  static std::size_t rows(std::size_t particles, HasRow& has_row) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < particles; ++i) count += has_row(i) ? 1 : 0;
    return count;
  }
  std::vector<int> previous_;  // the last numbering's unknown_of
  std::vector<std::size_t> old_row_of_new_;
};

}  // namespace freshflow
