#include "solvers/mps/wall_friction.hpp"

#include "core/parallel.hpp"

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
  for_each_index(n, [&](std::size_t i) {
    if (p.type[i] != ParticleType::Fluid) return;
    Vec<D> sum = Vec<D>::Zero();
    for (auto j : neighbors.neighbors(i)) {
      if (!decoupled_[j]) continue;
      const Vec<D> r = p.position[i] - p.position[j];
      sum += ops.laplacian_kernel().laplacian_weight(r.norm()) * r;
    }
    const double length = sum.norm();
    if (length <= 0.0) return;
    const Vec<D> normal = sum / length;
    share_[i] = spacing * c * length;
    const Vec<D>& u = p.velocity[i];
    const double sliding = (u - u.dot(normal) * normal).norm();
    drag_[i] = time_step * share_[i] * slip_.traction_coefficient(sliding) / (density[i] * spacing);
    drag_rhs_[i] = drag_[i] * u.dot(normal) * normal;
  });
}

template class WallFriction<2>;
template class WallFriction<3>;

}  // namespace freshflow
