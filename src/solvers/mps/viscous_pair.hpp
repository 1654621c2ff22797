#pragma once
// The pair viscosity of the implicit viscous operators (implicit_viscosity.hpp,
// projected_viscosity.hpp), thesis (4.3)/(4.7): the harmonic mean of the pair's viscosities
// over the arithmetic mean of their densities,
//
//   m_ij = [2 mu_i mu_j/(mu_i + mu_j)] [2/(rho_i + rho_j)]
//
// A fluid-wall pair takes the fluid particle's viscosity; a wall outside the coupling (a
// slipping wall, wall_friction.hpp) gives 0.

#include "solvers/mps/implicit_viscosity.hpp"

namespace freshflow {

template <int D>
double viscous_pair_mobility(const ViscosityProblem<D>& problem, std::size_t i, std::size_t j,
                             bool j_is_fluid) {
  if (problem.decoupled && (*problem.decoupled)[j]) return 0.0;
  const auto& mu = problem.viscosity;
  const double pair_mu =
      !j_is_fluid ? mu[i] : (mu[i] + mu[j] > 0.0 ? 2.0 * mu[i] * mu[j] / (mu[i] + mu[j]) : 0.0);
  const auto& rho = problem.density;
  return pair_mu * 2.0 / (rho[i] + rho[j]);
}

}  // namespace freshflow
