// Geometry `taylor_couette`: its `taylor_couette.*` keys, builder and profile probe with the
// exact Couette theory of the case's law (analysis/couette_theory.hpp) behind Geometry.

#include <algorithm>
#include <cmath>

#include "cases/registry.hpp"
#include "cases/spans.hpp"
#include "cases/taylor_couette/taylor_couette.hpp"
#include "core/errors.hpp"

namespace freshflow {
namespace {

/// The theory's cell: the law's plastic viscosity, unloaded yield stress and regularization.
CouetteCell couette_cell(const TaylorCouetteParams& p, const Rheology& law) {
  CouetteCell cell{p.inner_radius, p.outer_radius, p.inner_omega, p.outer_omega,
                   plastic_viscosity(law)};
  cell.yield_stress = unloaded_yield_stress(law);
  cell.regularization = regularization(law);
  return cell;
}

class TaylorCouette final : public DimensionalGeometry<TaylorCouette> {
 public:
  explicit TaylorCouette(const TaylorCouetteParams& p) : p_(p) {}

  /// No gravity in the cell's plane: no L of (3.31).
  double characteristic_length() const override { return 0.0; }
  double characteristic_speed() const override {
    return std::max(std::abs(p_.inner_omega) * p_.inner_radius,
                    std::abs(p_.outer_omega) * p_.outer_radius);
  }
  /// 2D is the horizontal plane; in 3D the cylinders' axis is vertical and the theory, that of
  /// infinite cylinders, has no gravity either.
  double gravity(double /*case_gravity*/) const override { return 0.0; }

  template <int D>
  BuiltGeometry<D> build_in(const CaseContext& c) const {
    BuiltGeometry<D> built;
    built.particles = build_taylor_couette<D>(p_, c.run.spacing, c.wall_layers);
    built.probes.push_back(make_taylor_couette_probe<D>(
        p_, couette_cell(p_, c.material.rheology), {c.material.rheology, c.number_density_radius}));
    return built;
  }

 private:
  TaylorCouetteParams p_;
};

/// The gap (and, in 3D, the height) whole spacings; with a yield stress the outer cylinder at
/// rest (the exact solution is built for that).
std::unique_ptr<const Geometry> read_taylor_couette(io::CaseReader& r, const CaseContext& c) {
  using io::Limits;
  const double l0 = c.run.spacing;
  TaylorCouetteParams p;
  if (c.run.dimension == 3) {
    p.height = r.real("taylor_couette.height", p.height, Limits::positive(), "m");
    check_span("taylor_couette.height", p.height, l0);
  } else {
    r.ignore("taylor_couette.height");
  }
  p.inner_radius = r.real("taylor_couette.inner_radius", Limits::positive(), "m");
  p.outer_radius =
      r.real("taylor_couette.outer_radius", Limits::above_up_to(p.inner_radius, 1e3), "m");
  check_span("taylor_couette.outer_radius", p.outer_radius - p.inner_radius, l0, true,
             "the gap of ");
  if (p.inner_radius < 2.0 * l0)
    throw InputError("taylor_couette.inner_radius", "must be at least 2 spacings");
  p.inner_omega = r.real("taylor_couette.inner_omega", 0.0, Limits::any(), "rad/s");
  p.outer_omega = r.real("taylor_couette.outer_omega", 0.0, Limits::any(), "rad/s");
  if (unloaded_yield_stress(c.material.rheology) > 0.0 && p.outer_omega != 0.0)
    throw InputError(
        "taylor_couette.outer_omega",
        "with a yield stress the exact solution is built for a fixed outer cylinder (0 rad/s)");
  return std::make_unique<TaylorCouette>(p);
}

}  // namespace

GeometryKind taylor_couette_geometry() {
  return {"taylor_couette", read_taylor_couette};
}

}  // namespace freshflow
