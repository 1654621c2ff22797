#pragma once
// Geometry `settling`: one coarse aggregate released at rest in a box of mortar at rest, the
// check of the two-phase model's drag and buoyancy (docs/dpmp.md, "Settling"). The box's
// inside is [0, box_width] (x [0, box_width] in 3D) x [0, box_height], filled with mortar to
// its top (an open, free surface); in 3D `settling.container = "tube"` makes it the vertical
// circular tube of diameter box_width on the same axis, closed by the floor. The aggregate's
// centre is on that axis, midway between the side walls, at `release_height` above the floor. Its
// elementary particles are the lattice's fluid particles within the aggregate's shape, given the
// aggregate's phase and one rigid body (solvers/rigid_clusters.hpp).

#include <memory>

#include "analysis/probe.hpp"
#include "solvers/case_particles.hpp"

namespace freshflow {

struct SettlingParams {
  double aggregate_diameter = 0.02;  ///< m, `settling.aggregate_diameter`
  double box_width = 0.1;            ///< m, whole spacings (a square section in 3D)
  double box_height = 0.1;           ///< m, whole spacings: the mortar's height
  double release_height = 0.06;      ///< m, the centre's height above the floor
  bool tube = false;                 ///< 3D: a circular tube of diameter box_width, not a box
  /// `settling.aggregate_shape = "random"`: the generator's star-shaped hull
  /// (aggregate/hull.hpp) of equal-volume diameter aggregate_diameter, drawn from `seed`
  /// (`run.seed`) with `settling.shape_roughness` and `settling.shape_modes`; else the disc /
  /// sphere.
  bool random_shape = false;
  double shape_roughness = 0.2;
  int shape_modes = 4;
  long seed = 1;
};

/// What the probe's theory needs of the two phases.
struct SettlingPhases {
  double mortar_density = 0.0;            ///< kg/m3
  double mortar_plastic_viscosity = 0.0;  ///< Pa s: the Newtonian prediction's viscosity
  double mortar_yield_stress = 0.0;       ///< Pa
  double aggregate_density = 0.0;         ///< kg/m3
  double gravity = 0.0;                   ///< m/s2
};

/// The box, its mortar, and the aggregate as body 0 of phase 1 with member mass
/// aggregate_density l0^d. Throws InputError when no lattice point falls in the aggregate.
template <int D>
CaseParticles<D> build_settling(const SettlingParams& p, double aggregate_density, double spacing,
                                int layers);

/// The radius of the container's wall correction: half the box's width, or the radius of the
/// circle with the tube's lattice cross-section area (cases/cross_section.hpp).
double settling_wall_radius(const SettlingParams& p, double spacing);

/// The aggregate's path: centre height and settling speed over time; the settling speed over
/// the last half of the path before it comes within one diameter of the floor (or of the run),
/// with the wall-corrected Stokes theory (mixture/bounded_settling.hpp) beside it.
template <int D>
std::unique_ptr<Probe<D>> make_settling_probe(const SettlingParams& p, const SettlingPhases& m);

}  // namespace freshflow
