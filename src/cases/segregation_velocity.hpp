#pragma once
// The segregation velocity of the coarse aggregate (thesis 4.5.2, Fig. 4.26): per cluster, the
// velocity of its centre minus the mean velocity of the mortar within two spacings of its
// surface, averaged over the clusters of each size class. A member's centre lies half a
// spacing inside the surface, so "within two spacings of the surface" is taken as within
// 2.5 l0 of a member's centre.

#include <vector>

#include "core/particles.hpp"

namespace freshflow {

/// Per size class (body_class[b] in 0..classes-1 for each body b), the mean over its clusters
/// of u_g - <u_mortar>; NaN components for a class with no cluster that has mortar around it.
template <int D>
std::vector<Vec<D>> segregation_velocity(const Particles<D>& particles,
                                         const std::vector<int>& body_class, int classes,
                                         double spacing);

}  // namespace freshflow
