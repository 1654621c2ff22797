// Resume of the pipe as two phases: cases/thesis/pipe_no1_dpmp.toml at 5 mm to 0.12 s (240
// steps of a few ms), killed with SIGKILL after its first checkpoint (0.02 s) and resumed, ends
// bit for bit where an uninterrupted run ends: the clusters, the pipe's probes and the
// migration probe's average of the wall layer all come back.

#include <gtest/gtest.h>

#include "driver/resume_support.hpp"
#include "support/cli.hpp"

namespace freshflow {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> run_args(const fs::path& dir) {
  return {"run",       testing::source_path("cases/thesis/pipe_no1_dpmp.toml"),
          "--set",     "run.spacing=0.005",
          "--set",     "run.end_time=0.12",
          "--set",     "run.checkpoint_interval=0.02",
          "--set",     "run.output_interval=0.02",
          "--threads", "1",
          "--out",     dir.string()};
}

TEST(ResumePipeTwoPhases, KilledRunResumesBitIdentical) {
  testing::expect_killed_run_resumes_bit_identical<2>(
      "resume_pipe_dpmp", run_args,
      {"piston_pressure_pa", "wall_shear_stress_pa", "wall_layer_thickness_m", "ca_count"});
}

}  // namespace
}  // namespace freshflow
