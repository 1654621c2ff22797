#pragma once
// Where the coarse aggregate goes in the pumped pipe (thesis Section 5.4.3, Figs. 5.15-5.16):
// the CA volume fraction of the column's inner and outer halves of equal cross-section (inner:
// |x| < R/2 in 2D, r < R/sqrt(2) in 3D) and of its upper and lower halves (above and below the
// column's mid-height at that time), the mean distance of the clusters' centres from the axis
// per size class, and the CA-depleted wall layer: the distance from the wall within which the
// CA fraction, in one-spacing bins of the distance from the wall, stays below half the column's
// mean. A fraction is counted on the lattice: members over fluid particles of the region.
//
// timeseries.csv: ca_fraction_inner, ca_fraction_outer, ca_fraction_upper, ca_fraction_lower,
// ca_mean_radius_class<k>_m (k from 1), wall_layer_thickness_m; summary.json:
// wall_layer_thickness_m, its mean over the run's last second (null before it).

#include <memory>
#include <vector>

#include "analysis/probe.hpp"

namespace freshflow {

/// `radius`: the simulated bulk's radius (half-width in 2D); `body_class`: each body's size class
/// (index into aggregate.size_classes_m); `classes`: how many there are.
template <int D>
std::unique_ptr<Probe<D>> make_pipe_migration_probe(double radius, std::vector<int> body_class,
                                                    int classes, double spacing);

}  // namespace freshflow
