#pragma once
// Cell-linked neighbour search, shared by I-MPS and WCSPH.
//
// The domain box is fixed when the case is built; cells are half a search radius wide, so the
// neighbours of a particle lie in the 5^d cells around its own: (5/2)^d radii^d of candidates
// instead of the 3^d of radius-wide cells (in 2D 105 instead of 151 for 53 neighbours at the
// 4.1 l0 Laplacian). The list is compressed
// (CSR in blocks of 256 particles): the neighbours of i are a contiguous run, in cell order,
// independent of the thread count. Particles that need no neighbours (dummy walls) get empty lists.
//
// A second, nearer radius (the MPS kernel's re = 2.1 l0 beside the Laplacian's 4.1 l0) gets its
// own list, filtered from the first in the same pass and in the same order: the operators of
// that kernel (number density, gradients) then visit their 13 neighbours in 2D (33 in 3D)
// instead of the 53 (290) of the wide list, and add up the same terms in the same order.

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/vec.hpp"

namespace freshflow {

template <int D>
struct Box {
  Vec<D> lo;
  Vec<D> hi;
  bool contains(const Vec<D>& x) const {
    return (x.array() >= lo.array()).all() && (x.array() < hi.array()).all();
  }
};

/// An allocator whose resize() leaves new ints uninitialised: a list is grown by all of a
/// particle's candidates, written, and cut back to its neighbours (neighbor_search.cpp), and
/// zeroing the candidates first cost more than writing them (about 1100 a particle in 3D).
template <class T>
struct UninitialisedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <class U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;  // default-initialised: no write
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// A neighbour list's storage.
using IndexList = std::vector<std::int32_t, UninitialisedAllocator<std::int32_t>>;

template <int D>
class NeighborSearch {
 public:
  NeighborSearch() = default;
  /// near_radius (< radius; 0 for none) gives near_neighbors() its own list.
  NeighborSearch(const Box<D>& domain, double radius, double near_radius = 0.0);

  /// Rebuilds the lists for the given positions; needs_neighbors[i] == 0 leaves i's list empty.
  /// Returns the index of a particle outside the domain, if one is (and then builds nothing).
  std::optional<std::size_t> build(const std::vector<Vec<D>>& positions,
                                   const std::vector<std::uint8_t>& needs_neighbors);

  double radius() const { return radius_; }
  const Box<D>& domain() const { return domain_; }

  /// The neighbours of i (j != i, |x_j - x_i| < radius).
  struct Range {
    const std::int32_t* first;
    const std::int32_t* last;
    const std::int32_t* begin() const { return first; }
    const std::int32_t* end() const { return last; }
    std::size_t size() const { return static_cast<std::size_t>(last - first); }
  };
  Range neighbors(std::size_t i) const { return wide_.range(i); }
  /// The neighbours of i within near_radius(), in the order of neighbors(i); all of neighbors(i)
  /// when the search has no near radius.
  Range near_neighbors(std::size_t i) const {
    if (near_radius_ <= 0.0) return neighbors(i);
    return near_.range(i);
  }
  double near_radius() const { return near_radius_ > 0.0 ? near_radius_ : radius_; }
  std::size_t pair_count() const { return wide_.size(); }
  /// The particles in the order the lists read them (by cell, the cells row by row): a list's
  /// entries appear in this order, so unknowns numbered in it give rows with rising columns.
  const std::vector<std::int32_t>& particles_in_cell_order() const { return cell_particles_; }

  /// The cell of a position, as one linear index; used to sort particles for memory locality.
  std::size_t cell_of(const Vec<D>& x) const;
  /// The order particles are sorted in once, for memory locality: blocks one radius wide.
  std::size_t sort_key(const Vec<D>& x) const;

 private:
  /// A compressed list kept as it is filled, block by block of particles: each block's
  /// neighbours in one array of its own, in particle order, with each particle's first entry
  /// there (the same lists for any thread count, and no second copy to join them).
  struct BlockedList {
    static constexpr std::size_t kBlockSize = 256;
    std::vector<std::uint32_t> start;  // a particle's first entry in its block
    std::vector<IndexList> blocks;     // kept for their capacity
    Range range(std::size_t i) const {
      const auto& block = blocks[i / kBlockSize];
      const std::size_t end =
          (i + 1) % kBlockSize == 0 || i + 1 == start.size() ? block.size() : start[i + 1];
      return {block.data() + start[i], block.data() + end};
    }
    std::size_t size() const;
  };
  void collect(const std::vector<Vec<D>>& positions, std::size_t i, IndexList& wide,
               IndexList* near) const;
  void cut_row(const Vec<D>& x, const IVec<D>& k, int& from, int& to) const;
  void sort_into_cells(const std::vector<Vec<D>>& positions);

  static constexpr int kCellsPerRadius = 2;
  Box<D> domain_{};
  double radius_ = 0.0;
  double near_radius_ = 0.0;
  double cell_size_ = 0.0;  // radius / 2
  IVec<D> cells_ = IVec<D>::Zero();
  std::vector<std::int32_t> cell_start_;      // CSR over cells of the sorted particles
  std::vector<std::int32_t> cell_particles_;  // particle indices sorted by cell
  std::vector<Vec<D>> sorted_position_;       // their positions in that order
  BlockedList wide_, near_;
};

/// The order that sorts particles by cell (stable, so ties keep their order).
template <int D>
std::vector<std::size_t> cell_order(const NeighborSearch<D>& search,
                                    const std::vector<Vec<D>>& positions);

}  // namespace freshflow
