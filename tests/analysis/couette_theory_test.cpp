// The exact Couette solutions used as theory: boundary conditions, the torque balance, and the
// Bingham solution's limits.

#include "analysis/couette_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace freshflow {
namespace {

const CouetteCell kTable41{0.05, 0.15, 1.0, 0.0, 100.0};  // thesis Table 4.1

TEST(CouetteTheory, NewtonianMeetsBothWallsAndTheTorqueOfEq42) {
  const CouetteTheory t(kTable41);
  EXPECT_NEAR(t.velocity(0.05), 0.05, 1e-12);
  EXPECT_NEAR(t.velocity(0.15), 0.0, 1e-12);
  const double b = 0.05 * 0.05 * 0.15 * 0.15 / (0.15 * 0.15 - 0.05 * 0.05);
  EXPECT_NEAR(t.torque(), 4.0 * std::numbers::pi * 100.0 * b, 1e-12);
  // The torque balance: 2 pi r^2 mu r d(u/r)/dr is the same at every radius.
  for (double r : {0.06, 0.1, 0.14}) {
    const double h = 1e-6;
    const double dw = (t.velocity(r + h) / (r + h) - t.velocity(r - h) / (r - h)) / (2 * h);
    EXPECT_NEAR(-2.0 * std::numbers::pi * r * r * 100.0 * r * dw, t.torque(), 1e-6 * t.torque());
  }
}

TEST(CouetteTheory, BinghamYieldsInsideItsYieldRadiusAndIsAtRestOutside) {
  CouetteCell cell = kTable41;
  cell.yield_stress = 100.0;
  const CouetteTheory t(cell);
  EXPECT_NEAR(t.velocity(0.05), 0.05, 1e-9);
  ASSERT_LT(t.yield_radius(), 0.15);
  EXPECT_NEAR(t.yield_radius(), std::sqrt(t.torque() / (2.0 * std::numbers::pi * 100.0)), 1e-12);
  EXPECT_EQ(t.velocity(0.5 * (t.yield_radius() + 0.15)), 0.0);
  // In the sheared zone the stress is tau_y + mu_p |r dw/dr| = T/(2 pi r^2).
  const double r = 0.5 * (0.05 + t.yield_radius()), h = 1e-7;
  const double dw = (t.velocity(r + h) / (r + h) - t.velocity(r - h) / (r - h)) / (2 * h);
  EXPECT_NEAR(100.0 + 100.0 * r * std::abs(dw), t.torque() / (2.0 * std::numbers::pi * r * r),
              1e-5);
}

TEST(CouetteTheory, BinghamWithAVanishingYieldStressIsNewtonian) {
  CouetteCell cell = kTable41;
  cell.yield_stress = 1e-9;
  const CouetteTheory bingham(cell), newtonian(kTable41);
  EXPECT_NEAR(bingham.torque(), newtonian.torque(), 1e-6 * newtonian.torque());
  for (double r : {0.06, 0.1, 0.14}) EXPECT_NEAR(bingham.velocity(r), newtonian.velocity(r), 1e-8);
}

TEST(RegularizedCouetteTheory, TendsToTheIdealBinghamAndCreepsOutsideItsYieldRadius) {
  CouetteCell cell = kTable41;
  cell.yield_stress = 100.0;
  const CouetteTheory ideal(cell);
  cell.regularization = 1e5;
  const RegularizedCouetteTheory sharp(cell);
  EXPECT_NEAR(sharp.velocity(0.05), 0.05, 1e-6);
  EXPECT_NEAR(sharp.velocity(0.15), 0.0, 1e-12);
  EXPECT_NEAR(sharp.torque(), ideal.torque(), 1e-3 * ideal.torque());
  for (double r : {0.06, 0.08, 0.1, 0.12}) EXPECT_NEAR(sharp.velocity(r), ideal.velocity(r), 2e-4);
  // beta = 100 s (the default): a lower torque, and a creeping "plug" whose rate g obeys the
  // regularized law mu_b g + tau_b (1 - exp(-beta g)) = T/(2 pi r^2).
  cell.regularization = 100.0;
  const RegularizedCouetteTheory soft(cell);
  EXPECT_LT(soft.torque(), ideal.torque());
  EXPECT_GT(soft.velocity(0.12), 0.0);
  const double r = 0.13, h = 1e-4;
  const double g = -r * (soft.velocity(r + h) / (r + h) - soft.velocity(r - h) / (r - h)) / (2 * h);
  EXPECT_NEAR(100.0 * g - 100.0 * std::expm1(-100.0 * g),
              soft.torque() / (2.0 * std::numbers::pi * r * r), 1e-3 * 66.0);
  // The 1 % criterion of the probe on the exact solutions: 0.0990 m ideal (u ~ (r_y - r)^2),
  // 0.1064 m regularized.
  EXPECT_NEAR(sharp.still_radius(0.01), 0.0990, 5e-4);
  EXPECT_NEAR(soft.still_radius(0.01), 0.1064, 5e-4);
}

TEST(RegularizedCouetteTheory, WithoutAYieldStressIsNewtonian) {
  CouetteCell cell = kTable41;
  cell.regularization = 100.0;
  const RegularizedCouetteTheory reg(cell);
  const CouetteTheory exact(kTable41);
  EXPECT_NEAR(reg.torque(), exact.torque(), 1e-6 * exact.torque());
  for (double r : {0.06, 0.1, 0.14}) EXPECT_NEAR(reg.velocity(r), exact.velocity(r), 1e-6);
}

}  // namespace
}  // namespace freshflow
