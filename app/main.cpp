// freshflow: the command line. Every subcommand lives in its own app/*_command.cpp.

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <vector>

#include "commands.hpp"
#include "core/errors.hpp"

int main(int argc, char** argv) {
  using namespace freshflow;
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
