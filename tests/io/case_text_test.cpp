// What the reader refuses before TOML parsing (io/case_text.hpp): NUL bytes, and non-ASCII
// characters outside comments, which toml++ 3.3.0 can meet with undefined behaviour. The
// inputs below are the fuzz target's findings (fuzz/case_reader_fuzz.cpp) and their neighbours.

#include "io/case_text.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "io/case_reader.hpp"

namespace freshflow::io {
namespace {

std::string refusal(std::string_view text) {
  try {
    check_case_text(text, "case.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseText, NonAsciiInCommentsIsFine) {
  EXPECT_EQ(refusal("# ρ g H, 1 m³, 20 °C\nrun.spacing = 0.01  # µm? no: m\n"), "");
  EXPECT_EQ(refusal("a = \"# not a comment\"  # a comment: é\n"), "");
  EXPECT_EQ(refusal("a = '''\n# still a string'''  # é\n"), "");
  EXPECT_EQ(refusal("a = \"\"\"x\"\"\"\"\"  # é\n"), "");  // two quotes of content at the end
  EXPECT_EQ(refusal("a = \"\\\"\"  # é\n"), "");           // an escaped quote
}

TEST(CaseText, NonAsciiOutsideCommentsIsRefusedWithLineAndColumn) {
  // The fuzz finding: U+021A where toml++ looks for whitespace before a value.
  EXPECT_NE(refusal("material.plastic_viscosity = \xc8\x9a-3\n").find("line 1, column 30"),
            std::string::npos);
  EXPECT_NE(refusal("[run]\nspacing = 0.01 é\n").find("line 2, column 16"), std::string::npos);
  EXPECT_NE(refusal("kind = \"colümn\"\n"), "");
  EXPECT_NE(refusal("s = \"\"\"\\\n\xc2\xa7\"\"\"\n"), "");  // toml++ bug report #190
  EXPECT_NE(refusal("a = \"# not a comment é\"\n"), "");
}

TEST(CaseText, BinaryDataIsRefused) {
  EXPECT_NE(refusal(std::string_view("a = 1\n\0", 7)).find("binary data"), std::string::npos);
}

TEST(CaseText, FromTextAndSetOverrideCheckFirst) {
  EXPECT_THROW(CaseReader::from_text("run.spacing = é\n", "x.toml"), InputError);
  auto reader = CaseReader::from_text("# é\n[run]\nspacing = 0.01\n", "x.toml");
  EXPECT_THROW(reader.set_override("material.rheology=bingh\xc3\xa4m"), InputError);
  // toml++ 3.3.0's debug assertions fail on these two (fuzz/toml_assert.hpp); the release
  // library reports them as syntax errors, and so must we.
  EXPECT_THROW(CaseReader::from_text("[run]\nspacing = 0.01\n[\n", "x.toml"), InputError);
  EXPECT_THROW(CaseReader::from_text("a = 1979-05-27T:0\n", "x.toml"), InputError);
}

}  // namespace
}  // namespace freshflow::io
