// Resume beyond the 2D column: the water dam break (a free surface that moves, and a
// probe with state: the front position and its stray particles, over time in timeseries.csv)
// killed with SIGKILL after its first checkpoint and resumed ends bit for bit where an
// uninterrupted run ends. cases/verification/dam_break_water.toml at 1 cm spacing (1 ms steps,
// 200 steps, about 7 ms each on one thread), checkpoints every 20 steps.

#include <gtest/gtest.h>

#include "driver/resume_support.hpp"
#include "support/cli.hpp"

namespace freshflow {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kSets = {
    "--set", "run.spacing=0.01",         "--set",     "run.time_step=0.001",
    "--set", "run.end_time=0.2",         "--set",     "run.checkpoint_interval=0.02",
    "--set", "run.output_interval=0.02", "--threads", "1"};

std::vector<std::string> run_args(const fs::path& dir) {
  std::vector<std::string> args{"run",
                                testing::source_path("cases/verification/dam_break_water.toml")};
  args.insert(args.end(), kSets.begin(), kSets.end());
  args.insert(args.end(), {"--out", dir.string()});
  return args;
}

TEST(ResumeDamBreak, KilledRunResumesBitIdentical) {
  testing::ScratchDir scratch("resume_dam_break");
  const auto reference = scratch / "reference";
  const pid_t first = testing::spawn_freshflow(run_args(reference), reference.string() + ".log");
  int status = 0;
  ::waitpid(first, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << testing::slurp(reference.string() + ".log");

  const auto run = scratch / "killed";
  const pid_t pid = testing::spawn_freshflow(run_args(run), run.string() + ".log");
  ASSERT_TRUE(testing::wait_for_checkpoint(run, pid)) << testing::slurp(run.string() + ".log");
  ASSERT_TRUE(testing::kill_hard(pid));
  ASSERT_FALSE(fs::exists(run / "summary.json")) << "the run ended before it was killed";

  const auto r = testing::run_freshflow("run --resume " + run.string(), scratch);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("resumed from checkpoint"), std::string::npos) << r.err;
  testing::expect_same_run<2>(reference, run,
                              {"front_position_m", "stray_fluid_particles", "density_ratio_min",
                               "density_ratio_max", "pressure_iterations_mean"});
}

}  // namespace
}  // namespace freshflow
