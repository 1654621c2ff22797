#pragma once
// toml++'s internal assertions in the fuzz build (force-included before toml++ by
// fuzz/CMakeLists.txt): off, as in the library `freshflow` links (Debian's, built with NDEBUG).
//
// toml++ 3.3.0 checks its parser's internal preconditions with TOML_ASSERT when NDEBUG is not
// defined, and two of them fail on malformed input that the parser itself then reports as a
// syntax error (so `freshflow run` exits 2 with "TOML syntax error at line L, column C"):
//  - parse_key() entered on a character that cannot start a key, "[\n" or "[[[a]]]"
//    (marzer/tomlplusplus pull request 301, fixed after 3.3.0);
//  - parse_time() entered on a non-digit, "a = 1979-05-27T:0".
// Both were the fuzzer's first findings; tests/io/bad_case_test.cpp holds the first, and
// tests/io/case_text_test.cpp the second. Left on, they would stop every fuzz run within seconds
// on an upstream debug check, never on our code. Turned off, they are what the release library
// does; the sanitizers still catch any memory error or undefined behaviour that follows (e.g.
// the __builtin_unreachable() that io/case_text.hpp keeps away), and every assertion of our own
// code stays on.
//
// Defining TOML_ASSERT also keeps TOML_ASSERT_ASSUME (which it expands to without NDEBUG) from
// becoming clang's __builtin_assume, which would turn a false precondition into undefined
// behaviour of its own.

#define TOML_ASSERT(expr) static_cast<void>(0)
