#include "config/aggregate_phase.hpp"

#include <fmt/format.h>

#include "core/errors.hpp"
#include "mixture/ca_system.hpp"

namespace freshflow::config {

using io::Limits;

std::optional<AggregatePhase> read_aggregate_phase(io::CaseReader& r, const Material& mortar,
                                                   const RunParams& run) {
  if (!r.has("aggregate")) return std::nullopt;
  AggregatePhase out;
  out.material.density = r.real("aggregate.density", Limits::positive(), "kg/m3");
  if (std::holds_alternative<Vgm>(mortar.rheology))
    throw InputError("aggregate",
                     "the CA particle system's constants (4.11)-(4.15) are Bingham constants: the "
                     "mortar must be \"newtonian\" or \"bingham\", not \"vgm\"");
  const auto given_mu = r.optional_real("aggregate.plastic_viscosity", Limits::positive(), "Pa s");
  const auto given_tau = r.optional_real("aggregate.yield_stress", Limits::non_negative(), "Pa");
  const double mortar_mu = plastic_viscosity(mortar.rheology);
  const double mortar_tau = unloaded_yield_stress(mortar.rheology);
  double mu = 0.0, tau = 0.0;
  if (given_mu) {
    mu = *given_mu;
    tau = given_tau.value_or(0.0);
    out.description =
        fmt::format("given: plastic viscosity {:.6g} Pa s, yield stress {:.6g} Pa", mu, tau);
  } else {
    if (given_tau)
      throw InputError("aggregate.yield_stress",
                       "given without aggregate.plastic_viscosity: give both, or neither to "
                       "compute them from the mortar's by (4.11)-(4.15)");
    mixture::CaSystem system;
    system.p.max_packing =
        r.real("aggregate.max_packing_fraction", Limits::above_up_to(0.0, 1.0), "");
    if (!mixture::CaSystem::in_fitted_range(system.p.max_packing))
      throw InputError("aggregate.max_packing_fraction",
                       fmt::format("{:g} is outside (0.52, 0.74), the range in which (4.13) was "
                                   "fitted",
                                   system.p.max_packing));
    system.p.intrinsic_viscosity = r.real("aggregate.intrinsic_viscosity",
                                          system.p.intrinsic_viscosity, Limits::positive(), "");
    system.p.intrinsic_yield_stress =
        r.real("aggregate.intrinsic_yield_stress", system.p.intrinsic_yield_stress,
               Limits::positive(), "");
    system.p.phi_prime_override = r.real("aggregate.system_volume_fraction", 0.0,
                                         Limits::between(0.0, system.p.max_packing), "");
    if (system.p.phi_prime_override >= system.p.max_packing)
      throw InputError("aggregate.system_volume_fraction",
                       "must be below aggregate.max_packing_fraction");
    mu = system.plastic_viscosity(mortar_mu);
    tau = system.yield_stress(mortar_tau);
    out.description = fmt::format(
        "from the mortar's by (4.11)-(4.15): plastic viscosity {:.6g} Pa s, yield stress {:.6g} "
        "Pa (phi_m {:g}, mu* {:g}, tau* {:g}, phi' {:.4g})",
        mu, tau, system.p.max_packing, system.p.intrinsic_viscosity,
        system.p.intrinsic_yield_stress, system.phi_prime());
  }
  if (const auto* bingham = std::get_if<RegularizedBingham>(&mortar.rheology)) {
    RegularizedBingham law = *bingham;
    law.p.plastic_viscosity = mu;
    law.p.yield_stress = tau;
    out.material.rheology = law;
  } else {
    out.material.rheology = Newtonian{{mu}};
  }
  if (r.has("aggregate.volume_fraction")) {
    out.fill = aggregate::read_aggregate_params(r, run.spacing);
    out.fill->seed = static_cast<std::uint64_t>(run.seed);
    out.warnings = aggregate::aggregate_warnings(*out.fill, run.spacing);
  }
  out.description =
      fmt::format("aggregate: density {:g} kg/m3; CA system ({}) {}", out.material.density,
                  rheology_name(out.material.rheology), out.description);
  return out;
}

}  // namespace freshflow::config
