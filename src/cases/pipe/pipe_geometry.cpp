// Geometry `pipe`: its `pipe.*` keys, builder and probe with the exact theory of the simulated
// pipe (analysis/pipe_theory.hpp) behind Geometry.

#include <fmt/format.h>

#include <algorithm>

#include "cases/aggregate_fill.hpp"
#include "cases/pipe/pipe.hpp"
#include "cases/pipe/pipe_migration.hpp"
#include "cases/registry.hpp"
#include "cases/spans.hpp"
#include "core/errors.hpp"

namespace freshflow {
namespace {

/// The exact theory's description of the simulated pipe: the law's plastic viscosity and
/// unloaded yield stress (with aggregate, the mortar's), the wall's slip law, and the density of
/// the concrete (with aggregate, the mixture's at the target volume fraction).
template <int D>
PipeCell pipe_cell(const PipeParams& p, const CaseContext& c) {
  PipeCell cell;
  cell.dimension = D;
  cell.radius = simulated_pipe_radius<D>(p, c.run.spacing);
  cell.fill_length = p.fill_length;
  // rho g L is most of the piston's pressure: with aggregate the mixture's mean density
  cell.density = c.material.density;
  if (c.aggregate_fill && c.aggregate)
    cell.density += c.aggregate_fill->volume_fraction * (c.aggregate->density - c.material.density);
  cell.gravity = c.run.gravity;
  cell.piston_speed = p.piston_speed();
  cell.plastic_viscosity = plastic_viscosity(c.material.rheology);
  cell.yield_stress = unloaded_yield_stress(c.material.rheology);
  cell.slips = c.wall.active();
  cell.viscous_constant = c.wall.viscous_constant;
  cell.slip_yield_stress = c.wall.yield_stress;
  return cell;
}

class Pipe final : public DimensionalGeometry<Pipe> {
 public:
  explicit Pipe(const PipeParams& p) : p_(p) {}

  /// L of (3.31): the fill's length.
  double characteristic_length() const override { return p_.fill_length; }
  /// The concrete column: the mortar filled with aggregate when the case asks for it.
  bool places_aggregate() const override { return true; }

  template <int D>
  BuiltGeometry<D> build_in(const CaseContext& c) const {
    BuiltGeometry<D> built;
    built.particles = build_pipe<D>(p_, c.run.end_time, c.run.spacing, c.wall_layers);
    built.probes.push_back(make_pipe_probe<D>(p_, PipeTheory(pipe_cell<D>(p_, c))));
    if (c.aggregate_fill) {
      // no SD zones: fixed boxes would not follow the rising column; its own migration probe
      std::vector<int> classes;
      built.probes.push_back(fill_with_aggregate<D>(built.particles, *c.aggregate_fill,
                                                    c.aggregate->density, c.run.spacing,
                                                    std::vector<ZoneSet<D>>{}, &classes));
      built.probes.push_back(make_pipe_migration_probe<D>(
          simulated_pipe_radius<D>(p_, c.run.spacing), std::move(classes),
          static_cast<int>(c.aggregate_fill->size_classes_m.size()), c.run.spacing));
    }
    return built;
  }

 private:
  PipeParams p_;
};

/// Vertical only so far; the fill whole spacings, the bulk at least 4 across, the pipe long
/// enough for the piston's travel and the probes inside the fill. A frictionless wall has no
/// pipe theory (nothing resists the plug).
std::unique_ptr<const Geometry> read_pipe(io::CaseReader& r, const CaseContext& c) {
  using io::Limits;
  const double l0 = c.run.spacing;
  PipeParams p;
  r.choice("pipe.orientation", "vertical", {"vertical"});
  p.diameter = r.real("pipe.diameter", Limits::positive(), "m");
  check_span("pipe.diameter", p.diameter, l0, false);
  p.fill_length = read_span(r, "pipe.fill_length", l0);
  p.flow_rate = r.real("pipe.flow_rate", Limits::positive(), "m3/s");
  p.slip_layer_thickness = r.real("pipe.slip_layer_thickness", 0.0, Limits::non_negative(), "m");
  p.start_up_time = r.real("pipe.start_up_time", 0.0, Limits::non_negative(), "s");
  if (p.bulk_radius() < 2.0 * l0)
    throw InputError("pipe.slip_layer_thickness",
                     fmt::format("{:g} m leaves a bulk of {:g} m across, under 4 spacings",
                                 p.slip_layer_thickness, 2.0 * p.bulk_radius()));
  const double needed = p.fill_length + p.piston_speed() * c.run.end_time;
  if (const auto length = r.optional_real("pipe.length", Limits::positive(), "m")) {
    if (*length < needed + 2.0 * l0)
      throw InputError("pipe.length",
                       fmt::format("{:g} m cannot hold the fill ({:g} m) and the piston's travel "
                                   "({:g} m in run.end_time = {:g} s)",
                                   *length, p.fill_length, needed - p.fill_length, c.run.end_time));
    p.length = *length;
  }
  p.probe_heights = r.real_list("pipe.probe_heights", p.probe_heights, Limits::positive(), "m");
  for (double h : p.probe_heights)
    if (h >= p.fill_length)
      throw InputError("pipe.probe_heights",
                       fmt::format("{:g} m is not inside the fill (pipe.fill_length = {:g} m)", h,
                                   p.fill_length));
  if (c.aggregate_fill) {  // the largest aggregate a third of the pipe across, within the fill
    const double largest = c.aggregate_fill->size_classes_m.back()[1];
    const double limit = std::min(p.diameter / 3.0, p.fill_length);
    if (largest > limit)
      throw InputError(
          "aggregate.size_classes_m",
          fmt::format("the largest aggregate, {:g} m, is more than {} ({:g} m): "
                      "it would block the pipe",
                      largest,
                      limit < p.fill_length ? "a third of pipe.diameter" : "pipe.fill_length",
                      limit));
  }
  if (c.wall.law == WallSlip::Law::Free)
    throw InputError("wall.slip",
                     "\"free\" (frictionless) has no pipe theory (nothing resists the plug): "
                     "use a slip law or \"none\"");
  return std::make_unique<Pipe>(p);
}

}  // namespace

GeometryKind pipe_geometry() {
  return {"pipe", read_pipe};
}

}  // namespace freshflow
