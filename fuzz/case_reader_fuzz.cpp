// libFuzzer target for the case-file reader: arbitrary bytes go through the path that
// `freshflow run CASE.toml --set KEY=VALUE...` takes before it builds anything,
// CaseReader::from_text -> set_override -> read_case, without writing a file or running a step.
//
// Lines of the input that start with "#set " (TOML comments, so a seed stays a valid case) are
// also applied as `--set` assignments, in order, so that the override parser is fuzzed too.
//
// A finding is anything but a clean return or an InputError (what `freshflow run` turns into
// exit code 2): a crash, a sanitizer report, another exception (std::terminate), a hang. And
// one property: the resolved case (what `--resume` reads back from DIR/case.toml) must read back
// to the very same resolved case, so that a resumed run runs exactly the case of the first.
//
// Built by preset `fuzz` (clang, -fsanitize=fuzzer,address,undefined; fuzz/CMakeLists.txt) and
// run by scripts/fuzz.sh [SECONDS]; docs/checkpoints.md has the numbers.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "config/case_config.hpp"
#include "core/errors.hpp"
#include "io/case_reader.hpp"

namespace {

/// The "#set KEY=VALUE" lines of the input, in order.
std::vector<std::string> set_lines(std::string_view text) {
  std::vector<std::string> out;
  constexpr std::string_view kPrefix = "#set ";
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const auto line = text.substr(start, end - start);
    if (line.substr(0, kPrefix.size()) == kPrefix) out.emplace_back(line.substr(kPrefix.size()));
    start = end + 1;
  }
  return out;
}

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "case_reader_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace freshflow;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string resolved;
  try {
    auto reader = io::CaseReader::from_text(text, "fuzz.toml");
    for (const auto& assignment : set_lines(text)) reader.set_override(assignment);
    config::read_case(reader);
    resolved = reader.resolved_text();
  } catch (const InputError&) {
    return 0;  // bad input, named: exit code 2 in `freshflow run`
  }
  // The case was accepted: its resolved form must be accepted too, and resolve to itself.
  try {
    auto again = io::CaseReader::from_text(resolved, "case.toml");
    config::read_case(again);
    if (again.resolved_text() != resolved)
      finding("the resolved case does not read back to itself",
              resolved + "\n--- read back as ---\n" + again.resolved_text());
  } catch (const InputError& e) {
    finding("the resolved case of an accepted case is rejected", resolved + "\n" + e.what());
  }
  return 0;
}
