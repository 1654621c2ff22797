// What must hold for every rheology law, run over the alternatives of `Rheology` (generated
// from the variant type): a monotone stress, the facts it reports (plastic viscosity and
// unloaded yield stress) matching its viscosity at high shear, the Newtonian limit at zero
// yield stress, and its schema read back from a case file to the same law.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <set>

#include "models/rheology/rheology_reader.hpp"
#include "support/law_samples.hpp"

namespace freshflow {
namespace {

template <class Law>
class EveryRheologyLaw : public ::testing::Test {
 protected:
  Law sample() const { return Law::from_values(testing::sample_values(Law::schema())); }
};
TYPED_TEST_SUITE(EveryRheologyLaw, testing::AlternativesOf<Rheology>::type);

TYPED_TEST(EveryRheologyLaw, StressIsNonDecreasingInTheShearRate) {
  // At a fixed state entering shear: VGM's contact angle decays with the shearing time (3.18),
  // which softens a sheared material on purpose, so the curve is taken at t - t_f = 0.
  const auto law = this->sample();
  for (double pressure : {0.0, 5000.0}) {
    double previous = 0.0;
    for (double rate = 1e-8; rate < 1e4; rate *= 1.3) {
      const double tau = law.viscosity(RheologyPoint{rate, pressure, 0.0}) * rate;
      EXPECT_GE(tau, previous) << TypeParam::name << " at " << rate << " 1/s";
      previous = tau;
    }
  }
}

TYPED_TEST(EveryRheologyLaw, HighShearStressIsPlasticViscosityTimesRatePlusYieldStress) {
  // Unloaded and long sheared (VGM's contact angle decayed): tau -> tau_y + mu_p gamma_dot.
  const auto law = this->sample();
  const Rheology held = law;
  for (double rate : {1e3, 1e4}) {
    const double tau = law.viscosity(RheologyPoint{rate, 0.0, 1e9}) * rate;
    const double expected = unloaded_yield_stress(held) + plastic_viscosity(held) * rate;
    EXPECT_NEAR(tau, expected, 1e-9 * expected) << TypeParam::name;
  }
}

TYPED_TEST(EveryRheologyLaw, WithoutYieldStressIsNewtonianInShearFailure) {
  // Above the samples' failure rates (VGM's gamma_dot_f = 10 1/s), unloaded, long sheared.
  const auto law = this->sample().without_yield_stress();
  EXPECT_EQ(law.unloaded_yield_stress(), 0.0);
  for (double rate = 100.0; rate < 1e4; rate *= 1.7)
    EXPECT_NEAR(law.viscosity(RheologyPoint{rate, 0.0, 1e9}), law.plastic_viscosity(),
                1e-12 * law.plastic_viscosity())
        << TypeParam::name << " at " << rate << " 1/s";
}

TYPED_TEST(EveryRheologyLaw, SchemaRoundTripGivesTheSameLaw) {
  const auto law = this->sample();
  const std::string text = fmt::format("material.rheology = \"{}\"\n", TypeParam::name) +
                           testing::schema_lines(TypeParam::schema(), law.values());
  auto reader = io::CaseReader::from_text(text, "round trip");
  const Rheology read = read_rheology(reader);
  ASSERT_TRUE(std::holds_alternative<TypeParam>(read)) << text;
  EXPECT_EQ(std::get<TypeParam>(read), law) << text;
  EXPECT_TRUE(reader.finish().empty()) << "every key was the law's own";
}

TEST(RheologyLaws, NamesAreTheVariantsAlternativesAndDistinct) {
  const auto names = rheology_names();
  ASSERT_EQ(names.size(), std::variant_size_v<Rheology>);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  EXPECT_EQ(names.front(), "newtonian");
}

TEST(RheologyLaws, AnotherLawsKeyIsSetAsideWithAWarningNamingIt) {
  auto reader = io::CaseReader::from_text(
      "[material]\nrheology = \"newtonian\"\nplastic_viscosity = 2.0\nyield_stress = 5.0\n"
      "[material.vgm]\nc_w1 = 3.0\n",
      "case");
  const Rheology law = read_rheology(reader);
  EXPECT_EQ(std::get<Newtonian>(law).p.viscosity, 2.0);
  const auto warnings = reader.finish();
  ASSERT_EQ(warnings.size(), 2u) << "one per law";
  const std::string all = warnings[0] + "\n" + warnings[1];
  EXPECT_NE(all.find("material.yield_stress belongs to the rheology law \"bingham\", not the "
                     "chosen \"newtonian\": ignored"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("material.vgm.c_w1 belongs to the rheology law \"vgm\""), std::string::npos)
      << all;
}

}  // namespace
}  // namespace freshflow
