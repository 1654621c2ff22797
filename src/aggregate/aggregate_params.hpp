#pragma once
// The coarse-aggregate (CA) grading and shape of the thesis's two-phase model (Chapter 4,
// Section 4.4.1/4.4.3: CA of 5-20 mm in the classes 5-10/10-15/15-20 mm at 28/36/36 % by
// volume, fineness modulus 6.72, maximum packing fraction phi_m = 0.592), read from the case
// keys aggregate.* (docs/aggregate.md lists them with units, defaults and ranges).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "io/case_reader.hpp"

namespace freshflow::aggregate {

enum class Shape { Round, Random };

struct AggregateParams {
  /// [d_min, d_max] per size class in m, ascending and not overlapping (thesis grading).
  std::vector<std::array<double, 2>> size_classes_m = {
      {0.005, 0.010}, {0.010, 0.015}, {0.015, 0.020}};
  /// The classes' shares of the CA volume, summing to 1 (thesis Section 4.4.3).
  std::vector<double> class_fractions = {0.28, 0.36, 0.36};
  Shape shape = Shape::Round;
  double shape_roughness = 0.2;  ///< a of hull.hpp: r within R (1 -+ a); shape "random" only
  int shape_modes = 4;           ///< M of hull.hpp: degrees 2..M+1; shape "random" only
  double volume_fraction = 0.0;  ///< CA volume / fill volume (lattice points: members / points)
  double max_packing_fraction = 0.592;  ///< phi_m (thesis Section 4.4.1)
  double min_gap_m = 0.0;               ///< clearance between hulls
  std::uint64_t seed = 1;               ///< of the placement (pack_aggregate): `run.seed`
};

/// Reads aggregate.* and checks them (check_aggregate_params); `spacing` is run.spacing.
AggregateParams read_aggregate_params(io::CaseReader& reader, double spacing);

/// Throws InputError naming the key: no classes, classes unordered or overlapping or with
/// d_min >= d_max, class_fractions of another length than size_classes_m or not summing to 1
/// within 1e-6, a class starting under one spacing, volume_fraction >= max_packing_fraction.
void check_aggregate_params(const AggregateParams& params, double spacing);

/// The warnings for a valid grading: a class starting under two spacings (its smallest clusters
/// hold one or a few lattice points; the thesis runs 5-10 mm at 5 mm so).
std::vector<std::string> aggregate_warnings(const AggregateParams& params, double spacing);

}  // namespace freshflow::aggregate
