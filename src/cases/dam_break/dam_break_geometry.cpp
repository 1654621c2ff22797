// Geometry `dam_break`: its `dam_break.*` keys, builder and probe behind Geometry.

#include <fmt/format.h>

#include "cases/dam_break/dam_break_probe.hpp"
#include "cases/registry.hpp"
#include "cases/spans.hpp"
#include "core/errors.hpp"

namespace freshflow {
namespace {

class DamBreak final : public DimensionalGeometry<DamBreak> {
 public:
  explicit DamBreak(const DamBreakParams& p) : p_(p) {}

  /// L of (3.31): the column's height.
  double characteristic_length() const override { return p_.column_height; }

  template <int D>
  BuiltGeometry<D> build_in(const CaseContext& c) const {
    BuiltGeometry<D> built;
    built.particles = build_dam_break<D>(p_, c.run.spacing, c.wall_layers);
    const DamBreakMaterial material{c.material.density, plastic_viscosity(c.material.rheology),
                                    unloaded_yield_stress(c.material.rheology), c.run.gravity};
    built.probes.push_back(make_dam_break_probe<D>(p_, material, c.run.spacing));
    return built;
  }

 private:
  DamBreakParams p_;
};

/// Each length a whole number (>= 4) of spacings, and the column inside the tank (narrower
/// than it, so that it can collapse, and no taller than its walls).
std::unique_ptr<const Geometry> read_dam_break(io::CaseReader& r, const CaseContext& c) {
  const double l0 = c.run.spacing;
  DamBreakParams p;
  p.column_width = read_span(r, "dam_break.column_width", l0);
  p.column_height = read_span(r, "dam_break.column_height", l0);
  p.tank_length = read_span(r, "dam_break.tank_length", l0);
  p.tank_height = read_span(r, "dam_break.tank_height", l0);
  if (c.run.dimension == 3 && r.has("dam_break.depth"))
    p.depth = read_span(r, "dam_break.depth", l0);
  else if (c.run.dimension == 3)  // default: a square column cross-section
    p.depth = r.real("dam_break.depth", p.column_width, io::Limits::positive(), "m");
  else
    r.ignore("dam_break.depth");
  p.stop_reference_time = read_stop_reference_time(r, "dam_break.stop_reference_time");
  if (p.column_width >= p.tank_length - 0.5 * l0)
    throw InputError(
        "dam_break.column_width",
        fmt::format("{:g} m is not less than dam_break.tank_length = {:g} m: the column "
                    "must leave room in the tank to collapse into",
                    p.column_width, p.tank_length));
  if (p.column_height > p.tank_height + 0.5 * l0)
    throw InputError("dam_break.column_height",
                     fmt::format("{:g} m is taller than dam_break.tank_height = {:g} m",
                                 p.column_height, p.tank_height));
  return std::make_unique<DamBreak>(p);
}

}  // namespace

GeometryKind dam_break_geometry() {
  return {"dam_break", read_dam_break};
}

}  // namespace freshflow
