// The local harmonic-mean viscosity (4.10) of solvers/particle_fields.hpp.

#include <gtest/gtest.h>

#include <vector>

#include "solvers/particle_fields.hpp"

namespace freshflow {
namespace {

// Fluid neighbours of viscosity 1, 2 and 4 Pa s: 3 / (1 + 1/2 + 1/4) = 12/7 Pa s; the particle
// itself and a wall particle do not count.
TEST(HarmonicMeanViscosity, IsTheNeighboursCountOverTheirInverseViscosities) {
  Particles<2> p;
  for (int k = 0; k < 5; ++k) p.add(ParticleSeed<2>{Vec<2>(0.01 * k, 0.0)});
  p.type[4] = ParticleType::Wall;
  p.viscosity = {100.0, 1.0, 2.0, 4.0, 1e-9};
  const std::vector<std::size_t> neighbors{0, 1, 2, 3, 4};
  EXPECT_NEAR(harmonic_mean_viscosity(p, 0, neighbors), 12.0 / 7.0, 1e-14);
  // The aggregate's high CA-system viscosity raises the mean only as far as its share.
  p.viscosity[3] = 1826.2;
  EXPECT_NEAR(harmonic_mean_viscosity(p, 0, neighbors), 3.0 / (1.0 + 0.5 + 1.0 / 1826.2), 1e-12);
  EXPECT_DOUBLE_EQ(harmonic_mean_viscosity(p, 0, std::vector<std::size_t>{0}), 100.0);
}

}  // namespace
}  // namespace freshflow
