#include "solvers/sph/slip_wall.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/parallel.hpp"
#include "solvers/slip_wall_area.hpp"

namespace freshflow {

template <int D>
void SphSlipWall<D>::mark(const Particles<D>& p) {
  slipping_.assign(p.size(), 0);
  if (!active()) return;
  for_each_index(p.size(), [&](std::size_t j) { slipping_[j] = is_slipping_wall(p, j); });
}

template <int D>
void SphSlipWall<D>::set_wall_normals(const Particles<D>& p, const Box<D>& domain,
                                      const CubicSpline<D>& kernel) {
  wall_normal_.assign(p.size(), Vec<D>::Zero());
  corner_wall_.assign(p.size(), 0);
  if (!active()) return;
  if (slipping_.size() != p.size()) mark(p);
  NeighborSearch<D> walls(domain, kernel.support());
  walls.build(p.position, slipping_);
  for_each_index(p.size(), [&](std::size_t j) {
    if (!slipping_[j]) return;
    Mat spread = Mat::Zero();
    for (auto k : walls.neighbors(j)) {
      if (!slipping_[k]) continue;
      const Vec<D> r = p.position[k] - p.position[j];
      spread += kernel.value(r.norm()) * r * r.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Mat> eigen(spread);
    wall_normal_[j] = eigen.eigenvectors().col(0);  // the smallest eigenvalue's
    // An edge or a corner: the wall spreads alike in two directions, no normal stands out.
    corner_wall_[j] = eigen.eigenvalues()[0] > kCornerSpread * eigen.eigenvalues()[1];
  });
}

template <int D>
void SphSlipWall<D>::update(const Particles<D>& p, const NeighborSearch<D>& neighbors,
                            const CubicSpline<D>& kernel, const RepulsiveWall& repulsion,
                            double spacing, const std::vector<double>& density,
                            const std::vector<Mat>& gradient) {
  const std::size_t n = p.size();
  spacing_ = spacing;
  rate_.assign(n, 0.0);
  depth_.assign(n, 0.0);
  correction_.assign(n, Vec<D>::Zero());
  repulsion_.assign(n, Vec<D>::Zero());
  if (!active()) return;
  if (slipping_.size() != n) mark(p);
  const double eta2 = 0.01 * kernel.h * kernel.h;
  const double volume = std::pow(spacing, D);
  // g_ij = l0 2 V_j (-r.grad W)/(r^2 + eta^2) (r.n): the viscous term's missing flux.
  auto part = [&](std::size_t i, std::size_t j, const Vec<D>& normal) {
    const Vec<D> r = p.position[i] - p.position[j];
    return spacing * 2.0 * volume * -r.dot(kernel.gradient(r)) / (r.squaredNorm() + eta2) *
           r.dot(normal);
  };
  if (wall_normal_.size() != n) throw std::logic_error("SphSlipWall: set_wall_normals first");
  normal_.assign(n, Vec<D>::Zero());
  in_corner_.assign(n, 0);
  for_each_index(n, [&](std::size_t i) {
    if (p.type[i] != ParticleType::Fluid) return;
    Vec<D> sum = Vec<D>::Zero();
    bool corner = false;
    for (auto j : neighbors.neighbors(i)) {
      if (!slipping_[j]) continue;
      if (corner_wall_[j]) {
        corner = true;
        continue;
      }
      const Vec<D> r = p.position[i] - p.position[j];
      const double w = kernel.value(r.norm());
      sum += r.dot(wall_normal_[j]) >= 0.0 ? w * wall_normal_[j] : -w * wall_normal_[j];
    }
    if (sum.norm() > 0.0) normal_[i] = sum.normalized();
    for (auto j : neighbors.neighbors(i))  // walls of more than one direction around i
      if (slipping_[j] && !corner_wall_[j] &&
          std::abs(wall_normal_[j].dot(normal_[i])) < kCornerCosine)
        corner = true;
    in_corner_[i] = corner;
  });
  share_ = slip_wall_shares(p, neighbors, slipping_, normal_, area_per_particle_, part);
  for_each_index(n, [&](std::size_t i) {
    if (in_corner_[i]) {  // Monaghan's own pair forces: no single wall to slide along
      for (auto j : neighbors.neighbors(i))
        if (slipping_[j] && p.wall_layer[j] == 0)
          repulsion_[i] += repulsion.acceleration<D>(p.position[i] - p.position[j]);
    }
    if (normal_[i].isZero()) return;
    depth_[i] = slip_wall_depth(p, neighbors, slipping_, i, normal_[i], spacing);
    const auto s = sliding<D>(p.velocity[i], normal_[i], depth_[i], gradient[i] * normal_[i]);
    correction_[i] = s.correction;
    rate_[i] = share_[i] * slip_.traction_coefficient(s.at_wall().norm()) / (density[i] * spacing);
    if (in_corner_[i]) return;
    double weight = 0.0, distance = 0.0;  // y_i, weighted along the wall by P_j
    for (auto j : neighbors.neighbors(i)) {
      if (!slipping_[j] || p.wall_layer[j] != 0) continue;
      const Vec<D> r = p.position[i] - p.position[j];
      const double y = r.dot(normal_[i]);
      const double t = (r - y * normal_[i]).norm() / spacing;
      if (t >= 1.0) continue;
      const double w = 0.5 * (1.0 + std::cos(std::numbers::pi * t));
      weight += w, distance += w * y;
    }
    if (weight > 0.0) repulsion_[i] = repulsion.acceleration<D>((distance / weight) * normal_[i]);
  });
}

template <int D>
void SphSlipWall<D>::apply(double dt, const Particles<D>& p, std::vector<Vec<D>>& velocity) const {
  if (!active()) return;
  for_each_index(p.size(), [&](std::size_t i) {
    if (rate_[i] <= 0.0) return;
    const double g = dt * rate_[i];
    WallSliding<D> s{Vec<D>::Zero(), correction_[i]};
    damp_extrapolation(s, g, depth_[i], spacing_);
    Vec<D>& u = velocity[i];
    const Vec<D> normal_part = u.dot(normal_[i]) * normal_[i];
    u = normal_part + (u - normal_part + g * s.correction) / (1.0 + g);
  });
}

template class SphSlipWall<2>;
template class SphSlipWall<3>;

}  // namespace freshflow
