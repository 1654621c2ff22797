#pragma once
// Geometry `lflow`: the mortar L-flow box of thesis Section 3.5.2 (Fig. 3.8). A vertical room
// (120 mm along the flow x 100 mm wide x 750 mm high) holds mortar to `fill_height`; at t = 0
// the gate at its foot is gone (lifted at once, as "quickly lifting upward the sliding gate")
// and the mortar flows into the horizontal room (600 mm long, 100 mm wide) under its own weight.
//
// What the thesis leaves open, chosen from the thesis's own hint (its
// WCSPH boundary counts of Table 3.4 fit this layout, docs/lflow.md): the 120 mm side lies along
// the flow, the horizontal room is closed by a ceiling `horizontal_room_height` = 80 mm above
// its floor and by an end wall 600 mm from the gate, and the vertical room's walls are modelled
// only `wall_height_above_fill` = 100 mm above the fill (the mortar never climbs there).
//
// Axes: x along the flow (the vertical room spans 0 <= x <= 120 mm, the gate face is at
// x = 120 mm), the last axis vertical, in 3D y across (0 <= y <= 100 mm). 2D is the vertical
// mid-plane. All walls are fixed and slip by the case's `wall.slip` law.

#include <memory>
#include <optional>
#include <string>

#include "analysis/bingham_deposit_theory.hpp"
#include "analysis/probe.hpp"
#include "analysis/stop_rule.hpp"
#include "cases/geometry.hpp"
#include "core/run_params.hpp"
#include "io/case_reader.hpp"
#include "solvers/case_particles.hpp"
#include "solvers/stages.hpp"

namespace freshflow {

struct LFlowParams {
  double fill_height = 0.25;             ///< m of mortar in the vertical room
  double vertical_room_length = 0.12;    ///< m along the flow
  double width = 0.1;                    ///< m across (3D)
  double vertical_room_height = 0.75;    ///< m
  double horizontal_room_length = 0.6;   ///< m from the gate face to the end wall
  double horizontal_room_height = 0.08;  ///< m, floor to ceiling
  double wall_height_above_fill = 0.1;   ///< m of vertical-room wall modelled above the fill
  double stop_reference_time = kStopReferenceTime;  ///< dt_ref of the stop threshold, s
  /// s: until then a gate closes the vertical room (the concrete stands, static segregation);
  /// 0: no gate, the flow starts at once. Flow times (the stop rule's) count from it.
  double gate_open_time = 0.0;

  /// x of the gate face, where the flow distance is measured from.
  double gate_x() const { return vertical_room_length; }
  /// The top of the modelled vertical-room walls.
  double wall_top() const;
};

/// Fluid fills [0, vertical_room_length] x [0, fill_height] (x [0, width]) on the particle
/// lattice (docs/architecture.md); the walls, `layers` deep, follow the L-shaped inside. The domain
/// is the particles' box widened by two spacings, with the fill height as headroom above.
/// With gate_open_time > 0 the gate is the `layers` columns of the horizontal room next to the
/// vertical room, floor to ceiling, a no-slip wall of its own motion (index 0, at rest), and the
/// domain reaches down to where withdraw_gate puts it.
template <int D>
CaseParticles<D> build_lflow(const LFlowParams& p, double spacing, int layers);

/// The hook, at the start of every step, that withdraws the gate at gate_open_time: the first
/// step starting at or after it finds the gate's particles in place and moves them straight
/// down, below the floor's lattice and out of every particle's reach, where they stay (the lift
/// itself, which the experiment does within a second, takes no time here, as the open-at-once
/// start without a gate).
template <int D>
StageHook<D> withdraw_gate(const LFlowParams& p, double spacing, int layers);

/// Reads an L-shaped box's keys over the defaults `p`: `<kind>.fill_height` (required where
/// `fill_required`), `.vertical_room_length`, `.width` (3D; ignored in 2D),
/// `.vertical_room_height`, `.horizontal_room_length`, `.horizontal_room_height`,
/// `.wall_height_above_fill` and `.stop_reference_time`. Every length whole spacings, the fill
/// inside the vertical room and above the horizontal room's ceiling.
LFlowParams read_l_shaped_box(io::CaseReader& reader, const std::string& kind, const RunParams& run,
                              LFlowParams p, bool fill_required);

/// The L-flow's measurements (docs/lflow.md, "What is measured"): the flow distance from the gate
/// face to the main body's front over time, `final_flow_distance_m`, `stop_time_s` (the stop
/// rule of analysis/stop_rule.hpp with dt_ref = stop_reference_time, in flow time, counted from
/// gate_open_time: the first time after 0.5 s from which the 95th percentile of the fluid speeds,
/// `speed_p95_m_s`, stays below stop_reference_time * yield_stress / (density * spacing) for 0.5 s;
/// the run ends there), and `bottom_pressure_pa`, the mean pressure of the fluid particles of the
/// lowest row within one spacing of the vertical room's centre line, over time. `yield_stress` is
/// the law's unloaded yield stress (Bingham's tau_b; VGM's C_w1); 0 never stops.
/// `deposit`, where the case has one: the shallow-layer deposit of the fill on the no-slip floor
/// (bingham_deposit_theory.hpp), given as `theory.final_flow_distance_m` (its run-out from the
/// gate face, beyond the end wall if it is so), `theory.back_height_m` and `theory.reached_end`,
/// with a warning when the material cannot stop before the end wall.
template <int D>
std::unique_ptr<Probe<D>> make_lflow_probe(const LFlowParams& p, double yield_stress,
                                           double density, double spacing,
                                           std::optional<BinghamDeposit> deposit = std::nullopt);

/// The deposit theory of the fill in the box `p`, for a regularized Bingham fluid of one phase
/// between walls that do not slip (the plane deposit in 2D, the channel of `p.width` in 3D),
/// else none: with a slip law the floor does not hold the yield stress, a concrete of two
/// phases is not one Bingham fluid, and a deposit higher at the back wall than the horizontal
/// room leans on the vertical room's front wall.
template <int D>
std::optional<BinghamDeposit> lflow_deposit_theory(const LFlowParams& p, const CaseContext& c);

}  // namespace freshflow
