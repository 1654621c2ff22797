// The hydrostatic column of cases/verification/hydrostatic_column.toml (issue: I-MPS part 1),
// in 2D and 3D: the bottom pressure within 2 % of rho g (H - l0/2) after settling, and no
// particle drifting more than 0.1 spacing in 2 s; and the no-slip ghosts that hold a stiff one.

#include <gtest/gtest.h>

#include "support/cli.hpp"

namespace freshflow {
namespace {

using testing::ScratchDir;

nlohmann::json run_column(const std::string& extra, const ScratchDir& scratch) {
  const auto result = testing::run_freshflow(
      "run " + testing::source_path("cases/verification/hydrostatic_column.toml") + " --out " +
          (scratch / "run").string() + " " + extra,
      scratch);
  EXPECT_EQ(result.code, 0) << result.err;
  return testing::read_json(scratch / "run" / "summary.json");
}

void expect_hydrostatic_pressure(const nlohmann::json& summary) {
  const double p = summary["bottom_pressure_pa"];
  const double theory = summary["theory"]["bottom_pressure_pa"];
  EXPECT_NEAR(p / theory, 1.0, 0.02)
      << "bottom pressure " << p << " Pa, theory " << theory << " Pa";
  EXPECT_EQ(summary["status"], "finished");
  EXPECT_NEAR(summary["simulated_time_s"].get<double>(), 2.0, 1e-9);
}

TEST(HydrostaticColumn, TwoDimensional) {
  ScratchDir scratch("hydrostatic_2d");
  const auto summary = run_column("", scratch);
  expect_hydrostatic_pressure(summary);
  EXPECT_LT(summary["max_drift_spacings"].get<double>(), 0.1);
}

TEST(HydrostaticColumn, ThreeDimensional) {
  // With the pressure predictor (docs/imps.md): 0.051 spacing; without it the box's top edges
  // drift 0.33 in 2 s.
  ScratchDir scratch("hydrostatic_3d");
  const auto summary = run_column("--set run.dimension=3", scratch);
  expect_hydrostatic_pressure(summary);
  EXPECT_LT(summary["max_drift_spacings"].get<double>(), 0.1);
}

TEST(HydrostaticColumn, ResultDoesNotDependOnTheThreadCount) {
  ScratchDir one("threads_1"), two("threads_2");
  const auto a = run_column("--set run.end_time=0.2 --threads 1", one);
  const auto b = run_column("--set run.end_time=0.2 --threads 2", two);
  // Every loop writes only its own particle and every reduction is serial: bit for bit.
  EXPECT_EQ(a["bottom_pressure_pa"].get<double>(), b["bottom_pressure_pa"].get<double>());
  EXPECT_EQ(a["max_drift_m"].get<double>(), b["max_drift_m"].get<double>());
  EXPECT_EQ(testing::slurp(one / "run/timeseries.csv"), testing::slurp(two / "run/timeseries.csv"));
}

// A stiff viscous column (1200 Pa s at 4 mm and 1 ms: mu dt / (rho l0^2) = 36) on no-slip walls.
// With lagged ghosts it slides along its side walls in a growing rotation and a particle leaves
// the box at t = 0.28 s; "auto" takes the implicit ghosts, says so, and holds it at rest.
constexpr const char* kStiffColumn =
    "--set run.spacing=0.004 --set run.time_step=0.001 --set column.width=0.1 "
    "--set column.height=0.1 --set material.plastic_viscosity=1200";

TEST(HydrostaticColumn, AStiffViscousColumnIsHeldByTheImplicitGhostsThatAutoChooses) {
  ScratchDir scratch("stiff_column");
  const auto summary = run_column(std::string(kStiffColumn) + " --set run.end_time=0.5", scratch);
  EXPECT_EQ(summary["status"], "finished");
  EXPECT_LT(summary["max_drift_spacings"].get<double>(), 0.05);
  const double p = summary["bottom_pressure_pa"];
  EXPECT_NEAR(p / summary["theory"]["bottom_pressure_pa"].get<double>(), 1.0, 0.02);
  EXPECT_NE(testing::slurp(scratch / "run/log.txt").find("no-slip ghosts: implicit"),
            std::string::npos);
}

TEST(HydrostaticColumn, LaggedGhostsAboveTheirLimitAreWarnedOf) {
  ScratchDir scratch("stiff_column_lagged");
  const auto summary = run_column(
      std::string(kStiffColumn) + " --set run.end_time=0.01 --set mps.no_slip_ghosts=lagged",
      scratch);
  bool warned = false;
  for (const auto& w : summary["warnings"])
    warned |= w.get<std::string>().find("mps.no_slip_ghosts") != std::string::npos;
  EXPECT_TRUE(warned) << summary["warnings"].dump();
}

}  // namespace
}  // namespace freshflow
