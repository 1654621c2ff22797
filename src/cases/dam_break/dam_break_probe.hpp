#pragma once
// The surge front of a collapsing column (geometry `dam_break`; docs/dam_break.md):
// `front_position_m`, the foremost fluid particle centre of the main body plus l0/2.

#include <memory>

#include "analysis/probe.hpp"
#include "cases/dam_break/dam_break.hpp"

namespace freshflow {

/// Two fluid particles belong to the same body when their centres are closer than this many
/// spacings: lattice neighbours (1 l0) and diagonal neighbours (sqrt(2) l0) touch; a droplet
/// separated by a gap of half a spacing or more does not.
inline constexpr double kBodyLinkSpacings = 1.5;

/// What `main_body_front` finds: the front x (m) and how many fluid particles lie outside the
/// main body (stray splashes).
struct BodyFront {
  double front_m = 0.0;
  long stray_particles = 0;
};

/// The main body is the largest connected cluster of fluid particles, linked when closer than
/// kBodyLinkSpacings * spacing (union-find over a cell-list neighbour search). Returns the largest
/// x of its particle centres plus spacing / 2, i.e. the physical front of the particle volumes
/// (centres lie l0/2 inside the fluid: docs/architecture.md, "The particle lattice"), and the
/// number of fluid particles in other clusters. With no fluid particle, front_m is 0.
template <int D>
BodyFront main_body_front(const Particles<D>& particles, double spacing);

/// `front_position_m` over time (timeseries column) and at the end (summary), with
/// `front_position_over_column_width` (Martin & Moyce's Z = z/a) and `stray_fluid_particles`.
template <int D>
std::unique_ptr<Probe<D>> make_dam_break_probe(const DamBreakParams& p);

}  // namespace freshflow
