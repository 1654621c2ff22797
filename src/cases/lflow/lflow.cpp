#include "cases/lflow/lflow.hpp"

#include <algorithm>
#include <array>

#include "cases/container.hpp"

namespace freshflow {

double LFlowParams::wall_top() const {
  return std::min(vertical_room_height, fill_height + wall_height_above_fill);
}

namespace {

/// Cells lo <= k < hi per axis.
template <int D>
struct CellRange {
  IVec<D> lo, hi;
  /// 0 for a cell just outside the range, k for k cells further out along the worst axis
  /// (the Chebyshev distance of container.cpp's layers), -1 inside.
  int depth_outside(const IVec<D>& k) const {
    int depth = -1;
    for (int a = 0; a < D; ++a) {
      if (k[a] < lo[a]) depth = std::max(depth, lo[a] - 1 - k[a]);
      if (k[a] >= hi[a]) depth = std::max(depth, k[a] - hi[a]);
    }
    return depth;
  }
};

}  // namespace

template <int D>
CaseParticles<D> build_lflow(const LFlowParams& p, double spacing, int layers) {
  constexpr int up = D - 1;
  const int room = cells_across(p.vertical_room_length, spacing);
  const int run = cells_across(p.horizontal_room_length, spacing);
  const int ceiling = cells_across(p.horizontal_room_height, spacing);
  const int top = cells_across(p.wall_top(), spacing);
  const int across = cells_across(p.width, spacing);

  // The inside: the vertical room (reaching past the walls' top, which is open) and the
  // horizontal room, as cell ranges; a lattice cell outside both within `layers` is wall.
  CellRange<D> vertical{IVec<D>::Zero(), IVec<D>::Zero()}, horizontal = vertical;
  vertical.hi[0] = room, vertical.hi[up] = top + layers;
  horizontal.lo[0] = room, horizontal.hi[0] = room + run, horizontal.hi[up] = ceiling;
  if constexpr (D == 3) vertical.hi[1] = horizontal.hi[1] = across;

  CaseParticles<D> out;
  CellBox<D> fluid{Vec<D>::Zero(), vertical.hi};
  fluid.cells[up] = cells_across(p.fill_height, spacing);
  add_fluid_block(out.particles, spacing, fluid);

  IVec<D> lo = IVec<D>::Constant(-layers), hi = (horizontal.hi.array() + layers).matrix();
  hi[up] = top;  // the vertical room's walls end at its top
  if constexpr (D == 3) hi[1] = across + layers;
  for_each_cell<D>(lo, hi, [&](const IVec<D>& k) {
    const int depth = std::min(vertical.depth_outside(k), horizontal.depth_outside(k));
    if (depth < 0 || depth >= layers) return;
    ParticleSeed<D> seed;
    seed.position = (k.template cast<double>().array() + 0.5).matrix() * spacing;
    seed.type = depth == 0 ? ParticleType::Wall : ParticleType::DummyWall;
    seed.wall_layer = depth;
    out.particles.add(seed);
  });
  link_dummy_walls(out.particles, spacing, layers);
  out.domain = bounding_box(out.particles, 2.0 * spacing);
  out.domain.hi[up] += p.fill_height;
  return out;
}

template CaseParticles<2> build_lflow(const LFlowParams&, double, int);
template CaseParticles<3> build_lflow(const LFlowParams&, double, int);

}  // namespace freshflow
