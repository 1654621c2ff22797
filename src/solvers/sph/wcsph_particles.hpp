#pragma once
// Which particles take part in which WCSPH term (docs/wcsph.md, "Walls"): fluid particles, and
// the first wall layer as Monaghan's repulsive particles; any other particle is inactive.

#include "core/particles.hpp"

namespace freshflow {

inline bool is_fluid(ParticleType t) {
  return t == ParticleType::Fluid;
}
inline bool is_repulsive_wall(ParticleType t) {
  return t == ParticleType::Wall;
}

}  // namespace freshflow
