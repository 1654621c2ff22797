// The slip wall's drag (wall_friction.hpp) on a lattice: fluid rows over a flat fixed wall.
// The shares f_i are the truncated Laplacian's missing flux; they must sum to one wall area per
// wall column (a wrong normalisation or a missing layer moves the sum by O(10 %)) and a moving
// wall must not slip.

#include "solvers/mps/wall_friction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cases/container.hpp"
#include "support/slip_laws.hpp"

namespace freshflow {
namespace {

constexpr double kSpacing = 0.01;

/// A periodic-free patch: `columns`^(D-1) columns, `rows` fluid rows above 5 wall layers.
template <int D>
struct HalfSpace {
  Particles<D> particles;
  NeighborSearch<D> search;
  MpsOperators<D> ops{kSpacing, 2.1 * kSpacing, 4.1 * kSpacing};
  std::vector<double> density;

  HalfSpace(int columns, int rows, int wall_motion) {
    const int half = columns / 2;
    IVec<D> k = IVec<D>::Constant(-half);
    k[D - 1] = -5;
    while (true) {
      ParticleSeed<D> seed;
      seed.position = (k.template cast<double>().array() + 0.5).matrix() * kSpacing;
      if (k[D - 1] < 0) {
        seed.wall_layer = -k[D - 1] - 1;
        seed.type = seed.wall_layer == 0 ? ParticleType::Wall : ParticleType::DummyWall;
        seed.wall_motion = wall_motion;
      }
      particles.add(seed);
      int a = 0;
      while (a < D && ++k[a] > (a == D - 1 ? rows - 1 : half)) k[a] = a == D - 1 ? -5 : -half, ++a;
      if (a == D) break;
    }
    link_dummy_walls(particles, kSpacing, 5);       // wall columns, as the geometry builders do
    for (auto& u : particles.velocity) u[0] = 0.2;  // sliding along x
    density.assign(particles.size(), 2000.0);
    Box<D> box{Vec<D>::Constant(-(half + 2) * kSpacing), Vec<D>::Constant((half + 2) * kSpacing)};
    box.lo[D - 1] = -7 * kSpacing, box.hi[D - 1] = (rows + 2) * kSpacing;
    search = NeighborSearch<D>(box, ops.max_radius());
    search.build(particles.position, std::vector<std::uint8_t>(particles.size(), 1));
  }

  /// The sum of f_i over the fluid particles of the central column, by row.
  std::vector<double> central_column_shares(const WallFriction<D>& friction) const {
    std::vector<double> rows;
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const auto& x = particles.position[i];
      bool central = particles.type[i] == ParticleType::Fluid;
      for (int a = 0; a + 1 < D; ++a) central = central && std::abs(x[a] - 0.5 * kSpacing) < 1e-9;
      if (!central) continue;
      const auto row = static_cast<std::size_t>(std::lround(x[D - 1] / kSpacing - 0.5));
      if (rows.size() <= row) rows.resize(row + 1, 0.0);
      rows[row] += friction.share()[i];
    }
    return rows;
  }
};

WallSlip tribological() {
  return testing::concrete_no1_slip_layer();
}

template <class T>
class WallFrictionTest : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(WallFrictionTest, Dimensions);

TYPED_TEST(WallFrictionTest, SharesSumToOneWallAreaPerColumn) {
  constexpr int D = TypeParam::value;
  HalfSpace<D> h(21, 6, -1);
  WallFriction<D> friction(tribological());
  friction.update(h.particles, h.search, h.ops, kSpacing, 5e-4, h.density);
  const auto rows = h.central_column_shares(friction);
  double sum = 0.0;
  for (double f : rows) sum += f;
  EXPECT_NEAR(sum, 1.0, 1e-9);
  ASSERT_GE(rows.size(), 5u);
  EXPECT_DOUBLE_EQ(rows[4], 0.0);  // beyond the Laplacian's radius of 4.1 l0
  if (D == 2) {                    // the first rows of a 2D lattice at re = 4.1 l0 (docs/pipe.md)
    EXPECT_NEAR(rows[0], 0.6335, 1e-4);
    EXPECT_NEAR(rows[1], 0.2601, 1e-3);
  }
}

TYPED_TEST(WallFrictionTest, DragIsTheSlipLawOverTheParticleMass) {
  constexpr int D = TypeParam::value;
  HalfSpace<D> h(21, 6, -1);
  const double dt = 5e-4;
  WallFriction<D> friction(tribological());
  friction.update(h.particles, h.search, h.ops, kSpacing, dt, h.density);
  for (std::size_t i = 0; i < h.particles.size(); ++i) {
    EXPECT_EQ(friction.decoupled()[i], h.particles.type[i] != ParticleType::Fluid);
    bool inner = friction.share()[i] > 0.0;  // away from the patch's edges, where n_i tilts
    for (int a = 0; a + 1 < D; ++a)
      inner = inner && std::abs(h.particles.position[i][a] - 0.5 * kSpacing) < 1.01 * kSpacing;
    if (!inner) continue;
    // tau = k V + tau_0 at V = 0.2 m/s on the share f_i of the area l0^(d-1), per mass rho l0^d.
    const double expected = dt * friction.share()[i] * (893.0 + 251.0 / 0.2) / (2000.0 * kSpacing);
    EXPECT_NEAR(friction.drag()[i], expected, 1e-12 * expected);
    EXPECT_NEAR(friction.drag_rhs()[i].norm(), 0.0, 1e-12);  // no normal velocity
  }
}

TYPED_TEST(WallFrictionTest, MovingWallsDoNotSlip) {
  constexpr int D = TypeParam::value;
  HalfSpace<D> h(7, 6, 0);
  WallFriction<D> friction(tribological());
  friction.update(h.particles, h.search, h.ops, kSpacing, 5e-4, h.density);
  for (std::size_t i = 0; i < h.particles.size(); ++i) {
    EXPECT_EQ(friction.decoupled()[i], 0);
    EXPECT_EQ(friction.drag()[i], 0.0);
  }
}

TEST(WallSlipLaw, TractionIsLinearAboveTheRegularizationVelocity) {
  const WallSlip s = tribological();
  EXPECT_NEAR(s.traction(0.1847), 893.0 * 0.1847 + 251.0, 1e-9);
  // Below V_reg the law is a stiff linear drag tau_0 / V_reg: it holds the material at rest.
  EXPECT_NEAR(s.traction(0.5 * s.regularization_velocity), 0.5 * 251.0 + 893.0 * 0.5e-4, 1e-9);
  EXPECT_FALSE(WallSlip{}.active());
}

}  // namespace
}  // namespace freshflow
