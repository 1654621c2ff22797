// The fineness modulus from the sieves' cumulative retained percentages (fineness_modulus.hpp).

#include "aggregate/fineness_modulus.hpp"

namespace freshflow::aggregate {

double fineness_modulus(const std::vector<GradedVolume>& grains) {
  double total = 0.0;
  for (const auto& g : grains) total += g.volume;
  if (!(total > 0.0)) return 0.0;
  double sum_percent = 0.0;
  for (double sieve : kSieveOpenings_m) {
    double retained = 0.0;
    // 1e-12 m: a grain drawn at exactly a sieve's size (a class bound) stays on it.
    for (const auto& g : grains)
      if (g.diameter_m >= sieve - 1e-12) retained += g.volume;
    sum_percent += 100.0 * retained / total;
  }
  return sum_percent / 100.0;
}

}  // namespace freshflow::aggregate
