#include "cases/container.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace freshflow {
int wall_layers_for(double radius_in_spacings) {
  return static_cast<int>(std::floor(radius_in_spacings)) + 1;
}

template <int D>
void add_fluid_block(Particles<D>& particles, double spacing, const CellBox<D>& fluid,
                     int material) {
  for_each_cell<D>(IVec<D>::Zero(), fluid.cells, [&](const IVec<D>& k) {
    ParticleSeed<D> seed;
    seed.position = fluid.origin + (k.template cast<double>().array() + 0.5).matrix() * spacing;
    seed.material = material;
    particles.add(seed);
  });
}

template <int D>
void add_open_container_walls(Particles<D>& particles, double spacing, const CellBox<D>& inside,
                              int layers) {
  IVec<D> lo = IVec<D>::Constant(-layers);
  IVec<D> hi = (inside.cells.array() + layers).matrix();
  hi[D - 1] = inside.cells[D - 1];  // open top: the side walls end at the container's top
  for_each_cell<D>(lo, hi, [&](const IVec<D>& k) {
    int depth = -1;  // how many cells outside the inside, minus one, along the worst axis
    for (int a = 0; a < D; ++a) {
      if (k[a] < 0) depth = std::max(depth, -k[a] - 1);
      if (k[a] >= inside.cells[a]) depth = std::max(depth, k[a] - inside.cells[a]);
    }
    if (depth < 0) return;  // inside
    ParticleSeed<D> seed;
    seed.position = inside.origin + (k.template cast<double>().array() + 0.5).matrix() * spacing;
    seed.type = depth == 0 ? ParticleType::Wall : ParticleType::DummyWall;
    seed.wall_layer = depth;
    particles.add(seed);
  });
}

template <int D>
void link_dummy_walls(Particles<D>& particles, double spacing, int layers) {
  std::vector<std::size_t> first_layer;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.type[i] == ParticleType::Wall && particles.wall_layer[i] == 0)
      first_layer.push_back(i);
  if (first_layer.empty()) return;
  NeighborSearch<D> search(bounding_box(particles, spacing), (layers + 1) * spacing * std::sqrt(D));
  // Nearest first-layer particle of each dummy, found among the cells around it.
  std::vector<std::uint8_t> is_first(particles.size(), 0);
  for (auto i : first_layer) is_first[i] = 1;
  std::vector<std::uint8_t> wants(particles.size(), 0);
  for (std::size_t i = 0; i < particles.size(); ++i)
    wants[i] = particles.type[i] == ParticleType::DummyWall;
  search.build(particles.position, wants);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (!wants[i]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (auto j : search.neighbors(i)) {
      if (!is_first[j] || particles.wall_motion[j] != particles.wall_motion[i]) continue;
      const double d = (particles.position[j] - particles.position[i]).squaredNorm();
      if (d < best - 1e-12 * spacing * spacing) best = d, particles.pressure_source[i] = j;
    }
  }
}

template <int D>
CaseParticles<D> build_block_in_open_tank(const Vec<D>& block, const Vec<D>& tank, double spacing,
                                          int layers, double headroom) {
  CellBox<D> fluid{Vec<D>::Zero(), IVec<D>::Zero()};
  CellBox<D> inside = fluid;
  for (int a = 0; a < D; ++a) {
    fluid.cells[a] = cells_across(block[a], spacing);
    inside.cells[a] = cells_across(tank[a], spacing);
  }
  CaseParticles<D> out;
  add_fluid_block(out.particles, spacing, fluid);
  add_open_container_walls(out.particles, spacing, inside, layers);
  link_dummy_walls(out.particles, spacing, layers);
  out.domain = bounding_box(out.particles, 2.0 * spacing);
  out.domain.hi[D - 1] += headroom;
  return out;
}

template <int D>
Box<D> bounding_box(const Particles<D>& particles, double margin) {
  Vec<D> lo = Vec<D>::Constant(std::numeric_limits<double>::infinity());
  Vec<D> hi = -lo;
  for (const auto& x : particles.position) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  return {(lo.array() - margin).matrix(), (hi.array() + margin).matrix()};
}

template void add_fluid_block(Particles<2>&, double, const CellBox<2>&, int);
template void add_fluid_block(Particles<3>&, double, const CellBox<3>&, int);
template void add_open_container_walls(Particles<2>&, double, const CellBox<2>&, int);
template void add_open_container_walls(Particles<3>&, double, const CellBox<3>&, int);
template void link_dummy_walls(Particles<2>&, double, int);
template void link_dummy_walls(Particles<3>&, double, int);
template CaseParticles<2> build_block_in_open_tank(const Vec<2>&, const Vec<2>&, double, int,
                                                   double);
template CaseParticles<3> build_block_in_open_tank(const Vec<3>&, const Vec<3>&, double, int,
                                                   double);
template Box<2> bounding_box(const Particles<2>&, double);
template Box<3> bounding_box(const Particles<3>&, double);

}  // namespace freshflow
