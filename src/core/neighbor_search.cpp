#include "core/neighbor_search.hpp"

#include <algorithm>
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

template <int D>
template <class Visit>
void NeighborSearch<D>::visit_candidates(const std::vector<Vec<D>>& positions, std::size_t i,
                                         Visit&& visit) const {
  const Vec<D>& xi = positions[i];
  IVec<D> c;
  for (int a = 0; a < D; ++a)
    c[a] = std::clamp(static_cast<int>(std::floor((xi[a] - domain_.lo[a]) / cell_size_)), 0,
                      cells_[a] - 1);
  const double r2 = radius_ * radius_;
  IVec<D> lo, hi;
  for (int a = 0; a < D; ++a) {
    lo[a] = std::max(c[a] - kCellsPerRadius, 0);
    hi[a] = std::min(c[a] + kCellsPerRadius, cells_[a] - 1);
  }
  // The cells lo[0]..hi[0] of one row are consecutive, and so are their particles in the
  // sorted arrays: each row of cells is one contiguous run of candidates.
  IVec<D> k = lo;
  while (true) {
    std::size_t row = 0;
    for (int a = D - 1; a >= 1; --a)
      row = row * static_cast<std::size_t>(cells_[a]) + static_cast<std::size_t>(k[a]);
    row *= static_cast<std::size_t>(cells_[0]);
    const auto last = cell_start_[row + static_cast<std::size_t>(hi[0]) + 1];
    for (auto s = cell_start_[row + static_cast<std::size_t>(lo[0])]; s < last; ++s) {
      const double d2 = (sorted_position_[static_cast<std::size_t>(s)] - xi).squaredNorm();
      if (d2 < r2) {
        const auto j = static_cast<std::size_t>(cell_particles_[static_cast<std::size_t>(s)]);
        if (j != i) visit(j, d2);
      }
    }
    int a = 1;
    while (a < D && ++k[a] > hi[a]) {
      k[a] = lo[a];
      ++a;
    }
    if (a == D) break;
  }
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
  const double near2 = near_radius_ * near_radius_;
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
      visit_candidates(positions, i, [&](std::size_t j, double d2) {
        wide.push_back(static_cast<std::int32_t>(j));
        if (near && d2 < near2) near_.blocks[b].push_back(static_cast<std::int32_t>(j));
      });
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
