#pragma once
// What a geometry builder hands the solver: the particles, the domain they must stay in, the
// prescribed wall motions (indexed by Particles::wall_motion), and for a closed domain without
// a free surface the point whose nearest first-layer wall particle fixes the reference pressure.

#include <optional>
#include <vector>

#include "core/neighbor_search.hpp"
#include "core/particles.hpp"
#include "models/walls/wall_motion.hpp"

namespace freshflow {

template <int D>
struct CaseParticles {
  Particles<D> particles;
  Box<D> domain;
  std::vector<WallMotion<D>> motions;
  std::optional<Vec<D>> pressure_reference;
  /// The wall surface each first-layer particle of a fixed wall stands for, in l0^(d-1): 1 on a
  /// flat lattice wall; a jagged lattice circle has 2 pi R / l0 + pi first-layer particles per
  /// row for a perimeter of 2 pi R (cases/pipe.cpp). Scales the slip walls' traction.
  double wall_area_per_particle = 1.0;
};

}  // namespace freshflow
