#include "solvers/sph/implicit_viscous_step.hpp"

#include "core/parallel.hpp"
#include "linalg/row_entries.hpp"
#include "solvers/sph/sph_operators.hpp"
#include "solvers/sph/wcsph_particles.hpp"

namespace freshflow {

template <int D>
linalg::SolveReport SphImplicitViscosity<D>::solve(const Particles<D>& p,
                                                   const NeighborSearch<D>& neighbors,
                                                   const CubicSpline<D>& kernel,
                                                   const SphViscousInputs& in, double dt,
                                                   const linalg::SparseSolverParams& params,
                                                   std::vector<Vec<D>>& velocity) {
  const std::size_t n = p.size();
  unknown_of_.assign(n, -1);
  particle_of_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (is_fluid(p.type[i])) {
      unknown_of_[i] = static_cast<int>(particle_of_.size());
      particle_of_.push_back(i);
    }
  const std::size_t rows = particle_of_.size();
  rows_.resize(rows);
  rhs_.resize(static_cast<Eigen::Index>(rows), D);
  solution_.resize(static_cast<Eigen::Index>(rows), D);
  for_each_index(rows, [&](std::size_t k) {
    const std::size_t i = particle_of_[k];
    auto& entries = rows_[k];
    entries.clear();
    const double m = in.mass[i];
    double diagonal = m;
    Vec<D> known = m * velocity[i];
    for (auto j : neighbors.neighbors(i)) {
      const bool fluid = unknown_of_[j] >= 0;
      const bool wall = is_repulsive_wall(p.type[j]) && (in.slipping.empty() || !in.slipping[j]);
      if (!fluid && !wall) continue;
      const Vec<D> r = p.position[i] - p.position[j];
      const double mu_j = fluid ? in.viscosity[j] : in.viscosity[i];
      const double a = -dt * m *
                       sph::viscous_coefficient<D>(in.mass[j], in.viscosity[i], in.density[i], mu_j,
                                                   in.density[j], r, kernel.gradient(r), kernel.h);
      if (a == 0.0) continue;
      diagonal += a;
      if (fluid)
        entries.emplace_back(unknown_of_[j], -a);
      else
        known += a * velocity[j];
    }
    entries.emplace_back(static_cast<int>(k), diagonal);
    entries.resize(linalg::merge_row_entries(entries.data(), entries.size()));
    rhs_.row(static_cast<Eigen::Index>(k)) = known.transpose();
    solution_.row(static_cast<Eigen::Index>(k)) = velocity[i].transpose();  // u* as first guess
  });
  linalg::pack_rows(
      rows, [&](std::size_t k) { return std::span<const std::pair<int, double>>(rows_[k]); },
      matrix_);
  auto cg = params;
  cg.method = linalg::KrylovMethod::ConjugateGradient;
  cg.warm_start = true;
  const auto report = linalg::solve_stacked(matrix_, rhs_, solution_, cg);
  for_each_index(rows, [&](std::size_t k) {
    velocity[particle_of_[k]] = solution_.row(static_cast<Eigen::Index>(k)).transpose();
  });
  return report;
}

template class SphImplicitViscosity<2>;
template class SphImplicitViscosity<3>;

}  // namespace freshflow
