// Geometry `settling`: its `settling.*` keys, builder and probe (settling.hpp) behind Geometry.

#include <fmt/format.h>

#include "cases/registry.hpp"
#include "cases/settling/settling.hpp"
#include "cases/spans.hpp"
#include "core/errors.hpp"

namespace freshflow {
namespace {

class Settling final : public DimensionalGeometry<Settling> {
 public:
  explicit Settling(const SettlingParams& p) : p_(p) {}

  /// L of (3.31): the mortar's height.
  double characteristic_length() const override { return p_.box_height; }
  bool places_aggregate() const override { return true; }

  template <int D>
  BuiltGeometry<D> build_in(const CaseContext& c) const {
    const Material& aggregate = *c.aggregate;  // the reader refused a case without one
    BuiltGeometry<D> built;
    built.particles = build_settling<D>(p_, aggregate.density, c.run.spacing, c.wall_layers);
    const SettlingPhases phases{c.material.density, plastic_viscosity(c.material.rheology),
                                unloaded_yield_stress(c.material.rheology), aggregate.density,
                                c.run.gravity};
    built.probes.push_back(make_settling_probe<D>(p_, phases));
    return built;
  }

 private:
  SettlingParams p_;
};

std::unique_ptr<const Geometry> read_settling(io::CaseReader& r, const CaseContext& c) {
  using io::Limits;
  if (!c.aggregate)
    throw InputError("aggregate.density",
                     "the settling geometry needs the aggregate: add an [aggregate] table with "
                     "its density (kg/m3)");
  if (c.aggregate_fill)
    throw InputError("aggregate.volume_fraction",
                     "the settling geometry places its one aggregate from settling.*: a fill "
                     "of the mortar with aggregate is not for it");
  SettlingParams p;
  p.aggregate_diameter = r.real("settling.aggregate_diameter", Limits::positive(), "m");
  p.random_shape = r.choice("settling.aggregate_shape", "round", {"round", "random"}) == "random";
  if (p.random_shape) {
    p.shape_roughness =
        r.real("settling.shape_roughness", p.shape_roughness, Limits::between(0.0, 0.5), "");
    p.shape_modes = static_cast<int>(r.integer("settling.shape_modes", p.shape_modes, 1, 8));
    p.seed = c.run.seed;
  } else {
    for (const char* key : {"settling.shape_roughness", "settling.shape_modes"})
      r.set_aside(key, "the aggregate shape \"random\", not the chosen \"round\"");
  }
  p.tube = r.choice("settling.container", "box", {"box", "tube"}) == "tube";
  if (p.tube && c.run.dimension != 3)
    throw InputError("settling.container",
                     "\"tube\" is a 3D container (a circular tube); in 2D the container is the "
                     "channel between two walls: give \"box\"");
  p.box_width = read_span(r, "settling.box_width", c.run.spacing);
  p.box_height = read_span(r, "settling.box_height", c.run.spacing);
  const double d = p.aggregate_diameter;
  if (d >= p.box_width)
    throw InputError("settling.aggregate_diameter",
                     fmt::format("{:g} m does not fit between the side walls ({:g} m apart): give "
                                 "less than {:g} m",
                                 d, p.box_width, p.box_width));
  p.release_height = r.real("settling.release_height", Limits::positive(), "m");
  if (p.release_height < 0.5 * d || p.release_height > p.box_height - 0.5 * d)
    throw InputError("settling.release_height",
                     fmt::format("{:g} m puts the aggregate outside the mortar (floor 0, surface "
                                 "{:g} m): give {:g} to {:g} m",
                                 p.release_height, p.box_height, 0.5 * d, p.box_height - 0.5 * d));
  if (c.aggregate->density <= c.material.density)
    throw InputError("aggregate.density",
                     fmt::format("{:g} kg/m3 is not heavier than the mortar ({:g} kg/m3): it would "
                                 "not settle",
                                 c.aggregate->density, c.material.density));
  return std::make_unique<Settling>(p);
}

}  // namespace

GeometryKind settling_geometry() {
  return {"settling", read_settling};
}

}  // namespace freshflow
