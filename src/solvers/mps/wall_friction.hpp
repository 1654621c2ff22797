#pragma once
// The slip wall's traction inside the implicit viscosity.
//
// A slipping wall leaves the viscous Laplacian (its particles do not couple to the fluid's
// velocity), and its shear stress tau = k_eff V (models/walls/wall_slip.hpp) acts on the fluid
// near it instead. Where it acts follows from the Laplacian itself: for a linear velocity
// profile u = V + gamma y next to a flat wall, dropping the wall particles j from particle i's
// stencil leaves the force
//   mu C sum_{j in wall} w_L(r_ij) (u_i - u_j) = mu gamma f_i / l0,
//   f_i = l0 C sum_{j in wall} w_L(r_ij) (x_i - x_j).n_i,
// on it, which is the share f_i of the interior shear flux mu gamma that the truncated stencil
// hands to particle i (0.634, 0.260, 0.094, 0.012 for the first four rows of a 2D lattice at
// re = 4.1 l0; they sum to 1 per wall column). The wall traction is spread over the same
// particles with the same shares, so each row's force balance holds for a linear profile and
// the sum is the wall area: on particle i the acceleration is -(f_i / (rho_i l0)) tau(V_i) t_i.
// Off the lattice the raw shares of a wall column do not sum to one (they depend on the fluid's
// distance from the wall and its sliding phase); each column's parts are scaled so that they do
// (wall_friction.cpp), which keeps the total traction tau times the wetted wall area.
// n_i is the unit vector of sum_j w_L (x_i - x_j) over the wall particles; V_i is particle i's
// velocity along the wall (the wall is fixed), taken at the wall surface: V_w = u_t - d_i
// (du_t/dn) with d_i the particle's distance from the surface and the normal gradient from u^n
// (with V_i itself the law would see the velocity about one spacing inside the fluid, k gamma_w
// l0 too fast: 9 % of tau_w for a soft bulk on a stiff slip layer at 2 mm). The linear part
// k_eff V goes into the matrix diagonal with k_eff lagged from u^n; only the tangential velocity
// is resisted, so the normal part of the drag and the extrapolation d_i du_t/dn are given back
// on the right side from u^n (a wall's normal velocity is zero at steady state; the pressure
// equation enforces it).

#include <cstdint>
#include <vector>

#include "core/neighbor_search.hpp"
#include "core/particles.hpp"
#include "models/walls/wall_slip.hpp"
#include "solvers/mps/mps_operators.hpp"
#include "solvers/slip_wall_area.hpp"

namespace freshflow {

template <int D>
class WallFriction {
 public:
  WallFriction() = default;
  /// `area_per_column`: the wall surface (in l0^(d-1)) that one wall column stands for.
  explicit WallFriction(WallSlip slip, double area_per_column = 1.0)
      : slip_(slip), area_per_column_(area_per_column) {}

  bool active() const { return slip_.active(); }
  const WallSlip& law() const { return slip_; }

  /// Whether particle j is part of a slipping wall: a fixed wall (moving walls are no-slip).
  static bool slipping(const Particles<D>& p, std::size_t j) { return is_slipping_wall(p, j); }

  /// Shares f_i, normals n_i and the drag of this step from r^n and u^n.
  void update(const Particles<D>& particles, const NeighborSearch<D>& neighbors,
              const MpsOperators<D>& ops, double spacing, double time_step,
              const std::vector<double>& density);

  /// Per particle: 1 for a slipping wall particle (outside the viscous coupling).
  const std::vector<std::uint8_t>& decoupled() const { return decoupled_; }
  /// Per particle: dt f_i k_eff / (rho_i l0), added to the viscosity matrix's diagonal.
  const std::vector<double>& drag() const { return drag_; }
  /// Per particle: drag_i [(u^n_i . n_i) n_i + d_i (du_t/dn)], given back on the right side.
  const std::vector<Vec<D>>& drag_rhs() const { return drag_rhs_; }
  /// Per particle: f_i, the share of the wall area l0^(d-1) it carries (0 away from walls).
  const std::vector<double>& share() const { return share_; }

 private:
  WallSlip slip_;
  double area_per_column_ = 1.0;
  std::vector<std::uint8_t> decoupled_;
  std::vector<double> drag_;
  std::vector<Vec<D>> drag_rhs_;
  std::vector<double> share_;
};

}  // namespace freshflow
