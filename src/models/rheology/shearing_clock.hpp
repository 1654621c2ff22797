#pragma once
// The shearing time t - t_f of the VGM law (3.18), one clock per fluid particle
// (Particles::shearing_time): after each step, a particle in shear failure (gamma_dot >=
// gamma_dot_f) adds the step to its clock, any other particle's clock goes back to 0. Particles
// of laws without shearing-time dependence keep 0. Both methods call it once per step, with the
// shear rates their viscosity was evaluated at.

#include <cstddef>
#include <variant>
#include <vector>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "models/material.hpp"

namespace freshflow {

template <int D>
void advance_shearing_time(Particles<D>& particles, const std::vector<double>& shear_rate,
                           const std::vector<Material>& materials, double dt) {
  for (std::size_t m = 0; m < materials.size(); ++m) {
    const auto* vgm = std::get_if<Vgm>(&materials[m].rheology);
    if (!vgm) continue;
    for_each_index(particles.size(), [&](std::size_t i) {
      if (particles.material[i] != m || particles.type[i] != ParticleType::Fluid) return;
      auto& clock = particles.shearing_time[i];
      clock = vgm->fails(shear_rate[i]) ? clock + dt : 0.0;
    });
  }
}

}  // namespace freshflow
