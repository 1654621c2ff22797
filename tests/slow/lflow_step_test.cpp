// The L-flow's run-out against the time step (slow label: four 2D runs of the thesis cases, a
// few minutes in all). With the density error relaxed in time (mps.density_relaxation_time =
// 2 ms, gamma = dt / 2 ms) the run-out of series 1 and 2 at 25 cm changes by less than 3 %
// between the case's 1 ms and 0.5 ms; measured -0.3 % and -0.7 % (with gamma = 1 both move by
// about 9 %; docs/lflow.md, "How much the time step moves these numbers").

#include <gtest/gtest.h>

#include "support/cli.hpp"

namespace freshflow {
namespace {

double run_out(const std::string& file, const std::string& time_step,
               const testing::ScratchDir& scratch) {
  const auto result = testing::run_freshflow(
      "run " + testing::source_path(file) + " --out " + (scratch / "run").string() +
          " --threads 1 --set run.dimension=2 --set mps.density_relaxation_time=0.002"
          " --set run.time_step=" +
          time_step,
      scratch);
  EXPECT_EQ(result.code, 0) << result.err;
  const auto s = testing::read_json(scratch / "run" / "summary.json");
  EXPECT_EQ(s["status"], "finished");
  return s["final_flow_distance_m"].get<double>();
}

void expect_converged_in_the_step(const std::string& file, const std::string& name) {
  testing::ScratchDir coarse(name + "_1ms"), fine(name + "_05ms");
  const double a = run_out(file, "0.001", coarse);
  const double b = run_out(file, "0.0005", fine);
  EXPECT_NEAR(b / a, 1.0, 0.03) << "1 ms: " << a << " m, 0.5 ms: " << b << " m";
}

TEST(LFlowSlow, SeriesOneRunOutIsConvergedInTheStepWithARelaxationTime) {
  expect_converged_in_the_step("cases/thesis/lflow_s1_h25.toml", "lflow_s1_step");
}

TEST(LFlowSlow, SeriesTwoRunOutIsConvergedInTheStepWithARelaxationTime) {
  expect_converged_in_the_step("cases/thesis/lflow_s2_h25.toml", "lflow_s2_step");
}

}  // namespace
}  // namespace freshflow
