#pragma once
// The typed case: what `freshflow run` builds from a case file (SPEC.md "Case-file keys").

#include <string>
#include <variant>
#include <vector>

#include "cases/column.hpp"
#include "cases/dam_break.hpp"
#include "cases/lflow.hpp"
#include "cases/pipe.hpp"
#include "cases/taylor_couette.hpp"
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

using GeometryParams =
    std::variant<ColumnParams, DamBreakParams, TaylorCouetteParams, PipeParams, LFlowParams>;

struct CaseConfig {
  RunParams run;
  Material material;
  WallSlip wall;  ///< `wall.*`: the slip law of the fixed walls
  ImpsParams mps;
  SphParams sph;
  linalg::SparseSolverParams viscosity_solver;
  linalg::SparseSolverParams pressure_solver;
  GeometryParams geometry;
  std::string geometry_kind;
};

/// Reads and validates the whole case; throws InputError naming the first bad key.
/// Unknown keys are rejected (reader.finish()).
CaseConfig read_case(CaseReader& reader);

}  // namespace freshflow::config
