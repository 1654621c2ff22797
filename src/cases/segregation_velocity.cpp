#include "cases/segregation_velocity.hpp"

#include <limits>

#include "core/neighbor_search.hpp"

namespace freshflow {

template <int D>
std::vector<Vec<D>> segregation_velocity(const Particles<D>& particles,
                                         const std::vector<int>& body_class, int classes,
                                         double spacing) {
  const double reach = 2.5 * spacing;
  Box<D> box{particles.position.front(), particles.position.front()};
  for (const auto& x : particles.position) box.lo = box.lo.cwiseMin(x), box.hi = box.hi.cwiseMax(x);
  box.lo.array() -= reach, box.hi.array() += reach;
  std::vector<std::uint8_t> needs(particles.size(), 0);
  for (std::size_t i = 0; i < particles.size(); ++i) needs[i] = particles.body[i] >= 0;
  NeighborSearch<D> search(box, reach);
  search.build(particles.position, needs);

  const std::size_t bodies = particles.bodies.size();
  std::vector<Vec<D>> mortar_sum(bodies, Vec<D>::Zero());
  std::vector<long> mortar_count(bodies, 0);
  std::vector<long> stamp(particles.size(), -1);  // the body that last counted a mortar particle
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto b = particles.body[i];
    if (b < 0) continue;
    for (auto j : search.neighbors(i)) {
      if (particles.type[j] != ParticleType::Fluid || particles.body[j] >= 0 || stamp[j] == b)
        continue;
      if ((particles.position[j] - particles.position[i]).squaredNorm() > reach * reach) continue;
      stamp[j] = b;
      mortar_sum[static_cast<std::size_t>(b)] += particles.velocity[j];
      ++mortar_count[static_cast<std::size_t>(b)];
    }
  }
  std::vector<Vec<D>> sum(static_cast<std::size_t>(classes), Vec<D>::Zero());
  std::vector<long> count(static_cast<std::size_t>(classes), 0);
  for (std::size_t b = 0; b < bodies; ++b) {
    if (mortar_count[b] == 0) continue;
    Vec<D> centre_velocity;
    for (int a = 0; a < D; ++a) centre_velocity[a] = particles.bodies[b].velocity[a];
    const auto k = static_cast<std::size_t>(body_class[b]);
    sum[k] += centre_velocity - mortar_sum[b] / static_cast<double>(mortar_count[b]);
    ++count[k];
  }
  std::vector<Vec<D>> out(static_cast<std::size_t>(classes),
                          Vec<D>::Constant(std::numeric_limits<double>::quiet_NaN()));
  for (std::size_t k = 0; k < out.size(); ++k)
    if (count[k] > 0) out[k] = sum[k] / static_cast<double>(count[k]);
  return out;
}

template std::vector<Vec<2>> segregation_velocity(const Particles<2>&, const std::vector<int>&, int,
                                                  double);
template std::vector<Vec<3>> segregation_velocity(const Particles<3>&, const std::vector<int>&, int,
                                                  double);

}  // namespace freshflow
