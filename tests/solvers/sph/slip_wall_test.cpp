// The slipping wall under WCSPH (solvers/sph/slip_wall.hpp) on a lattice: fluid rows over one
// layer of fixed wall particles, as WCSPH builds its walls. The shares are the viscous term's
// missing flux normalised per wall particle: they must sum to one wall area per wall column,
// the drag must be the slip law over the particle's mass, the semi-implicit update must give
// (u + dt r c)/(1 + dt r) along the wall and leave the normal velocity alone, and a moving wall
// must not slip. At the L-box's corners, where no single normal holds a particle off every
// wall, the corner wall particles are found and the repulsion is Monaghan's pair force.

#include "solvers/sph/slip_wall.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cases/lflow/lflow.hpp"
#include "cases/pipe/pipe.hpp"
#include "support/slip_laws.hpp"

namespace freshflow {
namespace {

constexpr double kSpacing = 0.01;
const RepulsiveWall kRepulsion{15.0,
                               1.2 * kSpacing};  // D (m2/s2), r0 = 1.2 l0: the first row pushed

/// `columns`^(D-1) columns, `rows` fluid rows above `layers` wall layers (all type Wall).
template <int D>
struct HalfSpace {
  Particles<D> particles;
  NeighborSearch<D> search;
  CubicSpline<D> kernel{1.2 * kSpacing};
  std::vector<double> density;
  std::vector<Eigen::Matrix<double, D, D>> gradient;
  Box<D> box;

  HalfSpace(int columns, int rows, int wall_motion, int layers = 1, double shift = 0.0) {
    const int half = columns / 2;
    IVec<D> k = IVec<D>::Constant(-half);
    k[D - 1] = -layers;
    while (true) {
      ParticleSeed<D> seed;
      seed.position = (k.template cast<double>().array() + 0.5).matrix() * kSpacing;
      if (k[D - 1] < 0) {
        seed.wall_layer = -k[D - 1] - 1;
        seed.type = ParticleType::Wall;
        seed.wall_motion = wall_motion;
      }
      if (k[D - 1] >= 0) seed.position[0] += shift * kSpacing;  // the fluid slid along x
      particles.add(seed);
      int a = 0;
      while (a < D && ++k[a] > (a == D - 1 ? rows - 1 : half))
        k[a] = a == D - 1 ? -layers : -half, ++a;
      if (a == D) break;
    }
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (particles.type[i] == ParticleType::Fluid) particles.velocity[i][0] = 0.2;
    density.assign(particles.size(), 2000.0);
    gradient.assign(particles.size(), Eigen::Matrix<double, D, D>::Zero());
    box = {Vec<D>::Constant(-(half + 2) * kSpacing), Vec<D>::Constant((half + 2) * kSpacing)};
    box.lo[D - 1] = -(layers + 2) * kSpacing, box.hi[D - 1] = (rows + 2) * kSpacing;
    search = NeighborSearch<D>(box, kernel.support());
    search.build(particles.position, std::vector<std::uint8_t>(particles.size(), 1));
  }

  bool central(std::size_t i) const {
    bool c = particles.type[i] == ParticleType::Fluid;
    for (int a = 0; a + 1 < D; ++a)
      c = c && std::abs(particles.position[i][a] - 0.5 * kSpacing) < 1e-9;
    return c;
  }
};

WallSlip tribological() {
  return testing::concrete_no1_slip_layer();
}

template <class T>
class SphSlipWallTest : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(SphSlipWallTest, Dimensions);

TYPED_TEST(SphSlipWallTest, SharesSumToOneWallAreaPerColumn) {
  constexpr int D = TypeParam::value;
  HalfSpace<D> h(15, 5, -1);
  SphSlipWall<D> wall(tribological(), 0.85);  // a wall particle standing for 0.85 l0^(d-1)
  wall.set_wall_normals(h.particles, h.box, h.kernel);
  wall.update(h.particles, h.search, h.kernel, kRepulsion, kSpacing, h.density, h.gradient);
  double sum = 0.0, first = 0.0;
  for (std::size_t i = 0; i < h.particles.size(); ++i) {
    if (!h.central(i)) continue;
    sum += wall.share()[i];
    if (h.particles.position[i][D - 1] < kSpacing) first = wall.share()[i];
  }
  EXPECT_NEAR(sum, 0.85, 1e-9);
  EXPECT_GT(first, 0.5 * 0.85);  // most of it on the first row; the kernel reaches 2.4 l0
}

TYPED_TEST(SphSlipWallTest, RawSharesOfADeepWallAreTheWholeShearFlux) {
  // The derivation's check: with every wall layer the kernel reaches (3 at 2h = 2.4 l0) the raw
  // parts g_ij of one wall column add up to one (the wall area l0^(d-1) in units of l0^(d-1)),
  // within the SPH viscous term's own lattice error (its Laplacian is within 3 % on a lattice,
  // docs/wcsph.md).
  constexpr int D = TypeParam::value;
  HalfSpace<D> h(15, 4, -1, 3);
  const double eta2 = 0.01 * h.kernel.h * h.kernel.h;
  double total = 0.0;  // over the wall column below the centre, x = l0/2
  for (std::size_t j = 0; j < h.particles.size(); ++j) {
    if (h.particles.type[j] != ParticleType::Wall) continue;
    bool below = true;
    for (int a = 0; a + 1 < D; ++a)
      below = below && std::abs(h.particles.position[j][a] - 0.5 * kSpacing) < 1e-9;
    if (!below) continue;
    for (std::size_t i = 0; i < h.particles.size(); ++i) {
      if (h.particles.type[i] != ParticleType::Fluid) continue;
      const Vec<D> r = h.particles.position[i] - h.particles.position[j];
      total += kSpacing * 2.0 * std::pow(kSpacing, D) * -r.dot(h.kernel.gradient(r)) /
               (r.squaredNorm() + eta2) * r[D - 1];
    }
  }
  EXPECT_NEAR(total, 1.0, 0.03);
}

TYPED_TEST(SphSlipWallTest, SemiImplicitDragIsTheSlipLawAlongTheWallOnly) {
  constexpr int D = TypeParam::value;
  HalfSpace<D> h(15, 5, -1);
  for (std::size_t i = 0; i < h.particles.size(); ++i)
    if (h.particles.type[i] == ParticleType::Fluid) h.particles.velocity[i][D - 1] = 0.05;
  SphSlipWall<D> wall(tribological(), 1.0);
  wall.set_wall_normals(h.particles, h.box, h.kernel);
  wall.update(h.particles, h.search, h.kernel, kRepulsion, kSpacing, h.density, h.gradient);
  const double dt = 1e-3;
  auto u = h.particles.velocity;
  wall.apply(dt, h.particles, u);
  int checked = 0;
  for (std::size_t i = 0; i < h.particles.size(); ++i) {
    EXPECT_EQ(wall.slipping()[i], h.particles.type[i] == ParticleType::Wall);
    if (!h.central(i) || wall.share()[i] <= 0.0) continue;
    // tau = k V + tau_0 at V = 0.2 m/s (the sliding speed, the normal 0.05 m/s left out) on
    // the share f_i of the area l0^(d-1), per mass rho l0^d; implicit on u_t.
    const double rate = wall.share()[i] * (893.0 + 251.0 / 0.2) / (2000.0 * kSpacing);
    EXPECT_NEAR(wall.drag_rate()[i], rate, 1e-12 * rate);
    EXPECT_NEAR(u[i][0], 0.2 / (1.0 + dt * rate), 1e-12);
    EXPECT_NEAR(u[i][D - 1], 0.05, 1e-12);
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

TYPED_TEST(SphSlipWallTest, RepulsionIsTheSameWhereverAlongTheWall) {
  // Monaghan's force summed over the wall row depends on where the fluid particle sits along
  // it (the corrugation that drove the pipe's acoustic mode, slip_wall.hpp); the slipping
  // wall's repulsion is that of one particle at the row's distance: 0.2 l0 inside r0 here.
  constexpr int D = TypeParam::value;
  const Vec<D> expected = kRepulsion.acceleration<D>(kSpacing * Vec<D>::Unit(D - 1));
  ASSERT_GT(expected[D - 1], 0.0);
  for (double shift : {0.0, 0.2, 0.5, 0.8}) {
    HalfSpace<D> h(15, 3, -1, 1, shift);
    SphSlipWall<D> wall(tribological(), 1.0);
    wall.set_wall_normals(h.particles, h.box, h.kernel);
    wall.update(h.particles, h.search, h.kernel, kRepulsion, kSpacing, h.density, h.gradient);
    for (std::size_t i = 0; i < h.particles.size(); ++i) {
      const auto& x = h.particles.position[i];
      bool inner = h.particles.type[i] == ParticleType::Fluid && x[D - 1] < kSpacing;
      for (int a = 0; a + 1 < D; ++a) inner = inner && std::abs(x[a]) < 1.5 * kSpacing;
      if (!inner) continue;
      EXPECT_NEAR((wall.repulsion()[i] - expected).norm(), 0.0, 1e-9 * expected.norm())
          << "shift " << shift;
    }
  }
}

TYPED_TEST(SphSlipWallTest, MovingWallsDoNotSlip) {
  constexpr int D = TypeParam::value;
  HalfSpace<D> h(7, 4, 0);
  SphSlipWall<D> wall(tribological(), 1.0);
  wall.set_wall_normals(h.particles, h.box, h.kernel);
  wall.update(h.particles, h.search, h.kernel, kRepulsion, kSpacing, h.density, h.gradient);
  auto u = h.particles.velocity;
  wall.apply(1e-3, h.particles, u);
  for (std::size_t i = 0; i < h.particles.size(); ++i) {
    EXPECT_EQ(wall.slipping()[i], 0);
    EXPECT_EQ(wall.drag_rate()[i], 0.0);
    EXPECT_EQ(u[i], h.particles.velocity[i]);
  }
}

/// The L-box of the thesis in 2D (one wall layer, as WCSPH builds it) with its slipping walls.
struct SlippingLBox {
  CaseParticles<2> built = build_lflow<2>(LFlowParams{}, kSpacing, 1);
  CubicSpline<2> kernel{1.2 * kSpacing};
  SphSlipWall<2> wall{tribological(), 1.0};
  SlippingLBox() { wall.set_wall_normals(built.particles, built.domain, kernel); }
};

TEST(SphSlipWallCorners, TheLBoxsFourCornersAndNothingElseAreCornerParticles) {
  // The spread of a straight row has one zero eigenvalue; at a right-angled corner of the
  // lattice the two are equal. The box has three inner corners (the vertical room's foot, the
  // horizontal room's two far ones) and one re-entrant corner (the gate's top).
  SlippingLBox box;
  std::vector<Vec<2>> corners;
  const auto& q = box.built.particles;
  for (std::size_t j = 0; j < q.size(); ++j)
    if (box.wall.corner_wall()[j]) corners.push_back(q.position[j]);
  const double h = 0.5 * kSpacing;
  const std::vector<Vec<2>> expected = {
      {-h, -h}, {0.72 + h, -h}, {0.12 + h, 0.08 + h}, {0.72 + h, 0.08 + h}};
  ASSERT_EQ(corners.size(), expected.size());
  for (const auto& e : expected) {
    bool found = false;
    for (const auto& c : corners) found = found || (c - e).norm() < 1e-9;
    EXPECT_TRUE(found) << "no corner particle at " << e.transpose();
  }
}

TEST(SphSlipWallCorners, AParticlePushedIntoACornerIsPushedBackOutOfIt) {
  // The fluid particle in the vertical room's foot at its lattice place (l0/2, l0/2) sits at r0
  // from both walls: no force. Moved 0.3 l0 toward the corner along the diagonal, it must be
  // pushed back along it, by both walls alike; and moved toward the gate's top corner from
  // below (where the mean normal of the ceiling and the vertical wall is tilted, the case
  // that failed at the first step), pushed away from that corner.
  SlippingLBox box;
  auto& q = box.built.particles;
  const RepulsiveWall repulsion{12.26, kSpacing};
  auto push = [&](const Vec<2>& from, const Vec<2>& to) {
    std::size_t moved = q.size();
    for (std::size_t i = 0; i < q.size(); ++i)
      if (q.type[i] == ParticleType::Fluid && (q.position[i] - from).norm() < 1e-9) moved = i;
    EXPECT_LT(moved, q.size());
    auto particles = q;
    particles.position[moved] = to;
    NeighborSearch<2> search(box.built.domain, box.kernel.support());
    search.build(particles.position, std::vector<std::uint8_t>(particles.size(), 1));
    std::vector<double> density(particles.size(), 2000.0);
    std::vector<Eigen::Matrix2d> gradient(particles.size(), Eigen::Matrix2d::Zero());
    box.wall.update(particles, search, box.kernel, repulsion, kSpacing, density, gradient);
    EXPECT_TRUE(box.wall.in_corner()[moved]);
    return Vec<2>(box.wall.repulsion()[moved]);
  };
  const Vec<2> foot(0.5 * kSpacing, 0.5 * kSpacing);
  EXPECT_NEAR(push(foot, foot).norm(), 0.0, 1e-9);
  const Vec<2> in = push(foot, foot - Vec<2>(0.3, 0.3) * kSpacing);
  EXPECT_GT(in[0], 0.0);
  EXPECT_NEAR(in[0], in[1], 1e-9 * in.norm());
  // Below the gate's top (0.12, 0.08): the fluid particle at (0.115, 0.075), moved up-right.
  const Vec<2> gate_top(0.12, 0.08);
  const Vec<2> below(0.115, 0.075);
  const Vec<2> moved = below + Vec<2>(0.3, 0.3) * kSpacing;
  const Vec<2> out = push(below, moved);
  EXPECT_LT(out.dot(gate_top - moved), 0.0) << out.transpose();
}

TEST(SphSlipWallCorners, ALatticeCirclePipeHasNoCorners) {
  // The 3D pipe's wall is a lattice circle: its staircase must keep the smooth repulsion that
  // the pipe's results rest on (docs/wcsph.md), at 10 and 5 mm.
  for (double l0 : {0.01, 0.005}) {
    PipeParams p;
    auto built = build_pipe<3>(p, 0.01, l0, 1);
    CubicSpline<3> kernel{1.2 * l0};
    SphSlipWall<3> wall{tribological(), built.wall_area_per_particle};
    wall.set_wall_normals(built.particles, built.domain, kernel);
    for (std::size_t j = 0; j < built.particles.size(); ++j)
      EXPECT_FALSE(wall.corner_wall()[j]) << "at " << built.particles.position[j].transpose();
  }
}

}  // namespace
}  // namespace freshflow
