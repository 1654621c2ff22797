#pragma once
// The implicit viscous step's interface: what a viscous operator is given (ViscosityProblem) and
// what it does, solve (I - dt L_mu) u** = u* for the fluid's u** and report the walls'
// reactions. Two forms (`mps.viscous_stress`): the Laplacian form of (3.8)
// (implicit_viscosity.hpp) and the projected pair form (projected_viscosity.hpp); the
// explicit "symmetric" correction rides on the first.

#include <cstdint>
#include <memory>
#include <vector>

#include "core/neighbor_search.hpp"
#include "core/particles.hpp"
#include "linalg/sparse_solver.hpp"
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

/// The columns the viscous row of fluid particle i can couple to, counted generously: itself,
/// each neighbour, and each member of an implicit ghost neighbour's mirror stencil. With the
/// unknowns' numbering `unknown_of`, it bounds a row for linalg::assemble_rows (a row of the
/// projected form has D entries for each).
template <int D>
std::size_t viscous_couplings(const ViscosityProblem<D>& problem,
                              const std::vector<int>& unknown_of, std::size_t i) {
  const WallGhosts<D>* ghosts = problem.ghosts;
  std::size_t count = 1;
  for (auto j : problem.neighbors.neighbors(i)) {
    ++count;
    if (ghosts && unknown_of[j] < 0 && ghosts->gain[j] != 0.0)
      count += ghosts->stencil[static_cast<std::size_t>(ghosts->source[j])].size();
  }
  return count;
}

template <int D>
class ViscousOperator {
 public:
  virtual ~ViscousOperator() = default;

  /// Replaces the fluid velocities in `velocity` (u* on entry) by u**; the previous u** is
  /// the initial guess. Reports the solve (the slowest component's where they are solved apart).
  virtual linalg::SolveReport solve(const ViscosityProblem<D>& problem, const MpsOperators<D>& ops,
                                    const linalg::SparseSolverParams& params,
                                    const Particles<D>& particles,
                                    std::vector<Vec<D>>& velocity) = 0;

  /// Viscous reactions of the walls with motion index m (particles.wall_motion == m) on the
  /// solved velocities, torques about centres[m].
  virtual std::vector<WallReaction<D>> wall_reactions(const ViscosityProblem<D>& problem,
                                                      const MpsOperators<D>& ops, double spacing,
                                                      const Particles<D>& particles,
                                                      const std::vector<Vec<D>>& velocity,
                                                      const std::vector<Vec<D>>& centres) const = 0;

  /// Drops the solver's kept multigrid hierarchy or two-level coarse space, so that the next
  /// solve sets one up as a resumed run's does (Stepper::forget_kept_setups).
  virtual void forget_kept_setups() = 0;
};

}  // namespace freshflow
