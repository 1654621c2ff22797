#pragma once
// Implicit viscosity in the projected pair form (`mps.viscous_stress = "projected"`): each pair
// acts along its own direction e_ij = (r_j - r_i)/|r_j - r_i|,
//
//   u**_i - dt C_V sum_j m_ij w_V(r_ij) e_ij e_ij^T (u**_j - u**_i) = u*_i
//
// with m_ij the pair's viscosity over i's density (viscous_pair.hpp; rows scaled as there), w_V the
// projected weight (mps_kernel.hpp) on the viscous radius re_L, C_V its lattice coefficient
// (mps_operators.hpp). With isotropic fourth moments of the kernel the sum is, in the continuum
// limit, (1/rho) [div(2 mu D) + mu grad(div u) + grad mu (div u)]: for a divergence-free u the
// divergence of the viscous stress 2 mu D also where mu varies, which the Laplacian form (3.8),
// div(mu grad u), is not (it omits (grad u)^T grad mu; docs/taylor_couette.md). A rigid
// rotation of a pair, u_j - u_i perpendicular to e_ij, carries no stress, pair by pair. The
// components are coupled: one SPD system of d N unknowns (particle k's in rows d k .. d k + d - 1).
// Walls as in implicit_viscosity.hpp: no-slip walls at their given (lagged ghost) velocity on
// the right side, or their ghosts taken implicitly (a nonsymmetric matrix), slipping walls
// through the drag.

#include <vector>

#include "solvers/mps/viscous_operator.hpp"
#include "solvers/viscous_rows.hpp"

namespace freshflow {

/// The projected viscous term at particle i on a given velocity field, the acceleration
/// C_V sum_j m_ij w_V e_ij e_ij^T (u_j - u_i): what the implicit solve below applies to u**
/// (problem.drag and problem.ghosts not included: walls at the velocity given here).
template <int D>
Vec<D> projected_viscous_acceleration(const ViscosityProblem<D>& problem,
                                      const MpsOperators<D>& ops, const Particles<D>& particles,
                                      std::size_t i, const std::vector<Vec<D>>& velocity);

template <int D>
class ProjectedViscosity final : public ViscousOperator<D> {
 public:
  /// Replaces the fluid velocities in `velocity` (u* on entry) by u**; the previous u** is
  /// the initial guess.
  linalg::SolveReport solve(const ViscosityProblem<D>& problem, const MpsOperators<D>& ops,
                            const linalg::SparseSolverParams& params, const Particles<D>& particles,
                            std::vector<Vec<D>>& velocity) override;

  /// Viscous reactions of the walls with motion index m on the solved velocities: the force on
  /// fluid i from wall j is rho_i l0^d C_V m_ij w_V e_ij e_ij^T (u_j - u_i).
  std::vector<WallReaction<D>> wall_reactions(const ViscosityProblem<D>& problem,
                                              const MpsOperators<D>& ops, double spacing,
                                              const Particles<D>& particles,
                                              const std::vector<Vec<D>>& velocity,
                                              const std::vector<Vec<D>>& centres) const override;

  void forget_kept_setups() override { solver_.forget_kept_setups(); }

 private:
  UnknownNumbering unknowns_;
  linalg::SparseMatrix matrix_;
  linalg::Vector rhs_;
  linalg::Vector solution_;
  linalg::SparseSolver solver_;
};

}  // namespace freshflow
