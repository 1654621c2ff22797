#pragma once
// The slipping wall under WCSPH (docs/wcsph.md, "Wall slip").
//
// A fixed wall with a slip law (models/walls/wall_slip.hpp: Murata (3.20), tribological (5.1))
// leaves the viscous term (3.6): its particles keep only Monaghan's repulsion, which holds the
// fluid off the wall, and the slip law's shear stress tau = k_eff(V) V acts on the fluid near it
// instead, as under I-MPS. Who carries the traction and how much follows from the viscous term
// itself (solvers/slip_wall_area.hpp): for a shear flow u = gamma y next to a flat wall, the
// wall particles j dropped from particle i's sum take the share
//   g_ij = l0 2 V_j (-r_ij . grad W_ij) / (r_ij^2 + 0.01 h^2) (r_ij . n_i)
// of the interior shear flux mu gamma with them (V_j = l0^d the wall particle's volume; the
// Morris form of (3.6) for one fluid is 2 mu/rho^2 sum_j m_j (r . grad W)/(r^2 + eta^2) u_ij).
// Each wall particle hands out its wall area A = CaseParticles::wall_area_per_particle with
// these shares, normalised per wall particle, so on particle i the acceleration is
//   a_i = -(f_i / (rho_i l0)) k_eff(V_i) V_i t_i,      f_i = sum_j g_ij A / T_j,
// V_i the velocity along the wall extrapolated to the wall surface, u_t - d_i (G n)_t, with G
// the velocity gradient of stage 4 (slipping walls left out of it: their velocity is not the
// fluid's at the wall). n_i is the unit vector of sum_j W_ij s_ij n_j over the wall's
// particles, n_j the wall particle's own normal: the direction in which its wall neighbours
// within 2h spread least (the smallest eigenvector of sum_k W_jk r_jk r_jk^T), computed once
// from the geometry (set_wall_normals; fixed walls do not move), turned toward particle i by
// s_ij = sign((x_i - x_j).n_j). From the fluid's positions, sum_j W_ij (x_i - x_j) would tilt
// with the particle's place along the row (by 1.4 % of the repulsion at 0.2 l0 off a wall
// particle), and the repulsion with it.
//
// Repulsion. Monaghan's force summed over a row of wall particles is corrugated: a fluid
// particle sliding along the wall at V rises and falls over each wall particle, and the row's
// tangential force resists sliding like a friction of its own. In the vertical pipe at 10 mm
// that friction put tau_w at 4 times the theory, and even its normal part alone, all first-row
// particles bobbing in phase at V / l0 = 19 Hz, drove the fill's first acoustic mode
// (c0 / 4L = 20 Hz) to +-5 kPa at the piston. A slipping wall therefore pushes with one
// smooth normal force, that of a wall particle right below at the wall's local distance,
//   a_i = n_i D [(r0/y_i)^p1 - (r0/y_i)^p2] / y_i  for y_i < r0,
//   y_i = sum_j P_j (x_i - x_j).n_i / sum_j P_j,  P_j = (1 + cos(pi t_j / l0)) / 2, t_j < l0,
// t_j the tangential distance to first-layer wall particle j (Monaghan & Kos 1999 weight the
// force along the wall the same way; their P sums to one on a straight row). On a flat wall
// y_i is the distance from the row whatever the tangential position.
//
// Pressure along the wall. The symmetric pressure gradient (3.12) runs over fluid particles
// only, so a particle next to the wall misses the wall side of its kernel: along the wall it
// feels a fraction of the pressure gradient, and the fluid near the wall carries less axial
// force than its width. In the pipe the fill's pressure slope then came out steeper than the
// force balance (tau_w +13 % at 10 mm). The slipping wall's particles therefore enter the
// pressure term with the pressure extrapolated from the fluid (wcsph_solver.cpp,
// update_wall_pressure) and rho0, and only the part of their term along the wall is kept,
// (I - n n^T) m_j (P_i/rho_i^2 + P_w/rho0^2) grad W_ij: its normal part is corrugated like
// the repulsion (with it the fill's acoustic mode grew again, +-1.3 kPa at the piston), and
// the smooth repulsion holds the fluid off the wall.
//
// Corners. At an edge or a corner of the wall (a wall particle whose neighbours spread alike in
// two directions, so that no normal stands out) and wherever walls of directions more than 60
// degrees apart are within 2h of a fluid particle, one normal n_i cannot hold the particle off
// every wall: in the L-box's corners the mean normal is tilted and the smooth repulsion pushed
// a particle into the wall at the first step. There the particle feels Monaghan's own pair
// force from each first-layer wall particle (the corrugation matters little where nothing
// slides far), and each face particle's pressure term keeps its part along that particle's own
// plane, (I - n_j n_j^T) f_ij; edge and corner particles, which have no plane, give none.
//
// Time integration, semi-implicit: the drag r_i = f_i k_eff / (rho_i l0) (1/s) acts on the
// particle's own new tangential velocity, with k_eff lagged from u^n,
//   u_t^{n+1} = (u_t^* + dt r_i c_i) / (1 + dt r_i),   u^* = u^n + dt a_i (every other force),
// c_i = d_i (G n)_t the extrapolation, explicit. The normal part is untouched (the repulsion
// and the pressure hold it). This is unconditionally stable for the drag, whose explicit limit
// dt < 1/r_i would be 8e-6 s at 5 mm for a wall at rest (tau_0 / V_reg = 2.5e6 Pa s/m), so the
// variable time step needs no term for it.

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "core/neighbor_search.hpp"
#include "core/particles.hpp"
#include "models/walls/wall_slip.hpp"
#include "solvers/sph/cubic_spline.hpp"
#include "solvers/sph/repulsive_wall.hpp"

namespace freshflow {

template <int D>
class SphSlipWall {
 public:
  using Mat = Eigen::Matrix<double, D, D>;

  SphSlipWall() = default;
  /// `area_per_particle`: the wall surface (in l0^(d-1)) that one wall particle stands for.
  SphSlipWall(WallSlip slip, double area_per_particle)
      : slip_(slip), area_per_particle_(area_per_particle) {}

  bool active() const { return slip_.active(); }
  const WallSlip& law() const { return slip_; }

  /// Per particle: 1 for a slipping wall particle (left out of the viscous term and the
  /// velocity gradient); all 0 when no law is active.
  const std::vector<std::uint8_t>& slipping() const { return slipping_; }
  void mark(const Particles<D>& particles);

  /// The wall particles' normals n_j (up to their sign) from the wall around them, once;
  /// `domain` holds every particle.
  void set_wall_normals(const Particles<D>& particles, const Box<D>& domain,
                        const CubicSpline<D>& kernel);

  /// Shares, normals, drag rates, extrapolations and repulsion of this step from x^n, u^n and
  /// the velocity gradient G of u^n (per particle).
  void update(const Particles<D>& particles, const NeighborSearch<D>& neighbors,
              const CubicSpline<D>& kernel, const RepulsiveWall& repulsion, double spacing,
              const std::vector<double>& density, const std::vector<Mat>& gradient);

  /// The semi-implicit drag on the fluid velocities u^* (above), in place.
  void apply(double dt, const Particles<D>& particles, std::vector<Vec<D>>& velocity) const;

  /// Per particle: f_i, the share of the wall area l0^(d-1) it carries (0 away from walls).
  const std::vector<double>& share() const { return share_; }
  /// Per particle: n_i, the unit normal of the slipping wall near it (zero away from walls).
  const std::vector<Vec<D>>& normal() const { return normal_; }
  /// Per particle: the slipping walls' smooth repulsion a_i (m/s2), above.
  const std::vector<Vec<D>>& repulsion() const { return repulsion_; }
  /// Per particle: r_i = f_i k_eff / (rho_i l0), 1/s.
  const std::vector<double>& drag_rate() const { return rate_; }
  /// Per fluid particle: 1 where walls of more than one direction are within 2h (above, "Corners").
  const std::vector<std::uint8_t>& in_corner() const { return in_corner_; }
  /// Per wall particle: its own normal n_j (up to sign), and 1 for an edge or corner particle.
  const std::vector<Vec<D>>& wall_normal() const { return wall_normal_; }
  const std::vector<std::uint8_t>& corner_wall() const { return corner_wall_; }

  /// A wall particle is an edge or corner where the smallest eigenvalue of its spread is more
  /// than this fraction of the next (a flat row: 0; a right-angled corner of the lattice: 1;
  /// 0.5 flagged 1024 particles of the 3D lattice-circle pipe at 5 mm, 0.9 none).
  static constexpr double kCornerSpread = 0.9;
  /// Walls whose normals differ by more than 60 degrees around one particle make a corner (45
  /// put 240 of the 3D pipe's 2400 fluid particles at 10 mm in corners; the L-box's are 90).
  static constexpr double kCornerCosine = 0.5;

 private:
  WallSlip slip_;
  double area_per_particle_ = 1.0;
  double spacing_ = 0.0;
  std::vector<std::uint8_t> slipping_, corner_wall_, in_corner_;
  std::vector<double> share_, rate_, depth_;
  std::vector<Vec<D>> wall_normal_, normal_, correction_, repulsion_;
};

}  // namespace freshflow
