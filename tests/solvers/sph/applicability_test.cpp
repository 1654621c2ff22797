// WCSPH's applicability, thesis (3.31)-(3.34): the thesis's own numbers for the L-flow mortars,
// and the warnings.

#include "solvers/sph/applicability.hpp"

#include <gtest/gtest.h>

#include "solvers/sph/tait_eos.hpp"

namespace freshflow {
namespace {

ApplicabilityInput mortar(double density, double mu_b, double tau_b, double length) {
  ApplicabilityInput in;
  in.density = density;
  in.gravity = 9.81;
  in.length = length;
  in.plastic_viscosity = mu_b;
  in.yield_stress = tau_b;
  in.sound_speed = thesis_sound_speed(9.81, length);
  return in;
}

TEST(Applicability, ThesisMortarsAtAQuarterMetre) {
  // Thesis 3.6 (Table 3.3's Bingham constants, L = 0.25 m): u_max = 1.4, 6.5, 12.3 m/s against
  // the limit 2.2 m/s; only series 1 satisfies (3.34).
  const auto s1 = assess_applicability(mortar(2039, 267.6, 1112.6, 0.25));
  const auto s2 = assess_applicability(mortar(2065, 85.7, 296.1, 0.25));
  const auto s3 = assess_applicability(mortar(2091, 47.1, 256.1, 0.25));
  EXPECT_NEAR(*s1.estimate, 1.4, 0.05);
  EXPECT_NEAR(*s2.estimate, 6.5, 0.1);
  EXPECT_NEAR(*s3.estimate, 12.3, 0.1);
  EXPECT_NEAR(s1.limit_speed, 2.2, 0.05);
  EXPECT_TRUE(s1.estimate_within());
  EXPECT_FALSE(s2.estimate_within());
  EXPECT_FALSE(s3.estimate_within());
  EXPECT_FALSE(estimate_warning(s1));
  ASSERT_TRUE(estimate_warning(s2));
  EXPECT_NE(estimate_warning(s2)->find("(3.34)"), std::string::npos);
}

TEST(Applicability, NoFlowBelowTheYieldStressAndNoEstimateWithoutGravity) {
  EXPECT_EQ(bingham_speed_estimate(mortar(2000, 50, 1e5, 0.25)), 0.0);
  auto in = mortar(2000, 50, 10, 0.25);
  in.gravity = 0.0;
  in.sound_speed = 0.5;
  const auto a = assess_applicability(in);
  EXPECT_FALSE(a.estimate);
  EXPECT_TRUE(a.estimate_within());
  EXPECT_FALSE(measured_speed_warning(a, 0.05));
  ASSERT_TRUE(measured_speed_warning(a, 0.06));
  EXPECT_NE(measured_speed_warning(a, 0.06)->find("Mach"), std::string::npos);
}

}  // namespace
}  // namespace freshflow
