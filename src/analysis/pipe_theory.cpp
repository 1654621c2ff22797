#include "analysis/pipe_theory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pumping/buckingham_reiner.hpp"
#include "pumping/root_find.hpp"

namespace freshflow {
namespace {

double slip_velocity(const PipeCell& c, double wall_shear_stress) {
  if (!c.slips) return 0.0;
  return std::max(0.0, (wall_shear_stress - c.slip_yield_stress) / c.viscous_constant);
}

/// tau_w from G: R G (plane), R G / 2 (circular).
double wall_stress(const PipeCell& c, double g) {
  return c.dimension == 2 ? c.radius * g : 0.5 * c.radius * g;
}

/// The plug's half-width or radius for the friction gradient G.
double plug(const PipeCell& c, double g) {
  if (g <= 0.0) return c.radius;
  return std::min(c.radius, (c.dimension == 2 ? 1.0 : 2.0) * c.yield_stress / g);
}

}  // namespace

double PipeTheory::mean_velocity(double g) const {
  const auto& c = cell_;
  const double r = c.radius, mu = c.plastic_viscosity;
  const double v_s = slip_velocity(c, wall_stress(c, g));
  if (c.dimension == 2) {
    const double y0 = plug(c, g);
    return v_s + g * (r - y0) * (r - y0) * (2.0 * r + y0) / (6.0 * mu * r);
  }
  return v_s +
         pumping::bingham_tube_flow_rate(mu, c.yield_stress, r, g) / (std::numbers::pi * r * r);
}

PipeTheory::PipeTheory(const PipeCell& cell) : cell_(cell) {
  const auto& c = cell_;
  // All flow by slip bounds tau_w from above: the bulk's shear only adds flow.
  const double all_slip =
      c.slips ? c.slip_yield_stress + c.viscous_constant * c.piston_speed : c.yield_stress + 1.0;
  const double guess = std::max(1.0, all_slip / wall_stress(c, 1.0));
  const double g = pumping::solve_increasing([this](double x) { return mean_velocity(x); },
                                             c.piston_speed, 0.0, guess);
  exact_.friction_gradient_pa_m = g;
  exact_.wall_shear_stress_pa = wall_stress(c, g);
  exact_.slip_velocity_m_s = slip_velocity(c, exact_.wall_shear_stress_pa);
  exact_.plug_radius_m = plug(c, g);
  exact_.friction_pressure_pa = g * c.fill_length;
  exact_.piston_pressure_pa = c.density * c.gravity * c.fill_length + exact_.friction_pressure_pa;
}

double PipeTheory::velocity(double r) const {
  const auto& c = cell_;
  const double g = exact_.friction_gradient_pa_m, r0 = exact_.plug_radius_m;
  const double x = std::clamp(std::abs(r), r0, c.radius);
  const double factor = c.dimension == 2 ? 2.0 : 4.0;
  return exact_.slip_velocity_m_s + g / (factor * c.plastic_viscosity) *
                                        ((c.radius * c.radius - x * x) - 2.0 * r0 * (c.radius - x));
}

double PipeTheory::pressure(double z) const {
  const auto& c = cell_;
  return (c.density * c.gravity + exact_.friction_gradient_pa_m) * (c.fill_length - z);
}

double PipeTheory::plug_radius_within(double fraction) const {
  const double centre = velocity(0.0);
  // u decreases monotonically outwards: bisect for u(r) = (1 - fraction) u(0).
  double lo = 0.0, hi = cell_.radius;
  if (velocity(hi) >= (1.0 - fraction) * centre) return hi;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (velocity(mid) >= (1.0 - fraction) * centre ? lo : hi) = mid;
  }
  return lo;
}

PipeSolution PipeTheory::thesis_plane(const PipeCell& c, double pipe_radius, double delta) {
  const double r = pipe_radius, bulk = pipe_radius - delta, l = c.fill_length;
  const double head = c.density * c.gravity * l;
  const double q = std::numbers::pi * r * r * c.piston_speed;
  auto flow_rate = [&](double friction) {  // (5.9) with Pf = P_2D - rho g L
    const double p = head + friction;
    const double x = std::min(1.0, 2.0 * c.yield_stress * l / p / bulk);
    const double shear = std::numbers::pi * std::pow(bulk, 4) / (4.0 * c.plastic_viscosity) *
                         friction / l * (1.0 - 4.0 / 3.0 * x + std::pow(x, 4) / 3.0);
    const double tau = r * friction / l;  // (5.8)
    return shear + std::numbers::pi * r * r * slip_velocity(c, tau);
  };
  const double all_slip =
      (c.slips ? c.slip_yield_stress + c.viscous_constant * c.piston_speed : c.yield_stress + 1.0) *
      l / r;
  PipeSolution s;
  s.friction_pressure_pa = pumping::solve_increasing(flow_rate, q, 0.0, std::max(1.0, all_slip));
  s.piston_pressure_pa = head + s.friction_pressure_pa;
  s.wall_shear_stress_pa = r * s.friction_pressure_pa / l;
  s.friction_gradient_pa_m = s.friction_pressure_pa / l;
  s.slip_velocity_m_s = slip_velocity(c, s.wall_shear_stress_pa);  // (5.11)
  s.plug_radius_m = std::min(bulk, 2.0 * c.yield_stress * l / s.piston_pressure_pa);
  return s;
}

}  // namespace freshflow
