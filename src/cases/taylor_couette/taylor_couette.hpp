#pragma once
// Geometry `taylor_couette` (thesis Table 4.1): fluid between two coaxial cylinders, 2D in the
// horizontal plane (no gravity in the plane) or 3D, the cylinders' axis along z. Particles sit
// on rings: fluid rings at R1 + (k + 1/2) l0, wall rings at R1 - (k + 1/2) l0 and
// R2 + (k + 1/2) l0, each ring with round(2 pi r / l0) particles; in 3D the rings are stacked at
// z = (m + 1/2) l0 over `taylor_couette.height`, between fixed lids (wall layers below 0 and
// above the height, across the whole annulus and the cylinder walls). The lids are fixed walls,
// so they slip by the case's `wall.slip` law: "free" makes them planes of symmetry and the
// flow the infinite cylinders' of (4.2); no-slip lids add end effects the theory does not have.

#include <memory>

#include "analysis/couette_theory.hpp"
#include "analysis/probe.hpp"
#include "models/rheology/rheology.hpp"
#include "solvers/case_particles.hpp"

namespace freshflow {

struct TaylorCouetteParams {
  double inner_radius = 0.05;  ///< m
  double outer_radius = 0.15;  ///< m
  double inner_omega = 1.0;    ///< rad/s, counter-clockwise
  double outer_omega = 0.0;    ///< rad/s
  double height = 0.1;         ///< m, 3D only: the fluid's height between the lids
};

/// Motion 0 turns the inner cylinder, motion 1 the outer; the reference pressure is fixed at the
/// outer wall's first layer on the +x axis.
template <int D>
CaseParticles<D> build_taylor_couette(const TaylorCouetteParams& p, double spacing, int layers);

/// What the probe needs to measure the fluid's shear stress: the rheology law (the effective
/// viscosity at the measured shear rate) and the radius of the gradient stencil in spacings
/// (the MPS number-density radius, whichever method runs).
struct TaylorCouetteStress {
  Rheology rheology;
  double number_density_radius = 2.1;
};

/// Profile (binned one spacing wide), its relative L2 error, the driving torque per length on
/// the inner cylinder from the fluid's shear stress, T = -2 pi r^2 tau_rtheta averaged over the
/// gap's interior and the last 20 % of the run (docs/taylor_couette.md) and, with a yield
/// stress, the yield radius: each against CouetteTheory.
template <int D>
std::unique_ptr<Probe<D>> make_taylor_couette_probe(const TaylorCouetteParams& p,
                                                    const CouetteCell& cell,
                                                    const TaylorCouetteStress& stress);

}  // namespace freshflow
