#pragma once
// Implicit viscosity of I-MPS, thesis (3.8) with the Laplacian of (3.7) and the pair
// coefficients of (4.3)/(4.7) (harmonic mean of the pair's viscosities, arithmetic mean of their
// densities):
//
//   u**_i - dt C sum_j [2 mu_i mu_j/(mu_i + mu_j)] [2/(rho_i + rho_j)] re_L/r_ij^3 (u**_j - u**_i)
//       = u*_i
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

#include "core/neighbor_search.hpp"
#include "core/particles.hpp"
#include "linalg/stacked_solver.hpp"
#include "models/walls/wall_reaction.hpp"
#include "solvers/mps/mps_operators.hpp"
#include "solvers/mps/wall_ghosts.hpp"

namespace freshflow {

template <int D>
struct ViscosityProblem {
  const std::vector<Vec<D>>& position;   ///< r^n
  const std::vector<double>& viscosity;  ///< effective viscosity of each particle (Pa s)
  const std::vector<double>& density;    ///< rho of each particle
  const NeighborSearch<D>& neighbors;    ///< built at r^n
  double time_step;
  const std::vector<std::uint8_t>* decoupled = nullptr;  ///< walls outside the coupling
  const std::vector<double>* drag = nullptr;             ///< wall drag on the diagonal
  const std::vector<Vec<D>>* drag_rhs = nullptr;         ///< its normal part, given back
  /// The no-slip ghosts taken implicitly (wall_ghosts.hpp): a wall neighbour j enters as
  /// offset_j - gain_j sum_f c_sf u**_f, which makes the matrix nonsymmetric (BiCGSTAB).
  /// nullptr: the walls' velocities as given (lagged ghosts).
  const WallGhosts<D>* ghosts = nullptr;
};

template <int D>
class ImplicitViscosity {
 public:
  /// Replaces the fluid velocities in `velocity` (u* on entry) by u**; the previous u** is
  /// the initial guess. Returns the report of the component that took most iterations.
  linalg::SolveReport solve(const ViscosityProblem<D>& problem, const MpsOperators<D>& ops,
                            const linalg::SparseSolverParams& params, const Particles<D>& particles,
                            std::vector<Vec<D>>& velocity);

  std::size_t unknowns() const { return particle_of_.size(); }

  /// Viscous reactions of the walls with motion index m (particles.wall_motion == m) on the
  /// solved velocities: the force on fluid i from wall j is rho_i l0^d a_ij/dt (u_j - u_i).
  std::vector<WallReaction<D>> wall_reactions(const ViscosityProblem<D>& problem,
                                              const MpsOperators<D>& ops, double spacing,
                                              const Particles<D>& particles,
                                              const std::vector<Vec<D>>& velocity,
                                              const std::vector<Vec<D>>& centres) const;

 private:
  std::vector<int> unknown_of_;
  std::vector<std::size_t> particle_of_;
  linalg::SparseMatrix matrix_;
  linalg::ColumnBlock rhs_;       ///< one column per component
  linalg::ColumnBlock solution_;  ///< the stacked solve's unknowns
  linalg::SparseSolver amg_;      ///< the multigrid path, which may keep its hierarchy
};

}  // namespace freshflow
