#include "solvers/mps/implicit_viscosity.hpp"

#include <algorithm>
#include <array>

#include "core/parallel.hpp"
#include "solvers/mps/viscous_pair.hpp"

namespace freshflow {
namespace {

/// a_ij of (3.8): dt C m_ij re_L/r^3, m_ij the pair's viscosity over density (viscous_pair.hpp).
template <int D>
double pair_coefficient(const ViscosityProblem<D>& problem, const MpsOperators<D>& ops,
                        std::size_t i, std::size_t j, bool j_is_fluid) {
  const double w =
      ops.laplacian_kernel().laplacian_weight((problem.position[j] - problem.position[i]).norm());
  if (w == 0.0) return 0.0;
  return problem.time_step * ops.laplacian_coefficient() * w *
         viscous_pair_mobility(problem, i, j, j_is_fluid);
}

}  // namespace

template <int D>
linalg::SolveReport ImplicitViscosity<D>::solve(const ViscosityProblem<D>& problem,
                                                const MpsOperators<D>& ops,
                                                const linalg::SparseSolverParams& params,
                                                const Particles<D>& particles,
                                                std::vector<Vec<D>>& velocity) {
  number_fluid_unknowns(unknowns_, particles, problem.neighbors, params, solver_);
  const auto& unknown_of = unknowns_.unknown_of;
  const std::size_t rows = unknowns_.size();

  // An implicit ghost adds the fluid particles of its mirror stencil, which may repeat a
  // neighbour: the rows' entries are merged by column (viscous_rows.hpp).
  rhs_.resize(static_cast<Eigen::Index>(rows), D);
  const WallGhosts<D>* ghosts = problem.ghosts;
  const double reference = viscous_reference_density(problem, unknowns_.particle_of);
  const auto build = [&](std::size_t k, std::span<RowEntries> block) {
    const std::size_t i = unknowns_.particle_of[k];
    ScalarViscousRow<D> row{block[0], 1.0, velocity[i]};
    for (auto j : problem.neighbors.neighbors(i)) {
      const double a = pair_coefficient(problem, ops, i, j, unknown_of[j] >= 0);
      if (a == 0.0 && unknown_of[j] < 0) continue;
      if (unknown_of[j] >= 0) {
        row.couple_unknown(unknown_of[j], a);
      } else if (ghosts && ghosts->gain[j] != 0.0) {  // u_j = offset_j - gain_j sum_f c_sf u_f
        row.couple_known(ghosts->offset[j], a);
        const auto& stencil = ghosts->stencil[static_cast<std::size_t>(ghosts->source[j])];
        for (const auto& [f, c] : stencil)
          if (unknown_of[f] >= 0) row.entries.emplace_back(unknown_of[f], a * ghosts->gain[j] * c);
      } else {
        row.couple_known(velocity[j], a);  // walls: their prescribed (or lagged ghost) velocity
      }
    }
    if (problem.drag) {
      row.diagonal += (*problem.drag)[i];
      row.known += (*problem.drag_rhs)[i];
    }
    row.scale(viscous_row_scale(problem, i, reference));
    row.finish(static_cast<int>(k), rhs_);
  };
  const auto bound = [&](std::size_t k) {
    return viscous_couplings(problem, unknown_of, unknowns_.particle_of[k]);
  };
  linalg::assemble_rows(rows, 1, bound, build, matrix_);

  // The components share the matrix. Conjugate gradients solve them as one stacked system
  // (the matrix read once an iteration for all of them, rows in parallel: stacked_solver.hpp).
  // BiCGSTAB solves each component by itself: on the stacked system it broke down (a NaN after
  // 199 iterations in step 186 of the viscous dam break, where the components converge in 54
  // and 39), so they run side by side, one thread each (a solve's passes stay serial inside a
  // parallel loop, bicgstab.hpp: the same result for any thread count); hypre's multigrid takes
  // them one after the other on the main thread (amg_solver.cpp).
  const bool stacked = params.method == linalg::KrylovMethod::ConjugateGradient &&
                       params.preconditioner != linalg::Preconditioner::Amg &&
                       params.preconditioner != linalg::Preconditioner::IncompleteLu;
  if (stacked)
    return solve_viscous_components<D>(matrix_, rhs_, solution_, unknowns_, params, solver_,
                                       velocity);
  std::array<linalg::Vector, D> u;
  std::array<linalg::SolveReport, D> reports;
  for (int a = 0; a < D; ++a) {
    u[a].resize(static_cast<Eigen::Index>(rows));
    for (std::size_t k = 0; k < rows; ++k)
      u[a][static_cast<Eigen::Index>(k)] = velocity[unknowns_.particle_of[k]][a];
  }
  // Multigrid and two-level keep their setup in solver_, which serves one solve at a time.
  const bool keeps_setup = params.preconditioner == linalg::Preconditioner::Amg ||
                           params.preconditioner == linalg::Preconditioner::TwoLevel;
  const auto solve_component = [&](std::size_t a) {
    linalg::Vector rhs = rhs_.col(static_cast<Eigen::Index>(a));
    reports[a] = keeps_setup ? solver_.solve(matrix_, rhs, u[a], params)
                             : linalg::solve(matrix_, rhs, u[a], params);
  };
  if (keeps_setup) {
    for (std::size_t a = 0; a < D; ++a) solve_component(a);
  } else {
    for_each_index(D, solve_component);
  }
  linalg::SolveReport worst{0, 0.0, true};
  for (int a = 0; a < D; ++a) {
    if (!reports[a].converged) return reports[a];
    if (reports[a].iterations >= worst.iterations) worst = reports[a];
  }
  for_each_index(rows, [&](std::size_t k) {
    for (int a = 0; a < D; ++a)
      velocity[unknowns_.particle_of[k]][a] = u[a][static_cast<Eigen::Index>(k)];
  });
  return worst;
}

template <int D>
std::vector<WallReaction<D>> ImplicitViscosity<D>::wall_reactions(
    const ViscosityProblem<D>& problem, const MpsOperators<D>& ops, double spacing,
    const Particles<D>& particles, const std::vector<Vec<D>>& velocity,
    const std::vector<Vec<D>>& centres) const {
  return viscous_wall_reactions(
      problem, spacing, particles, centres, [&](std::size_t i, std::size_t j) -> Vec<D> {
        return pair_coefficient(problem, ops, i, j, false) * (velocity[j] - velocity[i]);
      });
}

template class ImplicitViscosity<2>;
template class ImplicitViscosity<3>;

}  // namespace freshflow
