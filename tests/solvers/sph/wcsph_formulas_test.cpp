// The WCSPH formulas: the Tait EOS (3.9) and (3.31), the time-step formulas (3.26)-(3.28) with
// the viscous limit and the clipping to an event, the viscous term (3.6) on a lattice, and the
// gradient correction's inverse on a lattice and on a single row of particles.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solvers/corrected_gradient.hpp"
#include "solvers/sph/cubic_spline.hpp"
#include "solvers/sph/sph_operators.hpp"
#include "solvers/sph/tait_eos.hpp"
#include "solvers/sph/time_step.hpp"

namespace freshflow {
namespace {

TEST(TaitEos, PressureDensityAndSoundSpeed) {
  const TaitEos eos{1000.0, 20.0, 7.0};
  EXPECT_DOUBLE_EQ(eos.stiffness(), 1000.0 * 400.0 / 7.0);
  EXPECT_EQ(eos.pressure(1000.0), 0.0);
  EXPECT_NEAR(eos.pressure(1010.0), eos.stiffness() * (std::pow(1.01, 7.0) - 1.0), 1e-9);
  EXPECT_NEAR(eos.density(eos.pressure(1003.0)), 1003.0, 1e-9);
  // c^2 = dP/drho, and c0 at rho0.
  const double e = 1e-4;
  const double slope = (eos.pressure(1005.0 + e) - eos.pressure(1005.0 - e)) / (2 * e);
  EXPECT_NEAR(eos.sound_speed(1005.0), std::sqrt(slope), 1e-6);
  EXPECT_DOUBLE_EQ(eos.sound_speed(1000.0), 20.0);
  EXPECT_LT(eos.pressure(990.0), 0.0);  // tension below rho0
}

TEST(TaitEos, ThesisSoundSpeed) {
  // Thesis 3.6: an L-box fill of 0.25 m gives c0 = 22.1 m/s by (3.31).
  EXPECT_NEAR(thesis_sound_speed(9.81, 0.25), 22.1, 0.05);
  EXPECT_DOUBLE_EQ(thesis_sound_speed(9.81, 0.25) / 10.0, std::sqrt(2 * 9.81 * 0.25));
}

TEST(TimeStep, Formulas) {
  EXPECT_DOUBLE_EQ(force_step(0.012, 9.81), std::sqrt(0.012 / 9.81));
  EXPECT_TRUE(std::isinf(force_step(0.012, 0.0)));
  EXPECT_DOUBLE_EQ(courant_viscous_step(0.012, 24.0, 1.0), 0.012 / 25.0);
  EXPECT_DOUBLE_EQ(viscous_step(0.0048, 2354.0, 397.0, 0.125),
                   0.125 * 0.0048 * 0.0048 * 2354.0 / 397.0);
  EXPECT_TRUE(std::isinf(viscous_step(0.01, 1000.0, 0.0, 0.125)));
}

TEST(TimeStep, ClipsToLandOnTheEventWithoutASliver) {
  auto c = clip_to_event(1e-4, 1e-3);
  EXPECT_EQ(c.dt, 1e-4);
  EXPECT_FALSE(c.lands);
  c = clip_to_event(1e-4, 1.5e-4);  // more than half: take half, then land
  EXPECT_DOUBLE_EQ(c.dt, 0.75e-4);
  EXPECT_FALSE(c.lands);
  c = clip_to_event(1e-4, 0.75e-4);
  EXPECT_DOUBLE_EQ(c.dt, 0.75e-4);
  EXPECT_TRUE(c.lands);
}

TEST(ViscousTerm, IsMuOverRhoTimesTheLaplacianOfAQuadraticField) {
  // u = (y^2, 0): (mu/rho) lap u = (2 mu/rho, 0), on a full lattice.
  const double dx = 0.01, rho = 1000.0, mu = 2.0, m = rho * dx * dx;
  const CubicSpline<2> w(1.2 * dx);
  const Vec<2> xi(0.0, 0.003);
  const Vec<2> ui(xi[1] * xi[1], 0.0);
  Vec<2> a = Vec<2>::Zero();
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      const Vec<2> xj = xi + Vec<2>(i * dx, j * dx);
      if (i == 0 && j == 0) continue;
      const Vec<2> uj(xj[1] * xj[1], 0.0);
      const Vec<2> r_ij = xi - xj;
      a += sph::viscous_term<2>(m, mu, rho, mu, rho, r_ij, ui - uj, w.gradient(r_ij), w.h);
    }
  EXPECT_NEAR(a[0], 2.0 * mu / rho, 0.03 * 2.0 * mu / rho);
  EXPECT_NEAR(a[1], 0.0, 1e-12);
}

TEST(PressureTerm, UniformPressureExertsNoForceInside) {
  const double dx = 0.01, rho = 1000.0, m = rho * dx * dx;
  const CubicSpline<2> w(1.2 * dx);
  Vec<2> a = Vec<2>::Zero();
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      if (i || j)
        a += sph::pressure_term<2>(m, 500.0, rho, 500.0, rho, w.gradient(Vec<2>(i * dx, j * dx)));
  EXPECT_NEAR(a.norm(), 0.0, 1e-9);
  // A linear pressure P = -rho g y gives -grad P / rho = (0, g) in the interior.
  const double g = 9.81;
  a.setZero();
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      if (i || j) {
        const double pj = -rho * g * (j * dx) + 1000.0;
        a += sph::pressure_term<2>(m, 1000.0, rho, pj, rho, w.gradient(Vec<2>(-i * dx, -j * dx)));
      }
  EXPECT_NEAR(a[0], 0.0, 1e-9);
  EXPECT_NEAR(a[1], g, 0.02 * g);
}

/// G = F M^-1 at the origin from neighbours at `offsets` (multiples of dx) for u = A x.
Eigen::Matrix2d corrected_gradient(const std::vector<Vec<2>>& offsets, const Eigen::Matrix2d& A) {
  const double dx = 0.01;
  const CubicSpline<2> w(1.2 * dx);
  Eigen::Matrix2d moment = Eigen::Matrix2d::Zero(), flux = Eigen::Matrix2d::Zero();
  for (const Vec<2>& k : offsets) {
    const Vec<2> r_ij = -dx * k;  // x_i = 0, x_j = dx k
    const Vec<2> grad = w.gradient(r_ij);
    moment -= dx * dx * r_ij * grad.transpose();
    flux -= dx * dx * (A * r_ij) * grad.transpose();  // u_i - u_j = A r_ij
  }
  return flux * resolved_inverse<2>(moment, 1e-2);
}

TEST(GradientCorrection, ExactForALinearFieldOnALatticeAndAlongARow) {
  Eigen::Matrix2d A;
  A << 0.3, -1.2, 2.0, 0.7;
  std::vector<Vec<2>> lattice, half, row;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) {
      if (i == 0 && j == 0) continue;
      lattice.emplace_back(i, j);
      if (j >= 0) half.emplace_back(i, j);  // a free surface: one side missing
    }
  for (int j = -3; j <= 3; ++j)
    if (j != 0) row.emplace_back(0.0, j + 1e-3 * j * j);  // a strand, a hair off straight
  EXPECT_NEAR((corrected_gradient(lattice, A) - A).norm(), 0.0, 1e-9);
  EXPECT_NEAR((corrected_gradient(half, A) - A).norm(), 0.0, 1e-9);
  // Along a row only d/dy is resolved: G = A e_y e_y^T, the gradient across it zero instead of
  // the strand's tiny x offsets amplified (M's smallest eigenvalue is 1e-6 of its largest).
  Eigen::Matrix2d along = Eigen::Matrix2d::Zero();
  along.col(1) = A.col(1);
  EXPECT_NEAR((corrected_gradient(row, A) - along).norm(), 0.0, 1e-3 * A.norm());
}

}  // namespace
}  // namespace freshflow
