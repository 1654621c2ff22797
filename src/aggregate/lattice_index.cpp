// The candidate points of a fill region as lattice cells (lattice_index.hpp).

#include "aggregate/lattice_index.hpp"

#include <cmath>
#include <stdexcept>

namespace freshflow::aggregate {

template <int D>
LatticeIndex<D>::LatticeIndex(const std::vector<Vec<D>>& points, double spacing)
    : spacing_(spacing) {
  if (points.empty() || !(spacing > 0.0))
    throw std::invalid_argument("LatticeIndex: no points or a spacing that is not positive");
  const Vec<D> origin = points.front();
  cells_.reserve(points.size());
  for (const auto& p : points) {
    const Vec<D> k = (p - origin) / spacing;
    IVec<D> cell;
    for (int a = 0; a < D; ++a) {
      cell[a] = static_cast<int>(std::lround(k[a]));
      if (std::abs(k[a] - cell[a]) > 1e-6)
        throw std::invalid_argument("LatticeIndex: a point is off the lattice of the first");
    }
    cells_.push_back(cell);
  }
  lo_ = hi_ = cells_.front();
  for (const auto& c : cells_) {
    lo_ = lo_.cwiseMin(c);
    hi_ = hi_.cwiseMax(c);
  }
  std::size_t size = 1;
  for (int a = 0; a < D; ++a) size *= static_cast<std::size_t>(hi_[a] - lo_[a] + 1);
  table_.assign(size, -1);
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    long& slot = table_[static_cast<std::size_t>(slot_of(cells_[i]))];
    if (slot >= 0) throw std::invalid_argument("LatticeIndex: two points in one lattice cell");
    slot = static_cast<long>(i);
  }
}

template <int D>
long LatticeIndex<D>::slot_of(const IVec<D>& k) const {
  long flat = 0;
  for (int a = D - 1; a >= 0; --a) {
    if (k[a] < lo_[a] || k[a] > hi_[a]) return -1;
    flat = flat * (hi_[a] - lo_[a] + 1) + (k[a] - lo_[a]);
  }
  return flat;
}

template <int D>
long LatticeIndex<D>::find(const IVec<D>& k) const {
  const long slot = slot_of(k);
  return slot < 0 ? -1 : table_[static_cast<std::size_t>(slot)];
}

template class LatticeIndex<2>;
template class LatticeIndex<3>;

}  // namespace freshflow::aggregate
