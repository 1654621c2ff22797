// Geometry `column`: its `column.*` keys, builder and probe (column.hpp) behind Geometry.

#include "cases/aggregate_fill.hpp"
#include "cases/column/column.hpp"
#include "cases/registry.hpp"
#include "cases/spans.hpp"

namespace freshflow {
namespace {

class Column final : public DimensionalGeometry<Column> {
 public:
  explicit Column(const ColumnParams& p) : p_(p) {}

  /// L of (3.31): the fluid's height H.
  double characteristic_length() const override { return p_.height; }
  /// A column of concrete: the mortar filled with aggregate when the case asks for it.
  bool places_aggregate() const override { return true; }

  template <int D>
  BuiltGeometry<D> build_in(const CaseContext& c) const {
    BuiltGeometry<D> built;
    built.particles = build_column<D>(p_, c.run.spacing, c.wall_layers);
    built.probes.push_back(make_column_probe<D>(p_, c.material.density, c.run.gravity));
    if (c.aggregate_fill)
      built.probes.push_back(fill_with_aggregate<D>(built.particles, *c.aggregate_fill,
                                                    c.aggregate->density, c.run.spacing));
    return built;
  }

 private:
  ColumnParams p_;
};

/// Width and height whole spacings; the depth (3D) too where given, else the width.
std::unique_ptr<const Geometry> read_column(io::CaseReader& r, const CaseContext& c) {
  ColumnParams p;
  p.width = read_span(r, "column.width", c.run.spacing);
  p.height = read_span(r, "column.height", c.run.spacing);
  if (c.run.dimension == 3) {
    if (r.has("column.depth"))
      p.depth = read_span(r, "column.depth", c.run.spacing);
    else
      p.depth = r.real("column.depth", p.width, io::Limits::positive(), "m");
  } else {
    r.ignore("column.depth");
  }
  return std::make_unique<Column>(p);
}

}  // namespace

GeometryKind column_geometry() {
  return {"column", read_column};
}

}  // namespace freshflow
