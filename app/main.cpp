// freshflow: the command line. Every subcommand lives in its own app/*_command.cpp.

#include <fmt/core.h>
#include <malloc.h>

#include <CLI/CLI.hpp>
#include <vector>

#include "commands.hpp"
#include "core/errors.hpp"

int main(int argc, char** argv) {
  using namespace freshflow;
#ifdef __GLIBC__
  // One malloc arena for every thread. With glibc's default of one more per thread, the memory
  // a step frees in the worker's arena is not reused by the next step's allocations: the 3D
  // column of 1e5 fluid particles on 2 threads peaked at 1.45 GB against 1.03 GB with one
  // arena (1.01 GB on one thread), and its step took 1680 against 1448 ms (fewer fresh pages);
  // the 2D pipe's step is the same either way (docs/performance.md, "The step's memory").
  mallopt(M_ARENA_MAX, 1);
#endif
  CLI::App root{
      "freshflow: fresh-concrete flow by particle methods (I-MPS, WCSPH) and pumping models"};
  root.set_version_flag("--version", FRESHFLOW_VERSION);
  root.require_subcommand(1);

  std::vector<app::Command> commands;
  commands.push_back(app::add_run_command(root));
  commands.push_back(app::add_pump_command(root));
  commands.push_back(app::add_mix_command(root));
  commands.push_back(app::add_line_command(root));
  commands.push_back(app::add_report_command(root));

  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = root.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  for (const auto& command : commands) {
    if (!command.cli->parsed()) continue;
    try {
      return command.run();
    } catch (const InputError& e) {
      fmt::print(stderr, "freshflow: error: {}\n", e.what());
      return kExitBadInput;
    } catch (const RunError& e) {
      fmt::print(stderr, "freshflow: run failed: {}\n", e.what());
      return kExitRunFailed;
    }
  }
  return kExitBadInput;
}
