#pragma once
// Implicit viscosity of I-MPS, thesis (3.8) with the Laplacian of (3.7) and the pair
// coefficients of (4.3)/(4.5)/(4.7) (harmonic mean of the pair's viscosities, over the
// particle's own density: viscous_pair.hpp):
//
//   u**_i - dt C sum_j [2 mu_i mu_j/(mu_i + mu_j)] / rho_i re_L/r_ij^3 (u**_j - u**_i) = u*_i
//
// each row times rho_i / rho_ref, which keeps the matrix symmetric where densities differ.
//
// with C the lattice-normalised Laplacian coefficient (mps_operators.hpp). Unknowns are the
// fluid particles' velocities; wall and dummy particles carry their prescribed (no-slip) wall
// velocity and go to the right side; a fluid-wall pair takes the fluid particle's viscosity.
// The matrix is the same for every component, so one matrix is assembled and the d components
// are solved side by side; it is symmetric positive definite with the walls' velocities given
// (lagged ghosts), nonsymmetric with implicit ghosts (`mps.no_slip_ghosts`).
// Missing neighbours at a free surface drop out of the sum (a zero normal gradient).
// A slipping wall drops out too and acts through the wall drag of wall_friction.hpp: a term
// drag_i u**_i on the left, its normal part drag_rhs_i on the right.

#include <vector>

#include "linalg/stacked_solver.hpp"
#include "solvers/mps/viscous_operator.hpp"
#include "solvers/viscous_rows.hpp"

namespace freshflow {

template <int D>
class ImplicitViscosity final : public ViscousOperator<D> {
 public:
  /// The report is the component's that took most iterations.
  linalg::SolveReport solve(const ViscosityProblem<D>& problem, const MpsOperators<D>& ops,
                            const linalg::SparseSolverParams& params, const Particles<D>& particles,
                            std::vector<Vec<D>>& velocity) override;

  /// The force on fluid i from wall j is rho_i l0^d a_ij/dt (u_j - u_i).
  std::vector<WallReaction<D>> wall_reactions(const ViscosityProblem<D>& problem,
                                              const MpsOperators<D>& ops, double spacing,
                                              const Particles<D>& particles,
                                              const std::vector<Vec<D>>& velocity,
                                              const std::vector<Vec<D>>& centres) const override;

  void forget_kept_setups() override { solver_.forget_kept_setups(); }

 private:
  UnknownNumbering unknowns_;
  linalg::SparseMatrix matrix_;
  linalg::ColumnBlock rhs_;       ///< one column per component
  linalg::ColumnBlock solution_;  ///< the stacked solve's unknowns
  linalg::SparseSolver solver_;   ///< keeps a multigrid hierarchy or a two-level setup
};

}  // namespace freshflow
