#include "config/case_config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "core/errors.hpp"

namespace freshflow::config {
namespace {

RunParams read_run(CaseReader& r) {
  RunParams p;
  p.method = r.choice("run.method", "imps", {"imps", "wcsph"});
  p.dimension = static_cast<int>(r.integer("run.dimension", 2, 2, 3));
  p.spacing = r.real("run.spacing", Limits::positive(), "m");
  p.time_step = r.real("run.time_step", Limits::positive(), "s");
  p.end_time = r.real("run.end_time", Limits::positive(), "s");
  p.output_interval = r.real("run.output_interval", p.end_time / 20.0, Limits::positive(), "s");
  p.checkpoint_interval = r.real("run.checkpoint_interval", p.end_time, Limits::positive(), "s");
  p.seed = r.integer("run.seed", 1, 0, (1L << 62));
  p.gravity = r.real("gravity", 9.81, Limits::non_negative(), "m/s2");
  if (p.time_step > p.end_time)
    throw InputError("run.time_step", fmt::format("{:g} s is longer than run.end_time = {:g} s",
                                                  p.time_step, p.end_time));
  if (p.end_time / p.time_step > 1e9)
    throw InputError("run.time_step", "more than 1e9 steps to run.end_time");
  return p;
}

ImpsParams read_mps(CaseReader& r) {
  ImpsParams p;
  p.surface_threshold =
      r.real("run.surface_threshold", p.surface_threshold, Limits::above_up_to(0.0, 1.0), "");
  p.number_density_radius = r.real("mps.number_density_radius", p.number_density_radius,
                                   Limits::between(1.5, 5.0), "spacings");
  p.laplacian_radius =
      r.real("mps.laplacian_radius", p.laplacian_radius, Limits::between(1.5, 6.0), "spacings");
  p.pressure_laplacian_radius = r.real("mps.pressure_laplacian_radius", p.laplacian_radius,
                                       Limits::between(1.5, 6.0), "spacings");
  p.pressure_source = r.choice("mps.pressure_source", "density", {"density", "mixed"}) == "mixed"
                          ? ImpsParams::Source::Mixed
                          : ImpsParams::Source::Density;
  p.pressure_predictor = r.boolean("mps.pressure_predictor", p.pressure_predictor);
  p.density_relaxation =
      r.real("mps.density_relaxation", p.density_relaxation, Limits::between(0.0, 1.0), "");
  p.clamp_negative_pressure = r.boolean("mps.clamp_negative_pressure", p.clamp_negative_pressure);
  p.corrected_pressure_gradient =
      r.choice("mps.pressure_gradient", "standard", {"standard", "corrected"}) == "corrected";
  const auto viscous_stress =
      r.choice("mps.viscous_stress", "laplacian", {"laplacian", "symmetric", "projected"});
  p.viscous_stress = viscous_stress == "symmetric"   ? ImpsParams::ViscousStress::Symmetric
                     : viscous_stress == "projected" ? ImpsParams::ViscousStress::Projected
                                                     : ImpsParams::ViscousStress::Laplacian;
  p.no_slip_ghosts = r.choice("mps.no_slip_ghosts", "lagged", {"lagged", "implicit"}) == "implicit"
                         ? ImpsParams::NoSlipGhosts::Implicit
                         : ImpsParams::NoSlipGhosts::Lagged;
  return p;
}

/// `sph.*`: the WCSPH method's parameters (solvers/sph/sph_params.hpp; docs/wcsph.md).
SphParams read_sph(CaseReader& r) {
  SphParams p;
  p.smoothing_length =
      r.real("sph.smoothing_length", p.smoothing_length, Limits::between(1.0, 2.0), "spacings");
  p.gamma = r.real("sph.gamma", p.gamma, Limits::above_up_to(1.0, 100.0), "");
  p.sound_speed = r.real("sph.sound_speed", p.sound_speed, Limits::non_negative(), "m/s");
  p.cfl = r.real("sph.cfl", p.cfl, Limits::above_up_to(0.0, 1.0), "");
  p.viscous_number =
      r.real("sph.viscous_number", p.viscous_number, Limits::above_up_to(0.0, 1.0), "");
  p.shepard_interval =
      static_cast<int>(r.integer("sph.shepard_interval", p.shepard_interval, 0, 1000000));
  p.wall_strength = r.real("sph.wall_strength", p.wall_strength, Limits::non_negative(), "m2/s2");
  p.wall_cutoff =
      r.real("sph.wall_cutoff", p.wall_cutoff, Limits::above_up_to(0.0, 2.0), "spacings");
  p.wall_p1 = r.real("sph.wall_exponent_near", p.wall_p1, Limits::above_up_to(1.0, 100.0), "");
  p.wall_p2 = r.real("sph.wall_exponent_far", p.wall_p2, Limits::above_up_to(0.0, p.wall_p1), "");
  p.viscosity_cap = r.real("sph.viscosity_cap", p.viscosity_cap, Limits::non_negative(), "Pa s");
  p.implicit_viscosity =
      r.choice("sph.viscous_integration", "explicit", {"explicit", "implicit"}) == "implicit";
  return p;
}

linalg::SparseSolverParams read_solver(CaseReader& r, const std::string& section,
                                       const std::string& default_method) {
  linalg::SparseSolverParams p;
  const auto method = r.choice(section + ".method", default_method, {"bicgstab", "cg"});
  p.method =
      method == "cg" ? linalg::KrylovMethod::ConjugateGradient : linalg::KrylovMethod::BiCgStab;
  const auto pre =
      r.choice(section + ".preconditioner", "jacobi", {"jacobi", "ilut", "amg", "none"});
  p.preconditioner = pre == "ilut"   ? linalg::Preconditioner::IncompleteLu
                     : pre == "amg"  ? linalg::Preconditioner::Amg
                     : pre == "none" ? linalg::Preconditioner::None
                                     : linalg::Preconditioner::Jacobi;
  p.tolerance = r.real(section + ".tolerance", p.tolerance, Limits::above_up_to(0.0, 0.1), "");
  p.max_iterations =
      static_cast<int>(r.integer(section + ".max_iterations", p.max_iterations, 1, 1000000));
  p.warm_start = r.boolean(section + ".warm_start", p.warm_start);
  p.amg_setup_interval =
      static_cast<int>(r.integer(section + ".amg_setup_interval", p.amg_setup_interval, 1, 1000));
  return p;
}

/// A length that must hold a whole number (at least 4) of spacings; required unless a
/// `fallback` is given.
double read_span(CaseReader& r, const std::string& key, double spacing,
                 std::optional<double> fallback = std::nullopt) {
  const double length = fallback ? r.real(key, *fallback, Limits::positive(), "m")
                                 : r.real(key, Limits::positive(), "m");
  const double cells = length / spacing;
  if (cells < 4.0 - 1e-9)
    throw InputError(key,
                     fmt::format("{:g} m is {:.3g} spacings of run.spacing = {:g} m; at least 4 "
                                 "are needed across",
                                 length, cells, spacing));
  if (std::abs(cells - std::round(cells)) > 1e-6 * cells)
    throw InputError(key, fmt::format("{:g} m is not a whole number of spacings ({:.4g} x {:g} m)",
                                      length, cells, spacing));
  return length;
}

/// `material.vgm.*`: the simplified VGM law (3.18)-(3.19) with Table 3.3's names. The angles
/// lie in [0, pi/2] and theta_f + phi < pi/2, so that tan(theta + phi) is finite and positive.
Vgm read_vgm(CaseReader& r) {
  Vgm::Params p;
  p.mu0 = r.real("material.vgm.mu0", Limits::positive(), "Pa s");
  p.gamma_dot_f = r.real("material.vgm.gamma_dot_f", Limits::positive(), "1/s");
  p.kappa = r.real("material.vgm.kappa", Limits::non_negative(), "");
  const auto angle = Limits::between(0.0, std::numbers::pi / 2);
  p.theta_f = r.real("material.vgm.theta_f", angle, "rad");
  p.phi = r.real("material.vgm.phi", angle, "rad");
  if (p.theta_f + p.phi >= std::numbers::pi / 2)
    throw InputError("material.vgm.phi",
                     fmt::format("theta_f + phi = {:g} rad must stay below pi/2 (tan(theta + phi) "
                                 "of (3.19) is infinite there)",
                                 p.theta_f + p.phi));
  p.c_w1 = r.real("material.vgm.c_w1", Limits::non_negative(), "Pa");
  p.pressure_dependence = r.boolean("material.vgm.pressure_dependence", true);
  return Vgm{p};
}

/// `material.*`: density and the rheology law with its parameters (models/rheology/).
Material read_material(CaseReader& r) {
  Material m;
  m.density = r.real("material.density", Limits::positive(), "kg/m3");
  const auto law = r.choice("material.rheology", "newtonian", {"newtonian", "bingham", "vgm"});
  // A case file may hold both laws' constants, so that `--set material.rheology=...` switches
  // between them (cases/thesis/lflow_*.toml); the other law's keys are known but unused.
  if (law == "vgm") {
    for (const char* key :
         {"material.plastic_viscosity", "material.yield_stress", "material.regularization"})
      r.ignore(key);
    m.rheology = read_vgm(r);
    return m;
  }
  r.ignore("material.vgm");
  const double mu = r.real("material.plastic_viscosity", Limits::positive(), "Pa s");
  if (law == "newtonian") {
    m.rheology = Newtonian{{mu}};
  } else {
    RegularizedBingham::Params p;
    p.plastic_viscosity = mu;
    p.yield_stress = r.real("material.yield_stress", Limits::non_negative(), "Pa");
    p.regularization = r.real("material.regularization", p.regularization, Limits::positive(), "s");
    m.rheology = RegularizedBingham{p};
  }
  return m;
}

/// `wall.*`: the slip law of the fixed walls (SPEC.md section 5).
WallSlip read_wall(CaseReader& r) {
  WallSlip w;
  const bool law_given = r.has("wall.slip");
  const auto law = r.choice("wall.slip", "none", {"none", "murata", "tribological", "free"});
  if (law == "none" || law == "free") {
    if (law == "free") w.law = WallSlip::Law::Free;
    // A given `wall.slip = "none"` (or "free") switches a case's slip law off, e.g. by
    // `--set wall.slip=none`, and leaves its constants unused; constants without any
    // wall.slip are a forgotten law.
    for (const char* key :
         {"wall.viscous_constant", "wall.slip_yield_stress", "wall.slip_regularization_velocity"}) {
      if (r.has(key) && !law_given)
        throw InputError(key, "is set but wall.slip is not: say which slip law it is for");
      r.ignore(key);
    }
    return w;
  }
  w.law = law == "murata" ? WallSlip::Law::Murata : WallSlip::Law::Tribological;
  w.viscous_constant = r.real("wall.viscous_constant", Limits::non_negative(), "Pa s/m");
  w.yield_stress = r.real("wall.slip_yield_stress", Limits::non_negative(), "Pa");
  w.regularization_velocity = r.real("wall.slip_regularization_velocity", w.regularization_velocity,
                                     Limits::positive(), "m/s");
  if (w.viscous_constant == 0.0 && w.yield_stress == 0.0)
    throw InputError("wall.viscous_constant",
                     "and wall.slip_yield_stress are both 0: for a frictionless wall say "
                     "wall.slip = \"free\"");
  return w;
}

/// `pipe.*` (SPEC.md "Case-file keys"): vertical only so far.
PipeParams read_pipe(CaseReader& r, const RunParams& run) {
  PipeParams p;
  r.choice("pipe.orientation", "vertical", {"vertical"});
  p.diameter = r.real("pipe.diameter", Limits::positive(), "m");
  if (p.diameter < 4.0 * run.spacing - 1e-12)
    throw InputError("pipe.diameter",
                     fmt::format("{:g} m is {:.3g} spacings of run.spacing = {:g} m; at least 4 "
                                 "are needed across",
                                 p.diameter, p.diameter / run.spacing, run.spacing));
  p.fill_length = read_span(r, "pipe.fill_length", run.spacing);
  p.flow_rate = r.real("pipe.flow_rate", Limits::positive(), "m3/s");
  p.slip_layer_thickness = r.real("pipe.slip_layer_thickness", 0.0, Limits::non_negative(), "m");
  if (p.bulk_radius() < 2.0 * run.spacing)
    throw InputError("pipe.slip_layer_thickness",
                     fmt::format("{:g} m leaves a bulk of {:g} m across, under 4 spacings",
                                 p.slip_layer_thickness, 2.0 * p.bulk_radius()));
  const double needed = p.fill_length + p.piston_speed() * run.end_time;
  if (const auto length = r.optional_real("pipe.length", Limits::positive(), "m")) {
    if (*length < needed + 2.0 * run.spacing)
      throw InputError("pipe.length",
                       fmt::format("{:g} m cannot hold the fill ({:g} m) and the piston's travel "
                                   "({:g} m in run.end_time = {:g} s)",
                                   *length, p.fill_length, needed - p.fill_length, run.end_time));
    p.length = *length;
  }
  p.probe_heights = r.real_list("pipe.probe_heights", p.probe_heights, Limits::positive(), "m");
  for (double h : p.probe_heights)
    if (h >= p.fill_length)
      throw InputError("pipe.probe_heights",
                       fmt::format("{:g} m is not inside the fill (pipe.fill_length = {:g} m)", h,
                                   p.fill_length));
  return p;
}

/// The L-flow box (cases/lflow.hpp): every length a whole number of spacings, the fill inside
/// the vertical room and the horizontal room lower than the fill (else nothing would flow).
LFlowParams read_lflow(CaseReader& r, const RunParams& run) {
  LFlowParams p;
  const double l0 = run.spacing;
  p.fill_height = read_span(r, "lflow.fill_height", l0);
  p.vertical_room_length = read_span(r, "lflow.vertical_room_length", l0, p.vertical_room_length);
  p.width = run.dimension == 3 ? read_span(r, "lflow.width", l0, p.width) : p.width;
  p.vertical_room_height = read_span(r, "lflow.vertical_room_height", l0, p.vertical_room_height);
  p.horizontal_room_length =
      read_span(r, "lflow.horizontal_room_length", l0, p.horizontal_room_length);
  p.horizontal_room_height =
      read_span(r, "lflow.horizontal_room_height", l0, p.horizontal_room_height);
  p.wall_height_above_fill =
      r.real("lflow.wall_height_above_fill", p.wall_height_above_fill, Limits::non_negative(), "m");
  p.stop_reference_time =
      r.real("lflow.stop_reference_time", p.stop_reference_time, Limits::positive(), "s");
  if (p.fill_height > p.vertical_room_height)
    throw InputError("lflow.fill_height",
                     fmt::format("{:g} m does not fit in the vertical room ({:g} m high)",
                                 p.fill_height, p.vertical_room_height));
  if (p.horizontal_room_height >= p.fill_height)
    throw InputError("lflow.horizontal_room_height",
                     fmt::format("{:g} m must be lower than the fill ({:g} m)",
                                 p.horizontal_room_height, p.fill_height));
  return p;
}

ColumnParams read_column(CaseReader& r, const RunParams& run) {
  ColumnParams p;
  p.width = read_span(r, "column.width", run.spacing);
  p.height = read_span(r, "column.height", run.spacing);
  if (run.dimension == 3) {
    if (r.has("column.depth"))
      p.depth = read_span(r, "column.depth", run.spacing);
    else
      p.depth = r.real("column.depth", p.width, Limits::positive(), "m");
  } else {
    r.ignore("column.depth");
  }
  return p;
}

TaylorCouetteParams read_taylor_couette(CaseReader& r, const CaseConfig& c) {
  TaylorCouetteParams p;
  if (c.run.dimension == 3) {
    p.height = r.real("taylor_couette.height", p.height, Limits::positive(), "m");
    const double levels = p.height / c.run.spacing;
    if (levels < 4.0 - 1e-9 || std::abs(levels - std::round(levels)) > 1e-6 * levels)
      throw InputError("taylor_couette.height",
                       fmt::format("must hold a whole number (at least 4) of spacings of "
                                   "run.spacing = {:g} m",
                                   c.run.spacing));
  } else {
    r.ignore("taylor_couette.height");
  }
  p.inner_radius = r.real("taylor_couette.inner_radius", Limits::positive(), "m");
  p.outer_radius =
      r.real("taylor_couette.outer_radius", Limits::above_up_to(p.inner_radius, 1e3), "m");
  const double gap_cells = (p.outer_radius - p.inner_radius) / c.run.spacing;
  if (gap_cells < 4.0 - 1e-9 || std::abs(gap_cells - std::round(gap_cells)) > 1e-6 * gap_cells)
    throw InputError(
        "taylor_couette.outer_radius",
        fmt::format("the gap of {:g} m must hold a whole number (at least 4) of spacings "
                    "of run.spacing = {:g} m",
                    p.outer_radius - p.inner_radius, c.run.spacing));
  if (p.inner_radius < 2.0 * c.run.spacing)
    throw InputError("taylor_couette.inner_radius", "must be at least 2 spacings");
  p.inner_omega = r.real("taylor_couette.inner_omega", 0.0, Limits::any(), "rad/s");
  p.outer_omega = r.real("taylor_couette.outer_omega", 0.0, Limits::any(), "rad/s");
  if (const auto* b = std::get_if<RegularizedBingham>(&c.material.rheology);
      b && b->p.yield_stress > 0.0 && p.outer_omega != 0.0)
    throw InputError(
        "taylor_couette.outer_omega",
        "with a yield stress the exact solution is built for a fixed outer cylinder (0 rad/s)");
  return p;
}

/// The dam break's lengths: each a whole number (>= 4) of spacings, and the column inside the
/// tank (narrower than it, so that it can collapse, and no taller than its walls).
DamBreakParams read_dam_break(CaseReader& r, const RunParams& run) {
  DamBreakParams p;
  p.column_width = read_span(r, "dam_break.column_width", run.spacing);
  p.column_height = read_span(r, "dam_break.column_height", run.spacing);
  p.tank_length = read_span(r, "dam_break.tank_length", run.spacing);
  p.tank_height = read_span(r, "dam_break.tank_height", run.spacing);
  if (run.dimension == 3 && r.has("dam_break.depth"))
    p.depth = read_span(r, "dam_break.depth", run.spacing);
  else if (run.dimension == 3)  // default: a square column cross-section
    p.depth = r.real("dam_break.depth", p.column_width, Limits::positive(), "m");
  else
    r.ignore("dam_break.depth");
  if (p.column_width >= p.tank_length - 0.5 * run.spacing)
    throw InputError(
        "dam_break.column_width",
        fmt::format("{:g} m is not less than dam_break.tank_length = {:g} m: the column "
                    "must leave room in the tank to collapse into",
                    p.column_width, p.tank_length));
  if (p.column_height > p.tank_height + 0.5 * run.spacing)
    throw InputError("dam_break.column_height",
                     fmt::format("{:g} m is taller than dam_break.tank_height = {:g} m",
                                 p.column_height, p.tank_height));
  return p;
}

}  // namespace

CaseConfig read_case(CaseReader& reader) {
  CaseConfig c;
  c.run = read_run(reader);
  c.material = read_material(reader);
  c.wall = read_wall(reader);
  c.mps = read_mps(reader);
  c.sph = read_sph(reader);
  // Implicit ghosts make the I-MPS viscosity matrix nonsymmetric: BiCGSTAB, and CG refused.
  // WCSPH's implicit viscosity is symmetric (implicit_viscous_step.hpp).
  const bool symmetric_viscosity =
      c.run.method == "wcsph" || c.mps.no_slip_ghosts == ImpsParams::NoSlipGhosts::Lagged;
  c.viscosity_solver =
      read_solver(reader, "solver.viscosity", symmetric_viscosity ? "cg" : "bicgstab");
  if (!symmetric_viscosity && c.viscosity_solver.method == linalg::KrylovMethod::ConjugateGradient)
    throw InputError("solver.viscosity.method",
                     "cg needs a symmetric matrix; mps.no_slip_ghosts = \"implicit\" makes it "
                     "nonsymmetric (use bicgstab)");
  if (c.sph.implicit_viscosity && c.run.method == "wcsph" &&
      (c.viscosity_solver.method != linalg::KrylovMethod::ConjugateGradient ||
       c.viscosity_solver.preconditioner == linalg::Preconditioner::IncompleteLu ||
       c.viscosity_solver.preconditioner == linalg::Preconditioner::Amg))
    throw InputError(
        "solver.viscosity",
        "WCSPH's implicit viscosity (sph.viscous_integration = \"implicit\") is "
        "solved by conjugate gradients with a Jacobi preconditioner or none: set "
        "solver.viscosity.method = \"cg\" and .preconditioner = \"jacobi\" or \"none\"");
  c.mps.picard_iterations =
      static_cast<int>(reader.integer("solver.viscosity.picard_iterations", 1, 1, 100));
  c.mps.picard_tolerance = reader.real("solver.viscosity.picard_tolerance", c.mps.picard_tolerance,
                                       Limits::above_up_to(0.0, 1.0), "");
  c.pressure_solver = read_solver(reader, "solver.pressure", "bicgstab");
  c.geometry_kind =
      reader.choice("geometry.kind", {"column", "dam_break", "taylor_couette", "pipe", "lflow"});
  if (c.geometry_kind == "column") c.geometry = read_column(reader, c.run);
  if (c.geometry_kind == "dam_break") c.geometry = read_dam_break(reader, c.run);
  if (c.geometry_kind == "taylor_couette") c.geometry = read_taylor_couette(reader, c);
  if (c.geometry_kind == "pipe") c.geometry = read_pipe(reader, c.run);
  if (c.geometry_kind == "lflow") c.geometry = read_lflow(reader, c.run);
  if (c.geometry_kind == "pipe" && c.wall.law == WallSlip::Law::Free)
    throw InputError("wall.slip",
                     "\"free\" (frictionless) has no pipe theory (nothing resists the plug): "
                     "use a slip law or \"none\"");
  reader.finish();
  return c;
}

}  // namespace freshflow::config
