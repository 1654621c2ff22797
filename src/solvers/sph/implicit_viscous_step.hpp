#pragma once
// The WCSPH viscous term (3.6) taken implicitly (`sph.viscous_integration = "implicit"`;
// docs/wcsph.md, "Implicit viscosity"). With k_ij <= 0 the term's coefficient
// (sph::viscous_coefficient, a_i = sum_j k_ij u_ij), the new fluid velocities solve
//
//   u_i - dt sum_j k_ij (u_i - u_j) = u*_i,     u* = u^n + dt (every other acceleration),
//
// over fluid j (unknowns) and no-slip wall j (their own velocity, the fluid's viscosity, rho0,
// as in the explicit term); slipping walls stay out (the slip law's traction acts on them).
// Multiplied by m_i the matrix A_ii = m_i (1 - dt sum_j k_ij), A_ij = dt m_i k_ij is symmetric
// (m_i k_ij = m_i m_j s_ij with s_ij symmetric) and positive definite: Jacobi-preconditioned
// conjugate gradients, the components solved side by side (linalg/stacked_solver.hpp). The
// viscosities are lagged (from u^n, stage 4), so the step is backward Euler for the viscous
// term with its coefficients frozen, stable at any step: the variable step then needs no
// viscous limit, which on the regularized Bingham plateau (mu_b + tau_b beta, 10^4-10^5 Pa s)
// makes the explicit step 20-100 times shorter than the CFL step of (3.26)-(3.28).

#include <cstdint>
#include <vector>

#include "core/neighbor_search.hpp"
#include "core/particles.hpp"
#include "linalg/stacked_solver.hpp"
#include "solvers/sph/cubic_spline.hpp"
#include "solvers/viscous_rows.hpp"

namespace freshflow {

/// Per particle: mass m, density rho (fluid: the current one; walls: rho0), viscosity mu, and
/// whether it is a slipping wall particle (left out).
struct SphViscousInputs {
  const std::vector<double>& mass;
  const std::vector<double>& density;
  const std::vector<double>& viscosity;
  const std::vector<std::uint8_t>& slipping;  ///< empty: no slipping walls
  bool every_wall_layer = false;  ///< extrapolated walls: every layer, else the first only
};

template <int D>
class SphImplicitViscosity {
 public:
  /// Replaces the fluid particles' `velocity` (u* on entry) by the solution above; a wall
  /// particle's neighbours see its `wall_velocity` (its own, or its no-slip ghost's).
  linalg::SolveReport solve(const Particles<D>& particles, const NeighborSearch<D>& neighbors,
                            const CubicSpline<D>& kernel, const SphViscousInputs& inputs, double dt,
                            const linalg::SparseSolverParams& params,
                            const std::vector<Vec<D>>& wall_velocity,
                            std::vector<Vec<D>>& velocity);
  /// Drops the solver's kept multigrid hierarchy or two-level coarse space (a checkpoint).
  void forget_kept_setups() { solver_.forget_kept_setups(); }

 private:
  UnknownNumbering unknowns_;
  linalg::SparseMatrix matrix_;
  linalg::ColumnBlock rhs_, solution_;
  linalg::SparseSolver solver_;  ///< keeps a two-level setup between steps
};

}  // namespace freshflow
