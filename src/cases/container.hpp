#pragma once
// Particles of a rectangular container and its fluid, on the particle lattice
// (docs/architecture.md): the container's inner faces are the physical wall surfaces, fluid centres
// lie at (k + 1/2) l0 from them and wall layers at -(k + 1/2) l0, so N fluid particles fill N l0^d
// exactly.

#include <cmath>
#include <vector>

#include "core/neighbor_search.hpp"
#include "core/particles.hpp"
#include "solvers/case_particles.hpp"

namespace freshflow {

/// An axis-aligned box of lattice cells: cell k spans [lo + k l0, lo + (k+1) l0) per axis.
template <int D>
struct CellBox {
  Vec<D> origin;  ///< the corner of cell 0
  IVec<D> cells;  ///< cells per axis
};

/// Calls f(k) for every lattice cell index k with lo <= k < hi (per axis), x fastest.
template <int D, class F>
void for_each_cell(const IVec<D>& lo, const IVec<D>& hi, F&& f) {
  if ((hi.array() <= lo.array()).any()) return;
  IVec<D> k = lo;
  while (true) {
    f(k);
    int a = 0;
    while (a < D && ++k[a] >= hi[a]) k[a] = lo[a], ++a;
    if (a == D) break;
  }
}

/// The number of lattice cells of width `spacing` across `length` (nearest whole number).
inline int cells_across(double length, double spacing) {
  return static_cast<int>(std::lround(length / spacing));
}

/// Wall layers needed so that a first-layer wall particle has a full neighbourhood of radius
/// `radius_in_spacings` (the thesis's three layers for 2.1; five for a 4.1 Laplacian).
int wall_layers_for(double radius_in_spacings);

/// Adds fluid particles at the centres of every cell of `fluid`.
template <int D>
void add_fluid_block(Particles<D>& particles, double spacing, const CellBox<D>& fluid,
                     int material = 0);

/// Adds the walls of an open-top container whose inside is `inside`: `layers` layers below and
/// on the sides, up to the container's top. Layer 0 solves the pressure equation, deeper layers
/// are dummies.
template <int D>
void add_open_container_walls(Particles<D>& particles, double spacing, const CellBox<D>& inside,
                              int layers);

/// Gives every dummy wall particle the nearest first-layer wall particle of the same wall motion
/// (a piston's dummies move with it) as its pressure source.
template <int D>
void link_dummy_walls(Particles<D>& particles, double spacing, int layers);

/// A block of fluid of size `block` (m per axis, the last vertical) in the corner at the origin
/// of an open tank whose inside is `tank`, with its walls and dummies linked; the domain is the
/// particles' box widened by two spacings, plus `headroom` above.
template <int D>
CaseParticles<D> build_block_in_open_tank(const Vec<D>& block, const Vec<D>& tank, double spacing,
                                          int layers, double headroom);

/// The bounding box of all particles, widened by `margin` on every side.
template <int D>
Box<D> bounding_box(const Particles<D>& particles, double margin);

}  // namespace freshflow
