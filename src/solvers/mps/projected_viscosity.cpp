#include "solvers/mps/projected_viscosity.hpp"

#include <cmath>

#include "core/parallel.hpp"
#include "solvers/mps/viscous_pair.hpp"

namespace freshflow {
namespace {

/// dt C_V m_ij w_V(r_ij) e_ij e_ij^T: the pair's coupling block (zero outside re_L).
template <int D>
Eigen::Matrix<double, D, D> pair_block(const ViscosityProblem<D>& problem,
                                       const MpsOperators<D>& ops, std::size_t i, std::size_t j,
                                       bool j_is_fluid) {
  const Vec<D> r = problem.position[j] - problem.position[i];
  const double r2 = r.squaredNorm();
  const double w = ops.laplacian_kernel().projected_weight(std::sqrt(r2));
  if (w == 0.0) return Eigen::Matrix<double, D, D>::Zero();
  const double a = problem.time_step * ops.projected_coefficient() * w *
                   viscous_pair_mobility(problem, i, j, j_is_fluid);
  return a / r2 * (r * r.transpose());
}

}  // namespace

template <int D>
Vec<D> projected_viscous_acceleration(const ViscosityProblem<D>& problem,
                                      const MpsOperators<D>& ops, const Particles<D>& particles,
                                      std::size_t i, const std::vector<Vec<D>>& velocity) {
  Vec<D> sum = Vec<D>::Zero();
  for (auto j : problem.neighbors.neighbors(i)) {
    const bool j_is_fluid = particles.type[j] == ParticleType::Fluid;
    sum += pair_block(problem, ops, i, j, j_is_fluid) * (velocity[j] - velocity[i]);
  }
  return sum / problem.time_step;
}

template <int D>
linalg::SolveReport ProjectedViscosity<D>::solve(const ViscosityProblem<D>& problem,
                                                 const MpsOperators<D>& ops,
                                                 const linalg::SparseSolverParams& params,
                                                 const Particles<D>& particles,
                                                 std::vector<Vec<D>>& velocity) {
  number_fluid_unknowns(unknowns_, particles, problem.neighbors, params, solver_);
  const auto& unknown_of = unknowns_.unknown_of;
  const std::size_t blocks = unknowns_.size();
  const std::size_t rows = D * blocks;

  rhs_.resize(static_cast<Eigen::Index>(rows));
  const WallGhosts<D>* ghosts = problem.ghosts;
  const double reference = viscous_reference_density(problem, unknowns_.particle_of);
  const auto build = [&](std::size_t k, std::span<RowEntries> block_rows) {
    const std::size_t i = unknowns_.particle_of[k];
    Eigen::Matrix<double, D, D> diagonal = Eigen::Matrix<double, D, D>::Identity();
    Vec<D> known = velocity[i];
    for (auto j : problem.neighbors.neighbors(i)) {
      const auto block = pair_block(problem, ops, i, j, unknown_of[j] >= 0);
      if (block.isZero(0.0)) continue;
      diagonal += block;
      const auto couple = [&](int unknown, double factor) {  // factor * block on u**_unknown
        for (int c = 0; c < D; ++c)
          for (int b = 0; b < D; ++b)
            block_rows[static_cast<std::size_t>(c)].emplace_back(D * unknown + b,
                                                                 factor * block(c, b));
      };
      if (unknown_of[j] >= 0) {
        couple(unknown_of[j], -1.0);
      } else if (ghosts && ghosts->gain[j] != 0.0) {  // u_j = offset_j - gain_j sum_f c_sf u_f
        known += block * ghosts->offset[j];
        const auto& stencil = ghosts->stencil[static_cast<std::size_t>(ghosts->source[j])];
        for (const auto& [f, c] : stencil)
          if (unknown_of[f] >= 0) couple(unknown_of[f], ghosts->gain[j] * c);
      } else {
        known += block * velocity[j];  // walls: their prescribed (or lagged ghost) velocity
      }
    }
    if (problem.drag) {
      diagonal += (*problem.drag)[i] * Eigen::Matrix<double, D, D>::Identity();
      known += (*problem.drag_rhs)[i];
    }
    const double scale = viscous_row_scale(problem, i, reference);  // symmetric again
    if (scale != 1.0) {
      for (auto& entries : block_rows) scale_entries(entries, scale);
      diagonal *= scale;
      known *= scale;
    }
    const int column = static_cast<int>(D * k);
    for (int c = 0; c < D; ++c) {
      for (int b = 0; b < D; ++b)
        block_rows[static_cast<std::size_t>(c)].emplace_back(column + b, diagonal(c, b));
      rhs_[static_cast<Eigen::Index>(D * k) + c] = known[c];
    }
  };
  const auto bound = [&](std::size_t k) {  // D entries a row for each coupling
    return D * viscous_couplings(problem, unknown_of, unknowns_.particle_of[k]);
  };
  linalg::assemble_rows(blocks, D, bound, build, matrix_);

  solution_.resize(static_cast<Eigen::Index>(rows));
  for (std::size_t k = 0; k < blocks; ++k)
    solution_.segment<D>(static_cast<Eigen::Index>(D * k)) = velocity[unknowns_.particle_of[k]];
  const auto report = solver_.solve(matrix_, rhs_, solution_, params);
  if (!report.converged) return report;
  for_each_index(blocks, [&](std::size_t k) {
    velocity[unknowns_.particle_of[k]] = solution_.segment<D>(static_cast<Eigen::Index>(D * k));
  });
  return report;
}

template <int D>
std::vector<WallReaction<D>> ProjectedViscosity<D>::wall_reactions(
    const ViscosityProblem<D>& problem, const MpsOperators<D>& ops, double spacing,
    const Particles<D>& particles, const std::vector<Vec<D>>& velocity,
    const std::vector<Vec<D>>& centres) const {
  return viscous_wall_reactions(
      problem, spacing, particles, centres, [&](std::size_t i, std::size_t j) -> Vec<D> {
        return pair_block(problem, ops, i, j, false) * (velocity[j] - velocity[i]);
      });
}

template Vec<2> projected_viscous_acceleration(const ViscosityProblem<2>&, const MpsOperators<2>&,
                                               const Particles<2>&, std::size_t,
                                               const std::vector<Vec<2>>&);
template Vec<3> projected_viscous_acceleration(const ViscosityProblem<3>&, const MpsOperators<3>&,
                                               const Particles<3>&, std::size_t,
                                               const std::vector<Vec<3>>&);
template class ProjectedViscosity<2>;
template class ProjectedViscosity<3>;

}  // namespace freshflow
