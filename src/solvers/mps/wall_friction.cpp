#include "solvers/mps/wall_friction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parallel.hpp"
#include "solvers/mps/shear_rate.hpp"

namespace freshflow {

template <int D>
void WallFriction<D>::update(const Particles<D>& p, const NeighborSearch<D>& neighbors,
                             const MpsOperators<D>& ops, double spacing, double time_step,
                             const std::vector<double>& density) {
  const std::size_t n = p.size();
  decoupled_.assign(n, 0);
  drag_.assign(n, 0.0);
  drag_rhs_.assign(n, Vec<D>::Zero());
  share_.assign(n, 0.0);
  if (!active()) return;
  for_each_index(n, [&](std::size_t j) { decoupled_[j] = slipping(p, j); });
  const double c = ops.laplacian_coefficient();
  const auto& kernel = ops.laplacian_kernel();
  // g_ij = l0 C w_L (x_i - x_j).n_i: wall particle j's part of fluid particle i's share.
  auto part = [&](std::size_t i, std::size_t j, const Vec<D>& normal) {
    const Vec<D> r = p.position[i] - p.position[j];
    return spacing * c * kernel.laplacian_weight(r.norm()) * r.dot(normal);
  };
  std::vector<Vec<D>> normal(n, Vec<D>::Zero());
  for_each_index(n, [&](std::size_t i) {
    if (p.type[i] != ParticleType::Fluid) return;
    Vec<D> sum = Vec<D>::Zero();
    for (auto j : neighbors.neighbors(i))
      if (decoupled_[j])
        sum += kernel.laplacian_weight((p.position[i] - p.position[j]).norm()) *
               (p.position[i] - p.position[j]);
    if (sum.norm() > 0.0) normal[i] = sum.normalized();
  });
  // Each wall column (a first-layer particle s and the dummies behind it) hands out its wall
  // area (l0^(d-1) on a flat lattice wall, CaseParticles::wall_area_per_particle): its raw total T_s is 1 on a lattice but moves with the fluid's distance from the wall
  // (-12 % for a gap of 0.1 l0) and with its sliding phase (+7 %), so the parts are scaled by
  // 1 / T_s, at most by kMaxScale where the fluid covers a column only partly (a front).
  constexpr double kMaxScale = 2.0;
  std::vector<double> column_total(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {  // serial: a reduction, the same for any thread count
    if (normal[i].isZero()) continue;
    for (auto j : neighbors.neighbors(i))
      if (decoupled_[j])
        column_total[static_cast<std::size_t>(p.pressure_source[j])] += part(i, j, normal[i]);
  }
  for_each_index(n, [&](std::size_t i) {
    if (normal[i].isZero()) return;
    double share = 0.0;
    for (auto j : neighbors.neighbors(i)) {
      if (!decoupled_[j]) continue;
      const double total = column_total[static_cast<std::size_t>(p.pressure_source[j])];
      share += part(i, j, normal[i]) * area_per_column_ *
               std::min(kMaxScale, total > 0.0 ? 1.0 / total : 0.0);
    }
    share_[i] = share;
    // The slip law is evaluated at the wall surface: the velocity along the wall extrapolated
    // from particle i over its distance d_i to the surface with the lagged normal gradient,
    // V_w = |u_t - d_i (G n)_t|. Particle i sits d_i + l0/2 in front of its nearest first-layer
    // wall particle. The extrapolation goes to the right side (lagged), which amplifies a
    // disturbance where drag (d_i / l0 - 1) > 2; it is scaled down to stay below 1 there.
    double depth = std::numeric_limits<double>::infinity();
    for (auto j : neighbors.neighbors(i))
      if (decoupled_[j] && p.wall_layer[j] == 0)
        depth = std::min(depth, (p.position[i] - p.position[j]).dot(normal[i]) - 0.5 * spacing);
    depth = std::max(0.0, std::isfinite(depth) ? depth : 0.0);
    const Vec<D>& u = p.velocity[i];
    const Vec<D> along = u - u.dot(normal[i]) * normal[i];
    const Vec<D> slope =
        velocity_gradient(i, p.position, p.velocity, ops, neighbors.neighbors(i), &decoupled_) *
        normal[i];
    Vec<D> correction = depth * (slope - slope.dot(normal[i]) * normal[i]);
    const Vec<D> at_wall = along - correction;
    drag_[i] =
        time_step * share * slip_.traction_coefficient(at_wall.norm()) / (density[i] * spacing);
    const double gain = drag_[i] * (depth / spacing - 1.0);
    if (gain > 1.0) correction /= gain;
    drag_rhs_[i] = drag_[i] * (u.dot(normal[i]) * normal[i] + correction);
  });
}

template class WallFriction<2>;
template class WallFriction<3>;

}  // namespace freshflow
