#pragma once
// One row of a sparse matrix under assembly: (column, value) pairs gathered in any order,
// possibly with repeats (dummy walls sharing a pressure source, implicit ghosts' stencils).

#include <algorithm>
#include <cstddef>
#include <utility>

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

}  // namespace freshflow::linalg
