// Every rheology law: stress monotone in the shear rate, and its limits.

#include "models/rheology/rheology.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace freshflow {
namespace {

std::vector<Rheology> every_law() {
  // VGM with Table 3.3's series 2 constants.
  return {Newtonian{{2.5}}, RegularizedBingham{{50.0, 200.0, 100.0}},
          RegularizedBingham{{50.0, 0.0, 100.0}},
          Vgm{{85.4, 0.192, 1.9, 0.132, 0.096, 198.0, true}}};
}

TEST(Rheology, EveryLawHasAMonotoneStressAndAPositiveViscosity) {
  // At a fixed state (a pressure of 5 kPa, just entering shear failure).
  for (const auto& law : every_law()) {
    std::visit(
        [](const auto& l) {
          double previous = -1.0;
          for (double rate = 1e-8; rate < 1e4; rate *= 1.3) {
            const double mu = effective_viscosity(l, {rate, 5000.0, 0.0});
            EXPECT_GT(mu, 0.0) << l.name;
            EXPECT_GT(mu * rate, previous) << l.name << " at " << rate << " 1/s";
            previous = mu * rate;
          }
        },
        law);
  }
}

TEST(Rheology, BinghamWithoutYieldStressIsNewtonian) {
  const RegularizedBingham b{{50.0, 0.0, 100.0}};
  for (double rate : {0.0, 1e-6, 0.1, 10.0}) EXPECT_DOUBLE_EQ(b.viscosity(rate), 50.0);
}

TEST(Rheology, RegularizedBinghamTendsToTheIdealLawAsBetaGrows) {
  // Ideal Bingham stress tau_b + mu_b gamma_dot (3.14); the regularized one is short of it by
  // tau_b exp(-beta gamma_dot), so the error at a fixed rate falls as beta grows.
  const double rate = 0.05, mu = 50.0, tau = 200.0;
  double previous = INFINITY;
  for (double beta : {10.0, 100.0, 1000.0}) {
    const RegularizedBingham b{{mu, tau, beta}};
    const double error = std::abs(b.stress(rate) - (tau + mu * rate));
    EXPECT_NEAR(error, tau * std::exp(-beta * rate), 1e-9 * tau);
    EXPECT_LT(error, previous);
    previous = error;
  }
}

TEST(Rheology, RegularizedBinghamIsFiniteAtRest) {
  const RegularizedBingham b{{50.0, 200.0, 100.0}};
  EXPECT_DOUBLE_EQ(b.viscosity(0.0), 50.0 + 200.0 * 100.0);  // mu_b + tau_b beta
  // (1 - e^-x)/x = 1 - x/2 + ..., x = beta gamma_dot = 1e-7: short by tau_b beta x/2 = 1e-3 Pa s.
  EXPECT_NEAR(b.viscosity(1e-9), 50.0 + 200.0 * 100.0 - 1e-3, 1e-6);
}

TEST(Rheology, PlasticViscosityOfEachLaw) {
  EXPECT_DOUBLE_EQ(plastic_viscosity(Newtonian{{2.5}}), 2.5);
  EXPECT_DOUBLE_EQ(plastic_viscosity(RegularizedBingham{{50.0, 200.0, 100.0}}), 50.0);
  EXPECT_DOUBLE_EQ(plastic_viscosity(Vgm{{85.4, 0.192, 1.9, 0.132, 0.096, 198.0, true}}), 85.4);
}

}  // namespace
}  // namespace freshflow
