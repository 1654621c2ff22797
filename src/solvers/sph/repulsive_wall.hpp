#pragma once
// Monaghan's (1994) repulsive wall particles ("Simulating free surface flows with SPH",
// J. Comput. Phys. 110), the thesis's boundary for WCSPH (3.3.x, ref. [6]): one layer of fixed
// particles on the wall surface pushes an approaching fluid particle back with the
// Lennard-Jones-like force per unit mass
//   f = D [(r0/r)^p1 - (r0/r)^p2] r_ij / r^2   for r < r0, else 0,
// r_ij = x_i - x_j from the wall particle to the fluid particle. Monaghan takes p1 = 12,
// p2 = 4, r0 the initial spacing and D of the order of the square of the largest speed
// (5 g H for a dam break); `sph.wall_*` keys.

#include <cmath>

#include "core/vec.hpp"

namespace freshflow {

struct RepulsiveWall {
  double strength;  ///< D (m2/s2)
  double cutoff;    ///< r0 (m)
  double p1 = 12.0;
  double p2 = 4.0;

  template <int D>
  Vec<D> acceleration(const Vec<D>& r_ij) const {
    const double r2 = r_ij.squaredNorm();
    if (r2 >= cutoff * cutoff || r2 <= 0.0) return Vec<D>::Zero();
    const double ratio = cutoff / std::sqrt(r2);
    return (strength * (std::pow(ratio, p1) - std::pow(ratio, p2)) / r2) * r_ij;
  }
};

}  // namespace freshflow
