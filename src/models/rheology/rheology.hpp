#pragma once
// The rheology laws, chosen by name in the case file (`material.rheology`) and held as a
// variant: the solver visits it once per stage, outside the particle loop (STYLE.md point 2).

#include <type_traits>
#include <variant>

#include "models/rheology/newtonian.hpp"
#include "models/rheology/regularized_bingham.hpp"
#include "models/rheology/vgm.hpp"

namespace freshflow {

using Rheology = std::variant<Newtonian, RegularizedBingham, Vgm>;

/// What a law may depend on at a particle: its shear rate (3.16), its pressure (VGM's normal
/// stress) and how long it has been in shear failure (VGM's t - t_f).
struct RheologyPoint {
  double shear_rate = 0.0;     ///< 1/s
  double pressure = 0.0;       ///< Pa
  double shearing_time = 0.0;  ///< s
};

/// The effective viscosity mu = tau / gamma_dot of any law at a particle.
template <class Law>
double effective_viscosity(const Law& law, const RheologyPoint& at) {
  if constexpr (std::is_same_v<Law, Vgm>)
    return law.viscosity(at.shear_rate, at.pressure, at.shearing_time);
  else
    return law.viscosity(at.shear_rate);
}

inline double effective_viscosity(const Rheology& law, const RheologyPoint& at) {
  return std::visit([&](const auto& l) { return effective_viscosity(l, at); }, law);
}

/// The plastic (high-shear) viscosity of a law: what bounds the viscous time scale. VGM's
/// mu0 / cos(theta) tends to mu0 as the contact angle decays.
inline double plastic_viscosity(const Rheology& law) {
  return std::visit(
      [](const auto& l) {
        using Law = std::decay_t<decltype(l)>;
        if constexpr (std::is_same_v<Law, Newtonian>)
          return l.p.viscosity;
        else if constexpr (std::is_same_v<Law, Vgm>)
          return l.p.mu0;
        else
          return l.p.plastic_viscosity;
      },
      law);
}

/// The stress below which a material at rest stays at rest, unloaded: Bingham's tau_b, VGM's
/// tau_f at zero normal stress (C_w1), none for a Newtonian fluid. Scales the L-flow's stop
/// threshold (SPEC.md "summary.json").
inline double unloaded_yield_stress(const Rheology& law) {
  return std::visit(
      [](const auto& l) {
        using Law = std::decay_t<decltype(l)>;
        if constexpr (std::is_same_v<Law, Newtonian>)
          return 0.0;
        else if constexpr (std::is_same_v<Law, Vgm>)
          return l.p.c_w1;
        else
          return l.p.yield_stress;
      },
      law);
}

}  // namespace freshflow
