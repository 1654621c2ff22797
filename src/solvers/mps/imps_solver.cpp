#include "solvers/mps/imps_solver.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "models/rheology/shearing_clock.hpp"
#include "solvers/mps/implicit_viscosity.hpp"
#include "solvers/mps/pressure_gradient.hpp"
#include "solvers/mps/projected_viscosity.hpp"
#include "solvers/mps/shear_rate.hpp"

namespace freshflow {
template <int D>
ImpsSolver<D>::ImpsSolver(ImpsConfig config, CaseParticles<D> geometry)
    : config_(std::move(config)),
      particles_(std::move(geometry.particles)),
      motions_(std::move(geometry.motions)),
      ops_(config_.run.spacing, config_.mps.number_density_radius * config_.run.spacing,
           config_.mps.laplacian_radius * config_.run.spacing,
           config_.mps.pressure_laplacian_radius * config_.run.spacing),
      search_(geometry.domain, ops_.max_radius()),
      friction_(config_.wall_slip, geometry.wall_area_per_particle),
      gravity_(-config_.run.gravity * up<D>()) {
  if (config_.mps.viscous_stress == ImpsParams::ViscousStress::Projected)
    viscous_operator_ = std::make_unique<ProjectedViscosity<D>>();
  else
    viscous_operator_ = std::make_unique<ImplicitViscosity<D>>();
  // Sort once by cell for memory locality; every later loop walks particles in this order.
  particles_.reorder(cell_order(search_, particles_.position));
  const std::size_t n = particles_.size();
  set_particle_constants();
  shear_velocity_.assign(n, Vec<D>::Zero());
  pressure_offset_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto s = static_cast<std::size_t>(particles_.pressure_source[i]);
    if (s != i)
      pressure_offset_[i] =
          density_[i] * (particles_.position[s] - particles_.position[i]).dot(-gravity_);
  }
  if (geometry.pressure_reference) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      if (particles_.type[i] != ParticleType::Wall || particles_.wall_layer[i] != 0) continue;
      const double d = (particles_.position[i] - *geometry.pressure_reference).squaredNorm();
      if (d < best) best = d, pressure_reference_ = i;
    }
  }
  predicted_position_.resize(n);
  predicted_velocity_.resize(n);
  predicted_density_.resize(n);
  applied_pressure_acceleration_.assign(n, Vec<D>::Zero());
}

template <int D>
void ImpsSolver<D>::set_particle_constants() {
  const std::size_t n = particles_.size();
  density_.resize(n);
  needs_neighbors_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    density_[i] = config_.materials.at(particles_.material[i]).density;
    needs_neighbors_[i] = particles_.type[i] != ParticleType::DummyWall;
  }
}

template <int D>
ImpsState<D> ImpsSolver<D>::state() const {
  const std::int64_t reference =
      pressure_reference_ ? static_cast<std::int64_t>(*pressure_reference_) : -1;
  return {particles_, time_, step_, pressure_offset_, reference, {}};
}

template <int D>
void ImpsSolver<D>::restore(ImpsState<D> state) {
  particles_ = std::move(state.particles);
  time_ = state.time;
  step_ = state.step;
  pressure_offset_ = std::move(state.pressure_offset);
  pressure_reference_.reset();
  if (state.pressure_reference >= 0)
    pressure_reference_ = static_cast<std::size_t>(state.pressure_reference);
  set_particle_constants();  // elementwise from each particle's own type and material
}

template <int D>
void ImpsSolver<D>::fail(const std::string& what, std::size_t particle, const char* which,
                         const std::string& hint) const {
  const auto& x = particles_.position[particle];
  std::string where;
  for (int a = 0; a < D; ++a) where += fmt::format("{}{:.6g}", a ? ", " : "", x[a]);
  throw RunError(fmt::format("{} in step {} (t = {:.6g} to {:.6g} s), {} {} at ({}) m{}", what,
                             step_ + 1, time_, time_ + config_.run.time_step, which, particle,
                             where, hint.empty() ? "" : "; " + hint));
}

template <int D>
std::size_t ImpsSolver<D>::fastest_particle() const {
  std::size_t fastest = 0;
  double speed = -1.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const double s = particles_.velocity[i].norm();
    if (particles_.type[i] == ParticleType::Fluid && (s > speed || !std::isfinite(s)))
      fastest = i, speed = std::isfinite(s) ? s : std::numeric_limits<double>::infinity();
    if (std::isinf(speed)) break;
  }
  return fastest;
}

template <int D>
void ImpsSolver<D>::fail_outside(std::size_t particle, const char* stage) const {
  if (!particles_.position[particle].allFinite())
    fail(fmt::format("a particle's position became non-finite ({})", stage), particle);
  const auto& box = search_.domain();
  std::string bounds;
  for (int a = 0; a < D; ++a)
    bounds += fmt::format("{}[{:.6g}, {:.6g})", a ? " x " : "", box.lo[a], box.hi[a]);
  fail(fmt::format("a particle left the domain {} m ({})", bounds, stage), particle, "particle",
       fmt::format("a time step too long for the flow (run.time_step = {:g} s) does this",
                   config_.run.time_step));
}

template <int D>
void ImpsSolver<D>::fail_unconverged(const char* solve, const linalg::SolveReport& report,
                                     const linalg::SparseSolverParams& params) const {
  fail(fmt::format("the {0} solve did not converge (relative residual {1:.3g} after {2} "
                   "iterations; solver.{0}.tolerance = {3:g}, solver.{0}.max_iterations = {4})",
                   solve, report.relative_residual, report.iterations, params.tolerance,
                   params.max_iterations),
       fastest_particle(), "fastest particle");
}

template <int D>
void ImpsSolver<D>::find_neighbors(const std::vector<Vec<D>>& x, const char* stage) {
  const auto start = std::chrono::steady_clock::now();
  if (auto escaped = search_.build(x, needs_neighbors_)) fail_outside(*escaped, stage);
  stats_.neighbor_seconds += seconds_since(start);
}

template <int D>
void ImpsSolver<D>::measure_number_density() {
  find_neighbors(particles_.position, "neighbour search");
  const std::size_t n = particles_.size();
  for_each_index(n, [&](std::size_t i) {
    if (needs_neighbors_[i])
      particles_.number_density[i] =
          ops_.number_density(i, particles_.position, search_.neighbors(i));
  });
  const double threshold = config_.mps.surface_threshold * ops_.n0();
  for (std::size_t i = 0; i < n; ++i) {
    if (particles_.type[i] != ParticleType::Fluid) continue;
    const double ratio = particles_.number_density[i] / ops_.n0();
    if (particles_.number_density[i] < threshold) continue;
    stats_.density_ratio_min = std::min(stats_.density_ratio_min, ratio);
    stats_.density_ratio_max = std::max(stats_.density_ratio_max, ratio);
  }
}

template <int D>
void ImpsSolver<D>::begin_prediction() {
  for_each_index(particles_.size(), [&](std::size_t i) {
    const int m = particles_.wall_motion[i];
    if (m >= 0)
      particles_.velocity[i] =
          motions_[static_cast<std::size_t>(m)].velocity_at(particles_.position[i]);
    predicted_velocity_[i] = particles_.velocity[i];
  });
}

template <int D>
void ImpsSolver<D>::update_viscosity(const std::vector<Vec<D>>& velocity) {
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (particles_.type[i] != ParticleType::Fluid) return;
    particles_.shear_rate[i] = freshflow::shear_rate<D>(velocity_gradient(
        i, particles_.position, velocity, ops_, search_.neighbors(i), &friction_.decoupled()));
  });
  for (std::size_t m = 0; m < config_.materials.size(); ++m)
    std::visit(
        [&](const auto& law) {
          for_each_index(particles_.size(), [&](std::size_t i) {
            if (particles_.material[i] == m)
              particles_.viscosity[i] = effective_viscosity(
                  law,
                  {particles_.shear_rate[i], particles_.pressure[i], particles_.shearing_time[i]});
          });
        },
        config_.materials[m].rheology);
}

/// No-slip ghost velocities (after Adami, Hu & Adams 2012, extended linearly through the layers):
/// a first-layer wall particle s mirrors the fluid at its side, u_s = v_s + V(m_s) - u~_s, with
/// u~_s the fluid velocity at the mirror image of s across the wall surface; a wall particle of
/// layer k (depth (k + 1/2) l0) continues that line, u_j = v_j + (2k + 1)(V(m_s) - u~_s) with s its
/// source, m_s its mirror point and V the wall's rigid motion (extended through the fluid), i.e.
/// the velocity relative to the wall, u - V, is continued as an odd function of the depth.
/// With the walls' own velocity instead, the fluid next to a wall sees the wall's rigid motion as
/// far as the Laplacian reaches (4 layers) and slips: 17 % on the Taylor-Couette profile at 5 mm.
template <int D>
void ImpsSolver<D>::set_ghost_velocities() {
  const double spacing = config_.run.spacing;
  const std::size_t n = particles_.size();
  auto& g = ghosts_;
  g.offset.assign(n, Vec<D>::Zero());
  g.gain.assign(n, 0.0);
  g.source.assign(n, -1);
  g.stencil.resize(n);
  std::vector<Vec<D>> wall_at_mirror(n, Vec<D>::Zero());
  std::vector<std::uint8_t> has_mirror(n, 0);
  for_each_index(n, [&](std::size_t s) {
    g.stencil[s].clear();
    if (particles_.type[s] != ParticleType::Wall || particles_.wall_layer[s] != 0) return;
    const auto& x = particles_.position;
    Vec<D> centroid = Vec<D>::Zero();
    double weight = 0.0;
    for (auto f : search_.neighbors(s)) {
      if (particles_.type[f] != ParticleType::Fluid) continue;
      const double w = ops_.kernel().weight((x[f] - x[s]).norm());
      centroid += w * x[f];
      weight += w;
    }
    if (weight <= 0.0) return;
    centroid /= weight;
    // The mirror point of s across the wall surface (l0/2 from s along the normal, which points
    // to the fluid's centroid), and the fluid velocity there, linearly corrected from the
    // Shepard mean at the centroid: exact for a linear velocity field, so a curved wall's
    // mirror is not biased by where its fluid neighbours happen to sit (wall_ghosts.hpp).
    const Vec<D> towards = centroid - x[s];
    if (towards.norm() <= 0.0) return;
    const Vec<D> mirror = x[s] + spacing * towards.normalized();
    Eigen::Matrix<double, D, D> moment = Eigen::Matrix<double, D, D>::Zero();
    for (auto f : search_.neighbors(s)) {
      if (particles_.type[f] != ParticleType::Fluid) continue;
      const Vec<D> d = x[f] - centroid;
      moment += ops_.kernel().weight((x[f] - x[s]).norm()) * d * d.transpose();
    }
    Vec<D> slope = Vec<D>::Zero();  // M^-1 (m - centroid)
    if (std::abs(moment.determinant()) > 1e-6 * std::pow(moment.trace() / D, D))
      slope = moment.inverse() * (mirror - centroid);
    for (auto f : search_.neighbors(s)) {
      if (particles_.type[f] != ParticleType::Fluid) continue;
      const double w = ops_.kernel().weight((x[f] - x[s]).norm());
      if (w == 0.0) continue;
      g.stencil[s].emplace_back(f, w / weight + w * (x[f] - centroid).dot(slope));
    }
    // The wall's own velocity at the mirror point, not at s: the no-slip condition is on the
    // velocity relative to the wall's rigid motion V(x), w = u - V, odd across the surface. For
    // a translation V(mirror) = V(s); for a rotating cylinder V(s) is omega l0 short of
    // V(mirror), and taking u[s] made the inner cylinder's ghosts act as a wall turning
    // slower (the 6.7 % profile error of Table 4.1 at 5 mm, 13.6 % at 10 mm).
    const int m = particles_.wall_motion[s];
    wall_at_mirror[s] =
        m >= 0 ? motions_[static_cast<std::size_t>(m)].velocity_at(mirror) : particles_.velocity[s];
    has_mirror[s] = 1;
  });
  for_each_index(n, [&](std::size_t j) {
    if (!is_wall(particles_.type[j])) return;
    const auto s = static_cast<std::size_t>(particles_.pressure_source[j]);
    g.offset[j] = particles_.velocity[j];
    if (!has_mirror[s]) return;
    const double gain = 2.0 * particles_.wall_layer[j] + 1.0;
    g.offset[j] += gain * wall_at_mirror[s];
    g.gain[j] = gain;
    g.source[j] = static_cast<std::int64_t>(s);
  });
  for_each_index(n, [&](std::size_t j) {  // the lagged ghosts: the map at u^n
    if (is_wall(particles_.type[j])) predicted_velocity_[j] = g.velocity_of(j, particles_.velocity);
  });
}

/// div(2 mu D) = div(mu grad u) + (grad u)^T grad mu for a divergence-free u: the second term,
/// which the Laplacian form (3.8) omits, explicitly from u^n (walls with their ghost velocities)
/// and the viscosity of u^n, u* += dt/rho (grad u)^T grad mu. grad mu is the corrected gradient
/// over the fluid neighbours only (a wall particle has no effective viscosity of its own).
template <int D>
void ImpsSolver<D>::add_viscosity_gradient_term() {
  const double dt = config_.run.time_step;
  const auto& x = particles_.position;
  std::vector<Vec<D>> term(particles_.size(), Vec<D>::Zero());
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (particles_.type[i] != ParticleType::Fluid) return;
    const auto grad_u = velocity_gradient(i, x, predicted_velocity_, ops_, search_.neighbors(i),
                                          &friction_.decoupled());
    Eigen::Matrix<double, D, D> moment = Eigen::Matrix<double, D, D>::Zero();
    Vec<D> flux = Vec<D>::Zero();
    for (auto j : search_.neighbors(i)) {
      if (particles_.type[j] != ParticleType::Fluid) continue;
      const Vec<D> r = x[j] - x[i];
      const double r2 = r.squaredNorm();
      const double w = ops_.kernel().weight(std::sqrt(r2));
      if (w == 0.0) continue;
      moment += (w / r2) * r * r.transpose();
      flux += (w / r2) * (particles_.viscosity[j] - particles_.viscosity[i]) * r;
    }
    if (std::abs(moment.determinant()) < 1e-6 * std::pow(moment.trace() / D, D)) return;
    const Vec<D> grad_mu = moment.inverse() * flux;  // moment is symmetric
    term[i] = dt / density_[i] * (grad_u.transpose() * grad_mu);
  });
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (particles_.type[i] == ParticleType::Fluid) predicted_velocity_[i] += term[i];
  });
}

template <int D>
void ImpsSolver<D>::solve_viscosity() {
  const auto start = std::chrono::steady_clock::now();
  friction_.update(particles_, search_, ops_, config_.run.spacing, config_.run.time_step, density_);
  ViscosityProblem<D> problem{particles_.position, particles_.viscosity, density_, search_,
                              config_.run.time_step};
  if (friction_.active()) {
    problem.decoupled = &friction_.decoupled();
    problem.drag = &friction_.drag();
    problem.drag_rhs = &friction_.drag_rhs();
  }
  const bool implicit_ghosts = config_.mps.no_slip_ghosts == ImpsParams::NoSlipGhosts::Implicit;
  if (implicit_ghosts) problem.ghosts = &ghosts_;
  const auto& solver = config_.viscosity_solver;
  // Lagged: the viscosity of u^n, its shear rate next to no-slip walls taken with the walls at
  // their ghost velocities (the no-slip field continued through the wall), as the viscous
  // operator sees them; with the walls' rigid velocity the first rows' shear rate is too low
  // (Bingham Taylor-Couette at 5 mm: docs/taylor_couette.md).
  set_ghost_velocities();
  for_each_index(particles_.size(), [&](std::size_t i) {
    shear_velocity_[i] =
        is_wall(particles_.type[i]) ? predicted_velocity_[i] : particles_.velocity[i];
  });
  update_viscosity(shear_velocity_);
  if (config_.mps.viscous_stress == ImpsParams::ViscousStress::Symmetric)
    add_viscosity_gradient_term();
  stats_.viscosity_iterations = 0;
  // What each Picard iteration solves from: u^n, or u* with the pressure predictor's load.
  std::vector<Vec<D>> start_velocity;
  if (config_.mps.picard_iterations > 1) start_velocity = predicted_velocity_;
  for (int k = 0; k < config_.mps.picard_iterations; ++k) {
    if (k > 0) {  // Picard: the viscosity of the last u**, then solve again from the start
      const auto previous = particles_.viscosity;
      update_viscosity(predicted_velocity_);
      double change = 0.0;
      for (std::size_t i = 0; i < particles_.size(); ++i)
        if (particles_.type[i] == ParticleType::Fluid && previous[i] > 0.0)
          change = std::max(change, std::abs(particles_.viscosity[i] - previous[i]) / previous[i]);
      if (change < config_.mps.picard_tolerance) break;
      for_each_index(particles_.size(), [&](std::size_t i) {
        if (particles_.type[i] == ParticleType::Fluid) predicted_velocity_[i] = start_velocity[i];
      });
      if (config_.mps.viscous_stress == ImpsParams::ViscousStress::Symmetric)
        add_viscosity_gradient_term();
    }
    const auto report =
        viscous_operator_->solve(problem, ops_, solver, particles_, predicted_velocity_);
    stats_.viscosity_iterations += report.iterations;
    ++stats_.picard_iterations;
    if (!report.converged) {
      fail_unconverged("viscosity", report, solver);
    }
  }
  if (implicit_ghosts)  // the walls' ghosts of the solved u**, for the reactions
    for_each_index(particles_.size(), [&](std::size_t j) {
      if (is_wall(particles_.type[j]))
        predicted_velocity_[j] = ghosts_.velocity_of(j, predicted_velocity_);
    });
  if (!motions_.empty()) {
    std::vector<Vec<D>> centres;
    for (const auto& m : motions_) centres.push_back(m.centre);
    reactions_ = viscous_operator_->wall_reactions(problem, ops_, config_.run.spacing, particles_,
                                                   predicted_velocity_, centres);
  }
  for_each_index(particles_.size(), [&](std::size_t j) {  // walls move with their own velocity
    if (is_wall(particles_.type[j])) predicted_velocity_[j] = particles_.velocity[j];
  });
  stats_.viscosity_seconds = seconds_since(start);
}

template <int D>
void ImpsSolver<D>::apply_body_forces() {
  const double dt = config_.run.time_step;
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (particles_.type[i] == ParticleType::Fluid) predicted_velocity_[i] += dt * gravity_;
  });
}

/// The pressure predictor, before the viscosity solve: u* = u^n + dt (g + a_P(P^n, r^n)), with
/// a_P the last pressure's acceleration (3.13) at the current positions. At rest g + a_P ~ 0, so
/// the viscous solve sees the net force and resists it; without it, the gravity kick of each
/// step reaches the pressure equation unresisted and the projection turns it into one step of
/// an inviscid dam-break flow, whose shear the next viscosity solve reads as yielding
/// (docs/imps.md). remove_last_pressure() takes dt a_P out again after the solve: the pressure
/// equation solves for the whole pressure, so its error does not accumulate.
template <int D>
void ImpsSolver<D>::apply_last_pressure() {
  const double dt = config_.run.time_step;
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (particles_.type[i] != ParticleType::Fluid) return;
    applied_pressure_acceleration_[i] = pressure_acceleration(
        i, particles_.position, particles_.pressure, density_, ops_, search_.neighbors(i),
        config_.mps.corrected_pressure_gradient && !particles_.free_surface[i]);
    predicted_velocity_[i] += dt * applied_pressure_acceleration_[i];
  });
}

template <int D>
void ImpsSolver<D>::remove_last_pressure() {
  const double dt = config_.run.time_step;
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (particles_.type[i] == ParticleType::Fluid)
      predicted_velocity_[i] -= dt * applied_pressure_acceleration_[i];
  });
}

template <int D>
void ImpsSolver<D>::predict_positions() {
  const double dt = config_.run.time_step;
  for_each_index(particles_.size(), [&](std::size_t i) {
    const int m = particles_.wall_motion[i];
    predicted_position_[i] =
        m >= 0 ? motions_[static_cast<std::size_t>(m)].advance(particles_.position[i], dt)
               : particles_.position[i] + dt * predicted_velocity_[i];
  });
  find_neighbors(predicted_position_, "temporary positions");
  const double threshold = config_.mps.surface_threshold * ops_.n0();
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (!needs_neighbors_[i]) {
      predicted_density_[i] = ops_.n0();
      particles_.free_surface[i] = 0;
      return;
    }
    predicted_density_[i] = ops_.number_density(i, predicted_position_, search_.neighbors(i));
    particles_.free_surface[i] = predicted_density_[i] < threshold;
  });
  // A closed domain has no free surface: its reference particle is the one Dirichlet node.
  if (pressure_reference_) particles_.free_surface[*pressure_reference_] = 1;
}

template <int D>
void ImpsSolver<D>::solve_pressure() {
  const auto start = std::chrono::steady_clock::now();
  const bool mixed = config_.mps.pressure_source == ImpsParams::Source::Mixed;
  const PressureProblem<D> problem{predicted_position_,
                                   predicted_velocity_,
                                   mixed ? particles_.number_density : predicted_density_,
                                   density_,
                                   pressure_offset_,
                                   search_,
                                   config_.run.time_step,
                                   mixed ? 1.0 : 0.0,
                                   config_.mps.density_relaxation,
                                   pressure_reference_.has_value()};
  const auto& solver = config_.pressure_solver;
  const auto report = poisson_.solve(problem, ops_, solver, particles_);
  stats_.pressure_iterations = report.iterations;
  stats_.pressure_residual = report.relative_residual;
  stats_.pressure_unknowns = poisson_.unknowns();
  if (!report.converged) {
    fail_unconverged("pressure", report, solver);
  }
  // A closed domain's pressure level is arbitrary (fixed at its reference particle): no clamp.
  if (config_.mps.clamp_negative_pressure && !pressure_reference_)
    for_each_index(particles_.size(), [&](std::size_t i) {
      particles_.pressure[i] = std::max(particles_.pressure[i], 0.0);
    });
  stats_.pressure_seconds = seconds_since(start);
}

template <int D>
void ImpsSolver<D>::correct() {
  const double dt = config_.run.time_step;
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (particles_.type[i] == ParticleType::Fluid) {
      const Vec<D> a = pressure_acceleration(
          i, predicted_position_, particles_.pressure, density_, ops_, search_.neighbors(i),
          config_.mps.corrected_pressure_gradient && !particles_.free_surface[i]);
      particles_.velocity[i] = predicted_velocity_[i] + dt * a;
      particles_.position[i] = predicted_position_[i] + dt * dt * a;
    } else {
      particles_.velocity[i] = predicted_velocity_[i];
      particles_.position[i] = predicted_position_[i];
    }
  });
}

template <int D>
void ImpsSolver<D>::check_state() const {
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (!particles_.velocity[i].allFinite() || !std::isfinite(particles_.pressure[i]))
      fail("a non-finite velocity or pressure appeared", i);
    // Here too, not only at the next step's neighbour search, so that the last step is checked
    // and the step that moved the particle out is the one named.
    if (!particles_.position[i].allFinite() || !search_.domain().contains(particles_.position[i]))
      fail_outside(i, "end of step");
  }
}

template <int D>
std::size_t ImpsSolver<D>::count_fluid_inside_walls() const {
  const double l0 = config_.run.spacing;
  std::vector<std::uint8_t> inside(particles_.size(), 0);
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (particles_.type[i] != ParticleType::Fluid) return;
    for (auto j : search_.neighbors(i))
      if (particles_.type[j] == ParticleType::DummyWall &&
          (particles_.position[i] - particles_.position[j]).squaredNorm() < l0 * l0) {
        inside[i] = 1;
        return;
      }
  });
  std::size_t count = 0;
  for (auto v : inside) count += v;
  return count;
}

template <int D>
std::vector<std::string> ImpsSolver<D>::warnings() const {
  if (inside_walls_since_ < 0.0) return {};
  return {fmt::format(
      "{} fluid particle(s) went inside a wall (past its first layer, within one spacing of a "
      "dummy wall particle), the first at t = {:.4g} s: the flow near them is not to be trusted, "
      "and a stop rule on the largest speed may read their motion (docs/imps.md, \"Known "
      "limits\")",
      inside_walls_max_, inside_walls_since_)};
}

template <int D>
void ImpsSolver<D>::step() {
  const auto start = std::chrono::steady_clock::now();
  stats_ = StepStats{};
  measure_number_density();
  begin_prediction();
  if (config_.mps.pressure_predictor) {  // the viscosity solve resists g + a_P(P^n)
    apply_body_forces();
    apply_last_pressure();
    solve_viscosity();
    remove_last_pressure();
  } else {  // viscosity before gravity (docs/imps.md, "Choices and why")
    solve_viscosity();
    apply_body_forces();
  }
  predict_positions();
  solve_pressure();
  correct();
  check_state();
  advance_shearing_time(particles_, particles_.shear_rate, config_.materials,
                        config_.run.time_step);
  time_ += config_.run.time_step;
  if (const std::size_t inside = count_fluid_inside_walls(); inside > 0) {
    if (inside_walls_since_ < 0.0) inside_walls_since_ = time_;
    inside_walls_max_ = std::max(inside_walls_max_, inside);
  }
  ++step_;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    stats_.free_surface_particles += particles_.free_surface[i];
    if (particles_.type[i] == ParticleType::Fluid)
      stats_.max_speed = std::max(stats_.max_speed, particles_.velocity[i].norm());
  }
  stats_.other_seconds = seconds_since(start) - stats_.neighbor_seconds - stats_.viscosity_seconds -
                         stats_.pressure_seconds;
}

template class ImpsSolver<2>;
template class ImpsSolver<3>;

}  // namespace freshflow
