#pragma once
// One row of a sparse matrix under assembly: (column, value) pairs gathered in any order,
// possibly with repeats (dummy walls sharing a pressure source, implicit ghosts' stencils).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/parallel.hpp"
#include "linalg/sparse_solver.hpp"

namespace freshflow::linalg {

/// Sorts the `count` entries at `first` by column and adds up repeated columns in place;
/// returns how many entries remain.
inline std::size_t merge_row_entries(std::pair<int, double>* first, std::size_t count) {
  std::sort(first, first + count, [](const auto& l, const auto& r) { return l.first < r.first; });
  std::size_t merged = 0;
  for (std::size_t e = 0; e < count; ++e) {
    if (merged > 0 && first[merged - 1].first == first[e].first)
      first[merged - 1].second += first[e].second;
    else
      first[merged++] = first[e];
  }
  return merged;
}

/// Packs `rows` rows of sorted, merged (column, value) entries into `matrix` (square, CSR):
/// row(k) gives row k as a std::span<const std::pair<int, double>>. The rows are copied in
/// parallel.
template <class Row>
void pack_rows(std::size_t rows, Row row, SparseMatrix& matrix) {
  std::vector<int> outer(rows + 1, 0);
  for (std::size_t k = 0; k < rows; ++k) outer[k + 1] = outer[k] + static_cast<int>(row(k).size());
  matrix.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(rows));
  matrix.resizeNonZeros(outer[rows]);
  std::copy(outer.begin(), outer.end(), matrix.outerIndexPtr());
  for_each_index(rows, [&](std::size_t k) {
    const std::span<const std::pair<int, double>> entries = row(k);
    for (std::size_t e = 0; e < entries.size(); ++e) {
      matrix.innerIndexPtr()[outer[k] + static_cast<int>(e)] = entries[e].first;
      matrix.valuePtr()[outer[k] + static_cast<int>(e)] = entries[e].second;
    }
  });
}

/// Assembles a square CSR `matrix` of `rows` rows in its own arrays: row k has at most
/// bound(k) entries, which fill(k, entries) appends to `entries` (an emptied scratch vector of
/// the calling thread) in any order, repeats allowed; they are merged by column and written at
/// the row's slot, and the rows are then moved together. The matrix is never held twice, nor as
/// (column, value) pairs: on the 3D column that scratch was 16 bytes an entry beside the
/// matrix's 12 (docs/performance.md). Rows are filled in parallel.
template <class Bound, class Fill>
void assemble_rows(std::size_t rows, Bound bound, Fill fill, SparseMatrix& matrix) {
  std::vector<std::int64_t> slot(rows + 1, 0);
  for (std::size_t k = 0; k < rows; ++k)
    slot[k + 1] = slot[k] + static_cast<std::int64_t>(bound(k));
  std::vector<int> size(rows, 0);
  matrix.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(rows));
  matrix.resizeNonZeros(static_cast<Eigen::Index>(slot[rows]));
  int* inner = matrix.innerIndexPtr();
  double* value = matrix.valuePtr();
  for_each_index(rows, [&](std::size_t k) {
    thread_local std::vector<std::pair<int, double>> entries;
    entries.clear();
    fill(k, entries);
    const std::size_t merged = merge_row_entries(entries.data(), entries.size());
    for (std::size_t e = 0; e < merged; ++e) {
      inner[slot[k] + static_cast<std::int64_t>(e)] = entries[e].first;
      value[slot[k] + static_cast<std::int64_t>(e)] = entries[e].second;
    }
    size[k] = static_cast<int>(merged);
  });
  int* outer = matrix.outerIndexPtr();
  outer[0] = 0;
  for (std::size_t k = 0; k < rows; ++k) {  // left to right: a row never moves right
    std::copy_n(inner + slot[k], size[k], inner + outer[k]);
    std::copy_n(value + slot[k], size[k], value + outer[k]);
    outer[k + 1] = outer[k] + size[k];
  }
  matrix.resizeNonZeros(outer[rows]);
}

}  // namespace freshflow::linalg
