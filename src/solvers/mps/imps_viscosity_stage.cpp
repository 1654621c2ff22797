// The I-MPS viscosity stage (stage "viscosity" of imps_solver.hpp): the shear rate (3.16) and
// effective viscosity of u^n, the no-slip walls' ghost velocities, the explicit
// (grad u)^T grad mu term of the symmetric form, and the implicit solve (3.8), Picard-iterated
// when asked, with the moving walls' viscous reactions.

#include <cmath>

#include "core/parallel.hpp"
#include "solvers/mps/imps_solver.hpp"
#include "solvers/mps/shear_rate.hpp"
#include "solvers/particle_fields.hpp"

namespace freshflow {

template <int D>
void ImpsSolver<D>::update_viscosity(const std::vector<Vec<D>>& velocity) {
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (particles_.type[i] != ParticleType::Fluid) return;
    particles_.shear_rate[i] = freshflow::shear_rate<D>(velocity_gradient(
        i, particles_.position, velocity, ops_, search_.near_neighbors(i), &friction_.decoupled()));
  });
  update_effective_viscosity(particles_, config_.materials, ViscosityScope::AllParticles);
  if (!particles_.bodies.empty())  // the two-phase model's local mean (4.10), for the output
    for_each_index(particles_.size(), [&](std::size_t i) {
      if (particles_.type[i] == ParticleType::Fluid)
        particles_.mean_viscosity[i] =
            harmonic_mean_viscosity(particles_, i, search_.near_neighbors(i));
    });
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
    for (auto f : search_.near_neighbors(s)) {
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
    for (auto f : search_.near_neighbors(s)) {
      if (particles_.type[f] != ParticleType::Fluid) continue;
      const Vec<D> d = x[f] - centroid;
      moment += ops_.kernel().weight((x[f] - x[s]).norm()) * d * d.transpose();
    }
    Vec<D> slope = Vec<D>::Zero();  // M^-1 (m - centroid)
    if (resolves_all_directions<D>(moment, 1e-6)) slope = moment.inverse() * (mirror - centroid);
    const auto fill_stencil = [&] {
      g.stencil[s].clear();
      double total = 0.0;  // sum |c_sf|
      for (auto f : search_.near_neighbors(s)) {
        if (particles_.type[f] != ParticleType::Fluid) continue;
        const double w = ops_.kernel().weight((x[f] - x[s]).norm());
        if (w == 0.0) continue;
        const double c = w / weight + w * (x[f] - centroid).dot(slope);
        g.stencil[s].emplace_back(f, c);
        total += std::abs(c);
      }
      return total;
    };
    // An extrapolation, not an interpolation, where the fluid thins over the wall: Shepard's mean.
    if (fill_stencil() > WallGhosts<D>::kStencilBound) {
      slope.setZero();
      fill_stencil();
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
    const auto grad_u = velocity_gradient(i, x, predicted_velocity_, ops_,
                                          search_.near_neighbors(i), &friction_.decoupled());
    Eigen::Matrix<double, D, D> moment = Eigen::Matrix<double, D, D>::Zero();
    Vec<D> flux = Vec<D>::Zero();
    for (auto j : search_.near_neighbors(i)) {
      if (particles_.type[j] != ParticleType::Fluid) continue;
      const Vec<D> r = x[j] - x[i];
      const double r2 = r.squaredNorm();
      const double w = ops_.kernel().weight(std::sqrt(r2));
      if (w == 0.0) continue;
      moment += (w / r2) * r * r.transpose();
      flux += (w / r2) * (particles_.viscosity[j] - particles_.viscosity[i]) * r;
    }
    if (!resolves_all_directions<D>(moment, 1e-6)) return;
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

#define FRESHFLOW_IMPS_VISCOSITY(D)                                                   \
  template void ImpsSolver<D>::update_viscosity(const std::vector<Vec<D>>& velocity); \
  template void ImpsSolver<D>::set_ghost_velocities();                                \
  template void ImpsSolver<D>::add_viscosity_gradient_term();                         \
  template void ImpsSolver<D>::solve_viscosity();
FRESHFLOW_IMPS_VISCOSITY(2)
FRESHFLOW_IMPS_VISCOSITY(3)
#undef FRESHFLOW_IMPS_VISCOSITY

}  // namespace freshflow
