#pragma once
// A regular lattice of particles with neighbour lists, for the operator tests.

#include <cstdint>
#include <vector>

#include "core/neighbor_search.hpp"

namespace freshflow::testing {

constexpr double kSpacing = 0.01;

/// A cubic lattice of (2 half + 1)^D points centred on the origin, with neighbour lists.
template <int D>
struct Lattice {
  std::vector<Vec<D>> x;
  NeighborSearch<D> search;
  std::size_t centre = 0;

  Lattice(int half, double radius) {
    IVec<D> k = IVec<D>::Constant(-half);
    while (true) {
      if (k.isZero()) centre = x.size();
      x.push_back(k.template cast<double>() * kSpacing + Vec<D>::Constant(0.3));
      int a = 0;
      while (a < D && ++k[a] > half) k[a++] = -half;
      if (a == D) break;
    }
    Box<D> box{Vec<D>::Constant(0.3 - (half + 1) * kSpacing),
               Vec<D>::Constant(0.3 + (half + 1) * kSpacing)};
    search = NeighborSearch<D>(box, radius);
    search.build(x, std::vector<std::uint8_t>(x.size(), 1));
  }
};

}  // namespace freshflow::testing
