#pragma once
// The typed case: what `freshflow run` builds from a case file (its parts read themselves:
// docs/extending.md).

#include <memory>
#include <string>
#include <vector>

#include "cases/geometry.hpp"
#include "config/aggregate_phase.hpp"
#include "core/run_params.hpp"
#include "io/case_reader.hpp"
#include "linalg/sparse_solver.hpp"
#include "models/material.hpp"
#include "models/walls/wall_slip.hpp"
#include "solvers/mps/imps_params.hpp"
#include "solvers/sph/sph_params.hpp"

namespace freshflow::config {

using io::CaseReader;
using io::Limits;

struct CaseConfig {
  RunParams run;
  Material material;  ///< `material.*`: the fluid, or the mortar of a concrete of two phases
  std::optional<AggregatePhase> aggregate;  ///< `aggregate.*`: the coarse aggregate (DPMP)
  WallSlip wall;                            ///< `wall.*`: the slip law of the fixed walls
  ImpsParams mps;
  SphParams sph;
  linalg::SparseSolverParams viscosity_solver;
  linalg::SparseSolverParams pressure_solver;
  std::shared_ptr<const Geometry> geometry;  ///< the `geometry.kind` read (cases/registry.hpp)
  std::string geometry_kind;
  /// Keys of a law or geometry other than the chosen one, ignored: logged and listed in
  /// summary.json `warnings`.
  std::vector<std::string> warnings;
  /// Choices the program made from the case (a setting left to "auto"): logged.
  std::vector<std::string> notes;

  /// The phases by index (Particles::material): the material, then the aggregate if any.
  std::vector<Material> materials() const {
    std::vector<Material> out{material};
    if (aggregate) out.push_back(aggregate->material);
    return out;
  }
};

/// Reads and validates the whole case; throws InputError naming the first bad key.
/// Unknown keys are rejected (reader.finish()); another law's or geometry's are warned of.
CaseConfig read_case(CaseReader& reader);

/// What the geometry reads and builds against: the run, the material, the wall's slip law, the
/// stress probes' stencil radius and the wall layers the method needs (I-MPS enough to cover
/// its largest radius, thesis 3.3; WCSPH one layer of repulsive particles).
CaseContext context(const CaseConfig& config);

}  // namespace freshflow::config
