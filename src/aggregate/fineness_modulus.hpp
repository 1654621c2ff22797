#pragma once
// The fineness modulus of a grading (JIS A 1102 / ISO sieves; thesis Section 4.4.1, 6.72 for its
// coarse aggregate):
//   FM = (1/100) sum_s P(s),   s in {80, 40, 20, 10, 5, 2.5, 1.2, 0.6, 0.3, 0.15} mm,
// P(s) the cumulative percentage by volume retained on sieve s: the volume of the grains of
// diameter d >= s over the whole. A grain of 5 mm or more is retained on every finer sieve, so
// the classes 5-10/10-15/15-20 mm at 28/36/36 % give (72 + 100 + 5 x 100) / 100 = 6.72.

#include <array>
#include <vector>

namespace freshflow::aggregate {

/// The standard sieve openings in m, coarse to fine.
inline constexpr std::array<double, 10> kSieveOpenings_m = {
    0.080, 0.040, 0.020, 0.010, 0.005, 0.0025, 0.0012, 0.0006, 0.0003, 0.00015};

/// One grain or lot: its diameter (m) and its volume (any unit, the same for all).
struct GradedVolume {
  double diameter_m;
  double volume;
};

/// FM of the grains (above); 0 for no volume at all.
double fineness_modulus(const std::vector<GradedVolume>& grains);

}  // namespace freshflow::aggregate
