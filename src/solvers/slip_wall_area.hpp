#pragma once
// Where a slipping wall's traction acts, shared by both methods: I-MPS
// (solvers/mps/wall_friction.hpp) and WCSPH (solvers/sph/slip_wall.hpp).
//
// A slipping wall leaves the method's viscous operator, and its shear stress tau(V) (the
// WallSlip law, models/walls/wall_slip.hpp) acts on the fluid next to it instead. Each wall
// column (a first-layer wall particle s and, under I-MPS, the dummies behind it, linked by
// Particles::pressure_source) stands for the wall area A_s = CaseParticles::wall_area_per_particle
// (in l0^(d-1)). The method says how the wall particle j's part of fluid particle i is weighted,
// g_ij >= 0: the share of the interior shear flux that the viscous operator's stencil loses when
// j is dropped from it (the Laplacian (3.7) under I-MPS, the viscous term (3.6) under WCSPH). A
// column's raw parts T_s = sum_i g_ij do not sum to one off the lattice (they move with the
// fluid's distance from the wall and with its sliding phase), so each column's parts are scaled
// by 1/T_s, at most by kMaxScale where the fluid covers a column only partly (a front):
//   f_i = sum_{j slipping} g_ij A_s min(kMaxScale, 1/T_s(j)),
// and the acceleration of i is -(f_i / (rho_i l0)) tau(V_i) t_i: the sum of the forces is tau
// times the wetted wall area. The slip law reads the velocity along the wall at the wall
// surface, extrapolated from particle i over its distance d_i from the surface (sliding()).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/neighbor_search.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"

namespace freshflow {

/// Whether particle j is part of a slipping wall: a fixed wall (moving walls are no-slip).
template <int D>
bool is_slipping_wall(const Particles<D>& p, std::size_t j) {
  return is_wall(p.type[j]) && p.wall_motion[j] < 0;
}

/// Unit normal of the slipping wall at each fluid particle, n_i = sum_j w(r_ij) (x_i - x_j)
/// normalised, over the slipping wall particles j (`slipping`); zero away from them.
template <int D, class Weight>
std::vector<Vec<D>> slip_wall_normals(const Particles<D>& p, const NeighborSearch<D>& neighbors,
                                      const std::vector<std::uint8_t>& slipping, Weight weight) {
  std::vector<Vec<D>> normal(p.size(), Vec<D>::Zero());
  for_each_index(p.size(), [&](std::size_t i) {
    if (p.type[i] != ParticleType::Fluid) return;
    Vec<D> sum = Vec<D>::Zero();
    for (auto j : neighbors.neighbors(i))
      if (slipping[j])
        sum += weight((p.position[i] - p.position[j]).norm()) * (p.position[i] - p.position[j]);
    if (sum.norm() > 0.0) normal[i] = sum.normalized();
  });
  return normal;
}

/// The shares f_i above (in l0^(d-1)); `part(i, j, n_i)` is the method's raw part g_ij.
template <int D, class Part>
std::vector<double> slip_wall_shares(const Particles<D>& p, const NeighborSearch<D>& neighbors,
                                     const std::vector<std::uint8_t>& slipping,
                                     const std::vector<Vec<D>>& normal, double area_per_column,
                                     Part part) {
  constexpr double kMaxScale = 2.0;
  const std::size_t n = p.size();
  std::vector<double> column_total(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {  // serial: a reduction, the same for any thread count
    if (normal[i].isZero()) continue;
    for (auto j : neighbors.neighbors(i))
      if (slipping[j])
        column_total[static_cast<std::size_t>(p.pressure_source[j])] += part(i, j, normal[i]);
  }
  std::vector<double> share(n, 0.0);
  for_each_index(n, [&](std::size_t i) {
    if (normal[i].isZero()) return;
    double sum = 0.0;
    for (auto j : neighbors.neighbors(i)) {
      if (!slipping[j]) continue;
      const double total = column_total[static_cast<std::size_t>(p.pressure_source[j])];
      sum += part(i, j, normal[i]) * area_per_column *
             std::min(kMaxScale, total > 0.0 ? 1.0 / total : 0.0);
    }
    share[i] = sum;
  });
  return share;
}

/// d_i: how far fluid particle i sits in front of the wall surface, which lies l0/2 in front
/// of the first wall layer; the smallest over its first-layer slipping neighbours, >= 0.
template <int D>
double slip_wall_depth(const Particles<D>& p, const NeighborSearch<D>& neighbors,
                       const std::vector<std::uint8_t>& slipping, std::size_t i,
                       const Vec<D>& normal, double spacing) {
  double depth = std::numeric_limits<double>::infinity();
  for (auto j : neighbors.neighbors(i))
    if (slipping[j] && p.wall_layer[j] == 0)
      depth = std::min(depth, (p.position[i] - p.position[j]).dot(normal) - 0.5 * spacing);
  return std::max(0.0, std::isfinite(depth) ? depth : 0.0);
}

/// The velocity along the wall, u_t = u - (u.n) n, and its extrapolation to the wall surface,
/// V_w = u_t - correction with correction = d_i (G n)_t, G = du/dx at particle i.
template <int D>
struct WallSliding {
  Vec<D> along;
  Vec<D> correction;
  Vec<D> at_wall() const { return along - correction; }
};

template <int D>
WallSliding<D> sliding(const Vec<D>& u, const Vec<D>& normal, double depth, const Vec<D>& slope) {
  return {u - u.dot(normal) * normal, depth * (slope - slope.dot(normal) * normal)};
}

/// The extrapolation is lagged (it reads u^n) while the drag acts on the new velocity: with
/// g = dt f_i k_eff / (rho_i l0), a disturbance of u_i grows where g (d_i / l0 - 1) > 2; the
/// correction is scaled down so that g (d_i/l0 - 1) stays below 1 (I-MPS and WCSPH alike).
template <int D>
void damp_extrapolation(WallSliding<D>& s, double drag, double depth, double spacing) {
  const double gain = drag * (depth / spacing - 1.0);
  if (gain > 1.0) s.correction /= gain;
}

}  // namespace freshflow
