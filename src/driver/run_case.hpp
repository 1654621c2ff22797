#pragma once
// `freshflow run`: reads the case, builds the particles, runs the solver's time loop and writes
// the run directory (docs/architecture.md, "The run directory"):
//   case.toml (resolved), summary.json, timeseries.csv, particles.pvd + vtk/*.vtu, log.txt.
// Bad input is found before anything is written; a failed run keeps what it wrote, its last
// good checkpoint included, and `--resume DIR` continues from it (docs/checkpoints.md).

#include <string>
#include <vector>

namespace freshflow {

struct RunOptions {
  std::string case_path;
  std::vector<std::string> overrides;  ///< `--set KEY=VALUE`
  std::string out_dir;                 ///< empty: runs/<case file stem>
  bool overwrite = false;
  int threads = 0;           ///< 0: the OpenMP default
  bool interactive = false;  ///< a progress bar instead of plain lines
  /// `--resume DIR`: continue the run in DIR from its newest good checkpoint, with the case
  /// saved there (case_path, overrides, out_dir and overwrite are then unused).
  std::string resume_dir;
};

/// Runs the case; returns 0, 130/143 when SIGINT/SIGTERM stopped it (after a checkpoint), or
/// throws InputError (exit 2) / RunError (exit 3).
int run_case(const RunOptions& options);

}  // namespace freshflow
