#pragma once
// No-slip ghost velocities of the wall particles as an affine map of the fluid velocities
// (docs/taylor_couette.md, "no-slip ghosts"; docs/dam_break.md, "implicit ghosts").
//
// A first-layer wall particle s has a mirror point m_s one spacing into the fluid; the fluid
// velocity there is interpolated from s's fluid neighbours f, linearly corrected from their
// Shepard mean (exact for a linear field), so it is a fixed combination
//   u(m_s) = sum_f c_sf u_f,   c_sf = w_sf / W_s + w_sf (x_f - x̄_s)^T M_s^-1 (m_s - x̄_s),
// with x̄_s the weighted centroid and M_s the weighted second moment about it. The velocity
// relative to the wall's rigid motion V is odd across the surface, so wall layer k (centre
// (k + 1/2) l0 behind it) takes
//   u_j = V_j + (2k + 1) (V(m_s) - u(m_s)) = offset_j - gain_j sum_f c_sf u_f,
//   offset_j = V_j + (2k + 1) V(m_s),  gain_j = 2k + 1.
// Evaluated with u^n this is the lagged ghost; kept as the map, the viscosity solve can take the
// walls implicitly (`mps.no_slip_ghosts = "implicit"`): with the lagged ghost the wall feeds
// back (2k + 1) times the last step's slip, which grows once dt mu / (rho l0^2) is about 20
// (the viscous dam break at 2 mm and 5e-4 s, docs/dam_break.md).

#include <cstdint>
#include <utility>
#include <vector>

#include "core/vec.hpp"

namespace freshflow {

template <int D>
struct WallGhosts {
  /// The largest sum_f |c_sf| a mirror's linearly corrected stencil may have; above it the
  /// stencil is Shepard's mean (c_sf = w_sf / W_s, summing to 1). For a flat wall of the
  /// lattice the sum is about 1.05 (its four fluid neighbours within 2.1 l0). Where the fluid thins
  /// over the wall (a collapse's front on its no-slip floor) the moment M_s is nearly singular
  /// across the film, the correction extrapolates with large weights of both signs, and the
  /// implicit viscosity's matrix, which takes gain_j c_sf into its rows, lost what made it easy: on
  /// the 2 mm viscous collapse its iterations grew from 13 to 80 a step (204 at most) after 0.5 s,
  /// and stay at 13-15 with the bound (docs/dam_break.md, "Where the fluid thins over the floor").
  static constexpr double kStencilBound = 2.0;

  /// Per particle: offset_j and gain_j (walls only; gain 0 where no mirror was found, and for
  /// every non-wall particle).
  std::vector<Vec<D>> offset;
  std::vector<double> gain;
  /// Per particle: the first-layer wall whose mirror it uses (its pressure source), or -1.
  std::vector<std::int64_t> source;
  /// Per first-layer wall s: the interpolation (fluid particle f, c_sf) of u(m_s).
  std::vector<std::vector<std::pair<std::size_t, double>>> stencil;

  /// u_j for the fluid velocities `u`.
  Vec<D> velocity_of(std::size_t j, const std::vector<Vec<D>>& u) const {
    Vec<D> v = offset[j];
    if (gain[j] == 0.0) return v;
    for (const auto& [f, c] : stencil[static_cast<std::size_t>(source[j])]) v -= gain[j] * c * u[f];
    return v;
  }
};

}  // namespace freshflow
