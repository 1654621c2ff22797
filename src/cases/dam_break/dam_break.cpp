#include "cases/dam_break/dam_break.hpp"

namespace freshflow {

template <int D>
CaseParticles<D> build_dam_break(const DamBreakParams& p, double spacing, int layers) {
  Vec<D> block = Vec<D>::Constant(p.column_width), tank = Vec<D>::Constant(p.tank_length);
  if constexpr (D == 3) block[1] = tank[1] = p.depth;
  block[D - 1] = p.column_height;
  tank[D - 1] = p.tank_height;
  return build_block_in_open_tank<D>(block, tank, spacing, layers, p.column_height);
}

template CaseParticles<2> build_dam_break(const DamBreakParams&, double, int);
template CaseParticles<3> build_dam_break(const DamBreakParams&, double, int);

}  // namespace freshflow
