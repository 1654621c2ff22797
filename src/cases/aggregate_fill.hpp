#pragma once
// A geometry's fluid filled with coarse aggregate (the DPMP model, docs/dpmp.md): the
// generator (aggregate/packing.hpp) marks which of the fluid's lattice points become the
// elementary particles of which cluster; they take the aggregate's phase (1) and a body id, and
// the rigid-body table is filled from them (solvers/rigid_clusters.hpp). The probe it returns
// reports the packing (ca_count, ca_volume_fraction_achieved, per class, ca_fineness_modulus),
// the segregation degree SD = phi_zone / phi_mean (4.21) of the geometry's zones over time
// (segregation_zones.hpp; by default the bottom, middle and top thirds of the fill's initial
// height, `sd_bottom`, `sd_middle`, `sd_top`, summary `segregation_degree_thirds`), and each
// size class's segregation velocity over time (segregation_velocity.hpp).

#include <memory>
#include <optional>
#include <vector>

#include "aggregate/aggregate_params.hpp"
#include "analysis/probe.hpp"
#include "cases/segregation_zones.hpp"
#include "solvers/case_particles.hpp"

namespace freshflow {

/// Fills every fluid particle of `built` with aggregate by `params`; members get the density
/// `aggregate_density` (kg/m3) times l0^d as mass. Returns the packing's probe, which measures
/// SD in `zones` (not given: the fill's thirds in height; an empty list: none). `body_classes`,
/// where given, receives each body's size class (index into params.size_classes_m).
template <int D>
std::unique_ptr<Probe<D>> fill_with_aggregate(
    CaseParticles<D>& built, const aggregate::AggregateParams& params, double aggregate_density,
    double spacing, std::optional<std::vector<ZoneSet<D>>> zones = std::nullopt,
    std::vector<int>* body_classes = nullptr);

}  // namespace freshflow
