#pragma once
// One row of a sparse matrix under assembly: (column, value) pairs gathered in any order,
// possibly with repeats (dummy walls sharing a pressure source, implicit ghosts' stencils).

#include <algorithm>
#include <cstddef>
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

}  // namespace freshflow::linalg
