// A run driven unstable by an absurd time step stops with exit code 3 and a message that
// says what happened, in which step and at which time, and where (particle index and position);
// the outputs of the last good step stay (summary.json with the error, timeseries.csv rows, the
// last snapshot, the newest checkpoints), and --resume from them fails again the same way.
// The case is the 2D water dam break (cases/verification/dam_break_water.toml, dt 0.5 ms) with
// dt 10x and 100x too long: 2050 particles, a few steps, well under a second each.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <regex>

#include "driver/checkpoint.hpp"
#include "support/cli.hpp"

namespace freshflow {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDir;
using testing::slurp;

testing::CliResult run_dam_break(const fs::path& dir, const std::string& dt,
                                 const ScratchDir& scratch) {
  return testing::run_freshflow(
      "run " + testing::source_path("cases/verification/dam_break_water.toml") +
          " --set run.time_step=" + dt + " --set run.checkpoint_interval=0.01" +
          " --threads 1 --out " + dir.string(),
      scratch);
}

std::string fmt_vtu(long index) {
  return fmt::format("particles_{:06d}.vtu", index);
}

/// The message's "in step N (t = A to B s), particle P at (x, y) m": N, A, B, P, x, y.
struct Where {
  long step = -1;
  double from = 0, to = 0;
  long particle = -1;
  double x = 0, y = 0;
};

Where where_of(const std::string& message) {
  static const std::regex pattern(
      R"(in step (\d+) \(t = ([-0-9.e+]+) to ([-0-9.e+]+) s\), particle (\d+) at \(([-0-9.e+]+), ([-0-9.e+]+)\) m)");
  std::smatch m;
  if (!std::regex_search(message, m, pattern)) return {};
  return {std::stol(m[1]), std::stod(m[2]), std::stod(m[3]),
          std::stol(m[4]), std::stod(m[5]), std::stod(m[6])};
}

TEST(Divergence, TenfoldTimeStepFailsNamingStepTimeAndParticleAndKeepsTheLastGoodOutput) {
  ScratchDir scratch("diverge_10x");
  const auto run = scratch / "run";
  const auto r = run_dam_break(run, "0.005", scratch);
  ASSERT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("run failed: a particle left the domain"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run.time_step = 0.005 s"), std::string::npos) << r.err;
  const Where w = where_of(r.err);
  ASSERT_GT(w.step, 1) << r.err;  // at least one good step before
  EXPECT_NEAR(w.from, 0.005 * (w.step - 1), 1e-9);
  EXPECT_NEAR(w.to, 0.005 * w.step, 1e-9);
  // The particle named is outside the tank's box, or the message would not say so.
  EXPECT_TRUE(w.x < -0.0325 || w.x >= 0.6325 || w.y < -0.0325 || w.y >= 0.5075) << r.err;

  const auto summary = testing::read_json(run / "summary.json");
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_NE(r.err.find(summary["error"].get<std::string>()), std::string::npos) << r.err;
  const long good = w.step - 1;
  EXPECT_EQ(summary["steps"].get<long>(), good);
  EXPECT_NEAR(summary["simulated_time_s"].get<double>(), 0.005 * good, 1e-12);
  EXPECT_TRUE(summary.contains("front_position_m"));
  // One timeseries row per good step, the last that of the last good step.
  const std::string rows = slurp(run / "timeseries.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), good + 1) << rows;
  // Snapshots and checkpoints every 2 steps: the last of each is of a good step.
  const auto snapshots =
      std::distance(fs::directory_iterator(run / "vtk"), fs::directory_iterator{});
  EXPECT_EQ(snapshots, good / 2 + 1);  // step 0 too
  EXPECT_NE(slurp(run / "particles.pvd").find(fmt_vtu(good / 2)), std::string::npos);
  const auto kept = checkpoint_files(run);
  ASSERT_FALSE(kept.empty());
  const auto newest = decode_checkpoint<2>(slurp(kept.back()));
  EXPECT_EQ(newest.solver.step, good - good % 2);
  const std::string log = slurp(run / "log.txt");
  EXPECT_NE(log.find("the last good checkpoint is " + kept.back().filename().string()),
            std::string::npos)
      << log;

  // Deterministic: resuming from the kept checkpoint fails again, in the same step, the same way.
  const auto again = testing::run_freshflow("run --resume " + run.string(), scratch);
  EXPECT_EQ(again.code, 3) << again.err;
  EXPECT_NE(again.err.find("resumed from checkpoint at step " + std::to_string(newest.solver.step)),
            std::string::npos)
      << again.err;
  const Where w2 = where_of(again.err);
  EXPECT_EQ(w2.step, w.step);
  EXPECT_EQ(w2.particle, w.particle);
}

TEST(Divergence, HundredfoldTimeStepFailsInTheFirstStepAndSaysNoCheckpointWasDue) {
  ScratchDir scratch("diverge_100x");
  const auto run = scratch / "run";
  const auto r = run_dam_break(run, "0.05", scratch);
  ASSERT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("a particle left the domain"), std::string::npos) << r.err;
  const Where w = where_of(r.err);
  EXPECT_EQ(w.step, 1) << r.err;
  EXPECT_EQ(w.from, 0.0);
  EXPECT_GE(w.particle, 0);
  const auto summary = testing::read_json(run / "summary.json");
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_EQ(summary["steps"], 0);
  EXPECT_TRUE(fs::exists(run / "vtk" / "particles_000000.vtu"));  // the initial state
  EXPECT_TRUE(checkpoint_files(run).empty());
  EXPECT_NE(r.err.find("no checkpoint was due before the failure"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace freshflow
