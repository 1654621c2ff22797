// I-MPS against WCSPH on the same case: wall time per simulated second of the viscous
// dam break (cases/verification/dam_break_viscous.toml, 2D, 4 mm) by each method, in one run of
// this program, and their ratio. The thesis measured WCSPH about 2x slower than I-MPS on the
// L-flow (Fig. 3.12). Not a timed test: numbers for docs/performance.md.
//
//   build/bench/method_comparison_bench [--threads N] [--simulated SECONDS] [--case FILE]
//                                       [--set KEY=VALUE ...]
// e.g. the L-flow (docs/lflow.md): --case cases/thesis/lflow_s2_h25.toml --set run.dimension=2

#include <fmt/core.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "driver/run_case.hpp"

namespace {

struct Measured {
  long particles = 0, steps = 0;
  double simulated = 0.0, wall = 0.0, mean_step = 0.0;
};

Measured run(const std::string& file, const std::string& method, double simulated, int threads,
             const std::vector<std::string>& sets) {
  const auto out = std::filesystem::temp_directory_path() / ("freshflow_method_bench_" + method);
  freshflow::RunOptions options;
  options.case_path = file;
  options.overrides = {"run.method=" + method, fmt::format("run.end_time={}", simulated),
                       "run.output_interval=1000", "run.checkpoint_interval=1000"};
  options.overrides.insert(options.overrides.end(), sets.begin(), sets.end());
  options.out_dir = out.string();
  options.overwrite = true;
  options.threads = threads;
  freshflow::run_case(options);
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  std::filesystem::remove_all(out);
  return {s["particles"].get<long>(), s["steps"].get<long>(), s["simulated_time_s"].get<double>(),
          s["wall_time_s"].get<double>(), s["time_step_s"].get<double>()};
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 1;
  double simulated = 0.1;
  std::string file =
      std::string(FRESHFLOW_SOURCE_DIR) + "/cases/verification/dam_break_viscous.toml";
  std::vector<std::string> sets;
  for (int k = 1; k + 1 < argc; ++k) {
    if (!std::strcmp(argv[k], "--threads")) threads = std::atoi(argv[k + 1]);
    if (!std::strcmp(argv[k], "--simulated")) simulated = std::atof(argv[k + 1]);
    if (!std::strcmp(argv[k], "--case")) file = argv[k + 1];
    if (!std::strcmp(argv[k], "--set")) sets.emplace_back(argv[k + 1]);
  }
  const auto imps = run(file, "imps", simulated, threads, sets);
  const auto wcsph = run(file, "wcsph", simulated, threads, sets);
  fmt::print("{:<7} {:>9} {:>8} {:>11} {:>7} {:>9} {:>14}\n", "method", "particles", "steps",
             "mean dt s", "sim s", "wall s", "wall s / sim s");
  for (const auto& [name, m] : {std::pair{"imps", imps}, std::pair{"wcsph", wcsph}})
    fmt::print("{:<7} {:>9} {:>8} {:>11.3g} {:>7.3f} {:>9.2f} {:>14.1f}\n", name, m.particles,
               m.steps, m.mean_step, m.simulated, m.wall, m.wall / m.simulated);
  fmt::print("WCSPH / I-MPS wall time per simulated second: {:.2f}\n",
             (wcsph.wall / wcsph.simulated) / (imps.wall / imps.simulated));
  // A run that stops (the L-flow's stop rule) may end before --simulated: the whole runs too.
  fmt::print("WCSPH / I-MPS wall time of the whole runs: {:.2f}\n", wcsph.wall / imps.wall);
  return 0;
}
