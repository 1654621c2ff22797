// What the report plots: decimated curves that keep their extremes, axis labels with units, the
// thesis's L-flow numbers found by the run's material, and plots overlaid across runs.

#include "report/plot.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "report/run_plots.hpp"
#include "report/thesis_reference.hpp"

namespace freshflow::report {
namespace {

TEST(Decimate, KeepsAtMostTheLimitWithTheSpikesAndTheEnds) {
  std::vector<double> x, y;
  for (int i = 0; i < 100000; ++i) x.push_back(1e-3 * i), y.push_back(std::sin(1e-3 * i));
  y[31415] = 50.0, y[77777] = -40.0;  // one-sample spikes
  decimate(x, y, 2000);
  EXPECT_LE(x.size(), 2000u);
  EXPECT_GE(x.size(), 1900u);
  EXPECT_DOUBLE_EQ(x.front(), 0.0);
  EXPECT_DOUBLE_EQ(x.back(), 99.999);
  EXPECT_DOUBLE_EQ(*std::max_element(y.begin(), y.end()), 50.0);
  EXPECT_DOUBLE_EQ(*std::min_element(y.begin(), y.end()), -40.0);
  EXPECT_TRUE(std::is_sorted(x.begin(), x.end()));
}

TEST(Decimate, LeavesAShortCurveAloneButDropsNonFinitePoints) {
  std::vector<double> x{0, 1, 2, 3}, y{1, NAN, 3, 4};
  decimate(x, y, 2000);
  EXPECT_EQ(x, (std::vector<double>{0, 2, 3}));
  EXPECT_EQ(y, (std::vector<double>{1, 3, 4}));
}

TEST(AxisLabel, NamesTheQuantityAndItsUnit) {
  EXPECT_EQ(axis_label("r_m"), "r (m)");
  EXPECT_EQ(axis_label("u_sim_m_s"), "u (m/s)");
  EXPECT_EQ(axis_label("p_theory_pa"), "p (Pa)");
  EXPECT_EQ(axis_label("piston_pressure_pa"), "piston pressure (Pa)");
  EXPECT_EQ(axis_label("torque_per_length_n_m"), "torque per length (N m/m)");
  EXPECT_EQ(axis_label("stray_fluid_particles"), "stray fluid particles");
}

TEST(MergePlots, OverlaysPlotsOfOneIdInTheOrderTheyCame) {
  const Plot a{"p", "A", "t (s)", "p (Pa)", "", {{"one", SeriesKind::Simulated, 0, {0}, {1}}}};
  const Plot b{"q", "B", "t (s)", "u (m/s)", "", {{"two", SeriesKind::Simulated, 0, {0}, {1}}}};
  const Plot c{"p", "A'", "", "", "", {{"three", SeriesKind::Theory, 1, {0}, {2}}}};
  const auto merged = merge_plots({a, b, c});
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0].title, "A");
  ASSERT_EQ(merged[0].series.size(), 2u);
  EXPECT_EQ(merged[0].series[1].label, "three");
  EXPECT_EQ(to_json(merged[0])["series"][1]["kind"], "theory");
}

TEST(ThesisReference, FindsTheLFlowSeriesByItsDensityAndFill) {
  RunDirectory run;
  run.case_values = {{"geometry", {{"kind", "lflow"}}},
                     {"material", {{"density", 2039.0}}},
                     {"lflow", {{"fill_height", 0.25}}},
                     {"run", {{"method", "imps"}}},
                     {"wall", {{"slip", "murata"}}}};
  auto ref = thesis_reference(run);
  // data/thesis.toml [lflow.series.1]: Table 3.5 and Section 3.5.2.
  EXPECT_EQ(ref["series"], "1");
  EXPECT_DOUBLE_EQ(ref["final_flow_distance_m"]["experiment"].get<double>(), 0.063);
  EXPECT_DOUBLE_EQ(ref["stop_time_s"]["experiment"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(ref["final_flow_distance_m"]["thesis"].get<double>(), 0.108);  // MPS-B
  run.case_values["wall"]["slip"] = "none";
  run.case_values["run"]["method"] = "wcsph";
  EXPECT_DOUBLE_EQ(thesis_reference(run)["final_flow_distance_m"]["thesis"].get<double>(),
                   0.103);                          // SPH-0
  run.case_values["material"]["density"] = 1000.0;  // no thesis series
  EXPECT_TRUE(thesis_reference(run).empty());
}

TEST(ThesisReference, FindsTheLBoxSeriesByItsMortarOrBulkDensity) {
  RunDirectory run;
  run.case_values = {{"geometry", {{"kind", "lbox"}}},
                     {"material", {{"density", 2230.0}}},
                     {"aggregate", {{"volume_fraction", 0.346}}},
                     {"lbox", {{"standing_time", 10.0}}}};
  auto ref = thesis_reference(run);
  // data/thesis.toml [lbox_concrete.series.2]: Section 4.5.1, the mortar's density (Table 4.4).
  EXPECT_EQ(ref["series"], "2");
  EXPECT_DOUBLE_EQ(ref["final_flow_distance_m"]["experiment"].get<double>(), 0.63);
  EXPECT_DOUBLE_EQ(ref["stop_time_s"]["experiment"].get<double>(), 60.0);
  EXPECT_DOUBLE_EQ(ref["final_flow_distance_m"]["thesis"].get<double>(), 0.688);  // DPMP
  EXPECT_DOUBLE_EQ(ref["time_offset_s"].get<double>(), 10.0);
  // One phase: the concrete's bulk density (Table 4.2) and the thesis's one-phase run.
  run.case_values = {{"geometry", {{"kind", "lbox"}}}, {"material", {{"density", 2385.0}}}};
  ref = thesis_reference(run);
  EXPECT_EQ(ref["series"], "1");
  EXPECT_DOUBLE_EQ(ref["final_flow_distance_m"]["thesis"].get<double>(), 0.578);
  EXPECT_FALSE(ref.contains("time_offset_s"));
}

TEST(SweepPlots, PlotsPistonPressureAgainstFlowRateOfSeveralPipeRuns) {
  std::vector<RunDirectory> runs(3);
  const double rates[] = {0.0025, 0.0005, 0.0015};
  for (int k = 0; k < 3; ++k) {
    runs[k].case_values = {{"geometry", {{"kind", "pipe"}}}, {"pipe", {{"flow_rate", rates[k]}}}};
    runs[k].summary = {{"piston_pressure_pa", 1000.0 * (k + 1)},
                       {"theory", {{"piston_pressure_pa", 900.0 * (k + 1)}}}};
  }
  const auto plots = sweep_plots(runs);
  ASSERT_EQ(plots.size(), 1u);
  ASSERT_EQ(plots[0].series.size(), 2u);  // no thesis values given: simulated and theory
  const auto& q = plots[0].series[0].x;   // in cm3/s, by flow rate
  ASSERT_EQ(q.size(), 3u);
  EXPECT_NEAR(q[0], 500.0, 1e-9);
  EXPECT_NEAR(q[1], 1500.0, 1e-9);
  EXPECT_NEAR(q[2], 2500.0, 1e-9);
  EXPECT_EQ(plots[0].series[0].y, (std::vector<double>{2000.0, 3000.0, 1000.0}));
  EXPECT_EQ(plots[0].series[1].y, (std::vector<double>{1800.0, 2700.0, 900.0}));
  runs.resize(1);  // one flow rate is no sweep
  EXPECT_TRUE(sweep_plots(runs).empty());
}

TEST(SweepPlots, OnePhaseAndTwoPhaseRunsAreSeparateSeriesOverOneTheory) {
  std::vector<RunDirectory> runs(4);
  const double rates[] = {0.0005, 0.0005, 0.0015, 0.0015};
  for (int k = 0; k < 4; ++k) {
    runs[k].case_values = {{"geometry", {{"kind", "pipe"}}}, {"pipe", {{"flow_rate", rates[k]}}}};
    runs[k].summary = {{"piston_pressure_pa", 1000.0 + k},
                       {"ca_count", k % 2 == 1 ? 114 : 0},
                       {"theory", {{"piston_pressure_pa", 900.0 * (k / 2 + 1)}}}};
  }
  const auto plots = sweep_plots(runs);
  ASSERT_EQ(plots.size(), 1u);
  ASSERT_EQ(plots[0].series.size(), 3u);  // one phase, two phases, theory
  EXPECT_EQ(plots[0].series[0].label, "one phase");
  EXPECT_EQ(plots[0].series[0].y, (std::vector<double>{1000.0, 1002.0}));
  EXPECT_EQ(plots[0].series[1].label, "mortar + aggregate (DPMP)");
  EXPECT_EQ(plots[0].series[1].y, (std::vector<double>{1001.0, 1003.0}));
  EXPECT_NE(plots[0].series[0].run, plots[0].series[1].run);              // told apart by colour
  EXPECT_EQ(plots[0].series[2].y, (std::vector<double>{900.0, 1800.0}));  // once a flow rate
}

}  // namespace
}  // namespace freshflow::report
