#pragma once
// Fill regions for the aggregate tests: the lattice centres (k + 1/2) l0 of a box [0, L]^D, as a
// geometry lays them out (docs/architecture.md, "The particle lattice").

#include <cmath>
#include <vector>

#include "core/vec.hpp"

namespace freshflow::aggregate::testing {

template <int D>
std::vector<Vec<D>> box_points(const Vec<D>& size, double spacing) {
  IVec<D> n;
  for (int a = 0; a < D; ++a) n[a] = static_cast<int>(std::lround(size[a] / spacing));
  std::vector<Vec<D>> points;
  IVec<D> k = IVec<D>::Zero();
  for (;;) {
    points.push_back((k.template cast<double>().array() + 0.5).matrix() * spacing);
    int a = 0;
    while (a < D && ++k[a] == n[a]) k[a++] = 0;
    if (a == D) return points;
  }
}

}  // namespace freshflow::aggregate::testing
