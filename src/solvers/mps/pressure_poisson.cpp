#include "solvers/mps/pressure_poisson.hpp"

#include <algorithm>

#include "core/parallel.hpp"
#include "linalg/row_entries.hpp"

namespace freshflow {

template <int D>
bool PressurePoisson<D>::is_unknown(const Particles<D>& p, std::size_t i) {
  return has_row(p, i) && !p.free_surface[i];
}

template <int D>
bool PressurePoisson<D>::has_row(const Particles<D>& p, std::size_t i) {
  const auto t = p.type[i];
  return t == ParticleType::Fluid || (t == ParticleType::Wall && p.wall_layer[i] == 0);
}

template <int D>
bool PressurePoisson<D>::asks_own_density(const Particles<D>& particles,
                                          const NeighborSearch<D>& neighbors, std::size_t i) {
  const int body = particles.body[i];
  if (body < 0) return true;
  for (auto j : neighbors.near_neighbors(i))
    if (particles.body[j] >= 0 && particles.body[j] != body) return true;
  return false;
}

template <int D>
double PressurePoisson<D>::density_error(const Particles<D>& particles,
                                         const NeighborSearch<D>& neighbors,
                                         const MpsOperators<D>& ops, std::size_t i, double n) {
  return asks_own_density(particles, neighbors, i)
             ? (n - ops.n0()) / (ops.n0() * ops.dilation_sensitivity())
             : 0.0;
}

template <int D>
void PressurePoisson<D>::assemble(const PressureProblem<D>& problem, const MpsOperators<D>& ops,
                                  const Particles<D>& particles) {
  const auto& unknown_of = numbering_.unknown_of;
  const auto& particle_of = numbering_.particle_of;
  const std::size_t rows = particle_of.size();
  unknowns_ = 0;
  for (auto i : particle_of) unknowns_ += !particles.free_surface[i];

  rhs_.resize(static_cast<Eigen::Index>(rows));
  const double c = ops.pressure_laplacian_coefficient();
  const double dt = problem.time_step;
  const auto& x = problem.position;
  // A row has at most its neighbours and its diagonal; dummies sharing a source are merged.
  const auto bound = [&](std::size_t k) {
    return problem.neighbors.neighbors(particle_of[k]).size() + 1;
  };
  const auto fill = [&](std::size_t k, std::span<linalg::RowEntries> row) {
    auto& entries = row[0];
    const std::size_t i = particle_of[k];
    double diagonal = 0.0;
    double known = 0.0;  // dummy offsets, moved to the right side
    const bool surface = particles.free_surface[i];
    for (auto j : problem.neighbors.neighbors(i)) {
      const auto s = static_cast<std::size_t>(particles.pressure_source[j]);
      if (s == i) continue;
      const double w = ops.pressure_laplacian_kernel().laplacian_weight((x[j] - x[i]).norm());
      if (w == 0.0) continue;
      const double a = c * w * 2.0 / (problem.density[i] + problem.density[j]);
      diagonal += a;
      known += a * problem.pressure_offset[j];
      if (!surface && unknown_of[s] >= 0 && !particles.free_surface[s])
        entries.emplace_back(unknown_of[s], -a);
    }
    if (surface) {  // P = 0: its own row, scaled like the others
      entries.emplace_back(static_cast<int>(k), diagonal > 0.0 ? diagonal : 1.0);
      rhs_[static_cast<Eigen::Index>(k)] = 0.0;
      return;
    }
    entries.emplace_back(static_cast<int>(k), diagonal);
    const double divergence =
        problem.divergence_weight == 0.0
            ? 0.0
            : problem.divergence_weight *
                  ops.divergence(i, x, problem.velocity, problem.neighbors.near_neighbors(i));
    const double density_error = PressurePoisson<D>::density_error(
        particles, problem.neighbors, ops, i, problem.number_density[i]);
    rhs_[static_cast<Eigen::Index>(k)] =
        -divergence / dt + problem.density_relaxation * density_error / (dt * dt) + known;
  };
  linalg::assemble_rows(rows, 1, bound, fill, matrix_);
}

template <int D>
linalg::SolveReport PressurePoisson<D>::solve(const PressureProblem<D>& problem,
                                              const MpsOperators<D>& ops,
                                              const linalg::SparseSolverParams& params,
                                              Particles<D>& particles) {
  numbering_.update(
      problem.neighbors, particles.size(), [&](std::size_t i) { return has_row(particles, i); },
      params, solver_);
  assemble(problem, ops, particles);
  const auto& unknown_of = numbering_.unknown_of;
  const auto& particle_of = numbering_.particle_of;
  const std::size_t rows = particle_of.size();
  linalg::Vector p(static_cast<Eigen::Index>(rows));
  for (std::size_t k = 0; k < rows; ++k) {
    const std::size_t i = particle_of[k];
    p[static_cast<Eigen::Index>(k)] = particles.free_surface[i] ? 0.0 : particles.pressure[i];
  }
  if (problem.closed_domain && unknowns_ > 0) {  // the mean over the unknowns' rows
    double mean = 0.0;
    for (std::size_t k = 0; k < rows; ++k)
      if (!particles.free_surface[particle_of[k]]) mean += rhs_[static_cast<Eigen::Index>(k)];
    mean /= static_cast<double>(unknowns_);
    for (std::size_t k = 0; k < rows; ++k)
      if (!particles.free_surface[particle_of[k]]) rhs_[static_cast<Eigen::Index>(k)] -= mean;
  }
  const auto report = solver_.solve(matrix_, rhs_, p, params);

  for_each_index(particles.size(), [&](std::size_t i) {
    if (is_unknown(particles, i)) particles.pressure[i] = p[unknown_of[i]];
  });
  for_each_index(particles.size(), [&](std::size_t i) {
    const auto s = static_cast<std::size_t>(particles.pressure_source[i]);
    if (s != i)
      particles.pressure[i] =
          (is_unknown(particles, s) ? particles.pressure[s] : 0.0) + problem.pressure_offset[i];
    else if (!is_unknown(particles, i))
      particles.pressure[i] = 0.0;
  });
  return report;
}

template class PressurePoisson<2>;
template class PressurePoisson<3>;

}  // namespace freshflow
