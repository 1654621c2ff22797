// The WCSPH step's particle loops (stages 2, 4, 5 and 6 of wcsph_solver.hpp): Shepard filter,
// rates, accelerations, the adaptive step and the wall reactions.

#include <cmath>
#include <limits>

#include "core/parallel.hpp"
#include "solvers/corrected_gradient.hpp"
#include "solvers/particle_fields.hpp"
#include "solvers/sph/sph_operators.hpp"
#include "solvers/sph/time_step.hpp"
#include "solvers/sph/wcsph_particles.hpp"
#include "solvers/sph/wcsph_solver.hpp"

namespace freshflow {

/// Shepard filter (thesis 3.3): rho_i = sum_j m_j W_ij / sum_j (m_j/rho_j) W_ij over the fluid
/// particles around i and i itself (and extrapolated walls, with their rho(p_w)), a zeroth-order
/// kernel correction of the density field.
template <int D>
void WcsphSolver<D>::shepard_filter() {
  const auto& x = particles_.position;
  const auto& type = particles_.type;
  const bool extrapolated = config_.sph.extrapolated_walls;  // walls with their rho(p_w)
  std::vector<double> filtered = density_;
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (!is_fluid(type[i])) return;
    const double w0 = kernel_.value(0.0);
    double num = mass_[i] * w0, den = mass_[i] / density_[i] * w0;
    for (auto j : search_.neighbors(i)) {
      const bool fluid = is_fluid(type[j]);
      if (!fluid && !(extrapolated && takes_part(type[j]))) continue;  // (no slip with them)
      const double w = kernel_.value((x[i] - x[j]).norm());
      num += mass_[j] * w;
      den += mass_[j] / density_[j] * w;
    }
    filtered[i] = num / den;
  });
  density_ = std::move(filtered);
}

/// Velocity gradient G = [sum_j V_j (u_j - u_i) grad W^T] [sum_j V_j (x_j - x_i) grad W^T]^-1
/// (the corrected SPH gradient, exact for a linear field; no-slip walls take part with their
/// velocity, slipping walls do not: their velocity is not the fluid's at the wall),
/// its shear rate (3.16) and the effective viscosity; and the continuity equation (3.4)
/// over the fluid neighbours (walls left out: docs/wcsph.md, "Walls").
template <int D>
void WcsphSolver<D>::rates() {
  using Mat = Eigen::Matrix<double, D, D>;
  const auto& x = particles_.position;
  const auto& u = particles_.velocity;
  const auto& type = particles_.type;
  const auto& slipping = slip_.slipping();
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (!is_fluid(type[i])) return;
    Mat moment = Mat::Zero(), flux = Mat::Zero();
    double drho = 0.0;
    for (auto j : search_.neighbors(i)) {
      if (!takes_part(type[j])) continue;
      if (!slipping.empty() && slipping[j]) continue;
      const Vec<D> r_ij = x[i] - x[j];
      const Vec<D> grad = kernel_.gradient(r_ij);
      const Vec<D> u_ij = u[i] - u[j];
      // extrapolated walls carry mass, moving at their velocity
      if (is_fluid(type[j]) || config_.sph.extrapolated_walls)
        drho += sph::continuity_term<D>(mass_[j], u_ij, grad);
      const double volume = mass_[j] / density_[j];
      moment -= volume * r_ij * grad.transpose();
      flux -= volume * (u[i] - seen_velocity(j)) * grad.transpose();
    }
    density_rate_[i] = drho;
    velocity_gradient_[i] = flux * resolved_inverse<D>(moment, 1e-2);
    particles_.shear_rate[i] = freshflow::shear_rate<D>(velocity_gradient_[i]);
  });
  update_effective_viscosity(particles_, config_.materials, ViscosityScope::FluidOnly,
                             config_.sph.viscosity_cap);
}

template <int D>
void WcsphSolver<D>::accelerations() {
  const auto& x = particles_.position;
  const auto& u = particles_.velocity;
  const auto& p = particles_.pressure;
  const auto& type = particles_.type;
  const auto& slipping = slip_.slipping();
  const double h = kernel_.h;
  const bool explicit_viscosity = !config_.sph.implicit_viscosity;  // else in advance()
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (!is_fluid(type[i])) return;
    Vec<D> a = gravity_;
    double courant = 0.0;
    for (auto j : search_.neighbors(i)) {
      const bool fluid = is_fluid(type[j]);
      if (!takes_part(type[j])) continue;
      const Vec<D> r_ij = x[i] - x[j];
      const Vec<D> u_ij = u[i] - u[j];
      const Vec<D> grad = kernel_.gradient(r_ij);
      if (fluid) {
        a += sph::pressure_term<D>(mass_[j], p[i], density_[i], p[j], density_[j], grad);
        if (explicit_viscosity)
          a += sph::viscous_term<D>(mass_[j], particles_.viscosity[i], density_[i],
                                    particles_.viscosity[j], density_[j], r_ij, u_ij, grad, h);
      } else {  // a no-slip wall particle: viscous with the velocity it shows the fluid and
                // the fluid's viscosity, its pressure if extrapolated, the first layer's
                // repulsion
        if (slipping.empty() || !slipping[j]) {
          if (config_.sph.extrapolated_walls)
            a += sph::pressure_term<D>(mass_[j], p[i], density_[i], p[j], density_[j], grad);
          if (explicit_viscosity && (config_.sph.extrapolated_walls || is_repulsive_wall(type[j])))
            a += sph::viscous_term<D>(mass_[j], particles_.viscosity[i], density_[i],
                                      particles_.viscosity[i], rho0_[j], r_ij,
                                      u[i] - seen_velocity(j), grad, h);
          if (is_repulsive_wall(type[j])) a += wall_.acceleration<D>(r_ij);
        } else {  // a slipping wall: the part along the wall of its pressure term, its
                  // smooth repulsion below, its traction in advance() (slip_wall.hpp)
          const bool corner = slip_.in_corner()[i];
          if (!corner || !slip_.corner_wall()[j]) {
            const Vec<D> f =
                sph::pressure_term<D>(mass_[j], p[i], density_[i], p[j], rho0_[j], grad);
            const Vec<D>& n = corner ? slip_.wall_normal()[j] : slip_.normal()[i];
            a += f - f.dot(n) * n;
          }
        }
      }
      const double r2 = r_ij.squaredNorm() + 0.01 * h * h;
      courant = std::max(courant, std::abs(h * u_ij.dot(r_ij) / r2));
    }
    if (!slipping.empty()) a += slip_.repulsion()[i];
    acceleration_[i] = a;
    courant_term_[i] = courant;
  });
}

template <int D>
double WcsphSolver<D>::adaptive_step() const {
  const double h = kernel_.h;
  double force = std::numeric_limits<double>::infinity(), cv = force, viscous = force;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (!is_fluid(particles_.type[i])) continue;
    const double c = eos_[particles_.material[i]].sound_speed(density_[i]);
    force = std::min(force, force_step(h, acceleration_[i].norm()));
    cv = std::min(cv, courant_viscous_step(h, c, courant_term_[i]));
    if (!config_.sph.implicit_viscosity)
      viscous = std::min(viscous, viscous_step(h, density_[i], particles_.viscosity[i],
                                               config_.sph.viscous_number));
  }
  return std::min({config_.sph.cfl * std::min(force, cv), viscous, config_.run.time_step});
}

/// Force and torque of the fluid on each moving wall: minus the viscous and repulsive
/// accelerations that its particles give the fluid (and, extrapolated, the pressure), times the
/// fluid particles' mass.
template <int D>
void WcsphSolver<D>::measure_wall_reactions() {
  if (motions_.empty()) return;
  reactions_.assign(motions_.size(), WallReaction<D>{});
  const auto& x = particles_.position;
  const auto& u = particles_.velocity;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (!is_fluid(particles_.type[i])) continue;
    for (auto j : search_.neighbors(i)) {
      const int m = particles_.wall_motion[j];
      if (is_fluid(particles_.type[j]) || !takes_part(particles_.type[j]) || m < 0) continue;
      const Vec<D> r_ij = x[i] - x[j];
      const Vec<D> grad = kernel_.gradient(r_ij);
      Vec<D> a = Vec<D>::Zero();
      if (config_.sph.extrapolated_walls)
        a += sph::pressure_term<D>(mass_[j], particles_.pressure[i], density_[i],
                                   particles_.pressure[j], density_[j], grad);
      if (config_.sph.extrapolated_walls || is_repulsive_wall(particles_.type[j]))
        a += sph::viscous_term<D>(mass_[j], particles_.viscosity[i], density_[i],
                                  particles_.viscosity[i], rho0_[j], r_ij, u[i] - seen_velocity(j),
                                  grad, kernel_.h);
      if (is_repulsive_wall(particles_.type[j])) a += wall_.acceleration<D>(r_ij);
      auto& reaction = reactions_[static_cast<std::size_t>(m)];
      const Vec<D> f = -mass_[i] * a;
      reaction.force += f;
      const Vec<D> arm = x[j] - motions_[static_cast<std::size_t>(m)].centre;
      reaction.torque += arm[0] * f[1] - arm[1] * f[0];
    }
  }
}

#define FRESHFLOW_WCSPH_LOOPS(D)                         \
  template void WcsphSolver<D>::shepard_filter();        \
  template void WcsphSolver<D>::rates();                 \
  template void WcsphSolver<D>::accelerations();         \
  template double WcsphSolver<D>::adaptive_step() const; \
  template void WcsphSolver<D>::measure_wall_reactions();
FRESHFLOW_WCSPH_LOOPS(2)
FRESHFLOW_WCSPH_LOOPS(3)
#undef FRESHFLOW_WCSPH_LOOPS

}  // namespace freshflow
