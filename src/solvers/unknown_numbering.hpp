#pragma once
// How the unknowns of the particles' linear systems are numbered: in the order in which the
// neighbour search reads the particles (by cell, the cells row by row). A row assembled from a
// neighbour list then has its columns in rising order, and the merge by column
// (linalg/row_entries.hpp) has only the entries of dummy walls and ghost stencils left to sort.
// Numbered by particle index instead, a row of the pipe had half of its entries out of order
// once the column had moved a few cells (docs/performance.md, "Unknowns in cell order").
//
// A preconditioner kept over solves (`amg_setup_interval`, sparse_solver.hpp) is built on the
// numbering of its setup, so the numbering is kept as long as such a setup could be: it is
// renewed every `amg_setup_interval` updates, and the solver is then told to set up afresh.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/neighbor_search.hpp"
#include "linalg/sparse_solver.hpp"

namespace freshflow {

class UnknownNumbering {
 public:
  std::vector<int> unknown_of;           ///< particle -> unknown, -1 for none
  std::vector<std::size_t> particle_of;  ///< unknown -> particle

  /// Numbers the particles i with has_row(i), of `particles`, in `search`'s cell order when
  /// due: on the first update, when the particles or the rows are not those numbered, and after
  /// `params.amg_setup_interval` updates where `params` keeps a setup (every update otherwise),
  /// then forgetting `solver`'s kept setup. Returns whether it renumbered.
  template <int D, class HasRow>
  bool update(const NeighborSearch<D>& search, std::size_t particles, HasRow&& has_row,
              const linalg::SparseSolverParams& params, linalg::SparseSolver& solver) {
    const bool keeps = params.preconditioner == linalg::Preconditioner::Amg ||
                       params.preconditioner == linalg::Preconditioner::TwoLevel;
    const int interval = keeps ? std::max(1, params.amg_setup_interval) : 1;
    if (age_ > 0 && age_ < interval && unknown_of.size() == particles &&
        rows(particles, has_row) == particle_of.size()) {
      ++age_;
      return false;
    }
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
    age_ = 1;
    if (keeps) solver.forget_kept_setups();
    return true;
  }
  std::size_t size() const { return particle_of.size(); }
  bool is_unknown(std::size_t j) const { return unknown_of[j] >= 0; }
  /// The next update renumbers (a resumed run's solver starts without a kept setup).
  void forget() { age_ = 0; }

 private:
  template <class HasRow>
  static std::size_t rows(std::size_t particles, HasRow& has_row) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < particles; ++i) count += has_row(i) ? 1 : 0;
    return count;
  }
  int age_ = 0;  // updates served by the current numbering
};

}  // namespace freshflow
