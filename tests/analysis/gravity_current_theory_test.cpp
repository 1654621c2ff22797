// Huppert's (1982) viscous gravity current (analysis/gravity_current_theory.hpp): the constant
// eta_N, a hand value of the front, the area the profile holds, and the lubrication equation
// at the back wall.

#include "analysis/gravity_current_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace freshflow {
namespace {

TEST(GravityCurrentTheory, FrontConstantIsHupperts1411) {
  // Huppert's 1.411, to its printed digits.
  EXPECT_NEAR(huppert_front_constant(), 1.411, 5e-4);
}

TEST(GravityCurrentTheory, FrontMatchesAHandValue) {
  // A = 0.02 m^2, nu = 0.17 m^2/s, g = 9.81 m/s^2, t = 10 s: g A^3 t / (3 nu) = 1.5388e-3 m^5,
  // its fifth root 0.27382 m, times 1.411: 0.38636 m (1.411 is rounded: 2e-4 relative).
  const auto c = huppert_current_2d(0.02, 0.17, 9.81, 10.0);
  EXPECT_NEAR(c.front_m, 0.38636, 2e-4 * 0.38636);
  // The front grows as t^(1/5): 32 times the time, twice the length.
  EXPECT_NEAR(huppert_current_2d(0.02, 0.17, 9.81, 320.0).front_m, 2.0 * c.front_m, 1e-12);
}

TEST(GravityCurrentTheory, ProfileHoldsTheAreaAndMeetsTheLubricationEquation) {
  const double area = 0.02, nu = 0.17, g = 9.81, t = 10.0;
  const auto c = huppert_current_2d(area, nu, g, t);
  // h = h0 (1 - y^2)^(1/3) over [0, x_N]: int_0^1 (1 - y^2)^(1/3) dy by the midpoint rule (its
  // end singularity in the derivative costs it about 1e-5 at 10^5 panels).
  double shape = 0.0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) shape += std::cbrt(1.0 - std::pow((k + 0.5) / n, 2)) / n;
  EXPECT_NEAR(c.back_height_m * c.front_m * shape, area, 1e-4 * area);
  // At x = 0: h_t = (g / (3 nu)) (h^3 h_x)_x with h ~ h0 (1 - x^2 / (3 x_N^2)) there and
  // h0 ~ t^(-1/5) gives -h0 / (5 t) = -(g / (3 nu)) 2 h0^4 / (3 x_N^2), i.e.
  // h0^3 / x_N^2 = 9 nu / (10 g t).
  EXPECT_NEAR(std::pow(c.back_height_m, 3) / (c.front_m * c.front_m), 0.9 * nu / (g * t),
              1e-12 * nu / (g * t));
  EXPECT_EQ(huppert_current_2d(area, nu, g, 0.0).front_m, 0.0);
}

}  // namespace
}  // namespace freshflow
