// The Bingham deposit on a no-slip floor (analysis/bingham_deposit_theory.hpp): the plane
// deposit against a hand value and its own static balance, and the channel deposit against an
// independent integration of its ODE and against the plane one as the channel widens.

#include "analysis/bingham_deposit_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace freshflow {
namespace {

constexpr double kRho = 2354.0, kG = 9.81;

TEST(BinghamDepositTheory, PlaneDepositMatchesAHandValue) {
  // A = 0.08 x 0.08 m, tau_0 = 55.4 Pa, rho g = 23092.7 Pa/m: (3A/2)^(2/3) = 0.0096^(2/3) =
  // 0.045170 m^(4/3), (rho g / (2 tau_0))^(1/3) = 208.42^(1/3) = 5.9290 m^(-1/3): x_f = 0.26781 m;
  // h(0) = sqrt(2 x 55.4 x 0.26781 / 23092.7) = 0.035846 m.
  const auto d = bingham_deposit_2d(0.0064, 55.4, kRho, kG);
  EXPECT_NEAR(d.runout_m, 0.26781, 1e-5);
  EXPECT_NEAR(d.back_height_m, 0.035846, 1e-6);
  // The parabola's area, 2/3 h(0) x_f, is the column's.
  EXPECT_NEAR(2.0 / 3.0 * d.back_height_m * d.runout_m, 0.0064, 1e-12);
}

TEST(BinghamDepositTheory, PlaneDepositHoldsTheYieldStressOnTheFloorEverywhere) {
  // rho g h |dh/dx| = tau_0 at every x of the deposit (a central difference), 0 beyond x_f.
  const double tau = 55.4;
  const auto d = bingham_deposit_2d(0.0064, tau, kRho, kG);
  for (double x : {0.01, 0.1, 0.2, 0.26}) {
    const double dx = 1e-7;
    const double h = bingham_deposit_height_2d(x, d.runout_m, tau, kRho, kG);
    const double slope = (bingham_deposit_height_2d(x + dx, d.runout_m, tau, kRho, kG) -
                          bingham_deposit_height_2d(x - dx, d.runout_m, tau, kRho, kG)) /
                         (2 * dx);
    EXPECT_NEAR(-kRho * kG * h * slope, tau, 1e-5 * tau) << "x = " << x;
  }
  EXPECT_NEAR(bingham_deposit_height_2d(0.0, d.runout_m, tau, kRho, kG), d.back_height_m, 1e-15);
  EXPECT_EQ(bingham_deposit_height_2d(0.3, d.runout_m, tau, kRho, kG), 0.0);
}

TEST(BinghamDepositTheory, ChannelDepositSolvesItsOde) {
  // dh/dx = -(tau_0 / (rho g)) (1/h + 2/l), integrated here as x(h) by RK4 from the back wall
  // (h = h(0), x = 0) down to the front (h = 0): it must end at x_f and hold the area A.
  const double area = 0.0064, tau = 55.4, width = 0.1, k = tau / (kRho * kG);
  const auto d = bingham_deposit_channel(area, tau, kRho, kG, width);
  const auto dx_dh = [&](double h) { return -1.0 / (k * (1.0 / h + 2.0 / width)); };
  const int n = 20000;
  const double dh = -d.back_height_m / n;
  double x = 0.0, held = 0.0;
  for (int i = 0; i < n; ++i) {
    const double h = d.back_height_m + i * dh;
    const double k1 = dx_dh(h), k2 = dx_dh(h + 0.5 * dh), k3 = k2,
                 k4 = h + dh > 0 ? dx_dh(h + dh) : 0.0;  // dx/dh -> 0 at the front
    const double step = dh / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    held += (h + 0.5 * dh) * step;  // int h dx (dx > 0 towards the front), midpoint in h
    x += step;
  }
  EXPECT_NEAR(x, d.runout_m, 1e-9);
  EXPECT_NEAR(held, area, 1e-6 * area);
  // Hand value from the closed forms, with a = 2/l and u = 1 + a h(0):
  // A = (u^2/2 - 2u + ln u + 3/2) / (k a^3) and x_f = (h(0) - ln(u) / a) / (k a).
  const double a = 2.0 / width, u = 1.0 + a * d.back_height_m;
  EXPECT_NEAR((u * u / 2 - 2 * u + std::log(u) + 1.5) / (k * a * a * a), area, 1e-9 * area);
  EXPECT_NEAR((d.back_height_m - std::log(u) / a) / (k * a), d.runout_m, 1e-9);
  // The side walls hold it back: shorter and higher than the plane deposit.
  const auto plane = bingham_deposit_2d(area, tau, kRho, kG);
  EXPECT_LT(d.runout_m, plane.runout_m);
  EXPECT_GT(d.back_height_m, plane.back_height_m);
}

TEST(BinghamDepositTheory, ChannelDepositTendsToThePlaneOneAsItWidens) {
  const auto plane = bingham_deposit_2d(0.0064, 55.4, kRho, kG);
  const auto wide = bingham_deposit_channel(0.0064, 55.4, kRho, kG, 1e4);
  EXPECT_NEAR(wide.runout_m, plane.runout_m, 1e-5 * plane.runout_m);
  EXPECT_NEAR(wide.back_height_m, plane.back_height_m, 1e-5 * plane.back_height_m);
  const auto infinite = bingham_deposit_channel(0.0064, 55.4, kRho, kG);
  EXPECT_EQ(infinite.runout_m, plane.runout_m);
}

}  // namespace
}  // namespace freshflow
