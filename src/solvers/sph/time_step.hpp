#pragma once
// The WCSPH time step, thesis (3.26)-(3.28) (after Monaghan & Kos 1999), plus a viscous limit:
//   dt    = C_cfl min(dt_f, dt_cv)                                           (3.26), C_cfl = 0.1
//   dt_f  = min_i sqrt(h / |f_i|)                                            (3.27)
//   dt_cv = min_i h / (c_i + max_j |h u_ij . r_ij / r_ij^2|)                 (3.28)
//   dt_v  = C_v h^2 min_i (rho_i / mu_i)           (Morris, Fox & Zhu 1997, C_v = 0.125)
// f_i the acceleration (force per unit mass), c_i the local sound speed. The thesis's formulas
// have no viscous limit; with the effective viscosity of a regularized Bingham law it decides
// the step. The step is the smallest of these and `run.time_step` (only an upper bound here).

#include <algorithm>
#include <cmath>
#include <limits>

namespace freshflow {

/// (3.27) for one particle: sqrt(h/|f|), infinite for f = 0.
inline double force_step(double h, double acceleration) {
  return acceleration > 0.0 ? std::sqrt(h / acceleration) : std::numeric_limits<double>::infinity();
}

/// (3.28) for one particle: h / (c + max_j |h u_ij.r_ij / r_ij^2|), the largest term given.
inline double courant_viscous_step(double h, double sound_speed, double max_divergence_term) {
  return h / (sound_speed + max_divergence_term);
}

/// The viscous diffusion limit for one particle: C_v h^2 rho / mu.
inline double viscous_step(double h, double density, double viscosity, double number) {
  return viscosity > 0.0 ? number * h * h * density / viscosity
                         : std::numeric_limits<double>::infinity();
}

/// The step actually taken toward an event at `remaining` seconds (an output, a checkpoint,
/// the end): the whole remainder when the adaptive step reaches it, half of it when the
/// adaptive step covers more than half (so no sliver of a step is left for later), else the
/// adaptive step. `lands` says whether this step ends on the event.
struct ClippedStep {
  double dt;
  bool lands;
};
inline ClippedStep clip_to_event(double adaptive, double remaining) {
  if (adaptive >= remaining) return {remaining, true};
  if (adaptive > 0.5 * remaining) return {0.5 * remaining, false};
  return {adaptive, false};
}

}  // namespace freshflow
