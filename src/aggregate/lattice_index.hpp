#pragma once
// The candidate points of a fill region as cells of their square / cubic lattice of spacing l0
// (docs/architecture.md, "The particle lattice"): point i sits at x_0 + l0 k_i with integer k_i,
// and the index answers "which point, if any, sits at cell k" in O(1) from a dense table over the
// points' bounding box. A point off the lattice (by more than 1e-6 l0) or two points in one cell
// are a programming error of the caller (std::invalid_argument).

#include <cstddef>
#include <vector>

#include "core/vec.hpp"

namespace freshflow::aggregate {

template <int D>
class LatticeIndex {
 public:
  LatticeIndex(const std::vector<Vec<D>>& points, double spacing);

  /// The cell of point i.
  const IVec<D>& cell(std::size_t i) const { return cells_[i]; }
  /// The point at cell k, or -1 where no candidate point sits (also outside the bounding box).
  long find(const IVec<D>& k) const;
  /// The region's size along each axis: the bounding box of the points plus one spacing (each
  /// point fills the cell of side l0 about it).
  Vec<D> extent() const {
    return (hi_ - lo_).template cast<double>().array() * spacing_ + spacing_;
  }
  double spacing() const { return spacing_; }

 private:
  long slot_of(const IVec<D>& k) const;  ///< the table slot of cell k, -1 outside the box

  double spacing_;
  std::vector<IVec<D>> cells_;
  IVec<D> lo_, hi_;
  std::vector<long> table_;  ///< point index per cell of the bounding box, -1 where none
};

}  // namespace freshflow::aggregate
