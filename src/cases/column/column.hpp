#pragma once
// Geometry `column`: fluid at rest in an open box, the hydrostatic verification case.

#include <memory>

#include "analysis/probe.hpp"
#include "cases/container.hpp"
#include "solvers/case_particles.hpp"

namespace freshflow {

struct ColumnParams {
  double width = 0.1;   ///< m, inner width of the box (x)
  double height = 0.5;  ///< m, the fluid height H
  double depth = 0.1;   ///< m, inner depth (z in 3D; ignored in 2D)
};

/// The box is as wide (and deep) as the fluid; its walls rise `layers` spacings above it.
template <int D>
CaseParticles<D> build_column(const ColumnParams& p, double spacing, int layers);

/// Bottom pressure (mean over the lowest fluid row, averaged over the last 20 % of the run)
/// against rho g (H - l0/2), and the largest particle drift from the initial state.
template <int D>
std::unique_ptr<Probe<D>> make_column_probe(const ColumnParams& p, double density, double gravity);

}  // namespace freshflow
