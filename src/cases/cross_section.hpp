#pragma once
// The lattice points of a vertical tube's cross-section (the pipe, the settling tube): points at
// (i + 1/2 - n/2) l0 per horizontal axis about the tube's axis, n = round(2 R / l0) cells
// across, so the lattice is symmetric about the axis and a 2D channel holds n whole cells.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/vec.hpp"

namespace freshflow {

/// Distance of a point from the vertical axis through the origin (2D: |x|).
template <int D>
double axis_distance(const Vec<D>& x) {
  double s = 0.0;
  for (int a = 0; a + 1 < D; ++a) s += x[a] * x[a];
  return std::sqrt(s);
}

/// Calls f(offset) for every cross-section lattice point within `reach` of the axis of a tube
/// of radius `radius` (the last component of the offset is 0).
template <int D, class F>
void for_each_cross_point(double radius, double reach, double spacing, F&& f) {
  const int n = std::max(1, static_cast<int>(std::lround(2.0 * radius / spacing)));
  const int extra = static_cast<int>(std::ceil((reach - radius) / spacing)) + 1;
  Vec<D> x = Vec<D>::Zero();
  std::array<int, 2> k{-extra, -extra};
  const int hi = n + extra;
  while (true) {
    for (int a = 0; a + 1 < D; ++a) x[a] = (k[a] + 0.5 - 0.5 * n) * spacing;
    if (axis_distance<D>(x) < reach) f(x);
    int a = 0;
    while (a + 1 < D && ++k[a] >= hi) k[a] = -extra, ++a;
    if (a + 1 == D) break;
  }
}

/// 3D: the radius of the circle with the area of the lattice cells inside `radius`, the tube a
/// lattice holds (49.76 mm for 100 mm at 12 spacings across).
inline double lattice_tube_radius(double radius, double spacing) {
  long inside = 0;
  for_each_cross_point<3>(radius, radius, spacing, [&](const Vec<3>&) { ++inside; });
  return std::sqrt(static_cast<double>(inside) / std::numbers::pi) * spacing;
}

}  // namespace freshflow
