#pragma once
// Run control from the case file's `run` section and `gravity`.

#include <string>

#include "core/gravity.hpp"

namespace freshflow {

struct RunParams {
  std::string method = "imps";  ///< "imps" | "wcsph"
  int dimension = 2;
  double spacing = 0.01;         ///< l0 (m)
  double time_step = 1e-3;       ///< s; I-MPS: the fixed step; WCSPH: its upper bound
  double end_time = 1.0;         ///< s
  double output_interval = 0.1;  ///< s between particle snapshots
  double checkpoint_interval = 1.0;
  long seed = 1;
  /// `wall.guard`: keep every fluid centre in front of the wall surfaces (solvers/wall_guard.hpp)
  bool wall_guard = true;
  double gravity = kStandardGravity;  ///< m/s2, magnitude; it points along -y (2D) or -z (3D)
};

}  // namespace freshflow
