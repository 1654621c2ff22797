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
                                               c.material.density, c.run.spacing));
    return built;
  }

 private:
  LFlowParams p_;
};

/// Every length a whole number of spacings, the fill inside the vertical room and the
/// horizontal room lower than the fill (else nothing would flow).
std::unique_ptr<const Geometry> read_lflow(io::CaseReader& r, const CaseContext& c) {
  using io::Limits;
  const double l0 = c.run.spacing;
  LFlowParams p;
  p.fill_height = read_span(r, "lflow.fill_height", l0);
  p.vertical_room_length = read_span(r, "lflow.vertical_room_length", l0, p.vertical_room_length);
  p.width = c.run.dimension == 3 ? read_span(r, "lflow.width", l0, p.width) : p.width;
  p.vertical_room_height = read_span(r, "lflow.vertical_room_height", l0, p.vertical_room_height);
  p.horizontal_room_length =
      read_span(r, "lflow.horizontal_room_length", l0, p.horizontal_room_length);
  p.horizontal_room_height =
      read_span(r, "lflow.horizontal_room_height", l0, p.horizontal_room_height);
  p.wall_height_above_fill =
      r.real("lflow.wall_height_above_fill", p.wall_height_above_fill, Limits::non_negative(), "m");
  p.stop_reference_time = read_stop_reference_time(r, "lflow.stop_reference_time");
  if (p.fill_height > p.vertical_room_height)
    throw InputError("lflow.fill_height",
                     fmt::format("{:g} m does not fit in the vertical room ({:g} m high)",
                                 p.fill_height, p.vertical_room_height));
  if (p.horizontal_room_height >= p.fill_height)
    throw InputError("lflow.horizontal_room_height",
                     fmt::format("{:g} m must be lower than the fill ({:g} m)",
                                 p.horizontal_room_height, p.fill_height));
  return std::make_unique<LFlow>(p);
}

}  // namespace

GeometryKind lflow_geometry() {
  return {"lflow", read_lflow};
}

}  // namespace freshflow
