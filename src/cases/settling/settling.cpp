#include "cases/settling/settling.hpp"

#include <fmt/format.h>

#include <cmath>

#include "aggregate/hull.hpp"
#include "cases/container.hpp"
#include "cases/cross_section.hpp"
#include "core/errors.hpp"
#include "solvers/rigid_clusters.hpp"

namespace freshflow {
namespace {

/// A vertical circular tube of radius R about the axis through (W/2, W/2), its mortar from the
/// floor to `height` and its walls (`layers` deep, behind the lattice circle and the floor) up
/// to `layers` spacings above it. A wall point's layer is how many whole spacings it lies behind
/// the circle or the floor, whichever is more (as the box's corners); only layer 0 solves the
/// pressure equation. The domain reaches `headroom` above the particles (as the box's).
CaseParticles<3> build_tube(double radius, double height, double spacing, int layers,
                            double headroom) {
  CaseParticles<3> out;
  const long rows = std::lround(height / spacing);
  const Vec<3> axis(radius, radius, 0.0);
  for_each_cross_point<3>(radius, radius + layers * spacing, spacing, [&](const Vec<3>& cross) {
    const double r = axis_distance<3>(cross);
    const int side = r < radius ? -1 : static_cast<int>(std::floor((r - radius) / spacing));
    if (side >= layers) return;
    for (long m = -layers; m < rows + layers; ++m) {
      const int depth = std::max(side, m < 0 ? static_cast<int>(-m - 1) : -1);
      if (depth < 0 && m >= rows) continue;  // inside the tube, above the mortar
      ParticleSeed<3> seed;
      seed.position = axis + cross;
      seed.position[2] = (static_cast<double>(m) + 0.5) * spacing;
      if (depth >= 0) {
        seed.type = depth == 0 ? ParticleType::Wall : ParticleType::DummyWall;
        seed.wall_layer = depth;
      }
      out.particles.add(seed);
    }
  });
  link_dummy_walls(out.particles, spacing, layers);
  out.domain = bounding_box(out.particles, 2.0 * spacing);
  out.domain.hi[2] += headroom;
  return out;
}

}  // namespace

double settling_wall_radius(const SettlingParams& p, double spacing) {
  return p.tube ? lattice_tube_radius(0.5 * p.box_width, spacing) : 0.5 * p.box_width;
}

template <int D>
CaseParticles<D> build_settling(const SettlingParams& p, double aggregate_density, double spacing,
                                int layers) {
  Vec<D> block = Vec<D>::Constant(p.box_width);
  block[D - 1] = p.box_height;
  Vec<D> tank = block;
  tank[D - 1] += layers * spacing;  // the walls rise `layers` spacings above the mortar
  CaseParticles<D> out = [&] {
    if constexpr (D == 3)
      if (p.tube) return build_tube(0.5 * p.box_width, p.box_height, spacing, layers, p.box_height);
    return build_block_in_open_tank<D>(block, tank, spacing, layers, p.box_height);
  }();
  Vec<D> centre = Vec<D>::Constant(0.5 * p.box_width);
  centre[D - 1] = p.release_height;
  auto& particles = out.particles;
  aggregate::RandomStream random(static_cast<std::uint64_t>(p.seed));
  const auto hull = p.random_shape
                        ? aggregate::Hull<D>::random(p.aggregate_diameter, p.shape_roughness,
                                                     p.shape_modes, random)
                        : aggregate::Hull<D>::round(p.aggregate_diameter);
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.type[i] == ParticleType::Fluid && hull.contains(particles.position[i] - centre))
      particles.material[i] = 1, particles.body[i] = 0;
  bool any = false;
  for (auto b : particles.body) any = any || b == 0;
  if (!any)
    throw InputError("settling.aggregate_diameter",
                     fmt::format("{:g} m holds no particle of the lattice at {:g} m: give at least "
                                 "{:g} m",
                                 p.aggregate_diameter, spacing, 2.0 * spacing));
  attach_bodies(particles, aggregate_density * std::pow(spacing, D));
  return out;
}

template CaseParticles<2> build_settling(const SettlingParams&, double, double, int);
template CaseParticles<3> build_settling(const SettlingParams&, double, double, int);

}  // namespace freshflow
