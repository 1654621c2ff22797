#pragma once
// The coarse aggregate as the second phase of the DPMP model (thesis 4.3): its density and the
// Bingham constants of the CA particle system, the law of the CA-CA interactions (4.5)-(4.6).
// `aggregate.*` keys:
//   density                 kg/m3, the aggregate's (Table 4.4: 2730)
//   plastic_viscosity, yield_stress   the CA system's constants given directly (Pa s, Pa), or,
//                           without them, computed from the mortar's by (4.11)-(4.15) with
//   max_packing_fraction    phi_m of the aggregate (thesis 4.4.1: 0.592)
//   intrinsic_viscosity     mu_* (thesis 4.4.1: 4.2)
//   intrinsic_yield_stress  tau_* (thesis 4.4.1: 3.2)
//   system_volume_fraction  phi' instead of (4.15)'s phi_m / (1 + alpha)^3 (the thesis rounds it
//                           to 0.424, which gives Table 4.3's 1826.2 / 31.5 Pa)
// The CA system's law is the mortar's law with these constants (Newtonian: its viscosity;
// regularized Bingham: the same regularization); VGM mortar has no CA-system form.

#include <optional>
#include <string>
#include <vector>

#include "aggregate/aggregate_params.hpp"
#include "core/run_params.hpp"
#include "io/case_reader.hpp"
#include "models/material.hpp"

namespace freshflow::config {

struct AggregatePhase {
  Material material;        ///< phase 1: the aggregate's density and the CA system's law
  std::string description;  ///< for the log: the constants and where they came from
  /// The generator's grading, shapes and target (docs/aggregate.md), when the case gives
  /// `aggregate.volume_fraction`: a geometry that places aggregate fills its fluid with it,
  /// seeded by `run.seed`.
  std::optional<aggregate::AggregateParams> fill;
  std::vector<std::string> warnings;  ///< a grading valid but coarse for the lattice
};

/// Reads `aggregate.*` when the case has an `[aggregate]` table (else nothing); throws
/// InputError naming the key.
std::optional<AggregatePhase> read_aggregate_phase(io::CaseReader& reader, const Material& mortar,
                                                   const RunParams& run);

}  // namespace freshflow::config
