#pragma once
// The rheology laws, chosen by name in the case file (`material.rheology`) and held as a
// variant: the solver visits it once per stage, outside the particle loop. Every law carries
// its own facts (models/rheology/<law>.hpp): name, parameter schema, viscosity at a state,
// plastic viscosity, unloaded yield stress and regularization; the functions below only ask
// the chosen law, so a new law is one alternative added to `Rheology` (docs/extending.md).

#include <variant>

#include "models/rheology/newtonian.hpp"
#include "models/rheology/regularized_bingham.hpp"
#include "models/rheology/rheology_point.hpp"
#include "models/rheology/vgm.hpp"

namespace freshflow {

using Rheology = std::variant<Newtonian, RegularizedBingham, Vgm>;

/// The effective viscosity mu = tau / gamma_dot of any law at a particle.
template <class Law>
double effective_viscosity(const Law& law, const RheologyPoint& at) {
  return law.viscosity(at);
}

inline double effective_viscosity(const Rheology& law, const RheologyPoint& at) {
  return std::visit([&](const auto& l) { return l.viscosity(at); }, law);
}

/// The plastic (high-shear) viscosity of a law: what bounds the viscous time scale.
inline double plastic_viscosity(const Rheology& law) {
  return std::visit([](const auto& l) { return l.plastic_viscosity(); }, law);
}

/// The viscosity of a law at rest (zero shear rate, unloaded, no shearing time): the stiffest a
/// viscosity solve meets. Newtonian mu; Bingham's plateau mu_b + tau_b beta of (3.17); VGM's
/// pre-yield branch C_w1 / gamma_dot_f of (3.18) at zero normal stress.
inline double rest_viscosity(const Rheology& law) {
  return effective_viscosity(law, RheologyPoint{});
}

/// The stress below which a material at rest stays at rest, unloaded: Bingham's tau_b, VGM's
/// tau_f at zero normal stress (C_w1), none for a Newtonian fluid. Scales the L-flow's stop
/// threshold and sets the theories' yield stress.
inline double unloaded_yield_stress(const Rheology& law) {
  return std::visit([](const auto& l) { return l.unloaded_yield_stress(); }, law);
}

/// beta of (3.17) where the law regularizes its threshold that way, else 0.
inline double regularization(const Rheology& law) {
  return std::visit([](const auto& l) { return l.regularization(); }, law);
}

/// The law's name in the case file (`material.rheology`).
inline const char* rheology_name(const Rheology& law) {
  return std::visit([](const auto& l) { return std::decay_t<decltype(l)>::name; }, law);
}

}  // namespace freshflow
