#pragma once
// What a collapsing column does (geometry `dam_break`; docs/dam_break.md): the surge front
// `front_position_m` (the foremost fluid particle centre of the main body plus l0/2), the height
// at the back wall, the stop rule (analysis/stop_rule.hpp), and the exact references for flows
// on a no-slip floor: Huppert's (1982) viscous current for a fluid without yield stress
// (analysis/gravity_current_theory.hpp), the shallow Bingham deposit for one with
// (analysis/bingham_deposit_theory.hpp).

#include <memory>

#include "analysis/probe.hpp"
#include "cases/dam_break/dam_break.hpp"

namespace freshflow {

/// Two fluid particles belong to the same body when their centres are closer than this many
/// spacings: lattice neighbours (1 l0) and diagonal neighbours (sqrt(2) l0) touch; a droplet
/// separated by a gap of half a spacing or more does not.
inline constexpr double kBodyLinkSpacings = 1.5;

/// What `main_body_front` finds: the front x (m), the top of the main body at the back wall
/// x = 0 (m), and how many fluid particles lie outside the main body (stray splashes).
struct BodyFront {
  double front_m = 0.0;
  double back_height_m = 0.0;
  long stray_particles = 0;
};

/// The main body is the largest connected cluster of fluid particles, linked when closer than
/// kBodyLinkSpacings * spacing (union-find over a cell-list neighbour search). Returns the largest
/// x of its particle centres plus spacing / 2, i.e. the physical front of the particle volumes
/// (centres lie l0/2 inside the fluid: docs/architecture.md, "The particle lattice"), the largest
/// height (last axis) of its centres within one spacing of x = 0 plus spacing / 2 (0 when none is
/// there), and the number of fluid particles in other clusters. With no fluid particle, all are 0.
template <int D>
BodyFront main_body_front(const Particles<D>& particles, double spacing);

/// The material as the references need it.
struct DamBreakMaterial {
  double density = 1000.0;          ///< rho, kg/m^3
  double plastic_viscosity = 1e-3;  ///< mu (Newtonian) or mu_b (Bingham), Pa s
  double yield_stress = 0.0;        ///< the law's unloaded yield stress, Pa
  double gravity = 9.81;            ///< g, m/s^2
};

/// Timeseries columns `front_position_m`, `stray_fluid_particles`, `back_height_m`,
/// `aspect_ratio` (the mean height A / front over the front), `speed_p95_m_s` and, without a yield
/// stress, `theory_front_position_m` (Huppert's x_N at that time). Summary: the same at the end,
/// with `front_position_over_column_width` (Martin & Moyce's Z = z/a), `stop_time_s` (null if the
/// flow has not stopped; the run goes on to its end time), `stop_speed_threshold_m_s`,
/// `reached_end` (the front at the tank's end wall), and under `theory` Huppert's
/// `front_position_m` and `back_height_m` at the end time (no yield stress) or the Bingham
/// deposit's `runout_m`, `back_height_m` and `viscous_time_s`.
template <int D>
std::unique_ptr<Probe<D>> make_dam_break_probe(const DamBreakParams& p,
                                               const DamBreakMaterial& material, double spacing);

}  // namespace freshflow
