#pragma once
// What the implicit viscous operators (implicit_viscosity.hpp, projected_viscosity.hpp) share:
// the walls' reactions, the rows' scale, and the pair mobility of thesis (4.3)/(4.5)/(4.7), the
// harmonic mean of the pair's viscosities over the particle's own density,
//
//   m_ij = [2 mu_i mu_j/(mu_i + mu_j)] / rho_i
//
// The pair's viscous force, mu_ij (u_j - u_i) times the kernel's weight, acts on i and on j
// equal and opposite, so each particle's acceleration is that force over its own mass: (1/rho)
// div(tau) of the continuum, and the two phases exchange momentum without making any. The
// thesis's (4.7) divides by the pair's mean density (rho_i + rho_j)/2 instead, which gives the
// two particles equal and opposite accelerations: where the densities differ (an aggregate
// member, 2630 kg/m3, beside mortar, 2199) the member gains 2 rho_i/(rho_i + rho_j) = 1.09
// times the pair's force and the mortar loses 0.91 times it, a net force on the mixture
// wherever the two phases pass stress to each other (docs/dpmp.md, "The interactions"). With one
// density the two forms are the same number.
//
// A fluid-wall pair takes the fluid particle's viscosity; a wall outside the coupling (a
// slipping wall, wall_friction.hpp) gives 0.

#include <algorithm>
#include <cmath>
#include <vector>

#include "solvers/mps/viscous_operator.hpp"

namespace freshflow {

template <int D>
double viscous_pair_mobility(const ViscosityProblem<D>& problem, std::size_t i, std::size_t j,
                             bool j_is_fluid) {
  if (problem.decoupled && (*problem.decoupled)[j]) return 0.0;
  const auto& mu = problem.viscosity;
  const double pair_mu =
      !j_is_fluid ? mu[i] : (mu[i] + mu[j] > 0.0 ? 2.0 * mu[i] * mu[j] / (mu[i] + mu[j]) : 0.0);
  return pair_mu / problem.density[i];
}

/// The smallest density of the fluid unknowns: the reference of viscous_row_scale.
template <int D>
double viscous_reference_density(const ViscosityProblem<D>& problem,
                                 const std::vector<std::size_t>& fluid) {
  double lowest = fluid.empty() ? 1.0 : problem.density[fluid.front()];
  for (auto i : fluid) lowest = std::min(lowest, problem.density[i]);
  return lowest;
}

/// Row i of the viscous system times rho_i / rho_ref: with the mobilities over each particle's
/// own density the row's couplings are then mu_ij / rho_ref, the same in row i and row j, and the
/// matrix is symmetric again (for one density the scale is 1 exactly).
template <int D>
double viscous_row_scale(const ViscosityProblem<D>& problem, std::size_t i, double reference) {
  return problem.density[i] / reference;
}

/// Viscous reactions of the walls with motion index m (particles.wall_motion == m) on the solved
/// velocities: force and torque (about centres[m], in the xy plane) of the fluid-wall pairs,
/// pair_acceleration(i, j) giving the acceleration of fluid i by wall j times dt (the operator's
/// pair term), so that the force on i is rho_i l0^d pair_acceleration / dt. Serial: a
/// reduction, the same for any thread count.
template <int D, class PairAcceleration>
std::vector<WallReaction<D>> viscous_wall_reactions(const ViscosityProblem<D>& problem,
                                                    double spacing, const Particles<D>& particles,
                                                    const std::vector<Vec<D>>& centres,
                                                    PairAcceleration pair_acceleration) {
  std::vector<WallReaction<D>> out(centres.size());
  const double volume = std::pow(spacing, D);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.type[i] != ParticleType::Fluid) continue;
    for (auto j : problem.neighbors.neighbors(i)) {
      const int m = particles.wall_motion[j];
      if (m < 0 || particles.type[j] == ParticleType::Fluid) continue;
      const Vec<D> on_fluid =
          problem.density[i] * volume / problem.time_step * pair_acceleration(i, j);
      auto& r = out[static_cast<std::size_t>(m)];
      r.force -= on_fluid;
      const Vec<D> arm = problem.position[j] - centres[static_cast<std::size_t>(m)];
      r.torque -= arm[0] * on_fluid[1] - arm[1] * on_fluid[0];
    }
  }
  return out;
}

}  // namespace freshflow
