#pragma once
// What the case reader refuses before the TOML parser sees the text (the fuzz target
// fuzz/case_reader_fuzz.cpp found why).
//
// A case file's keys and values are ASCII (numbers, key words); other characters may stand in
// comments only (units like "m³", names like "ρ g H"). Anything else is refused here, naming line
// and column: such a file would be refused later anyway, and this keeps it away from a parser
// bug. toml++ 3.3.0 (Debian bookworm's) reaches __builtin_unreachable() in
// is_non_ascii_horizontal_whitespace() for many non-ASCII code points where it looks for
// whitespace (U+00A1..U+0499, U+2D4E..U+3147, U+FB26..U+FEFE; marzer/tomlplusplus issues 190 and
// 295, fixed after 3.3.0): undefined behaviour on input a user can write.

#include <string>
#include <string_view>

namespace freshflow::io {

/// Throws InputError naming `source` when the text holds a NUL byte, or a non-ASCII byte
/// outside a comment (a '#' outside a string, to the end of its line).
void check_case_text(std::string_view text, const std::string& source);

}  // namespace freshflow::io
