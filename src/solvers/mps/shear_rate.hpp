#pragma once
// The corrected velocity gradient (solvers/corrected_gradient.hpp) with the MPS kernel (3.3)
// and, for a neighbourhood too thin to invert, the plain MPS gradient's d/n0 (3.13).

#include <cstdint>
#include <vector>

#include "solvers/corrected_gradient.hpp"
#include "solvers/mps/mps_operators.hpp"

namespace freshflow {

template <int D>
Matrix<D> velocity_gradient(std::size_t i, const std::vector<Vec<D>>& x,
                            const std::vector<Vec<D>>& u, const MpsOperators<D>& ops,
                            typename MpsOperators<D>::Neighbors nbrs,
                            const std::vector<std::uint8_t>* excluded = nullptr) {
  const auto& kernel = ops.kernel();
  return corrected_velocity_gradient<D>(
      i, x, u, nbrs, [&](double r) { return kernel.weight(r); }, ops.gradient_coefficient(),
      excluded);
}

}  // namespace freshflow
