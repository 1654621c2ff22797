#pragma once
// What a run has made of its solver beyond the configuration and the initial geometry: the
// whole state that the next step reads, as a checkpoint stores it (docs/checkpoints.md).

#include <cstdint>
#include <vector>

#include "core/particles.hpp"

namespace freshflow {

template <int D>
struct SolverState {
  Particles<D> particles;  ///< in the solver's (cell-sorted) order
  double time = 0.0;
  long step = 0;
  /// I-MPS: the dummy walls' hydrostatic offsets, from the initial geometry (stored: walls move).
  std::vector<double> pressure_offset;
  std::int64_t pressure_reference = -1;  ///< I-MPS: the closed domain's Dirichlet particle
  /// WCSPH: each particle's density rho (kg/m3), the field its continuity equation advances;
  /// empty for I-MPS.
  std::vector<double> density;
};

}  // namespace freshflow
