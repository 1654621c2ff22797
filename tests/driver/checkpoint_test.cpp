// Issue 6, "A run that loses nothing": a run killed with SIGKILL midway and resumed ends bit for
// bit where an uninterrupted run ends; SIGINT/SIGTERM write a checkpoint and exit 130/143;
// --resume on a finished run says so and exits 0; a torn newest checkpoint is passed over; a
// run without a checkpoint starts again. The case is a small 2D column, 250 steps (about 0.5 s) on
// 1 thread.

#include "driver/checkpoint.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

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

/// Starts `freshflow run CASE --out DIR` in the background (fork + exec, so that the test can
/// signal the program itself, not a shell), its output in DIR.log.
pid_t spawn_run(const fs::path& dir, const std::string& path, const std::string& method = "imps",
                const std::string& end_time = "0.5", const std::string& every = "0.1") {
  const std::string method_set = "run.method=" + method, end_set = "run.end_time=" + end_time,
                    every_set = "run.checkpoint_interval=" + every;
  const std::string log = dir.string() + ".log";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::execl(FRESHFLOW_BINARY, FRESHFLOW_BINARY, "run", path.c_str(), "--set", end_set.c_str(),
            "--set", every_set.c_str(), "--set", method_set.c_str(), "--threads", "1", "--out",
            dir.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

/// Waits until the run has written its first checkpoint; false if it ended before.
bool wait_for_checkpoint(const fs::path& dir, pid_t pid) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (!checkpoint_files(dir).empty()) return true;
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

Checkpoint<2> read_checkpoint(const fs::path& p) {
  return decode_checkpoint<2>(slurp(p));
}

/// Every output of `run` matches the reference byte for byte: timeseries.csv, the .pvd, every
/// snapshot, and the final checkpoint's particle arrays.
void expect_same_run(const fs::path& reference, const fs::path& run) {
  EXPECT_EQ(slurp(run / "timeseries.csv"), slurp(reference / "timeseries.csv"));
  EXPECT_EQ(slurp(run / "particles.pvd"), slurp(reference / "particles.pvd"));
  std::size_t snapshots = 0;
  for (const auto& e : fs::directory_iterator(reference / "vtk")) {
    ++snapshots;
    EXPECT_EQ(slurp(run / "vtk" / e.path().filename()), slurp(e.path())) << e.path().filename();
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(run / "vtk"), fs::directory_iterator{}),
            static_cast<std::ptrdiff_t>(snapshots));
  auto a = read_checkpoint(checkpoint_files(reference).back());
  auto b = read_checkpoint(checkpoint_files(run).back());
  EXPECT_EQ(a.solver.step, b.solver.step);
  EXPECT_EQ(a.solver.time, b.solver.time);
  EXPECT_TRUE(a.solver.density == b.solver.density);
  EXPECT_EQ(encode_checkpoint(a).size(), encode_checkpoint(b).size());
  a.solver.particles.for_each_field([&](std::string_view name, auto& field, FieldRole) {
    b.solver.particles.for_each_field([&](std::string_view other, auto& field_b, FieldRole) {
      if constexpr (std::is_same_v<decltype(field), decltype(field_b)>)
        if (name == other) EXPECT_TRUE(field == field_b) << name;
    });
  });
  const auto sa = testing::read_json(reference / "summary.json");
  const auto sb = testing::read_json(run / "summary.json");
  EXPECT_EQ(sb["status"], "finished");
  EXPECT_EQ(sa["steps"], sb["steps"]);
  EXPECT_EQ(sa["simulated_time_s"], sb["simulated_time_s"]);
  EXPECT_EQ(sa["bottom_pressure_pa"], sb["bottom_pressure_pa"]);
  EXPECT_EQ(sa["max_drift_m"], sb["max_drift_m"]);
}

testing::CliResult resume(const fs::path& dir, const ScratchDir& scratch) {
  return testing::run_freshflow("run --resume " + dir.string(), scratch);
}

TEST(Checkpoint, KilledRunResumesBitIdentical) {
  ScratchDir scratch("ckpt_kill");
  const auto reference = reference_run(scratch);
  const auto run = scratch / "killed";
  const pid_t pid = spawn_run(run, case_path(scratch));
  ASSERT_TRUE(wait_for_checkpoint(run, pid)) << slurp(run.string() + ".log");
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_FALSE(fs::exists(run / "summary.json")) << "the run ended before it was killed";

  const auto r = resume(run, scratch);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("resumed from checkpoint"), std::string::npos) << r.err;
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
  ASSERT_TRUE(wait_for_checkpoint(run, pid)) << slurp(run.string() + ".log");
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_FALSE(fs::exists(run / "summary.json")) << "the run ended before it was killed";
  const auto r = resume(run, scratch);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("resumed from checkpoint"), std::string::npos) << r.err;
  expect_same_run(reference, run);
  const auto summary = testing::read_json(run / "summary.json");
  EXPECT_EQ(summary["time_step_min_s"],
            testing::read_json(reference / "summary.json")["time_step_min_s"]);
  EXPECT_FALSE(read_checkpoint(checkpoint_files(run).back()).solver.density.empty());
}

/// SIGINT/SIGTERM: a checkpoint of the step it stopped at, the exit code, and how to resume.
void expect_interrupt(int signal, int code, const std::string& name) {
  ScratchDir scratch("ckpt_" + name);
  const auto run = scratch / "interrupted";
  const pid_t pid = spawn_run(run, case_path(scratch));
  ASSERT_TRUE(wait_for_checkpoint(run, pid));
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
  // The same coarse column run on to 1 s goes unstable near t = 0.56 s (a particle leaves the
  // domain; water is not stable at rest in this I-MPS, docs/imps.md): exit 3, summary.json says
  // why, and the checkpoint of t = 0.5 s is still there.
  ScratchDir scratch("ckpt_unstable");
  const auto run = scratch / "unstable";
  const auto r = testing::run_freshflow(
      "run " + case_path(scratch) + kCaseArgs + " --set run.end_time=1.0 --out " + run.string(),
      scratch);
  ASSERT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(testing::read_json(run / "summary.json")["status"], "failed");
  const auto kept = checkpoint_files(run);
  ASSERT_FALSE(kept.empty());
  const auto last = read_checkpoint(kept.back());
  EXPECT_EQ(last.solver.step, 250);
  EXPECT_NE(r.err.find("--resume " + run.string()), std::string::npos) << r.err;
}

}  // namespace
}  // namespace freshflow
