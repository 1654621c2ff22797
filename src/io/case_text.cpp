#include "io/case_text.hpp"

#include <fmt/format.h>

#include "core/errors.hpp"

namespace freshflow::io {
namespace {

/// Where the scanner is: TOML's four string kinds (toml.io v1.0.0, "String") and comments.
enum class Where { Code, Comment, Basic, Literal, MultiBasic, MultiLiteral };

bool starts_with(std::string_view text, std::size_t at, std::string_view what) {
  return text.substr(at, what.size()) == what;
}

}  // namespace

void check_case_text(std::string_view text, const std::string& source) {
  if (text.find('\0') != std::string_view::npos)
    throw InputError(source, "not a TOML case file (it contains binary data)");
  Where where = Where::Code;
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (static_cast<unsigned char>(c) >= 0x80 && where != Where::Comment)
      throw InputError(source,
                       fmt::format("line {}, column {}: a non-ASCII character outside a comment "
                                   "(keys and values of a case file are ASCII)",
                                   line, i - line_start + 1));
    if (c == '\n') {
      ++line, line_start = i + 1;
      // A comment and a one-line string end with their line (an unclosed string is the
      // parser's error to name).
      if (where == Where::Comment || where == Where::Basic || where == Where::Literal)
        where = Where::Code;
      continue;
    }
    switch (where) {
      case Where::Code:
        if (c == '#') {
          where = Where::Comment;
        } else if (starts_with(text, i, "\"\"\"")) {
          where = Where::MultiBasic, i += 2;
        } else if (starts_with(text, i, "'''")) {
          where = Where::MultiLiteral, i += 2;
        } else if (c == '"') {
          where = Where::Basic;
        } else if (c == '\'') {
          where = Where::Literal;
        }
        break;
      case Where::Comment:
        break;
      case Where::Basic:
        if (c == '\\' && i + 1 < text.size() && text[i + 1] != '\n')
          ++i;  // an escape
        else if (c == '"')
          where = Where::Code;
        break;
      case Where::Literal:
        if (c == '\'') where = Where::Code;
        break;
      case Where::MultiBasic:
      case Where::MultiLiteral: {
        const char quote = where == Where::MultiBasic ? '"' : '\'';
        if (where == Where::MultiBasic && c == '\\' && i + 1 < text.size() && text[i + 1] != '\n') {
          ++i;  // an escape (a line-ending backslash is left to the newline branch)
        } else if (c == quote && i + 2 < text.size() && text[i + 1] == quote &&
                   text[i + 2] == quote) {
          i += 2;  // the closing delimiter, and up to two quotes of content just before it
          while (i + 1 < text.size() && text[i + 1] == quote) ++i;
          where = Where::Code;
        }
        break;
      }
    }
  }
}

}  // namespace freshflow::io
