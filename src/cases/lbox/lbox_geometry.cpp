// Geometry `lbox`: its `lbox.*` keys, builder and probes (lbox.hpp) behind Geometry.

#include <fmt/format.h>

#include "cases/aggregate_fill.hpp"
#include "cases/lbox/lbox.hpp"
#include "cases/registry.hpp"
#include "core/errors.hpp"

namespace freshflow {
namespace {

class LBox final : public DimensionalGeometry<LBox> {
 public:
  explicit LBox(const LBoxParams& p) : p_(p) {}

  /// L of (3.31): the fill's height.
  double characteristic_length() const override { return p_.box.fill_height; }
  /// Concrete: the mortar filled with aggregate when the case asks for it.
  bool places_aggregate() const override { return true; }

  /// The flow's probe (lflow.hpp) stops on the material's unloaded yield stress: the
  /// concrete's as one phase, the mortar's with aggregate.
  template <int D>
  BuiltGeometry<D> build_in(const CaseContext& c) const {
    BuiltGeometry<D> built;
    built.particles = build_lflow<D>(p_.box, c.run.spacing, c.wall_layers);
    built.probes.push_back(make_lflow_probe<D>(p_.box, unloaded_yield_stress(c.material.rheology),
                                               c.material.density, c.run.spacing,
                                               lflow_deposit_theory<D>(p_.box, c)));
    if (c.aggregate_fill)
      built.probes.push_back(fill_with_aggregate<D>(built.particles, *c.aggregate_fill,
                                                    c.aggregate->density, c.run.spacing,
                                                    lbox_zones<D>(p_)));
    if (p_.box.gate_open_time > 0.0)
      built.step_start_hooks.push_back(withdraw_gate<D>(p_.box, c.run.spacing, c.wall_layers));
    return built;
  }

 private:
  LBoxParams p_;
};

std::unique_ptr<const Geometry> read_lbox(io::CaseReader& r, const CaseContext& c) {
  using io::Limits;
  LBoxParams p;
  p.box = read_l_shaped_box(r, "lbox", c.run, LBoxParams::default_box(), false);
  p.box.gate_open_time = r.real("lbox.standing_time", 0.0, Limits::non_negative(), "s");
  p.zone_length = r.real("lbox.zone_length", p.zone_length, Limits::positive(), "m");
  if (p.zone_count() < 1)
    throw InputError("lbox.zone_length",
                     fmt::format("{:g} m is longer than the horizontal room ({:g} m)",
                                 p.zone_length, p.box.horizontal_room_length));
  return std::make_unique<LBox>(p);
}

}  // namespace

GeometryKind lbox_geometry() {
  return {"lbox", read_lbox};
}

}  // namespace freshflow
