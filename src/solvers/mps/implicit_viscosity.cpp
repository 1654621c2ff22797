#include "solvers/mps/implicit_viscosity.hpp"

#include <algorithm>
#include <array>

#include "core/parallel.hpp"
#include "linalg/row_entries.hpp"
#include "linalg/stacked_solver.hpp"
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
  number_fluid_unknowns(particles, unknown_of_, particle_of_);
  const std::size_t rows = particle_of_.size();

  // Each row's entries are collected (an implicit ghost adds the fluid particles of its mirror
  // stencil, which may repeat a neighbour), sorted and merged by column, then packed into CSR.
  std::vector<std::vector<std::pair<int, double>>> row_entries(rows);
  rhs_.resize(static_cast<Eigen::Index>(rows), D);
  const WallGhosts<D>* ghosts = problem.ghosts;
  for_each_index(rows, [&](std::size_t k) {
    const std::size_t i = particle_of_[k];
    auto& entries = row_entries[k];
    entries.clear();
    double diagonal = 1.0;
    Vec<D> known = velocity[i];
    for (auto j : problem.neighbors.neighbors(i)) {
      const double a = pair_coefficient(problem, ops, i, j, unknown_of_[j] >= 0);
      if (a == 0.0 && unknown_of_[j] < 0) continue;
      diagonal += a;
      if (unknown_of_[j] >= 0) {
        entries.emplace_back(unknown_of_[j], -a);
      } else if (ghosts && ghosts->gain[j] != 0.0) {  // u_j = offset_j - gain_j sum_f c_sf u_f
        known += a * ghosts->offset[j];
        const auto& stencil = ghosts->stencil[static_cast<std::size_t>(ghosts->source[j])];
        for (const auto& [f, c] : stencil)
          if (unknown_of_[f] >= 0) entries.emplace_back(unknown_of_[f], a * ghosts->gain[j] * c);
      } else {
        known += a * velocity[j];  // walls: their prescribed (or lagged ghost) velocity
      }
    }
    if (problem.drag) {
      diagonal += (*problem.drag)[i];
      known += (*problem.drag_rhs)[i];
    }
    entries.emplace_back(static_cast<int>(k), diagonal);
    entries.resize(linalg::merge_row_entries(entries.data(), entries.size()));
    rhs_.row(static_cast<Eigen::Index>(k)) = known.transpose();
  });
  linalg::pack_rows(
      rows, [&](std::size_t k) { return std::span<const std::pair<int, double>>(row_entries[k]); },
      matrix_);

  // The components share the matrix. Conjugate gradients solve them as one stacked system
  // (the matrix read once an iteration for all of them, rows in parallel: stacked_solver.hpp).
  // BiCGSTAB solves each component by itself: on the stacked system it broke down (a NaN after
  // 199 iterations in step 186 of the viscous dam break, where the components converge in 54
  // and 39), so they run side by side, one thread each (Eigen's own loops stay serial inside a
  // parallel region: the same result for any thread count); hypre's multigrid takes them one
  // after the other on the main thread (amg_solver.cpp).
  const bool stacked = params.method == linalg::KrylovMethod::ConjugateGradient &&
                       params.preconditioner != linalg::Preconditioner::Amg &&
                       params.preconditioner != linalg::Preconditioner::IncompleteLu;
  if (stacked) {
    solution_.resize(static_cast<Eigen::Index>(rows), D);
    for (std::size_t k = 0; k < rows; ++k)
      solution_.row(static_cast<Eigen::Index>(k)) = velocity[particle_of_[k]].transpose();
    const auto report = linalg::solve_stacked(matrix_, rhs_, solution_, params);
    if (!report.converged) return report;
    for_each_index(rows, [&](std::size_t k) {
      velocity[particle_of_[k]] = solution_.row(static_cast<Eigen::Index>(k)).transpose();
    });
    return report;
  }
  std::array<linalg::Vector, D> u;
  std::array<linalg::SolveReport, D> reports;
  for (int a = 0; a < D; ++a) {
    u[a].resize(static_cast<Eigen::Index>(rows));
    for (std::size_t k = 0; k < rows; ++k)
      u[a][static_cast<Eigen::Index>(k)] = velocity[particle_of_[k]][a];
  }
  const auto solve_component = [&](std::size_t a) {
    linalg::Vector rhs = rhs_.col(static_cast<Eigen::Index>(a));
    reports[a] = params.preconditioner == linalg::Preconditioner::Amg
                     ? amg_.solve(matrix_, rhs, u[a], params)
                     : linalg::solve(matrix_, rhs, u[a], params);
  };
  if (params.preconditioner == linalg::Preconditioner::Amg) {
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
    for (int a = 0; a < D; ++a) velocity[particle_of_[k]][a] = u[a][static_cast<Eigen::Index>(k)];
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
