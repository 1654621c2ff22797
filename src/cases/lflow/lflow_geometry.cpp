// Geometry `lflow`: its `lflow.*` keys, builder and probe (lflow.hpp) behind Geometry.

#include <fmt/format.h>

#include "cases/lflow/lflow.hpp"
#include "cases/registry.hpp"
#include "cases/spans.hpp"
#include "core/errors.hpp"

namespace freshflow {
namespace {

class LFlow final : public DimensionalGeometry<LFlow> {
 public:
  explicit LFlow(const LFlowParams& p) : p_(p) {}

  /// L of (3.31): the fill's height.
  double characteristic_length() const override { return p_.fill_height; }

  /// The probe's stop threshold scales with the law's unloaded yield stress.
  template <int D>
  BuiltGeometry<D> build_in(const CaseContext& c) const {
    BuiltGeometry<D> built;
    built.particles = build_lflow<D>(p_, c.run.spacing, c.wall_layers);
    built.probes.push_back(make_lflow_probe<D>(p_, unloaded_yield_stress(c.material.rheology),
                                               c.material.density, c.run.spacing,
                                               lflow_deposit_theory<D>(p_, c)));
    return built;
  }

 private:
  LFlowParams p_;
};

std::unique_ptr<const Geometry> read_lflow(io::CaseReader& r, const CaseContext& c) {
  return std::make_unique<LFlow>(read_l_shaped_box(r, "lflow", c.run, LFlowParams{}, true));
}

}  // namespace

/// Every length a whole number of spacings, the fill inside the vertical room and the
/// horizontal room lower than the fill (else nothing would flow).
LFlowParams read_l_shaped_box(io::CaseReader& r, const std::string& kind, const RunParams& run,
                              LFlowParams p, bool fill_required) {
  using io::Limits;
  const double l0 = run.spacing;
  const auto key = [&](const char* name) { return kind + "." + name; };
  p.fill_height = read_span(r, key("fill_height"), l0,
                            fill_required ? std::nullopt : std::optional(p.fill_height));
  p.vertical_room_length = read_span(r, key("vertical_room_length"), l0, p.vertical_room_length);
  if (run.dimension == 3)
    p.width = read_span(r, key("width"), l0, p.width);
  else
    r.ignore(key("width"));
  p.vertical_room_height = read_span(r, key("vertical_room_height"), l0, p.vertical_room_height);
  p.horizontal_room_length =
      read_span(r, key("horizontal_room_length"), l0, p.horizontal_room_length);
  p.horizontal_room_height =
      read_span(r, key("horizontal_room_height"), l0, p.horizontal_room_height);
  p.wall_height_above_fill =
      r.real(key("wall_height_above_fill"), p.wall_height_above_fill, Limits::non_negative(), "m");
  p.stop_reference_time = read_stop_reference_time(r, key("stop_reference_time"));
  if (p.fill_height > p.vertical_room_height)
    throw InputError(key("fill_height"),
                     fmt::format("{:g} m does not fit in the vertical room ({:g} m high)",
                                 p.fill_height, p.vertical_room_height));
  if (p.horizontal_room_height >= p.fill_height)
    throw InputError(key("horizontal_room_height"),
                     fmt::format("{:g} m must be lower than the fill ({:g} m)",
                                 p.horizontal_room_height, p.fill_height));
  return p;
}

GeometryKind lflow_geometry() {
  return {"lflow", read_lflow};
}

}  // namespace freshflow
