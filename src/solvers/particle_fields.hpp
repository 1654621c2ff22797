#pragma once
// The per-particle fields that both methods set the same way from what the case prescribes:
// each particle's rest density from its material, a moving wall's velocity from its motion,
// and the effective viscosity from the material's rheology law at the particle's shear rate.

#include <algorithm>
#include <cstdint>
#include <variant>
#include <vector>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "models/material.hpp"
#include "models/walls/wall_motion.hpp"

namespace freshflow {

/// rho_i = the density of particle i's material (kg/m3).
template <int D>
std::vector<double> material_densities(const Particles<D>& particles,
                                       const std::vector<Material>& materials) {
  std::vector<double> density(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i)
    density[i] = materials.at(particles.material[i]).density;
  return density;
}

/// 1 for each particle whose type `needs(type)` says takes part in the neighbour search.
template <int D, class Needs>
std::vector<std::uint8_t> neighbor_mask(const Particles<D>& particles, Needs needs) {
  std::vector<std::uint8_t> mask(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) mask[i] = needs(particles.type[i]);
  return mask;
}

/// A moving wall's particles take their motion's velocity at their place, u_i = V_m(x_i)
/// (rotation about the motion's axis, or translation), at the start of a step.
template <int D>
void set_wall_velocities(Particles<D>& particles, const std::vector<WallMotion<D>>& motions) {
  if (motions.empty()) return;
  for_each_index(particles.size(), [&](std::size_t i) {
    if (const int m = particles.wall_motion[i]; m >= 0)
      particles.velocity[i] =
          motions[static_cast<std::size_t>(m)].velocity_at(particles.position[i]);
  });
}

/// Which particles take an effective viscosity: all those of a material (I-MPS, whose
/// fluid-wall pairs read the fluid's), or its fluid particles only (WCSPH).
enum class ViscosityScope { AllParticles, FluidOnly };

/// mu_i = mu(gamma_dot_i, P_i, t_i) of particle i's rheology law, from the shear rate (3.16),
/// pressure and shearing time already in `particles`; above `cap` > 0 the viscosity is cut to
/// max(cap, plastic viscosity), so that the plastic part is never capped (cap <= 0: no cap).
template <int D>
void update_effective_viscosity(Particles<D>& particles, const std::vector<Material>& materials,
                                ViscosityScope scope, double cap = 0.0) {
  for (std::size_t m = 0; m < materials.size(); ++m)
    std::visit(
        [&](const auto& law) {
          const double ceiling = std::max(cap, plastic_viscosity(materials[m].rheology));
          for_each_index(particles.size(), [&](std::size_t i) {
            if (particles.material[i] != m) return;
            if (scope == ViscosityScope::FluidOnly && particles.type[i] != ParticleType::Fluid)
              return;
            const double mu = effective_viscosity(
                law, {particles.shear_rate[i], particles.pressure[i], particles.shearing_time[i]});
            particles.viscosity[i] = cap > 0.0 ? std::min(mu, ceiling) : mu;
          });
        },
        materials[m].rheology);
}

/// The local harmonic-mean viscosity of thesis (4.10), mean_mu_i = N_i / sum_j 1/mu_j over the
/// N_i fluid neighbours j != i in `neighbors` (the kernel's influence domain): where coarse
/// aggregate gathers, its CA-system viscosity raises the mean (thesis Fig. 4.11). A fluid
/// particle without fluid neighbours keeps its own viscosity.
template <int D, class Neighbors>
double harmonic_mean_viscosity(const Particles<D>& particles, std::size_t i,
                               const Neighbors& neighbors) {
  double inverse_sum = 0.0;
  int count = 0;
  for (auto j : neighbors) {
    if (static_cast<std::size_t>(j) == i || particles.type[j] != ParticleType::Fluid ||
        !(particles.viscosity[j] > 0.0))
      continue;
    inverse_sum += 1.0 / particles.viscosity[j];
    ++count;
  }
  return count > 0 ? count / inverse_sum : particles.viscosity[i];
}

}  // namespace freshflow
