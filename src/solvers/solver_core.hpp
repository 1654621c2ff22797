#pragma once
// What both time steps take from the case alike: the particles and the prescribed wall motions
// that a geometry hands over (CaseParticles), and gravity as a vector g = -|g| e_up. I-MPS and
// WCSPH derive from it (privately) and name these members as their own.

#include <utility>
#include <vector>

#include "core/particles.hpp"
#include "core/vec.hpp"
#include "models/walls/wall_motion.hpp"
#include "solvers/case_particles.hpp"

namespace freshflow {

template <int D>
struct SolverCore {
  /// Takes the particles and wall motions out of `geometry`; its domain and wall area stay.
  SolverCore(CaseParticles<D>& geometry, double gravity)
      : particles_(std::move(geometry.particles)),
        motions_(std::move(geometry.motions)),
        gravity_(-gravity * up<D>()) {}

  Particles<D> particles_;
  std::vector<WallMotion<D>> motions_;
  Vec<D> gravity_;
};

}  // namespace freshflow
