#include "solvers/mps/free_surface.hpp"

#include "core/parallel.hpp"
#include "solvers/mps/pressure_poisson.hpp"

namespace freshflow {

template <int D>
void FreeSurface<D>::classify(const std::vector<Vec<D>>& x,
                              const std::vector<std::uint8_t>& needs_neighbors,
                              const MpsOperators<D>& ops, const NeighborSearch<D>& search,
                              const GapPressureInputs& gap_pressure, std::vector<double>& n_star,
                              Particles<D>& particles) {
  const std::size_t n = particles.size();
  const double n0 = ops.n0();
  const double threshold = rule_.threshold * n0;
  const double asymmetry = rule_.asymmetry * ops.flat_surface_asymmetry();
  mark_.assign(n, None);
  for_each_index(n, [&](std::size_t i) {
    if (!needs_neighbors[i]) {
      n_star[i] = n0;
      particles.free_surface[i] = 0;
      return;
    }
    const auto near = ops.neighborhood(i, x, search.near_neighbors(i));
    n_star[i] = near.number_density;
    particles.free_surface[i] = near.number_density < threshold;
    const bool slipping_wall = particles.type[i] == ParticleType::Wall && rule_.fixed_walls_slip &&
                               particles.wall_motion[i] < 0;
    if (particles.free_surface[i] && !slipping_wall && near.asymmetry < asymmetry &&
        near.number_density >= FreeSurfaceRule::kSparse * n0)
      mark_[i] = Candidate;
  });
  // The candidates read their neighbours' n*, all known now.
  const double re2 = ops.kernel().re * ops.kernel().re;
  for_each_index(n, [&](std::size_t i) {
    if (mark_[i] != Candidate) return;
    double sum = 0.0;
    int count = 0;
    for (auto j : search.near_neighbors(i))  // the dummies' n* is n0 by fiat, not measured
      if (particles.type[j] != ParticleType::DummyWall && (x[j] - x[i]).squaredNorm() < re2)
        sum += n_star[j], ++count;
    if (count == 0 || sum < threshold * count) return;
    if (gap_pressure_estimate(i, x, ops, search, gap_pressure, n_star[i], particles) < 0.0) return;
    particles.free_surface[i] = 0;
    mark_[i] = Kept;
  });
  kept_ = 0;
  for (std::size_t i = 0; i < n; ++i) kept_ += mark_[i] == Kept;
}

/// The Jacobi estimate of row i of the pressure equation (pressure_poisson.cpp) with the
/// neighbours' last pressures: (sum_j a_ij P^n_j + s_i) / sum_j a_ij,
/// a_ij = C_P w_P(r_ij) 2 / (rho_i + rho_j), s_i = gamma (n* - n0) / (n0 kappa dt^2), or 0
/// where the row has no density source (PressurePoisson::density_error, the row's own).
template <int D>
double FreeSurface<D>::gap_pressure_estimate(std::size_t i, const std::vector<Vec<D>>& x,
                                             const MpsOperators<D>& ops,
                                             const NeighborSearch<D>& search,
                                             const GapPressureInputs& in, double n_star,
                                             const Particles<D>& particles) const {
  double diagonal = 0.0;
  double pull = 0.0;
  for (auto j : search.neighbors(i)) {
    if (static_cast<std::size_t>(particles.pressure_source[j]) == i) continue;
    const double w = ops.pressure_laplacian_kernel().laplacian_weight((x[j] - x[i]).norm());
    if (w == 0.0) continue;
    const double a = w * 2.0 / (in.density[i] + in.density[j]);
    diagonal += a;
    pull += a * in.pressure[j];
  }
  if (diagonal == 0.0) return -1.0;
  const double dt = in.time_step;
  const double source = in.density_relaxation *
                        PressurePoisson<D>::density_error(particles, search, ops, i, n_star) /
                        (dt * dt);
  return (pull + source / ops.pressure_laplacian_coefficient()) / diagonal;
}

template <int D>
bool FreeSurface<D>::open_gaps_in_tension(Particles<D>& particles) {
  bool any = false;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (mark_[i] == Kept && particles.pressure[i] < 0.0) {
      particles.free_surface[i] = 1;
      mark_[i] = Candidate;
      --kept_;
      any = true;
    }
  return any;
}

template class FreeSurface<2>;
template class FreeSurface<3>;

}  // namespace freshflow
