#include "solvers/sph/implicit_viscous_step.hpp"

#include "solvers/sph/sph_operators.hpp"
#include "solvers/sph/wcsph_particles.hpp"

namespace freshflow {

template <int D>
linalg::SolveReport SphImplicitViscosity<D>::solve(
    const Particles<D>& p, const NeighborSearch<D>& neighbors, const CubicSpline<D>& kernel,
    const SphViscousInputs& in, double dt, const linalg::SparseSolverParams& params,
    const std::vector<Vec<D>>& wall_velocity, std::vector<Vec<D>>& velocity) {
  auto cg = params;
  cg.method = linalg::KrylovMethod::ConjugateGradient;
  cg.warm_start = true;  // from u*
  number_fluid_unknowns(unknowns_, p, neighbors, cg, solver_);
  const std::size_t rows = unknowns_.size();
  rhs_.resize(static_cast<Eigen::Index>(rows), D);
  const auto build = [&](std::size_t k, std::span<RowEntries> block) {
    const std::size_t i = unknowns_.particle_of[k];
    const double m = in.mass[i];
    ScalarViscousRow<D> row{block[0], m, m * velocity[i]};
    for (auto j : neighbors.neighbors(i)) {
      const bool fluid = unknowns_.is_unknown(j);
      const bool wall = (is_repulsive_wall(p.type[j]) ||
                         (in.every_wall_layer && p.type[j] == ParticleType::DummyWall)) &&
                        (in.slipping.empty() || !in.slipping[j]);
      if (!fluid && !wall) continue;
      const Vec<D> r = p.position[i] - p.position[j];
      const double mu_j = fluid ? in.viscosity[j] : in.viscosity[i];
      const double a = -dt * m *
                       sph::viscous_coefficient<D>(in.mass[j], in.viscosity[i], in.density[i], mu_j,
                                                   in.density[j], r, kernel.gradient(r), kernel.h);
      if (a == 0.0) continue;
      if (fluid)
        row.couple_unknown(unknowns_.unknown_of[j], a);
      else
        row.couple_known(wall_velocity[j], a);
    }
    row.finish(static_cast<int>(k), rhs_);
  };
  const auto bound = [&](std::size_t k) {  // the neighbours and the diagonal
    return neighbors.neighbors(unknowns_.particle_of[k]).size() + 1;
  };
  linalg::assemble_rows(rows, 1, bound, build, matrix_);
  return solve_viscous_components<D>(matrix_, rhs_, solution_, unknowns_, cg, solver_, velocity);
}

template class SphImplicitViscosity<2>;
template class SphImplicitViscosity<3>;

}  // namespace freshflow
