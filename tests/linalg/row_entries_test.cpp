// In-place assembly of a CSR matrix (linalg/row_entries.hpp): rows given in any order with
// repeated columns come out sorted and merged, items of several rows each land in their rows,
// the result is the same on 1 and 2 threads, and a row longer than its bound is refused.

#include "linalg/row_entries.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "core/parallel.hpp"

namespace freshflow::linalg {
namespace {

/// Item k has `width` rows; row c of item k couples to columns (k + 1) mod n, k, (k + 2) mod n
/// and again (k + 1) mod n (a repeat), with values that name the row and the column.
SparseMatrix assemble(std::size_t items, std::size_t width) {
  const std::size_t n = items * width;
  SparseMatrix m;
  assemble_rows(
      items, width, [](std::size_t) { return 4; },
      [&](std::size_t k, std::span<RowEntries> rows) {
        for (std::size_t c = 0; c < width; ++c) {
          const auto r = static_cast<int>(k * width + c);
          const auto col = [&](std::size_t d) { return static_cast<int>((r + d) % n); };
          rows[c].emplace_back(col(1), 1.0 + r);
          rows[c].emplace_back(col(0), 10.0 + r);
          rows[c].emplace_back(col(2), 100.0 + r);
          rows[c].emplace_back(col(1), 1000.0);
        }
      },
      m);
  return m;
}

TEST(AssembleRows, MergesRepeatsSortsColumnsAndPlacesEachItemsRows) {
  for (int threads : {1, 2}) {
    set_thread_count(threads);
    const SparseMatrix m = assemble(700, 2);  // 1400 rows, more than one parallel chunk
    ASSERT_EQ(m.rows(), 1400);
    ASSERT_EQ(m.nonZeros(), 3 * 1400);  // the repeat merged
    for (int r = 0; r < 1400; ++r) {
      EXPECT_DOUBLE_EQ(m.coeff(r, r), 10.0 + r);
      EXPECT_DOUBLE_EQ(m.coeff(r, (r + 1) % 1400), 1001.0 + r);
      EXPECT_DOUBLE_EQ(m.coeff(r, (r + 2) % 1400), 100.0 + r);
      const int* inner = m.innerIndexPtr() + m.outerIndexPtr()[r];
      const int count = m.outerIndexPtr()[r + 1] - m.outerIndexPtr()[r];
      for (int e = 1; e < count; ++e) EXPECT_LT(inner[e - 1], inner[e]) << r;
    }
  }
  set_thread_count(1);
}

/// The merge keeps the sorted run and sorts only the entries that break it: a sorted row, a row
/// in reverse order (all but one break it) and a shuffled one, each column three times, all come
/// out sorted and summed.
TEST(MergeRowEntries, SortsAndSumsNearlySortedReversedAndShuffledRows) {
  for (const int kind : {0, 1, 2}) {
    std::vector<std::pair<int, double>> row;
    for (int c = 0; c < 300; ++c) row.emplace_back(c % 100, 1.0 + c);  // each column 3 times
    if (kind == 1) std::reverse(row.begin(), row.end());
    if (kind == 2)
      for (std::size_t e = 0; e < row.size(); ++e) std::swap(row[e], row[(e * 7919) % row.size()]);
    const std::size_t merged = merge_row_entries(row.data(), row.size());
    ASSERT_EQ(merged, 100u) << kind;
    for (int c = 0; c < 100; ++c) {
      EXPECT_EQ(row[static_cast<std::size_t>(c)].first, c) << kind;
      EXPECT_DOUBLE_EQ(row[static_cast<std::size_t>(c)].second, 3.0 + 3 * c + 300.0) << kind;
    }
  }
}

TEST(AssembleRows, ARowLongerThanItsBoundIsRefused) {
  set_thread_count(2);  // thrown after the parallel loop, so on two threads too
  SparseMatrix m;
  const auto too_long = [&] {
    assemble_rows(
        3, 1, [](std::size_t) { return 1; },
        [](std::size_t k, std::span<RowEntries> rows) {
          rows[0].emplace_back(static_cast<int>(k), 1.0);
          if (k == 2) rows[0].emplace_back(0, 1.0);
        },
        m);
  };
  EXPECT_THROW(too_long(), std::logic_error);
  set_thread_count(1);
}

}  // namespace
}  // namespace freshflow::linalg
