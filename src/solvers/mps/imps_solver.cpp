#include "solvers/mps/imps_solver.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "solvers/mps/pressure_gradient.hpp"
#include "solvers/mps/shear_rate.hpp"

namespace freshflow {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

template <int D>
ImpsSolver<D>::ImpsSolver(ImpsConfig config, CaseParticles<D> geometry)
    : config_(std::move(config)),
      particles_(std::move(geometry.particles)),
      motions_(std::move(geometry.motions)),
      ops_(config_.run.spacing, config_.mps.number_density_radius * config_.run.spacing,
           config_.mps.laplacian_radius * config_.run.spacing),
      search_(geometry.domain, ops_.max_radius()),
      gravity_(-config_.run.gravity * up<D>()) {
  // Sort once by cell for memory locality; every later loop walks particles in this order.
  particles_.reorder(cell_order(search_, particles_.position));
  const std::size_t n = particles_.size();
  set_particle_constants();
  viscosity_.assign(n, 0.0);
  shear_rate_.assign(n, 0.0);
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
void ImpsSolver<D>::fail(const std::string& what, std::size_t particle) const {
  const auto& x = particles_.position[particle];
  std::string where;
  for (int a = 0; a < D; ++a) where += fmt::format("{}{:.6g}", a ? ", " : "", x[a]);
  throw RunError(fmt::format("{} at step {} (t = {:.6g} s), particle {} at ({}) m", what, step_ + 1,
                             time_, particle, where));
}

template <int D>
void ImpsSolver<D>::find_neighbors(const std::vector<Vec<D>>& x, const char* stage) {
  const auto start = std::chrono::steady_clock::now();
  if (auto escaped = search_.build(x, needs_neighbors_)) {
    fail(fmt::format("a particle left the domain or became non-finite ({})", stage), *escaped);
  }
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
    shear_rate_[i] = freshflow::shear_rate<D>(
        velocity_gradient(i, particles_.position, velocity, ops_, search_.neighbors(i)));
  });
  for (std::size_t m = 0; m < config_.materials.size(); ++m)
    std::visit(
        [&](const auto& law) {
          for_each_index(particles_.size(), [&](std::size_t i) {
            if (particles_.material[i] == m) viscosity_[i] = law.viscosity(shear_rate_[i]);
          });
        },
        config_.materials[m].rheology);
}

/// No-slip ghost velocities (after Adami, Hu & Adams 2012, extended linearly through the layers):
/// a first-layer wall particle s mirrors the fluid at its side, u_s = 2 v_s - u~_s, with u~_s the
/// fluid velocity at the mirror image of s across the wall surface; a wall particle of layer k
/// (depth (k + 1/2) l0) continues that line, u_j = v_j + (2k + 1)(v_s - u~_s) with s its source.
/// With the walls' own velocity instead, the fluid next to a wall sees the wall's rigid motion as
/// far as the Laplacian reaches (4 layers) and slips: 17 % on the Taylor-Couette profile at 5 mm.
template <int D>
void ImpsSolver<D>::set_ghost_velocities() {
  const double spacing = config_.run.spacing;
  std::vector<Vec<D>> mirror_gap(particles_.size(), Vec<D>::Zero());  // v_s - u(mirror of s)
  for_each_index(particles_.size(), [&](std::size_t s) {
    if (particles_.type[s] != ParticleType::Wall || particles_.wall_layer[s] != 0) return;
    const auto& x = particles_.position;
    const auto& u = particles_.velocity;
    Vec<D> centroid = Vec<D>::Zero(), mean = Vec<D>::Zero();
    double weight = 0.0;
    for (auto f : search_.neighbors(s)) {
      if (particles_.type[f] != ParticleType::Fluid) continue;
      const double w = ops_.kernel().weight((x[f] - x[s]).norm());
      centroid += w * x[f];
      mean += w * u[f];
      weight += w;
    }
    if (weight <= 0.0) return;
    centroid /= weight;
    mean /= weight;
    // The mirror point of s across the wall surface (l0/2 from s along the normal, which points
    // to the fluid's centroid), and the fluid velocity there, linearly corrected from the
    // Shepard mean at the centroid: exact for a linear velocity field, so a curved wall's
    // mirror is not biased by where its fluid neighbours happen to sit.
    const Vec<D> towards = centroid - x[s];
    if (towards.norm() <= 0.0) return;
    const Vec<D> mirror = x[s] + spacing * towards.normalized();
    Eigen::Matrix<double, D, D> moment = Eigen::Matrix<double, D, D>::Zero(), flux = moment;
    for (auto f : search_.neighbors(s)) {
      if (particles_.type[f] != ParticleType::Fluid) continue;
      const double w = ops_.kernel().weight((x[f] - x[s]).norm());
      const Vec<D> d = x[f] - centroid;
      moment += w * d * d.transpose();
      flux += w * (u[f] - mean) * d.transpose();
    }
    Vec<D> at_mirror = mean;
    if (std::abs(moment.determinant()) > 1e-6 * std::pow(moment.trace() / D, D))
      at_mirror += flux * moment.inverse() * (mirror - centroid);
    mirror_gap[s] = u[s] - at_mirror;
  });
  for_each_index(particles_.size(), [&](std::size_t j) {
    if (!is_wall(particles_.type[j])) return;
    const auto s = static_cast<std::size_t>(particles_.pressure_source[j]);
    predicted_velocity_[j] =
        particles_.velocity[j] + (2.0 * particles_.wall_layer[j] + 1.0) * mirror_gap[s];
  });
}

template <int D>
void ImpsSolver<D>::solve_viscosity() {
  const auto start = std::chrono::steady_clock::now();
  const ViscosityProblem<D> problem{particles_.position, viscosity_, density_, search_,
                                    config_.run.time_step};
  const auto& solver = config_.viscosity_solver;
  update_viscosity(particles_.velocity);  // lagged: the viscosity of u^n
  set_ghost_velocities();
  stats_.viscosity_iterations = 0;
  for (int k = 0; k < config_.mps.picard_iterations; ++k) {
    if (k > 0) {  // Picard: the viscosity of the last u**, then solve again from u^n
      const auto previous = viscosity_;
      update_viscosity(predicted_velocity_);
      double change = 0.0;
      for (std::size_t i = 0; i < particles_.size(); ++i)
        if (particles_.type[i] == ParticleType::Fluid && previous[i] > 0.0)
          change = std::max(change, std::abs(viscosity_[i] - previous[i]) / previous[i]);
      if (change < config_.mps.picard_tolerance) break;
      for_each_index(particles_.size(), [&](std::size_t i) {
        if (particles_.type[i] == ParticleType::Fluid)
          predicted_velocity_[i] = particles_.velocity[i];
      });
    }
    const auto report =
        viscosity_solve_.solve(problem, ops_, solver, particles_, predicted_velocity_);
    stats_.viscosity_iterations += report.iterations;
    ++stats_.picard_iterations;
    if (!report.converged) {
      throw RunError(
          fmt::format("the viscosity solve did not converge at step {} (t = {:.6g} s): relative "
                      "residual {:.3g} "
                      "after {} iterations (solver.viscosity.tolerance = {:g}, "
                      "solver.viscosity.max_iterations = {})",
                      step_ + 1, time_, report.relative_residual, report.iterations,
                      solver.tolerance, solver.max_iterations));
    }
  }
  if (!motions_.empty()) {
    std::vector<Vec<D>> centres;
    for (const auto& m : motions_) centres.push_back(m.centre);
    reactions_ = viscosity_solve_.wall_reactions(problem, ops_, config_.run.spacing, particles_,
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
    throw RunError(fmt::format(
        "the pressure solve did not converge at step {} (t = {:.6g} s): relative residual {:.3g} "
        "after {} iterations (solver.pressure.tolerance = {:g}, solver.pressure.max_iterations = "
        "{})",
        step_ + 1, time_, report.relative_residual, report.iterations, solver.tolerance,
        solver.max_iterations));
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
      const Vec<D> a = pressure_acceleration(i, predicted_position_, particles_.pressure, density_,
                                             ops_, search_.neighbors(i));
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
  }
}

template <int D>
void ImpsSolver<D>::step() {
  const auto start = std::chrono::steady_clock::now();
  stats_ = StepStats{};
  measure_number_density();
  begin_prediction();
  solve_viscosity();
  apply_body_forces();
  predict_positions();
  solve_pressure();
  correct();
  check_state();
  time_ += config_.run.time_step;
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
