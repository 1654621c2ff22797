#pragma once
// What one time step reports beside the new state: solver effort and compression.

#include <chrono>
#include <limits>

namespace freshflow {

struct StepStats {
  int viscosity_iterations = 0;  ///< Krylov iterations, all components and Picard passes
  int picard_iterations = 0;
  int pressure_iterations = 0;
  double pressure_residual = 0.0;
  std::size_t pressure_unknowns = 0;
  std::size_t free_surface_particles = 0;
  /// n/n0 (I-MPS) or rho/rho0 (WCSPH) of the fluid particles not on the free surface, this step.
  double density_ratio_min = std::numeric_limits<double>::infinity();
  double density_ratio_max = -std::numeric_limits<double>::infinity();
  double max_speed = 0.0;
  /// The step taken (s): I-MPS's fixed one, WCSPH's adaptive one.
  double time_step = 0.0;
  /// Seconds spent per stage in this step.
  double neighbor_seconds = 0.0;
  double viscosity_seconds = 0.0;
  double pressure_seconds = 0.0;
  double other_seconds = 0.0;
};

/// Seconds of wall time since `start`, for the stages' time split.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace freshflow
