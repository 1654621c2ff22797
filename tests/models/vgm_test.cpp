// The simplified VGM law (3.18)-(3.19) and its shearing clock, against the formulas by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "models/rheology/rheology.hpp"
#include "models/rheology/shearing_clock.hpp"

namespace freshflow {
namespace {

/// Table 3.3, series 2.
Vgm::Params series2() {
  return {85.4, 0.192, 1.9, 0.132, 0.096, 198.0, true};
}

TEST(Vgm, FailureStressGrowsWithTheNormalStressByTheFrictionOfTheContacts) {
  const Vgm law{series2()};
  // tau_f = sigma_n tan(theta_f + phi) + C_w1 (3.19) at the start of failure.
  EXPECT_NEAR(law.failure_stress(5000.0, 0.132), 5000.0 * std::tan(0.228) + 198.0, 1e-9);
  EXPECT_NEAR(law.failure_stress(5000.0, 0.132), 1358.17, 0.01);  // 5000 x 0.23203 + 198
  // A tension is no normal stress: the skeleton does not hold the grains together.
  EXPECT_DOUBLE_EQ(law.failure_stress(-300.0, 0.132), 198.0);
}

TEST(Vgm, BelowTheFailureRateTheStressIsTheStraightLineToTauF) {
  const Vgm law{series2()};
  const double sigma = 3000.0, tau_f = law.failure_stress(sigma, 0.132);
  for (double rate : {1e-6, 0.01, 0.1, 0.19}) {
    EXPECT_NEAR(law.stress(rate, sigma, 0.0), tau_f * rate / 0.192, 1e-9 * tau_f);
    // No clock runs before failure: a stale shearing time changes nothing.
    EXPECT_DOUBLE_EQ(law.viscosity(rate, sigma, 7.0), law.viscosity(rate, sigma, 0.0));
  }
}

TEST(Vgm, InShearFailureItIsBinghamWithTheContactAngleOfTheShearingTime) {
  const Vgm law{series2()};
  const double rate = 2.0, sigma = 4000.0, t = 0.3;
  const double theta = 0.132 * std::exp(-1.9 * rate * t);
  const double tau = 85.4 / std::cos(theta) * rate + sigma * std::tan(theta + 0.096) + 198.0;
  EXPECT_NEAR(law.stress(rate, sigma, t), tau, 1e-9 * tau);
  // A long shearing time wears the contact angle off: mu0 gamma_dot + sigma tan(phi) + C_w1.
  EXPECT_NEAR(law.stress(rate, sigma, 1e3), 85.4 * rate + sigma * std::tan(0.096) + 198.0, 1e-6);
}

TEST(Vgm, WithoutPressureDependenceItIsTheIdealBinghamLawAboveTheFailureRate) {
  auto p = series2();
  p.pressure_dependence = false;
  p.kappa = 0.0;
  const Vgm law{p};
  // tau = C_w1 + (mu0 / cos theta_f) gamma_dot (3.14) at any pressure and shearing time.
  const double mu_b = 85.4 / std::cos(0.132), tau_b = 198.0;
  for (double sigma : {0.0, 5000.0, 1e5})
    for (double rate : {0.192, 1.0, 30.0})
      for (double t : {0.0, 2.0})
        EXPECT_NEAR(law.stress(rate, sigma, t), tau_b + mu_b * rate, 1e-9 * (tau_b + mu_b * rate));
  // ... and below it, the law's own linear regularization up to tau_b.
  EXPECT_NEAR(law.stress(0.096, 5000.0, 0.0), 0.5 * tau_b, 1e-9);
  // Table 3.3: mu0 / cos(theta_f) is the Bingham plastic viscosity measured (85.7 Pa s).
  EXPECT_NEAR(mu_b, 85.7, 0.5);
}

TEST(Vgm, ShearingClockRunsInFailureAndResetsBelowIt) {
  Particles<2> particles;
  for (int k = 0; k < 3; ++k) particles.add({Vec<2>(k, 0.0)});
  particles.add({Vec<2>(3, 0.0), ParticleType::Wall, 0});
  const std::vector<Material> materials{{2065.0, Vgm{series2()}}};
  std::vector<double> rate{1.0, 0.1, 5.0, 5.0};
  advance_shearing_time(particles, rate, materials, 0.002);
  advance_shearing_time(particles, rate, materials, 0.002);
  EXPECT_DOUBLE_EQ(particles.shearing_time[0], 0.004);
  EXPECT_DOUBLE_EQ(particles.shearing_time[1], 0.0);  // below gamma_dot_f: never started
  EXPECT_DOUBLE_EQ(particles.shearing_time[3], 0.0);  // walls keep no clock
  rate[0] = 0.05;                                     // falls back below failure
  advance_shearing_time(particles, rate, materials, 0.002);
  EXPECT_DOUBLE_EQ(particles.shearing_time[0], 0.0);
  EXPECT_DOUBLE_EQ(particles.shearing_time[2], 0.006);
  // Other laws keep no clock.
  const std::vector<Material> bingham{{2065.0, RegularizedBingham{{85.7, 296.1, 100.0}}}};
  advance_shearing_time(particles, rate, bingham, 0.002);
  EXPECT_DOUBLE_EQ(particles.shearing_time[2], 0.006);
}

}  // namespace
}  // namespace freshflow
