#pragma once
// Geometry `pipe` (thesis Chapter 5; docs/pipe.md): concrete of length `fill_length` in a
// vertical pipe, pushed up from below by a piston at U = Q / (pi R^2) (the thesis's definition,
// also in 2D), its top a free surface. 2D is the thesis's plane model: a channel of width
// `diameter`; 3D a circular pipe. Both are built on the square (cubic) particle lattice
// (docs/architecture.md): fluid centres at (k + 1/2) l0 from the piston face, the cross-section's
// lattice points inside the bulk radius R - delta are fluid, those within `layers` spacings outside
// it are the pipe wall (layer = whole spacings outside). The piston (wall motion 0) fills the
// section below the face with `layers` layers and moves with U; the pipe wall is fixed and
// slips by the case's `wall.slip` law. The pipe reaches from the piston's lowest layer to
// `length` above the face (default: the fill plus the piston's travel plus 5 spacings).
//
// A slip layer of thickness delta (`pipe.slip_layer_thickness`, Fig. 5.8) is modelled as the
// thesis does: the bulk, of radius R - delta, is what is simulated, the slip law acts at its
// surface, and the piston speed stays Q / (pi R^2) with the pipe's radius R.

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "analysis/pipe_theory.hpp"
#include "analysis/probe.hpp"
#include "cases/cross_section.hpp"
#include "solvers/case_particles.hpp"

namespace freshflow {

struct PipeParams {
  double diameter = 0.1;              ///< m, the pipe's inner diameter 2R
  double fill_length = 0.3;           ///< m, concrete above the piston
  double flow_rate = 1.5e-3;          ///< m3/s
  double length = 0.0;                ///< m above the piston face; 0: long enough for the run
  double slip_layer_thickness = 0.0;  ///< delta, m
  double start_up_time = 0.0;         ///< s for the piston to reach U from rest; 0: at once
  std::vector<double> probe_heights = {0.24, 0.15, 0.06};  ///< m above the piston face

  double radius() const { return 0.5 * diameter; }
  double bulk_radius() const { return radius() - slip_layer_thickness; }
  /// U = Q / (pi R^2), thesis Section 5.3.3.
  double piston_speed() const { return flow_rate / (std::numbers::pi * radius() * radius()); }
  /// The piston's travel by time t: U t, less U T/2 once a start-up of T is over.
  double piston_travel(double t) const {
    if (start_up_time > 0.0 && t < start_up_time)
      return piston_speed() * 0.5 * t * t / start_up_time;
    return piston_speed() * (t - 0.5 * start_up_time);
  }
  /// The pipe length needed to hold the fill and the piston's travel over `end_time`.
  double length_for(double end_time, double spacing) const {
    return fill_length + piston_speed() * end_time + 5.0 * spacing;
  }
};

/// The bulk radius the lattice holds: 2D, half of round(2 (R - delta) / l0) spacings; 3D, the
/// radius of the circle with the area of the fluid's lattice cells. The theory uses it.
template <int D>
double simulated_pipe_radius(const PipeParams& p, double spacing);

/// Particles of the pipe, its piston (motion 0, translating at U) and fixed walls.
template <int D>
CaseParticles<D> build_pipe(const PipeParams& p, double end_time, double spacing, int layers);

/// Piston pressure, friction pressure, wall shear stress from the axial pressure gradient,
/// slip velocity, plug radius and `steady` (docs/pipe.md), with the exact
/// theory of the simulated geometry and the thesis's relation beside them; profiles at the
/// probe heights and along the axis.
template <int D>
std::unique_ptr<Probe<D>> make_pipe_probe(const PipeParams& p, const PipeTheory& theory);

}  // namespace freshflow
