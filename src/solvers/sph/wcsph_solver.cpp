#include "solvers/sph/wcsph_solver.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "solvers/mps/shear_rate.hpp"
#include "solvers/sph/sph_operators.hpp"
#include "solvers/sph/time_step.hpp"

namespace freshflow {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool is_fluid(ParticleType t) { return t == ParticleType::Fluid; }
bool is_repulsive_wall(ParticleType t) { return t == ParticleType::Wall; }

}  // namespace

template <int D>
WcsphSolver<D>::WcsphSolver(WcsphConfig config, CaseParticles<D> geometry)
    : config_(std::move(config)),
      particles_(std::move(geometry.particles)),
      motions_(std::move(geometry.motions)),
      kernel_(config_.sph.smoothing_length * config_.run.spacing),
      wall_{config_.sph.wall_strength > 0.0 ? config_.sph.wall_strength
                                            : config_.sound_speed * config_.sound_speed / 40.0,
            config_.sph.wall_cutoff * config_.run.spacing, config_.sph.wall_p1,
            config_.sph.wall_p2},
      search_(geometry.domain, kernel_.support()),
      gravity_(-config_.run.gravity * up<D>()) {
  particles_.reorder(cell_order(search_, particles_.position));
  for (const auto& m : config_.materials)
    eos_.push_back({m.density, config_.sound_speed, config_.sph.gamma});
  set_particle_constants();
  const std::size_t n = particles_.size();
  // Start hydrostatic: rho from P = rho0 g (y_top - y), y_top the fluid's top surface.
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
    if (is_fluid(particles_.type[i])) top = std::max(top, particles_.position[i][D - 1]);
  top += 0.5 * config_.run.spacing;
  density_ = rho0_;
  for (std::size_t i = 0; i < n; ++i)
    if (is_fluid(particles_.type[i])) {
      const double p = rho0_[i] * config_.run.gravity * (top - particles_.position[i][D - 1]);
      density_[i] = eos_[particles_.material[i]].density(p);
    }
  update_pressure();
  density_rate_.assign(n, 0.0);
  viscosity_.assign(n, 0.0);
  shear_rate_.assign(n, 0.0);
  acceleration_.assign(n, Vec<D>::Zero());
  courant_term_.assign(n, 0.0);
  reactions_.assign(motions_.size(), WallReaction<D>{});
  dt_ = config_.run.time_step;
}

template <int D>
void WcsphSolver<D>::set_particle_constants() {
  const std::size_t n = particles_.size();
  rho0_.resize(n);
  mass_.resize(n);
  needs_neighbors_.resize(n);
  const double volume = std::pow(config_.run.spacing, D);
  for (std::size_t i = 0; i < n; ++i) {
    rho0_[i] = config_.materials.at(particles_.material[i]).density;
    mass_[i] = rho0_[i] * volume;
    needs_neighbors_[i] = is_fluid(particles_.type[i]);
  }
}

template <int D>
SolverState<D> WcsphSolver<D>::state() const {
  SolverState<D> s;
  s.particles = particles_;
  s.time = time_;
  s.step = step_;
  s.pressure_offset.assign(particles_.size(), 0.0);
  s.density = density_;
  return s;
}

template <int D>
void WcsphSolver<D>::restore(SolverState<D> state) {
  if (state.density.size() != state.particles.size())
    throw std::runtime_error("the checkpoint holds no WCSPH density field");
  particles_ = std::move(state.particles);
  time_ = state.time;
  step_ = state.step;
  density_ = std::move(state.density);
  set_particle_constants();
}

template <int D>
std::string WcsphSolver<D>::describe() const {
  const auto& eos = eos_.front();
  return fmt::format(
      "h {:.4g} m ({:g} spacings) | c0 {:.4g} m/s | B {:.4g} Pa | gamma {:g} | wall D {:.4g} "
      "m2/s2, r0 {:.4g} m",
      kernel_.h, config_.sph.smoothing_length, config_.sound_speed, eos.stiffness(), eos.gamma,
      wall_.strength, wall_.cutoff);
}

template <int D>
std::vector<std::string> WcsphSolver<D>::warnings() const {
  std::vector<std::string> out;
  const double cap = config_.sph.viscosity_cap;
  if (cap <= 0.0) return out;
  for (const auto& m : config_.materials) {
    const double plastic = plastic_viscosity(m.rheology);
    const double zero_shear = std::visit([](const auto& law) { return law.viscosity(0.0); },
                                         m.rheology);
    if (zero_shear > std::max(cap, plastic))
      out.push_back(fmt::format(
          "WCSPH: the effective viscosity is capped at {:g} Pa s (sph.viscosity_cap; the "
          "plastic viscosity {:g} Pa s is never capped): the regularized yield part above it "
          "is cut, so the yield stress acts only where the shear rate is high enough",
          std::max(cap, plastic), plastic));
  }
  return out;
}

template <int D>
void WcsphSolver<D>::fail(const std::string& what, std::size_t particle) const {
  const auto& x = particles_.position[particle];
  std::string where;
  for (int a = 0; a < D; ++a) where += fmt::format("{}{:.6g}", a ? ", " : "", x[a]);
  throw RunError(fmt::format("{} at step {} (t = {:.6g} s), particle {} at ({}) m", what, step_ + 1,
                             time_, particle, where));
}

template <int D>
void WcsphSolver<D>::find_neighbors() {
  const auto start = std::chrono::steady_clock::now();
  if (auto escaped = search_.build(particles_.position, needs_neighbors_))
    fail("a particle left the domain or became non-finite (neighbour search)", *escaped);
  stats_.neighbor_seconds += seconds_since(start);
}

/// Shepard filter (thesis 3.3): rho_i = sum_j m_j W_ij / sum_j (m_j/rho_j) W_ij over the fluid
/// particles around i and i itself, a zeroth-order kernel correction of the density field.
template <int D>
void WcsphSolver<D>::shepard_filter() {
  const auto& x = particles_.position;
  const auto& type = particles_.type;
  std::vector<double> filtered = density_;
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (!is_fluid(type[i])) return;
    const double w0 = kernel_.value(0.0);
    double num = mass_[i] * w0, den = mass_[i] / density_[i] * w0;
    for (auto j : search_.neighbors(i)) {
      if (!is_fluid(type[j])) continue;
      const double w = kernel_.value((x[i] - x[j]).norm());
      num += mass_[j] * w;
      den += mass_[j] / density_[j] * w;
    }
    filtered[i] = num / den;
  });
  density_ = std::move(filtered);
}

template <int D>
void WcsphSolver<D>::update_pressure() {
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (!is_fluid(particles_.type[i])) {
      particles_.pressure[i] = 0.0;
      particles_.number_density[i] = 1.0;
      return;
    }
    particles_.pressure[i] = eos_[particles_.material[i]].pressure(density_[i]);
    particles_.number_density[i] = density_[i] / rho0_[i];  // the VTK field holds rho/rho0
  });
}

/// Velocity gradient G = [sum_j V_j (u_j - u_i) grad W^T] [sum_j V_j (x_j - x_i) grad W^T]^-1
/// (the corrected SPH gradient, exact for a linear field; walls take part with their velocity),
/// its shear rate (3.16) and the effective viscosity; and the continuity equation (3.4).
template <int D>
void WcsphSolver<D>::rates() {
  using Mat = Eigen::Matrix<double, D, D>;
  const auto& x = particles_.position;
  const auto& u = particles_.velocity;
  const auto& type = particles_.type;
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (!is_fluid(type[i])) return;
    Mat moment = Mat::Zero(), flux = Mat::Zero();
    double drho = 0.0;
    for (auto j : search_.neighbors(i)) {
      if (!is_fluid(type[j]) && !is_repulsive_wall(type[j])) continue;
      const Vec<D> r_ij = x[i] - x[j];
      const Vec<D> grad = kernel_.gradient(r_ij);
      const Vec<D> u_ij = u[i] - u[j];
      if (is_fluid(type[j])) drho += sph::continuity_term<D>(mass_[j], u_ij, grad);
      const double volume = mass_[j] / density_[j];
      moment -= volume * r_ij * grad.transpose();
      flux -= volume * u_ij * grad.transpose();
    }
    density_rate_[i] = drho;
    const double scale = moment.trace();
    Mat g = Mat::Zero();
    if (scale > 0.0)
      g = std::abs(moment.determinant()) < 1e-6 * std::pow(scale / D, D) ? flux
                                                                          : Mat(flux * moment.inverse());
    shear_rate_[i] = freshflow::shear_rate<D>(g);
  });
  const double cap = config_.sph.viscosity_cap;
  for (std::size_t m = 0; m < config_.materials.size(); ++m)
    std::visit(
        [&](const auto& law) {
          const double ceiling = std::max(cap, plastic_viscosity(config_.materials[m].rheology));
          for_each_index(particles_.size(), [&](std::size_t i) {
            if (particles_.material[i] != m || !is_fluid(type[i])) return;
            const double mu = law.viscosity(shear_rate_[i]);
            viscosity_[i] = cap > 0.0 ? std::min(mu, ceiling) : mu;
          });
        },
        config_.materials[m].rheology);
}

template <int D>
void WcsphSolver<D>::accelerations() {
  const auto& x = particles_.position;
  const auto& u = particles_.velocity;
  const auto& p = particles_.pressure;
  const auto& type = particles_.type;
  const double h = kernel_.h;
  for_each_index(particles_.size(), [&](std::size_t i) {
    if (!is_fluid(type[i])) return;
    Vec<D> a = gravity_;
    double courant = 0.0;
    for (auto j : search_.neighbors(i)) {
      const bool fluid = is_fluid(type[j]);
      if (!fluid && !is_repulsive_wall(type[j])) continue;
      const Vec<D> r_ij = x[i] - x[j];
      const Vec<D> u_ij = u[i] - u[j];
      const Vec<D> grad = kernel_.gradient(r_ij);
      if (fluid) {
        a += sph::pressure_term<D>(mass_[j], p[i], density_[i], p[j], density_[j], grad);
        a += sph::viscous_term<D>(mass_[j], viscosity_[i], density_[i], viscosity_[j],
                                  density_[j], r_ij, u_ij, grad, h);
      } else {  // a wall particle: no-slip with its own velocity, the fluid's viscosity
        a += sph::viscous_term<D>(mass_[j], viscosity_[i], density_[i], viscosity_[i], rho0_[j],
                                  r_ij, u_ij, grad, h);
        a += wall_.acceleration<D>(r_ij);
      }
      const double r2 = r_ij.squaredNorm() + 0.01 * h * h;
      courant = std::max(courant, std::abs(h * u_ij.dot(r_ij) / r2));
    }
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
    viscous = std::min(viscous,
                       viscous_step(h, density_[i], viscosity_[i], config_.sph.viscous_number));
  }
  return std::min({config_.sph.cfl * std::min(force, cv), viscous, config_.run.time_step});
}

/// Force and torque of the fluid on each moving wall: minus the viscous and repulsive
/// accelerations that its particles give the fluid, times the fluid particles' mass.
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
      if (!is_repulsive_wall(particles_.type[j]) || m < 0) continue;
      const Vec<D> r_ij = x[i] - x[j];
      const Vec<D> a = sph::viscous_term<D>(mass_[j], viscosity_[i], density_[i], viscosity_[i],
                                            rho0_[j], r_ij, u[i] - u[j],
                                            kernel_.gradient(r_ij), kernel_.h) +
                       wall_.acceleration<D>(r_ij);
      auto& reaction = reactions_[static_cast<std::size_t>(m)];
      const Vec<D> f = -mass_[i] * a;
      reaction.force += f;
      const Vec<D> arm = x[j] - motions_[static_cast<std::size_t>(m)].centre;
      reaction.torque += arm[0] * f[1] - arm[1] * f[0];
    }
  }
}

template <int D>
void WcsphSolver<D>::advance(double dt) {
  for_each_index(particles_.size(), [&](std::size_t i) {
    const auto t = particles_.type[i];
    if (is_fluid(t)) {
      particles_.velocity[i] += dt * acceleration_[i];
      particles_.position[i] += dt * particles_.velocity[i];
      density_[i] += dt * density_rate_[i];
    } else if (const int m = particles_.wall_motion[i]; m >= 0) {
      const auto& motion = motions_[static_cast<std::size_t>(m)];
      particles_.position[i] = motion.advance(particles_.position[i], dt);
      particles_.velocity[i] = motion.velocity_at(particles_.position[i]);
    }
  });
}

template <int D>
void WcsphSolver<D>::check_state() const {
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (!is_fluid(particles_.type[i])) continue;
    if (!particles_.velocity[i].allFinite() || !std::isfinite(density_[i]) || density_[i] <= 0.0)
      fail("a non-finite velocity or a non-positive density appeared", i);
  }
}

template <int D>
void WcsphSolver<D>::step(double until) {
  const auto start = std::chrono::steady_clock::now();
  stats_ = StepStats{};
  for (std::size_t i = 0; i < particles_.size(); ++i)  // walls move with their motion
    if (const int m = particles_.wall_motion[i]; m >= 0)
      particles_.velocity[i] =
          motions_[static_cast<std::size_t>(m)].velocity_at(particles_.position[i]);
  find_neighbors();
  const int every = config_.sph.shepard_interval;
  if (every > 0 && step_ > 0 && step_ % every == 0) shepard_filter();
  update_pressure();
  rates();
  accelerations();
  measure_wall_reactions();
  const auto clipped = clip_to_event(adaptive_step(), until - time_);
  if (!(clipped.dt > 0.0)) fail("the time step fell to zero", 0);
  advance(clipped.dt);
  update_pressure();
  check_state();
  dt_ = clipped.dt;
  time_ = clipped.lands ? until : time_ + clipped.dt;
  ++step_;
  stats_.time_step = dt_;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (!is_fluid(particles_.type[i])) continue;
    const double ratio = density_[i] / rho0_[i];
    stats_.density_ratio_min = std::min(stats_.density_ratio_min, ratio);
    stats_.density_ratio_max = std::max(stats_.density_ratio_max, ratio);
    stats_.max_speed = std::max(stats_.max_speed, particles_.velocity[i].norm());
  }
  stats_.other_seconds = seconds_since(start) - stats_.neighbor_seconds;
}

template class WcsphSolver<2>;
template class WcsphSolver<3>;

}  // namespace freshflow
