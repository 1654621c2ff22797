// What must hold for every wall slip law, run over the alternatives of `SlipLaws` (generated
// from the variant type): its schema read back from a case file to the same WallSlip, and a
// traction that is zero at rest, non-decreasing in the sliding speed and k V + tau_0 for a
// sliding wall (V >= V_reg), thesis (3.20)/(5.1).

#include "models/walls/slip_laws.hpp"

#include <gtest/gtest.h>

#include "support/law_samples.hpp"

namespace freshflow {
namespace {

template <class Law>
class EverySlipLaw : public ::testing::Test {
 protected:
  WallSlip sample() const { return Law::from_values(testing::sample_values(Law::schema())); }
};
TYPED_TEST_SUITE(EverySlipLaw, testing::AlternativesOf<SlipLaws>::type);

TYPED_TEST(EverySlipLaw, SchemaRoundTripGivesTheSameWall) {
  const auto wall = this->sample();
  EXPECT_EQ(wall.law, TypeParam::law);
  EXPECT_EQ(slip_law_name(wall.law), TypeParam::name);
  const std::string text = std::string("wall.slip = \"") + TypeParam::name + "\"\n" +
                           testing::schema_lines(TypeParam::schema(), TypeParam::values(wall));
  auto reader = io::CaseReader::from_text(text, "round trip");
  EXPECT_EQ(read_wall_slip(reader), wall) << text;
  EXPECT_TRUE(reader.finish().empty()) << "every key was the law's own";
}

TYPED_TEST(EverySlipLaw, TractionIsZeroAtRestMonotoneAndLinearWhenSliding) {
  const auto wall = this->sample();
  EXPECT_EQ(wall.traction(0.0), 0.0);
  double previous = 0.0;
  for (double speed = 1e-8; speed < 10.0; speed *= 1.5) {
    const double tau = wall.traction(speed);
    EXPECT_GE(tau, previous) << TypeParam::name << " at " << speed << " m/s";
    previous = tau;
    if (speed >= wall.regularization_velocity) {
      const double expected = wall.viscous_constant * speed + wall.yield_stress;
      EXPECT_NEAR(tau, expected, 1e-12 * (1.0 + expected)) << TypeParam::name;
    }
  }
}

TEST(SlipLaws, AGivenNoSlipSetsTheConstantsAsideWithAWarning) {
  auto reader = io::CaseReader::from_text(
      "[wall]\nslip = \"none\"\nviscous_constant = 893.0\nslip_yield_stress = 251.0\n", "case");
  EXPECT_FALSE(read_wall_slip(reader).active());
  const auto warnings = reader.finish();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("wall.slip_yield_stress, wall.viscous_constant belong to the slip "
                             "laws \"murata\", \"tribological\", not the chosen \"none\""),
            std::string::npos)
      << warnings[0];
}

}  // namespace
}  // namespace freshflow
