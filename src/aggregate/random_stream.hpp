#pragma once
// A portable random stream for the aggregate generator: the same seed gives the same numbers on
// every platform and standard library.
//
// std::mt19937_64 is specified bit for bit by the C++ standard, but std::uniform_real_distribution
// and friends are not (libstdc++ and libc++ differ). So the numbers are made here from the raw
// 64-bit words:
//   uniform in [0, 1):  u = (w >> 11) 2^-53             (the 53 high bits, every double exact)
//   integer in [0, n):  w mod n with rejection of the biased low words
//   direction in 2D:    (cos t, sin t), t = 2 pi u
//   direction in 3D:    z = 2 u1 - 1, (sqrt(1 - z^2) cos t, sqrt(1 - z^2) sin t, z)  (Archimedes)
// The directions go through cos/sin/sqrt of the C library, correctly rounded on glibc.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "core/vec.hpp"

namespace freshflow::aggregate {

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// Uniform integer in [0, n), n > 0: w mod n, redrawing the words below 2^64 mod n, which
  /// would make the small residues more likely.
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
    for (;;) {
      const std::uint64_t w = engine_();
      if (w >= threshold) return w % n;
    }
  }

  /// A unit vector uniform on the circle (D = 2) or the sphere (D = 3).
  template <int D>
  Vec<D> direction() {
    const double t = 2.0 * std::numbers::pi * uniform();
    Vec<D> u;
    if constexpr (D == 2) {
      u << std::cos(t), std::sin(t);
    } else {
      const double z = 2.0 * uniform() - 1.0;
      const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
      u << s * std::cos(t), s * std::sin(t), z;
    }
    return u;
  }

  /// The indices 0..n-1 in a uniformly random order (Fisher-Yates with below()).
  std::vector<std::size_t> permutation(std::size_t n) {
    std::vector<std::size_t> order(n);
    for (std::size_t k = 0; k < n; ++k) order[k] = k;
    for (std::size_t k = n; k > 1; --k) std::swap(order[k - 1], order[below(k)]);
    return order;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace freshflow::aggregate
