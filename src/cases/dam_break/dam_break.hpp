#pragma once
// Geometry `dam_break`: a fluid column against the left wall of an open tank, released at t = 0
// (Martin & Moyce 1952; docs/dam_break.md).

#include "analysis/stop_rule.hpp"
#include "cases/column/column.hpp"

namespace freshflow {

struct DamBreakParams {
  double column_width = 0.1;   ///< m, the column's base a (x), against the tank's left wall
  double column_height = 0.2;  ///< m, the column's height (n^2 a in Martin & Moyce's notation)
  double tank_length = 0.5;    ///< m, inner length of the tank (x)
  double tank_height = 0.3;    ///< m, inner height of the tank, to the top of its walls
  double depth = 0.1;          ///< m, inner depth of tank and column (z in 3D; ignored in 2D)
  double stop_reference_time = kStopReferenceTime;  ///< dt_ref of the stop threshold, s
};

/// The column fills [0, column_width] x [0, column_height] (x [0, depth]) on the particle
/// lattice (docs/architecture.md); the open tank's inside is [0, tank_length] x [0, tank_height]
/// (x [0, depth]), with `layers` wall layers. The domain is the bounding box of all particles
/// widened by two spacings, with one column height of headroom above the walls for splashes.
template <int D>
CaseParticles<D> build_dam_break(const DamBreakParams& p, double spacing, int layers);

}  // namespace freshflow
