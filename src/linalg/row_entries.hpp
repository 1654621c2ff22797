#pragma once
// Assembling a sparse matrix row by row: a row's (column, value) pairs are gathered in any
// order, possibly with repeats (dummy walls sharing a pressure source, implicit ghosts'
// stencils), merged by column, and written straight into the CSR matrix's own arrays.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/parallel.hpp"
#include "linalg/sparse_solver.hpp"

namespace freshflow::linalg {

/// Sorts the `count` entries at `first` by column and adds up repeated columns in place;
/// returns how many entries remain. A row comes sorted (its unknowns numbered in the order the
/// neighbour lists read them, solvers/unknown_numbering.hpp), but for a few entries (a dummy
/// wall's pressure source, a ghost's stencil): a row that rises is left as it is; otherwise one
/// pass keeps the entries that continue the sorted run, the others alone are sorted and merged
/// back, n + k log k for k such entries.
inline std::size_t merge_row_entries(std::pair<int, double>* first, std::size_t count) {
  const auto by_column = [](const auto& l, const auto& r) { return l.first < r.first; };
  std::size_t rising = 1;  // most rows (unknowns in cell order) rise already, without repeats
  while (rising < count && first[rising - 1].first < first[rising].first) ++rising;
  if (rising >= count) return count;
  thread_local std::vector<std::pair<int, double>> outliers;
  outliers.clear();
  std::size_t kept = rising;
  for (std::size_t e = rising; e < count; ++e) {
    if (kept == 0 || first[e].first >= first[kept - 1].first)
      first[kept++] = first[e];
    else
      outliers.push_back(first[e]);
  }
  if (!outliers.empty()) {  // merged from the back: the write never overtakes the kept run
    std::sort(outliers.begin(), outliers.end(), by_column);
    std::size_t a = kept, b = outliers.size(), out = count;
    while (b > 0) {
      if (a > 0 && first[a - 1].first > outliers[b - 1].first)
        first[--out] = first[--a];
      else
        first[--out] = outliers[--b];
    }
  }
  std::size_t merged = 0;
  for (std::size_t e = 0; e < count; ++e) {
    if (merged > 0 && first[merged - 1].first == first[e].first)
      first[merged - 1].second += first[e].second;
    else
      first[merged++] = first[e];
  }
  return merged;
}

using RowEntries = std::vector<std::pair<int, double>>;

/// Assembles a square CSR `matrix` of items * width rows in its own arrays: item k owns rows
/// k width .. k width + width - 1, each with at most bound(k) entries, which fill(k, rows)
/// appends to `rows` (a span of `width` emptied scratch rows of the calling thread) in any
/// order, repeats allowed. Each row is merged by column and written at its slot, and the rows
/// are then moved together: the matrix is never held twice, nor kept as (column, value) pairs
/// (16 bytes an entry beside the matrix's 12; docs/performance.md). Items are filled in
/// parallel. A row longer than its bound is a bug of the caller's bound: std::logic_error.
template <class Bound, class Fill>
void assemble_rows(std::size_t items, std::size_t width, Bound bound, Fill fill,
                   SparseMatrix& matrix) {
  const std::size_t rows = items * width;
  std::vector<std::int64_t> slot(rows + 1, 0);
  for (std::size_t k = 0; k < items; ++k) {
    const auto b = static_cast<std::int64_t>(bound(k));
    for (std::size_t c = 0; c < width; ++c) slot[k * width + c + 1] = slot[k * width + c] + b;
  }
  std::vector<int> size(rows, 0);
  matrix.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(rows));
  matrix.resizeNonZeros(static_cast<Eigen::Index>(slot[rows]));
  int* inner = matrix.innerIndexPtr();
  double* value = matrix.valuePtr();
  std::atomic<bool> overflow{false};  // thrown after the parallel loop, not from inside it
  for_each_index(items, [&](std::size_t k) {
    thread_local std::vector<RowEntries> scratch;
    scratch.resize(width);
    for (auto& row : scratch) row.clear();
    fill(k, std::span<RowEntries>(scratch.data(), width));
    for (std::size_t c = 0; c < width; ++c) {
      auto& row = scratch[c];
      const std::size_t r = k * width + c;
      if (static_cast<std::int64_t>(row.size()) > slot[r + 1] - slot[r]) {
        overflow = true;
        return;
      }
      const std::size_t merged = merge_row_entries(row.data(), row.size());
      for (std::size_t e = 0; e < merged; ++e) {
        inner[slot[r] + static_cast<std::int64_t>(e)] = row[e].first;
        value[slot[r] + static_cast<std::int64_t>(e)] = row[e].second;
      }
      size[r] = static_cast<int>(merged);
    }
  });
  if (overflow) throw std::logic_error("assemble_rows: a row has more entries than its bound");
  int* outer = matrix.outerIndexPtr();
  outer[0] = 0;
  for (std::size_t r = 0; r < rows; ++r) {  // left to right: a row never moves right
    std::copy_n(inner + slot[r], size[r], inner + outer[r]);
    std::copy_n(value + slot[r], size[r], value + outer[r]);
    outer[r + 1] = outer[r] + size[r];
  }
  matrix.resizeNonZeros(outer[rows]);
}

}  // namespace freshflow::linalg
