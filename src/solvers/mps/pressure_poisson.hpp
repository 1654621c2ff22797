#pragma once
// The pressure Poisson equation of I-MPS, thesis (3.10)-(3.11) with the pair densities of (4.8):
//
//   C sum_j 2/(rho_i + rho_j) re_L/r_ij^3 (P_j - P_i)
//        = a (1/dt) <div u**>_i  -  gamma/dt^2 (n_i - n0)/(kappa n0)
//
// Two right sides (`mps.pressure_source`):
// - "density" (a = 0, n = n*): the number-density error of the temporary positions, as in
//   Koshizuka & Oka (1996), divided by the lattice's dilation sensitivity kappa
//   (mps_operators.hpp) so that gamma = 1 removes a smooth density error in one step instead
//   of overshooting it by kappa. The pressure is whatever keeps the particles at n0, so at rest its
//   gradient balances gravity in the discrete sense of the gradient operator itself.
// - "mixed" (a = 1, n = n^n): the velocity divergence of u** (what (3.10) writes as the rate of
//   number density, with its sign misprinted) plus the density error of the current positions
//   relaxed by gamma (Tanaka & Masunaga 2010). Smoother, but the Laplacian is not the
//   divergence of the gradient, so the pressure it gives at rest is off by a factor of order one
//   near walls, and only gamma pulls it back (docs/imps.md).
// An aggregate's member has no density error of its own on the right side unless another
// body's member is within re (asks_own_density below).
// Free-surface particles are Dirichlet nodes with P = 0; first-layer walls solve the same
// equation; a dummy wall d takes the pressure of its nearest first-layer particle s plus the
// hydrostatic difference between them,
//   P_d = P_s + rho (x_s - x_d) . (-g)                    (cf. Adami, Hu & Adams 2012)
// so its column is s's and the offset goes to the right side. With the plain copy P_d = P_s the
// wall imposes dP/dn = 0 where hydrostatics needs rho g.

#include <vector>

#include "core/neighbor_search.hpp"
#include "core/particles.hpp"
#include "linalg/sparse_solver.hpp"
#include "solvers/mps/mps_operators.hpp"
#include "solvers/unknown_numbering.hpp"

namespace freshflow {

/// The inputs of one pressure solve, all at the temporary positions r*.
template <int D>
struct PressureProblem {
  const std::vector<Vec<D>>& position;         ///< r*
  const std::vector<Vec<D>>& velocity;         ///< u**
  const std::vector<double>& number_density;   ///< n of the density error (n* or n^n)
  const std::vector<double>& density;          ///< rho of each particle
  const std::vector<double>& pressure_offset;  ///< P_d - P_s of each dummy wall (0 otherwise)
  const NeighborSearch<D>& neighbors;          ///< built at r*
  double time_step;
  double divergence_weight;   ///< a: 1 for the mixed source, else 0
  double density_relaxation;  ///< gamma
  /// A closed domain (no free surface, one reference particle pinned): the right side's mean
  /// is removed, so that the reference fixes the pressure level and is no point source.
  bool closed_domain = false;
};

template <int D>
class PressurePoisson {
 public:
  /// Which particles carry a pressure unknown: fluid (aggregate members too) and first-layer walls
  /// that are not on the free surface.
  static bool is_unknown(const Particles<D>& p, std::size_t i);
  /// Which particles have a row: the same without the free-surface test. A free-surface
  /// particle's row is its own, P = 0, so that the system's size stays the same from step to
  /// step (a kept multigrid hierarchy needs that, amg_solver.hpp) and its solution is the one
  /// of the unknowns alone.
  static bool has_row(const Particles<D>& p, std::size_t i);
  /// Whether particle i's row asks for its own number density n0 (the density source). A
  /// member of a rigid body (an aggregate, Particles::body) does not, unless a member of another
  /// body is within re (`neighbors`' near list): whatever the pressure moves a member by, the
  /// rigid update puts it back into its body (rigid_clusters.hpp), so the member cannot
  /// correct its own density error (the fluid sliding past the lattice steps of the body's
  /// surface), and that error returned every step as a pressure of order error / dt^2 that
  /// slowed a settling aggregate the more, the shorter the step (docs/dpmp.md). The fluid's rows
  /// around the body still correct the fluid's density, and a wall's rows the density at the
  /// wall; two bodies that meet have no fluid row between them, so there the members keep their
  /// source (contact).
  static bool asks_own_density(const Particles<D>& particles, const NeighborSearch<D>& neighbors,
                               std::size_t i);
  /// Row i's density error (n - n0) / (n0 kappa) for its number density n, or 0 where the row
  /// asks nothing for its own density (asks_own_density); the right side takes gamma / dt^2 of it.
  static double density_error(const Particles<D>& particles, const NeighborSearch<D>& neighbors,
                              const MpsOperators<D>& ops, std::size_t i, double n);

  /// Assembles and solves; writes the pressure of every particle (surface 0, dummies copied).
  /// The previous pressures are the initial guess.
  linalg::SolveReport solve(const PressureProblem<D>& problem, const MpsOperators<D>& ops,
                            const linalg::SparseSolverParams& params, Particles<D>& particles);

  std::size_t unknowns() const { return unknowns_; }
  /// Drops the solver's kept multigrid hierarchy or two-level coarse space (a checkpoint).
  void forget_kept_setups() { solver_.forget_kept_setups(); }
  std::size_t nonzeros() const { return static_cast<std::size_t>(matrix_.nonZeros()); }

 private:
  void assemble(const PressureProblem<D>& problem, const MpsOperators<D>& ops,
                const Particles<D>& particles);

  UnknownNumbering numbering_;  // particle <-> row, in the search's cell order
  std::size_t unknowns_ = 0;    // rows that are not free-surface rows
  linalg::SparseMatrix matrix_;
  linalg::Vector rhs_;
  linalg::SparseSolver solver_;
};

}  // namespace freshflow
