// The fineness modulus against the thesis's value and hand-counted sieve sums.

#include "aggregate/fineness_modulus.hpp"

#include <gtest/gtest.h>

namespace freshflow::aggregate {
namespace {

TEST(FinenessModulus, ThesisGradingGives672) {
  // Section 4.4.1/4.4.3: 5-10/10-15/15-20 mm at 28/36/36 % -> 6.72. Retained: 80, 40, 20 mm:
  // 0 %; 10 mm: 72 %; 5 mm and the five finer sieves: 100 %: (72 + 600) / 100.
  EXPECT_NEAR(fineness_modulus({{0.0075, 0.28}, {0.0125, 0.36}, {0.0175, 0.36}}), 6.72, 1e-12);
}

TEST(FinenessModulus, SievesRetainGrainsOfTheirSizeOrLarger) {
  // One grain of 20 mm: retained on 20, 10, 5 and the five finer: 8 sieves, FM 8.
  EXPECT_NEAR(fineness_modulus({{0.020, 1.0}}), 8.0, 1e-12);
  // Just under 20 mm it passes the 20 mm sieve: 7.
  EXPECT_NEAR(fineness_modulus({{0.0199, 1.0}}), 7.0, 1e-12);
  // Half 100 mm, half 3 mm (retained on 2.5 mm and finer: 5 sieves): (10 + 5) / 2.
  EXPECT_NEAR(fineness_modulus({{0.1, 2.0}, {0.003, 2.0}}), 7.5, 1e-12);
  // The volumes' unit does not matter, only their ratios.
  EXPECT_NEAR(fineness_modulus({{0.0075, 28.0}, {0.0125, 36.0}, {0.0175, 36.0}}), 6.72, 1e-12);
}

TEST(FinenessModulus, NoVolumeIsZero) {
  EXPECT_EQ(fineness_modulus({}), 0.0);
}

}  // namespace
}  // namespace freshflow::aggregate
