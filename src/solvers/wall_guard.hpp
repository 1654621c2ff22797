#pragma once
// The wall guard, shared by both methods: no fluid particle's centre crosses a wall surface.
//
// A wall's surface lies l0/2 in front of its first layer of wall particles, and a fluid
// particle at its lattice place sits l0/2 in front of the surface. Nothing in I-MPS's pressure
// term pushes back a particle that has gone past the surface: (3.13) reads a square lattice's
// hole (0.71 l0 from four wall particles of like pressure) as open, a lone particle at a thin
// front sees a wall at the free surface's zero pressure, and a particle thrown at the wall in
// one implicit step can land among the dummies. After each step's positions, the guard moves
// any fluid particle found behind the surface out along the wall's normal, to the surface (in
// 3D also at least 0.8 l0 from the first-layer wall particles), and takes away its velocity into
// the wall (relative to the wall's own). With n_s the unit normal of first-layer wall particle s
// (pointing to the fluid), for the first-layer particles s within 2 l0 of fluid particle i,
//   h_is = (x_i - x_s) . n_s,   t_is = |(x_i - x_s) - h_is n_s|   (height over s, offset along),
// the least height over s is
//   H(t) = max(l0/2 if t < reach, sqrt(c^2 - t^2) if t < c),   c = 0.8 l0 in 3D, 0 in 2D,
// the surface within a reach of 0.6 l0 in 2D, 0.75 l0 in 3D (half the spacing between two wall
// columns, the middle of a square lattice's hole), and in 3D c from s itself, so that a particle
// put back does not sit l0/2 straight over a wall particle, where the number density and the
// next pressure would kick it off the wall (kWallParticleClearance3d). The s with the largest
// shortfall moves it, x_i += (H - h_is) n_s, u_i -= min(0, (u_i - u_s) . n_s) n_s; three passes
// settle an edge or a corner, where two walls meet. A particle in front of every surface (h_is >=
// l0/2 for every s within the reach) is not touched, so the guard changes nothing where no particle
// would have entered a wall. Members of a coarse-aggregate cluster are left to the clusters' own
// contact (solvers/rigid_clusters.hpp), which moves whole bodies.
//
// The normals (WallNormals): where a first-layer particle has dummies behind it (I-MPS),
// n_s = normalised sum_j (1 - r_sj / R)^2 (x_s - x_j) over the wall particles j within
// R = 2 l0, exact on a flat wall and along the diagonal at an edge or corner; a wall of one
// layer (WCSPH) takes the direction in which its first layer spreads least, without a sign,
// which the fluid particle's side gives, and none at an edge, where WCSPH's repulsive wall
// force acts alone (docs/walls.md).

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "core/vec.hpp"

namespace freshflow {

/// How far in front of the first wall layer a fluid centre is kept: the wall surface.
inline constexpr double kWallGuardClearance = 0.5;  // spacings
/// How near a fluid centre put back may come to a first-layer wall particle, in 3D: on the plane
/// surface straight over a wall particle it would sit l0/2 from it, where that one neighbour
/// weighs w = re/r - 1 = 3.2 in the number density against the lattice's 1.1, and the next
/// pressure throws it off the wall (the 3D L-flow's creeping front: kicks to 0.3 m/s, then a
/// particle out of the box at 9.41 s); at 0.8 l0 it weighs 1.6, 3.5 % of n0 in 3D. In 2D the
/// raised surface made particles sliding over the wall columns ride up into the first fluid
/// row, and the L-flow failed (series 3 at 1.41 s), so 2D keeps the plane (docs/walls.md).
inline constexpr double kWallParticleClearance3d = 0.8;  // spacings

/// What the guard did in one step: how many particles it moved, and from how far behind a
/// surface the deepest came (spacings).
struct WallGuardStep {
  std::size_t moved = 0;
  double deepest = 0.0;
};

/// The first-layer wall particles' normals, pointing to the fluid; zero elsewhere.
template <int D>
struct WallNormals {
  std::vector<Vec<D>> normal;
  std::vector<std::uint8_t> oriented;  ///< 0: a one-layer wall's normal, its sign unknown

  /// From `pairs(s)`, a range holding every particle within 2 l0 of wall particle s.
  template <class Pairs>
  void update(const Particles<D>& p, double spacing, Pairs&& pairs) {
    using Mat = Eigen::Matrix<double, D, D>;
    const double radius = 2.0 * spacing;
    normal.assign(p.size(), Vec<D>::Zero());
    oriented.assign(p.size(), 0);
    for_each_index(p.size(), [&](std::size_t s) {
      if (p.type[s] != ParticleType::Wall || p.wall_layer[s] != 0) return;
      Vec<D> away = Vec<D>::Zero();
      Mat spread = Mat::Zero();
      bool dummies = false;
      for (auto j : pairs(s)) {
        if (!is_wall(p.type[j])) continue;
        const Vec<D> r = p.position[s] - p.position[j];
        const double d = r.norm();
        if (d >= radius) continue;
        const double w = (1.0 - d / radius) * (1.0 - d / radius);
        away += w * r;
        dummies = dummies || p.wall_layer[j] >= 1;
        if (p.wall_layer[j] == 0) spread += w * r * r.transpose();
      }
      if (dummies) {
        if (away.norm() > 0.0) normal[s] = away.normalized(), oriented[s] = 1;
        return;
      }
      const Eigen::SelfAdjointEigenSolver<Mat> eigen(spread);
      // An edge or a corner of a one-layer wall: no direction spreads least by far.
      if (eigen.eigenvalues()[0] < 0.25 * eigen.eigenvalues()[1])
        normal[s] = eigen.eigenvectors().col(0);
    });
  }
};

/// Puts the fluid particles behind a wall surface back on it (see above); `x` and `u` are the
/// step's new positions and velocities, `pairs(i)` a range holding every particle within
/// 2 l0 of i.
template <int D, class Pairs>
WallGuardStep guard_walls(const Particles<D>& p, std::vector<Vec<D>>& x, std::vector<Vec<D>>& u,
                          const WallNormals<D>& walls, double spacing, Pairs&& pairs) {
  const double radius = 2.0 * spacing;
  const double reach = (D == 2 ? 0.6 : 0.75) * spacing;
  const double surface_height = kWallGuardClearance * spacing;
  const double nearest = (D == 3 ? kWallParticleClearance3d : 0.0) * spacing;
  std::vector<double> depth(p.size(), -1.0);  // >= 0: moved; how far behind the surface it was
  const auto behind_a_surface = [&](std::size_t i) {
    for (auto s : pairs(i)) {
      if (walls.normal[s].isZero()) continue;
      const Vec<D> r = x[i] - x[s];
      if (r.squaredNorm() >= radius * radius) continue;
      const double h =
          walls.oriented[s] ? r.dot(walls.normal[s]) : std::abs(r.dot(walls.normal[s]));
      if (h < surface_height && r.squaredNorm() - h * h < reach * reach) return true;
    }
    return false;
  };
  for_each_index(p.size(), [&](std::size_t i) {
    if (p.type[i] != ParticleType::Fluid || p.body[i] >= 0) return;
    // Only a particle behind a surface is moved; where to, the clearance from s too decides.
    for (int pass = 0; pass < 3 && (pass > 0 || behind_a_surface(i)); ++pass) {
      double worst = 0.0, lowest = std::numeric_limits<double>::infinity();
      std::size_t surface = p.size();
      Vec<D> n = Vec<D>::Zero();
      for (auto s : pairs(i)) {
        if (walls.normal[s].isZero()) continue;
        const Vec<D> r = x[i] - x[s];
        if (r.squaredNorm() >= radius * radius) continue;
        Vec<D> ns = walls.normal[s];
        double h = r.dot(ns);
        if (!walls.oriented[s] && h < 0.0) ns = -ns, h = -h;  // the fluid's side of one layer
        const double t2 = std::max(0.0, r.squaredNorm() - h * h);
        // The least height over s: the surface within the reach, and the distance from s.
        if (t2 >= reach * reach && t2 >= nearest * nearest) continue;  // not over s
        double least = t2 < reach * reach ? surface_height : 0.0;
        if (t2 < nearest * nearest) least = std::max(least, std::sqrt(nearest * nearest - t2));
        if (t2 < reach * reach) lowest = std::min(lowest, h);
        if (least - h > worst) worst = least - h, surface = s, n = ns;
      }
      if (surface == p.size()) break;
      x[i] += worst * n;
      const double inward = (u[i] - u[surface]).dot(n);
      if (inward < 0.0) u[i] -= inward * n;
      if (pass == 0) depth[i] = std::max(0.0, surface_height - lowest);
    }
  });
  WallGuardStep step;
  for (double d : depth)
    if (d >= 0.0) ++step.moved, step.deepest = std::max(step.deepest, d / spacing);
  return step;
}

/// Fluid particles closer than one spacing to a dummy wall particle (wall layer >= 1): past the
/// first layer's plane, inside the wall. Legitimately the nearest dummy is 1.5 l0 away or more
/// (2 l0 below a fluid particle at its lattice place). The check behind the guard, and the
/// warning where the guard is off.
template <int D, class Neighbours>
std::size_t count_inside_walls(const Particles<D>& p, const std::vector<Vec<D>>& x, double spacing,
                               Neighbours&& neighbours) {
  std::vector<std::uint8_t> inside(p.size(), 0);
  for_each_index(p.size(), [&](std::size_t i) {
    if (p.type[i] != ParticleType::Fluid) return;
    for (auto j : neighbours(i))
      if (is_wall(p.type[j]) && p.wall_layer[j] >= 1 &&
          (x[i] - x[j]).squaredNorm() < spacing * spacing) {
        inside[i] = 1;
        return;
      }
  });
  std::size_t count = 0;
  for (auto v : inside) count += v;
  return count;
}

/// What the guard did over a run, or, with the guard off (`wall.guard = false`), how many
/// particles went inside a wall: the run's warning.
struct WallGuardRecord {
  bool guarding = true;
  std::size_t most_at_once = 0;
  std::size_t total = 0;     ///< particle-steps
  double deepest = 0.0;      ///< spacings behind a surface, the guard's deepest catch
  double first_time = -1.0;  ///< s; < 0: never

  void note(WallGuardStep step, double time) {
    if (step.moved == 0) return;
    if (first_time < 0.0) first_time = time;
    most_at_once = std::max(most_at_once, step.moved);
    total += step.moved;
    deepest = std::max(deepest, step.deepest);
  }

  std::vector<std::string> warnings() const {
    if (first_time < 0.0) return {};
    if (guarding)
      return {fmt::format(
          "the wall guard put fluid particles that had crossed a wall surface back on it {} "
          "time(s), at most {} in one step, the deepest {:.2g} spacings behind it, the first at "
          "t = {:.4g} s: the flow next to the wall is not resolved there (docs/walls.md)",
          total, most_at_once, deepest, first_time)};
    return {fmt::format(
        "{} fluid particle(s) went inside a wall (past its first layer, within one spacing of a "
        "dummy wall particle), the first at t = {:.4g} s: the flow near them is not to be "
        "trusted, and a stop rule may read their motion (wall.guard = false; docs/walls.md)",
        most_at_once, first_time)};
  }
};

}  // namespace freshflow
