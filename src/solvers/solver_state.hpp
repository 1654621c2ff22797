#pragma once
// What a run has made of its solver beyond the configuration and the initial geometry: the
// whole state that the next step reads, as a checkpoint stores it (docs/checkpoints.md). The
// part both methods have (particles, time, step) and each method's own part, separately.

#include <cstdint>
#include <variant>
#include <vector>

#include "core/particles.hpp"

namespace freshflow {

/// I-MPS's own state: what it made of the initial geometry and cannot make again from a
/// moved one.
struct ImpsOwnState {
  /// Each dummy wall particle's hydrostatic offset P_d - P_s from its pressure source, from
  /// the initial geometry (stored: walls move); 0 for the other particles.
  std::vector<double> pressure_offset;
  std::int64_t pressure_reference = -1;  ///< the closed domain's Dirichlet particle, or -1
};

/// WCSPH's own state: each particle's density rho (kg/m3), the field its continuity equation
/// (3.4) advances.
struct WcsphOwnState {
  std::vector<double> density;
};

template <int D>
struct SolverState {
  Particles<D> particles;  ///< in the solver's (cell-sorted) order
  double time = 0.0;
  long step = 0;
  std::variant<ImpsOwnState, WcsphOwnState> own;
};

}  // namespace freshflow
