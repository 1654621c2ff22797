// A run that loses nothing: a run killed with SIGKILL midway and resumed ends bit for
// bit where an uninterrupted run ends; SIGINT/SIGTERM write a checkpoint and exit 130/143;
// --resume on a finished run says so and exits 0; a torn newest checkpoint is passed over; a
// run without a checkpoint starts again. The case is a small 2D column, 250 steps (about 0.5 s) on
// 1 thread.

#include "driver/checkpoint.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include "driver/resume_support.hpp"
#include "support/cli.hpp"

namespace freshflow {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDir;
using testing::slurp;

const std::string kCaseArgs =
    " --set run.end_time=0.5 --set run.checkpoint_interval=0.1 --threads 1";

/// A 2D water column of 0.1 m x 0.3 m at 1 cm spacing (750 particles, about 2 ms a step on one
/// thread), written by the test so that changes to the examples leave these tests alone.
constexpr const char* kCase = R"(
[run]
dimension = 2
spacing = 0.01
time_step = 0.002
end_time = 1.0
output_interval = 0.05

[material]
density = 1000.0
plastic_viscosity = 1e-3

[geometry]
kind = "column"

[column]
width = 0.1
height = 0.3
)";

std::string case_path(const ScratchDir& scratch) {
  return scratch.write("water_column.toml", kCase).string();
}

/// The uninterrupted run every other one is compared with.
fs::path reference_run(const ScratchDir& scratch) {
  const auto dir = scratch / "reference";
  const auto r = testing::run_freshflow(
      "run " + case_path(scratch) + kCaseArgs + " --out " + dir.string(), scratch);
  EXPECT_EQ(r.code, 0) << r.err;
  return dir;
}

/// Starts `freshflow run CASE --out DIR` (by default I-MPS, 0.5 s, checkpoints every 0.1 s;
/// 1 thread) in the background, its output in DIR.log.
pid_t spawn_run(const fs::path& dir, const std::string& path, const std::string& method = "imps",
                const std::string& end_time = "0.5", const std::string& every = "0.1") {
  return testing::spawn_freshflow(
      {"run", path, "--set", "run.method=" + method, "--set", "run.end_time=" + end_time, "--set",
       "run.checkpoint_interval=" + every, "--threads", "1", "--out", dir.string()},
      dir.string() + ".log");
}

Checkpoint<2> read_checkpoint(const fs::path& p) {
  return testing::read_checkpoint<2>(p);
}

void expect_same_run(const fs::path& reference, const fs::path& run) {
  testing::expect_same_run<2>(reference, run, {"bottom_pressure_pa", "max_drift_m"});
}

testing::CliResult resume(const fs::path& dir, const ScratchDir& scratch) {
  return testing::run_freshflow("run --resume " + dir.string(), scratch);
}

TEST(Checkpoint, KilledRunResumesBitIdentical) {
  ScratchDir scratch("ckpt_kill");
  const auto reference = reference_run(scratch);
  const auto run = scratch / "killed";
  const pid_t pid = spawn_run(run, case_path(scratch));
  ASSERT_TRUE(testing::wait_for_checkpoint(run, pid)) << slurp(run.string() + ".log");
  ASSERT_TRUE(testing::kill_hard(pid));
  ASSERT_FALSE(fs::exists(run / "summary.json")) << "the run ended before it was killed";

  const auto r = resume(run, scratch);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("resumed from checkpoint"), std::string::npos) << r.err;
  expect_same_run(reference, run);
}

TEST(Checkpoint, KilledRunWithAKeptCoarseSpaceResumesBitIdentical) {
  // The pressure's two-level coarse space kept for 20 solves (the pipe cases' setting): the
  // checkpoints (every 50 steps) fall inside a kept interval. The run drops its kept setup
  // when it writes one, as the resumed run starts without it, so the two stay the same run.
  ScratchDir scratch("ckpt_kill_kept");
  const std::string kept = std::string(kCase) +
                           "\n[solver.pressure]\npreconditioner = \"two_level\"\n"
                           "amg_setup_interval = 20\n";
  const auto path = scratch.write("kept_column.toml", kept).string();
  const auto reference = scratch / "reference";
  const auto r0 =
      testing::run_freshflow("run " + path + kCaseArgs + " --out " + reference.string(), scratch);
  ASSERT_EQ(r0.code, 0) << r0.err;
  const auto run = scratch / "killed";
  const pid_t pid = spawn_run(run, path);
  ASSERT_TRUE(testing::wait_for_checkpoint(run, pid)) << slurp(run.string() + ".log");
  ASSERT_TRUE(testing::kill_hard(pid));
  ASSERT_FALSE(fs::exists(run / "summary.json")) << "the run ended before it was killed";
  const auto r = resume(run, scratch);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_run(reference, run);
}

TEST(Checkpoint, KilledWcsphRunResumesBitIdentical) {
  // The same column under WCSPH (adaptive steps, about 2000 to 0.1 s): the resumed run takes
  // the same steps and lands on the same output times.
  ScratchDir scratch("ckpt_kill_wcsph");
  const std::string args =
      " --set run.method=wcsph --set run.end_time=0.1 --set run.checkpoint_interval=0.02";
  const auto reference = scratch / "reference";
  const auto r0 = testing::run_freshflow(
      "run " + case_path(scratch) + args + " --threads 1 --out " + reference.string(), scratch);
  ASSERT_EQ(r0.code, 0) << r0.err;
  const auto run = scratch / "killed";
  const pid_t pid = spawn_run(run, case_path(scratch), "wcsph", "0.1", "0.02");
  ASSERT_TRUE(testing::wait_for_checkpoint(run, pid)) << slurp(run.string() + ".log");
  ASSERT_TRUE(testing::kill_hard(pid));
  ASSERT_FALSE(fs::exists(run / "summary.json")) << "the run ended before it was killed";
  const auto r = resume(run, scratch);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("resumed from checkpoint"), std::string::npos) << r.err;
  expect_same_run(reference, run);
  const auto summary = testing::read_json(run / "summary.json");
  EXPECT_EQ(summary["time_step_min_s"],
            testing::read_json(reference / "summary.json")["time_step_min_s"]);
  const auto last = read_checkpoint(checkpoint_files(run).back());
  const auto* own = std::get_if<WcsphOwnState>(&last.solver.own);
  ASSERT_NE(own, nullptr) << "a WCSPH run's checkpoint holds its own state";
  EXPECT_EQ(own->density.size(), last.solver.particles.size());
}

/// SIGINT/SIGTERM: a checkpoint of the step it stopped at, the exit code, and how to resume.
void expect_interrupt(int signal, int code, const std::string& name) {
  ScratchDir scratch("ckpt_" + name);
  const auto run = scratch / "interrupted";
  const pid_t pid = spawn_run(run, case_path(scratch));
  ASSERT_TRUE(testing::wait_for_checkpoint(run, pid));
  ::kill(pid, signal);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), code);
  const std::string log = slurp(run.string() + ".log");
  EXPECT_NE(log.find("freshflow run --resume " + run.string()), std::string::npos) << log;
  const auto summary = testing::read_json(run / "summary.json");
  EXPECT_EQ(summary["status"], "interrupted");
  const auto newest = read_checkpoint(checkpoint_files(run).back());
  EXPECT_EQ(newest.solver.step, summary["steps"].get<long>());

  const auto r = resume(run, scratch);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_run(reference_run(scratch), run);
}

TEST(Checkpoint, SigintWritesCheckpointAndExits130) {
  expect_interrupt(SIGINT, 130, "sigint");
}
TEST(Checkpoint, SigtermWritesCheckpointAndExits143) {
  expect_interrupt(SIGTERM, 143, "sigterm");
}

TEST(Checkpoint, ResumeOnFinishedRunSaysSoAndExits0) {
  ScratchDir scratch("ckpt_finished");
  const auto reference = reference_run(scratch);
  const auto before = slurp(reference / "timeseries.csv");
  const auto r = resume(reference, scratch);
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.err.find("already finished"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(reference / "timeseries.csv"), before);
  // The last two checkpoints are kept: steps 200 and 250 of 250.
  const auto kept = checkpoint_files(reference);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].filename(), "step_00000200.ckpt");
  EXPECT_EQ(kept[1].filename(), "step_00000250.ckpt");
}

TEST(Checkpoint, TornNewestCheckpointIsPassedOver) {
  ScratchDir scratch("ckpt_torn");
  const auto reference = reference_run(scratch);
  const auto run = scratch / "torn";
  fs::copy(reference, run, fs::copy_options::recursive);
  fs::remove(run / "summary.json");
  const auto newest = checkpoint_files(run).back();
  std::string bytes = slurp(newest);
  bytes[bytes.size() / 2] ^= 0x01;
  std::ofstream(newest, std::ios::binary | std::ios::trunc) << bytes;
  EXPECT_THROW(read_checkpoint(newest), std::runtime_error);

  const auto r = resume(run, scratch);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("checksum does not match"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("resumed from checkpoint at step 200"), std::string::npos) << r.err;
  expect_same_run(reference, run);
}

TEST(Checkpoint, ResumeWithoutCheckpointStartsAgain) {
  ScratchDir scratch("ckpt_none");
  const auto reference = reference_run(scratch);
  const auto run = scratch / "none";
  fs::copy(reference, run, fs::copy_options::recursive);
  fs::remove(run / "summary.json");
  fs::remove_all(run / "checkpoints");
  const auto r = resume(run, scratch);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("starting again from the beginning"), std::string::npos) << r.err;
  expect_same_run(reference, run);
}

TEST(Checkpoint, ResumeNeedsARunDirectory) {
  ScratchDir scratch("ckpt_baddir");
  const auto r = resume(scratch / "nothing_here", scratch);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  const auto both = testing::run_freshflow(
      "run " + case_path(scratch) + " --resume " + scratch.path().string(), scratch);
  EXPECT_EQ(both.code, 2);
}

TEST(Checkpoint, UnstableRunKeepsLastGoodCheckpoint) {
  // The same coarse column run on to 1 s, checkpoints every 0.02 s (10 steps), with the
  // pressure solve capped at 34 iterations: it takes 33-34 a step at first and more once the
  // column sloshes (water is not quite at rest in this I-MPS, docs/imps.md; left alone it
  // goes unstable near 0.6 s, a step that moves with round-off), so the run fails with exit 3
  // some tens of steps in. summary.json says why, and the last checkpoint before the failing
  // step is still there, whichever step it was.
  ScratchDir scratch("ckpt_unstable");
  const auto run = scratch / "unstable";
  const auto r = testing::run_freshflow(
      "run " + case_path(scratch) +
          " --set run.end_time=1.0 --set run.checkpoint_interval=0.02 --threads 1"
          " --set solver.pressure.max_iterations=34 --out " +
          run.string(),
      scratch);
  ASSERT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(testing::read_json(run / "summary.json")["status"], "failed");
  const auto at = r.err.find("in step ");
  ASSERT_NE(at, std::string::npos) << r.err;
  const long failed_step = std::stol(r.err.substr(at + 8));
  ASSERT_GT(failed_step, 10) << "failed before the first checkpoint: " << r.err;
  const auto kept = checkpoint_files(run);
  ASSERT_FALSE(kept.empty());
  const auto last = read_checkpoint(kept.back());
  EXPECT_LT(last.solver.step, failed_step);
  EXPECT_GE(last.solver.step, failed_step - 10);
  EXPECT_EQ(last.solver.step % 10, 0);
  EXPECT_NE(r.err.find("--resume " + run.string()), std::string::npos) << r.err;
}

}  // namespace
}  // namespace freshflow
