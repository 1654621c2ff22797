#include "cases/pipe/pipe.hpp"

#include <cmath>
#include <numbers>

#include "cases/container.hpp"
#include "cases/cross_section.hpp"

namespace freshflow {

template <int D>
double simulated_pipe_radius(const PipeParams& p, double spacing) {
  if (D == 2) return 0.5 * spacing * std::max(1L, std::lround(2.0 * p.bulk_radius() / spacing));
  return lattice_tube_radius(p.bulk_radius(), spacing);
}

template <int D>
CaseParticles<D> build_pipe(const PipeParams& p, double end_time, double spacing, int layers) {
  CaseParticles<D> out;
  const double bulk = D == 2 ? simulated_pipe_radius<D>(p, spacing) : p.bulk_radius();
  const long fill_rows = std::lround(p.fill_length / spacing);
  const double length = p.length > 0.0 ? p.length : p.length_for(end_time, spacing);
  const long top_rows = std::lround(length / spacing);
  const double reach = bulk + layers * spacing;
  long first_layer = 0;  // first-layer wall particles per row
  for_each_cross_point<D>(p.bulk_radius(), reach, spacing, [&](const Vec<D>& cross) {
    const double r = axis_distance<D>(cross);
    ParticleSeed<D> seed;
    seed.position = cross;
    if (r < bulk) {  // fluid above the face, the piston below it
      for (long m = 0; m < fill_rows; ++m) {
        seed.position[D - 1] = (m + 0.5) * spacing;
        out.particles.add(seed);
      }
      seed.wall_motion = 0;
      for (int k = 0; k < layers; ++k) {
        seed.type = k == 0 ? ParticleType::Wall : ParticleType::DummyWall;
        seed.wall_layer = k;
        seed.position[D - 1] = -(k + 0.5) * spacing;
        out.particles.add(seed);
      }
      return;
    }
    const int layer = static_cast<int>(std::floor((r - bulk) / spacing));
    first_layer += layer == 0;
    seed.type = layer == 0 ? ParticleType::Wall : ParticleType::DummyWall;
    seed.wall_layer = layer;
    for (long m = -layers; m < top_rows; ++m) {
      seed.position[D - 1] = (m + 0.5) * spacing;
      out.particles.add(seed);
    }
  });
  link_dummy_walls(out.particles, spacing, layers);
  // The wall's perimeter in spacings over its first-layer particles per row: 1 for the channel's
  // two walls, about 2 pi R / (2 pi R + pi l0) for a lattice circle (0.92 at 12 spacings across).
  const double perimeter =
      D == 2 ? 2.0 : 2.0 * std::numbers::pi * simulated_pipe_radius<D>(p, spacing) / spacing;
  out.wall_area_per_particle = perimeter / static_cast<double>(first_layer);
  out.domain = bounding_box(out.particles, 2.0 * spacing);
  out.domain.hi[D - 1] += 10.0 * spacing;
  out.motions = {WallMotion<D>::translation(p.piston_speed() * up<D>())};
  out.motions.front().start_up_time = p.start_up_time;
  return out;
}

template double simulated_pipe_radius<2>(const PipeParams&, double);
template double simulated_pipe_radius<3>(const PipeParams&, double);
template CaseParticles<2> build_pipe(const PipeParams&, double, double, int);
template CaseParticles<3> build_pipe(const PipeParams&, double, double, int);

}  // namespace freshflow
