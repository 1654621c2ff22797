#include "core/neighbor_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "core/parallel.hpp"

namespace freshflow {

template <int D>
NeighborSearch<D>::NeighborSearch(const Box<D>& domain, double radius, double near_radius)
    : domain_(domain),
      radius_(radius),
      near_radius_(near_radius < radius ? near_radius : 0.0),
      cell_size_(radius / kCellsPerRadius) {
  for (int a = 0; a < D; ++a)
    cells_[a] =
        std::max(1, static_cast<int>(std::ceil((domain.hi[a] - domain.lo[a]) / cell_size_)));
}

template <int D>
std::size_t NeighborSearch<D>::cell_of(const Vec<D>& x) const {
  std::size_t linear = 0;
  for (int a = D - 1; a >= 0; --a) {
    int c = static_cast<int>(std::floor((x[a] - domain_.lo[a]) / cell_size_));
    c = std::clamp(c, 0, cells_[a] - 1);
    linear = linear * static_cast<std::size_t>(cells_[a]) + static_cast<std::size_t>(c);
  }
  return linear;
}

template <int D>
std::size_t NeighborSearch<D>::sort_key(const Vec<D>& x) const {
  std::size_t linear = 0;
  for (int a = D - 1; a >= 0; --a) {
    const int cells = (cells_[a] + kCellsPerRadius - 1) / kCellsPerRadius;
    int c = static_cast<int>(std::floor((x[a] - domain_.lo[a]) / radius_));
    c = std::clamp(c, 0, cells - 1);
    linear = linear * static_cast<std::size_t>(cells) + static_cast<std::size_t>(c);
  }
  return linear;
}

/// Cuts the row of cells k (cells from..to along x) to those the sphere of the radius around
/// x reaches: none when the row's nearest point is farther than the radius, else the cells
/// within the sphere's half-chord at that distance. Every bound is widened by a relative 1e-9,
/// so no neighbour is dropped: the lists are those of the whole rows. Used in 3D, where it
/// takes the search from 29.6 to 25.8 ms a step on the column of 1e4 (one thread); in 2D the
/// cut cost more than the candidates it saved (docs/performance.md).
template <int D>
void NeighborSearch<D>::cut_row(const Vec<D>& x, const IVec<D>& k, int& from, int& to) const {
  const double slack = 1e-9 * cell_size_;
  const double reach2 = radius_ * radius_ * (1.0 + 1e-9);
  double across2 = 0.0;  // squared distance from x to the row, across its direction
  for (int a = 1; a < D; ++a) {
    const double low = domain_.lo[a] + k[a] * cell_size_ - slack;
    const double high = domain_.lo[a] + (k[a] + 1) * cell_size_ + slack;
    const double gap = std::max({0.0, low - x[a], x[a] - high});
    across2 += gap * gap;
  }
  if (across2 >= reach2) {
    to = from - 1;
    return;
  }
  const double half_chord = std::sqrt(reach2 - across2) + slack;
  from = std::max(from,
                  static_cast<int>(std::floor((x[0] - half_chord - domain_.lo[0]) / cell_size_)));
  to = std::min(to, static_cast<int>(std::floor((x[0] + half_chord - domain_.lo[0]) / cell_size_)));
}

/// Appends to `wide` the particles within the radius of x_i (i itself left out), in cell order,
/// and to `near` (when given) those within the near radius, in the same order. The cells
/// lo[0]..hi[0] of one row are consecutive, and so are their particles in the sorted arrays:
/// each row of cells is one contiguous run of candidates. In 2D every candidate is written and
/// the end of a list moves on only for a neighbour, so the test is arithmetic, not a branch
/// (half of the 105 candidates are neighbours, in short runs: a branch on it is mispredicted
/// often; 0.39 -> 0.18 ms a step for the 2D L-flow). In 3D, where a quarter of the candidates
/// are neighbours in long runs, the branch is predicted and cheaper than the stores.
template <int D>
void NeighborSearch<D>::collect(const std::vector<Vec<D>>& positions, std::size_t i,
                                IndexList& wide, IndexList* near) const {
  const Vec<D>& xi = positions[i];
  IVec<D> c;
  for (int a = 0; a < D; ++a)
    c[a] = std::clamp(static_cast<int>(std::floor((xi[a] - domain_.lo[a]) / cell_size_)), 0,
                      cells_[a] - 1);
  IVec<D> lo, hi;
  for (int a = 0; a < D; ++a) {
    lo[a] = std::max(c[a] - kCellsPerRadius, 0);
    hi[a] = std::min(c[a] + kCellsPerRadius, cells_[a] - 1);
  }
  constexpr int kRows =
      D == 2 ? 2 * kCellsPerRadius + 1 : (2 * kCellsPerRadius + 1) * (2 * kCellsPerRadius + 1);
  std::array<std::int32_t, kRows> first{}, last{};
  int rows = 0;
  std::size_t candidates = 0;
  IVec<D> k = lo;
  while (true) {
    int from = lo[0], to = hi[0];
    if constexpr (D == 3) cut_row(xi, k, from, to);
    if (from <= to) {
      std::size_t row = 0;
      for (int a = D - 1; a >= 1; --a)
        row = row * static_cast<std::size_t>(cells_[a]) + static_cast<std::size_t>(k[a]);
      row *= static_cast<std::size_t>(cells_[0]);
      first[rows] = cell_start_[row + static_cast<std::size_t>(from)];
      last[rows] = cell_start_[row + static_cast<std::size_t>(to) + 1];
      candidates += static_cast<std::size_t>(last[rows] - first[rows]);
      ++rows;
    }
    int a = 1;
    while (a < D && ++k[a] > hi[a]) {
      k[a] = lo[a];
      ++a;
    }
    if (a == D) break;
  }
  const std::size_t wide_base = wide.size();
  wide.resize(wide_base + candidates);
  std::int32_t* w = wide.data() + wide_base;
  std::int32_t* m = nullptr;
  std::size_t near_base = 0;
  if (near) {
    near_base = near->size();
    near->resize(near_base + candidates);
    m = near->data() + near_base;
  }
  const double r2 = radius_ * radius_;
  const double near2 = near_radius_ * near_radius_;
  const auto self = static_cast<std::int32_t>(i);
  for (int r = 0; r < rows; ++r)
    for (auto s = first[r]; s < last[r]; ++s) {
      const double d2 = (sorted_position_[static_cast<std::size_t>(s)] - xi).squaredNorm();
      const std::int32_t j = cell_particles_[static_cast<std::size_t>(s)];
      if constexpr (D == 2) {
        *w = j;
        w += (d2 < r2) & (j != self);
        if (m) {
          *m = j;
          m += (d2 < near2) & (j != self);
        }
      } else {
        if (d2 < r2 && j != self) {
          *w++ = j;
          if (m && d2 < near2) *m++ = j;
        }
      }
    }
  wide.resize(static_cast<std::size_t>(w - wide.data()));
  if (near) near->resize(static_cast<std::size_t>(m - near->data()));
}

template <int D>
std::size_t NeighborSearch<D>::BlockedList::size() const {
  std::size_t total = 0;
  for (const auto& b : blocks) total += b.size();
  return total;
}

/// Counting sort of the particles by cell.
template <int D>
void NeighborSearch<D>::sort_into_cells(const std::vector<Vec<D>>& positions) {
  const std::size_t n = positions.size();
  const std::size_t cell_count = static_cast<std::size_t>(cells_.prod());
  std::vector<std::size_t> cell(n);
  for_each_index(n, [&](std::size_t i) { cell[i] = cell_of(positions[i]); });
  cell_start_.assign(cell_count + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell[i] + 1];
  std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  cell_particles_.resize(n);
  std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    cell_particles_[fill[cell[i]]++] = static_cast<std::int32_t>(i);
  sorted_position_.resize(n);
  for_each_index(n, [&](std::size_t s) {
    sorted_position_[s] = positions[static_cast<std::size_t>(cell_particles_[s])];
  });
}

template <int D>
std::optional<std::size_t> NeighborSearch<D>::build(
    const std::vector<Vec<D>>& positions, const std::vector<std::uint8_t>& needs_neighbors) {
  const std::size_t n = positions.size();
  for (std::size_t i = 0; i < n; ++i)
    if (!domain_.contains(positions[i]) || !positions[i].allFinite()) return i;

  // One pass over fixed blocks of particles, each block into its own lists, then the blocks
  // are joined in order: each distance is computed once, and the lists do not depend on the
  // thread count.
  sort_into_cells(positions);
  constexpr std::size_t block_size = BlockedList::kBlockSize;
  const std::size_t blocks = (n + block_size - 1) / block_size;
  const bool near = near_radius_ > 0.0;
  for (auto* list : {&wide_, &near_}) {
    list->start.assign(n, 0);
    list->blocks.resize(near || list == &wide_ ? blocks : 0);
  }
  for_each_index(blocks, [&](std::size_t b) {
    auto& wide = wide_.blocks[b];
    wide.clear();
    if (near) near_.blocks[b].clear();
    for (std::size_t i = b * block_size; i < std::min(n, (b + 1) * block_size); ++i) {
      wide_.start[i] = static_cast<std::uint32_t>(wide.size());
      if (near) near_.start[i] = static_cast<std::uint32_t>(near_.blocks[b].size());
      if (!needs_neighbors[i]) continue;
      collect(positions, i, wide, near ? &near_.blocks[b] : nullptr);
    }
  });
  return std::nullopt;
}

template <int D>
std::vector<std::size_t> cell_order(const NeighborSearch<D>& search,
                                    const std::vector<Vec<D>>& positions) {
  std::vector<std::size_t> order(positions.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return search.sort_key(positions[a]) < search.sort_key(positions[b]);
  });
  return order;
}

template class NeighborSearch<2>;
template class NeighborSearch<3>;
template std::vector<std::size_t> cell_order(const NeighborSearch<2>&, const std::vector<Vec<2>>&);
template std::vector<std::size_t> cell_order(const NeighborSearch<3>&, const std::vector<Vec<3>>&);

}  // namespace freshflow
