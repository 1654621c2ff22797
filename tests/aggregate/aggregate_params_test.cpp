// The aggregate.* keys: defaults (the thesis grading), the shape keys, and one InputError naming
// the key for each bad input.

#include "aggregate/aggregate_params.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "core/errors.hpp"

namespace freshflow::aggregate {
namespace {

io::CaseReader reader_of(const std::string& text) {
  return io::CaseReader(toml::parse(text));
}

/// The InputError's key and message from reading `text` at spacing l0 ("" when none).
std::pair<std::string, std::string> error_of(const std::string& text, double l0 = 0.005) {
  try {
    auto r = reader_of(text);
    read_aggregate_params(r, l0);
  } catch (const InputError& e) {
    return {e.key(), e.what()};
  }
  return {"", ""};
}

TEST(AggregateParams, DefaultsAreTheThesisGrading) {
  auto r = reader_of("[aggregate]\nvolume_fraction = 0.31\n");
  const auto p = read_aggregate_params(r, 0.005);
  ASSERT_EQ(p.size_classes_m.size(), 3u);
  EXPECT_DOUBLE_EQ(p.size_classes_m[2][1], 0.020);
  EXPECT_DOUBLE_EQ(p.class_fractions[0], 0.28);
  EXPECT_EQ(p.shape, Shape::Round);
  EXPECT_DOUBLE_EQ(p.volume_fraction, 0.31);
  EXPECT_DOUBLE_EQ(p.max_packing_fraction, 0.592);
  EXPECT_NO_THROW(r.finish());
  // The resolved case holds the defaults and reads back to the same parameters.
  auto again = reader_of(r.resolved_text());
  const auto q = read_aggregate_params(again, 0.005);
  EXPECT_EQ(q.size_classes_m, p.size_classes_m);
  EXPECT_EQ(q.class_fractions, p.class_fractions);
  EXPECT_EQ(q.seed, p.seed);
}

TEST(AggregateParams, RandomShapeReadsItsKeysRoundSetsThemAside) {
  auto r = reader_of(
      "[aggregate]\nvolume_fraction = 0.3\nshape = \"random\"\nshape_roughness = 0.35\n"
      "shape_modes = 6\nsize_classes_m = [[0.01, 0.02]]\nclass_fractions = [1.0]\n");
  const auto p = read_aggregate_params(r, 0.005);
  EXPECT_EQ(p.shape, Shape::Random);
  EXPECT_DOUBLE_EQ(p.shape_roughness, 0.35);
  EXPECT_EQ(p.shape_modes, 6);
  auto round = reader_of("[aggregate]\nvolume_fraction = 0.3\nshape_roughness = 0.35\n");
  read_aggregate_params(round, 0.005);
  const auto warnings = round.finish();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("aggregate.shape_roughness"), std::string::npos) << warnings[0];
}

TEST(AggregateParams, FractionsNotSummingToOneNameTheKeyAndAFix) {
  const auto [key, message] =
      error_of("[aggregate]\nvolume_fraction = 0.3\nclass_fractions = [0.3, 0.36, 0.36]\n");
  EXPECT_EQ(key, "aggregate.class_fractions");
  EXPECT_NE(message.find("1.02"), std::string::npos) << message;
  EXPECT_NE(message.find("[0.2941, 0.3529, 0.3529]"), std::string::npos) << message;
  // Within 1e-6 is accepted.
  EXPECT_EQ(error_of("[aggregate]\nvolume_fraction = 0.3\n"
                     "class_fractions = [0.28, 0.36, 0.3600005]\n")
                .first,
            "");
}

TEST(AggregateParams, ClassesAndFractionsOfDifferentLengths) {
  const auto [key, message] =
      error_of("[aggregate]\nvolume_fraction = 0.3\nclass_fractions = [0.5, 0.5]\n");
  EXPECT_EQ(key, "aggregate.class_fractions");
  EXPECT_NE(message.find("3 classes"), std::string::npos) << message;
}

TEST(AggregateParams, ClassUnderOneSpacingIsAnErrorUnderTwoAWarning) {
  const auto [key, message] = error_of("[aggregate]\nvolume_fraction = 0.3\n", 0.006);
  EXPECT_EQ(key, "aggregate.size_classes_m");
  EXPECT_NE(message.find("one particle spacing"), std::string::npos) << message;
  AggregateParams p;  // 5-10 mm at 5 mm, as the thesis runs it: a warning
  EXPECT_NO_THROW(check_aggregate_params(p, 0.005));
  const auto warnings = aggregate_warnings(p, 0.005);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("aggregate.size_classes_m"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("class 1"), std::string::npos) << warnings[0];
  EXPECT_TRUE(aggregate_warnings(p, 0.002).empty());
}

TEST(AggregateParams, OverlappingUnorderedOrEmptyClasses) {
  const std::string tail = "class_fractions = [0.5, 0.5]\nvolume_fraction = 0.3\n";
  for (const std::string classes :
       {"[[0.005, 0.012], [0.010, 0.020]]", "[[0.010, 0.020], [0.005, 0.010]]",
        "[[0.010, 0.005], [0.010, 0.020]]"}) {
    const auto [key, message] = error_of("[aggregate]\nsize_classes_m = " + classes + "\n" + tail);
    EXPECT_EQ(key, "aggregate.size_classes_m") << classes << ": " << message;
  }
  EXPECT_EQ(error_of("[aggregate]\nsize_classes_m = []\nclass_fractions = []\n"
                     "volume_fraction = 0.3\n")
                .first,
            "aggregate.size_classes_m");
  // Not pairs of numbers: the reader's own message.
  EXPECT_EQ(error_of("[aggregate]\nsize_classes_m = [[0.005, 0.01, 0.02]]\n"
                     "class_fractions = [1.0]\nvolume_fraction = 0.3\n")
                .first,
            "aggregate.size_classes_m");
}

TEST(AggregateParams, VolumeFractionAtOrAboveMaxPacking) {
  const auto [key, message] = error_of("[aggregate]\nvolume_fraction = 0.592\n");
  EXPECT_EQ(key, "aggregate.volume_fraction");
  EXPECT_NE(message.find("max_packing_fraction"), std::string::npos) << message;
  EXPECT_EQ(error_of("[aggregate]\nvolume_fraction = 0.5\nmax_packing_fraction = 0.45\n").first,
            "aggregate.volume_fraction");
  EXPECT_EQ(error_of("[aggregate]\n").first, "aggregate.volume_fraction");  // required
}

}  // namespace
}  // namespace freshflow::aggregate
