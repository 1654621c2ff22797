// The strict case reader: types, ranges, defaults in the resolved case, --set, unknown keys.

#include "io/case_reader.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "support/input_error.hpp"

namespace freshflow::io {
namespace {

CaseReader reader_of(const std::string& text) {
  return CaseReader(toml::parse(text));
}

using testing::message_of;

TEST(CaseReader, ReadsNumbersAndFillsDefaults) {
  auto r = reader_of("[run]\nspacing = 0.01\nsteps = 3\n");
  EXPECT_DOUBLE_EQ(r.real("run.spacing", Limits::positive(), "m"), 0.01);
  EXPECT_DOUBLE_EQ(r.real("run.end_time", 2.5, Limits::positive(), "s"), 2.5);
  EXPECT_EQ(r.integer("run.steps", 1, 0, 10), 3);
  r.finish();
  EXPECT_NE(r.resolved_text().find("end_time = 2.5"), std::string::npos) << r.resolved_text();
}

TEST(CaseReader, IntegerIsAcceptedWhereANumberIsExpected) {
  auto r = reader_of("gravity = 10\n");
  EXPECT_DOUBLE_EQ(r.real("gravity", Limits::positive(), "m/s2"), 10.0);
}

TEST(CaseReader, RangeAndTypeErrorsNameTheKeyAndTheUnit) {
  auto r = reader_of("[run]\nspacing = -0.01\nmethod = 3\n");
  const auto range = message_of([&] { r.real("run.spacing", Limits::positive(), "m"); });
  EXPECT_NE(range.find("run.spacing"), std::string::npos);
  EXPECT_NE(range.find("> 0 m"), std::string::npos) << range;
  const auto type = message_of([&] { r.choice("run.method", "imps", {"imps", "wcsph"}); });
  EXPECT_NE(type.find("run.method"), std::string::npos);
  EXPECT_NE(type.find("an integer"), std::string::npos) << type;
}

TEST(CaseReader, UnknownKeyIsRejectedWithASuggestion) {
  auto r = reader_of("[run]\nspacing = 0.01\nend_tme = 1.0\n");
  r.real("run.spacing", Limits::positive(), "m");
  r.real("run.end_time", 1.0, Limits::positive(), "s");
  const auto message = message_of([&] { r.finish(); });
  EXPECT_NE(message.find("run.end_tme"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'run.end_time'"), std::string::npos) << message;
}

TEST(CaseReader, SetOverridesTakeTomlLiteralsOrBareWords) {
  auto r = reader_of("[run]\nspacing = 0.01\n");
  r.set_override("run.spacing=0.002");
  r.set_override("run.method=imps");
  r.set_override("mps.laplacian_radius=3.1");
  EXPECT_DOUBLE_EQ(r.real("run.spacing", Limits::positive(), "m"), 0.002);
  EXPECT_EQ(r.choice("run.method", "wcsph", {"imps", "wcsph"}), "imps");
  EXPECT_DOUBLE_EQ(r.real("mps.laplacian_radius", 4.1, Limits::positive(), ""), 3.1);
  EXPECT_NE(message_of([&] { r.set_override("no_equals_sign"); }).find("--set"), std::string::npos);
}

TEST(CaseReader, RealPairsAreCheckedAndRecordedInTheResolvedCase) {
  auto r = reader_of("[aggregate]\nsize_classes_m = [[0.005, 0.01], [0.01, 2]]\n");
  const auto pairs = r.real_pairs("aggregate.size_classes_m", {}, Limits::positive(), "m");
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_DOUBLE_EQ(pairs[0][0], 0.005);
  EXPECT_DOUBLE_EQ(pairs[1][1], 2.0);  // an integer is a number
  const auto fallback = r.real_pairs("aggregate.other", {{1.5, 2.5}}, Limits::positive(), "m");
  EXPECT_DOUBLE_EQ(fallback[0][1], 2.5);
  EXPECT_NO_THROW(r.finish());
  // The resolved case reads back to the same pairs, the default included.
  auto again = reader_of(r.resolved_text());
  EXPECT_EQ(again.real_pairs("aggregate.size_classes_m", {}, Limits::positive(), "m"), pairs);
  EXPECT_EQ(again.real_pairs("aggregate.other", {}, Limits::positive(), "m"), fallback);

  for (const std::string bad : {"k = 0.5", "k = [0.5, 1.0]", "k = [[0.5, 1.0, 2.0]]",
                                "k = [[0.5, \"a\"]]", "k = [[0.5, -1.0]]"}) {
    auto b = reader_of(bad);
    const auto message = message_of([&] { b.real_pairs("k", {}, Limits::positive(), "m"); });
    EXPECT_EQ(message.rfind("k: ", 0), 0u) << bad << ": " << message;
  }
  auto negative = reader_of("k = [[0.5, -1.0]]");
  EXPECT_NE(
      message_of([&] { negative.real_pairs("k", {}, Limits::positive(), "m"); }).find("> 0 m"),
      std::string::npos);
}

TEST(CaseReader, IgnoredKeysPassFinish) {
  auto r = reader_of("[column]\ndepth = 0.1\n");
  r.ignore("column.depth");
  EXPECT_NO_THROW(r.finish());
}

}  // namespace
}  // namespace freshflow::io
