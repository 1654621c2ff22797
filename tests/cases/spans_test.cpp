// The whole-spacings check of lengths (cases/spans.hpp), shared by every geometry's reader.

#include "cases/spans.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace freshflow {
namespace {

std::string message_of(double length, bool whole, const std::string& what = "") {
  try {
    check_span("box.width", length, 0.01, whole, what);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Spans, AcceptsWholeSpacingsFromFourUp) {
  for (double cells : {4.0, 5.0, 37.0, 1000.0}) EXPECT_EQ(message_of(cells * 0.01, true), "");
  EXPECT_EQ(message_of(0.0450, false), "") << "4.5 spacings where only at least 4 are needed";
}

TEST(Spans, RejectsFewerThanFourOrAFractionNamingTheKey) {
  const auto few = message_of(0.0399, true);
  EXPECT_NE(few.find("box.width"), std::string::npos) << few;
  EXPECT_NE(few.find("at least 4"), std::string::npos) << few;
  EXPECT_NE(message_of(0.0399, false).find("at least 4"), std::string::npos);
  const auto fraction = message_of(0.065, true, "the gap of ");
  EXPECT_NE(fraction.find("the gap of 0.065 m is not a whole number of spacings"),
            std::string::npos)
      << fraction;
}

TEST(Spans, ReadSpanReadsTheKeyAndChecksIt) {
  auto reader = io::CaseReader::from_text("[box]\nwidth = 0.06\nheight = 0.055\n", "case");
  EXPECT_DOUBLE_EQ(read_span(reader, "box.width", 0.01), 0.06);
  EXPECT_DOUBLE_EQ(read_span(reader, "box.depth", 0.01, 0.08), 0.08);
  EXPECT_THROW(read_span(reader, "box.height", 0.01), InputError);
  EXPECT_THROW(read_span(reader, "box.length", 0.01), InputError) << "required";
}

}  // namespace
}  // namespace freshflow
