#pragma once
// Sums of a kernel over the regular lattice the particles start on: the normalisations that
// make the particle operators exact inside a full neighbourhood (docs/operators.md).

#include <cmath>

#include "core/vec.hpp"
#include "models/kernels/mps_kernel.hpp"

namespace freshflow {

/// Calls f(offset) for every lattice offset k*spacing, k != 0, with |offset| < radius.
template <int D, class F>
void for_each_lattice_offset(double spacing, double radius, F&& f) {
  const int reach = static_cast<int>(std::ceil(radius / spacing));
  IVec<D> k = IVec<D>::Constant(-reach);
  while (true) {
    const Vec<D> offset = k.template cast<double>() * spacing;
    if (!k.isZero() && offset.norm() < radius) f(offset);
    int a = 0;
    while (a < D && ++k[a] > reach) k[a++] = -reach;
    if (a == D) break;
  }
}

/// n0 = sum_lattice w(r), thesis (3.5): the number density of a full neighbourhood.
template <int D>
double lattice_number_density(double spacing, const MpsKernel& kernel) {
  double n0 = 0.0;
  for_each_lattice_offset<D>(spacing, kernel.re,
                             [&](const Vec<D>& r) { n0 += kernel.weight(r.norm()); });
  return n0;
}

}  // namespace freshflow
