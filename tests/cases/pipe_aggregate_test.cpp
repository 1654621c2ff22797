// The pipe with coarse aggregate (DPMP): the quick example's coarse 2D pipe (5 mm) with its
// concrete made of a mortar and 30 % of aggregate of Table 5.4's grading, the mortar's density
// chosen so that the mixture's is the concrete's 2354 kg/m3. The wall balance against the exact
// theory of the simulated pipe, whose rho g L takes the mixture's density; the largest aggregate
// limited to a third of the pipe.

#include <gtest/gtest.h>

#include <filesystem>

#include "support/cli.hpp"
#include "support/timeseries.hpp"

namespace freshflow {
namespace {

using testing::ScratchDir;

/// The quick pipe with `aggregate` as its [aggregate] table and the mortar's density.
std::filesystem::path write_case(const ScratchDir& scratch, const std::string& classes) {
  std::string text = testing::slurp(testing::source_path("cases/examples/pipe_no1_quick.toml"));
  const std::string density = "density = 2354.0";
  const auto at = text.find(density);
  EXPECT_NE(at, std::string::npos);
  // 0.3 x 2630 + 0.7 x 2235.7 = 2354 kg/m3
  text.replace(at, density.size(), "density = 2235.7");
  text +=
      "\n[aggregate]\ndensity = 2630.0\nplastic_viscosity = 397.0\nyield_stress = 190.0\n"
      "volume_fraction = 0.3\nsize_classes_m = " +
      classes + "\nclass_fractions = [0.3, 0.4, 0.3]\n";
  return scratch.write("pipe_dpmp.toml", text);
}

const char* kTable54 = "[[0.005, 0.010], [0.010, 0.015], [0.015, 0.020]]";

TEST(PipeWithAggregate, PumpsTheMixtureAgainstTheTheoryOfItsMeanDensity) {
  ScratchDir scratch("pipe_dpmp");
  const auto result =
      testing::run_freshflow("run " + write_case(scratch, kTable54).string() +
                                 " --set run.end_time=0.6 --out " + (scratch / "run").string(),
                             scratch);
  ASSERT_EQ(result.code, 0) << result.err;
  const auto s = testing::read_json(scratch / "run" / "summary.json");
  EXPECT_GT(s["ca_count"].get<int>(), 100);
  EXPECT_NEAR(s["ca_volume_fraction_achieved"].get<double>(), 0.3, 0.01);
  // The theory's piston pressure carries the mixture's rho g L: 2354 x 9.81 x 0.3 = 6928 Pa of it
  // (the mortar's density alone would make it 348 Pa less).
  const auto& theory = s["theory"];
  EXPECT_GT(theory["piston_pressure_pa"].get<double>(), 2354.0 * 9.81 * 0.3);
  // Measured at 1 s: piston +0.8 %, slip velocity +0.6 %, wall shear stress +2.3 %.
  auto rel = [&](const char* name) {
    return s[name].get<double>() / theory[name].get<double>() - 1.0;
  };
  EXPECT_NEAR(rel("piston_pressure_pa"), 0.0, 0.03);
  EXPECT_NEAR(rel("slip_velocity_m_s"), 0.0, 0.03);
  EXPECT_NEAR(rel("wall_shear_stress_pa"), 0.0, 0.05);
  // The migration measures: the inner and outer halves hold ten lattice columns each, so at
  // the start their mean fraction is the column's; the wall layer is a whole number of bins.
  const auto csv = scratch / "run" / "timeseries.csv";
  const double inner = testing::read_series(csv, "ca_fraction_inner").front().second;
  const double outer = testing::read_series(csv, "ca_fraction_outer").front().second;
  EXPECT_NEAR(0.5 * (inner + outer), s["ca_volume_fraction_achieved"].get<double>(), 1e-9);
  const auto text = testing::slurp(csv);
  const auto header = text.substr(0, text.find('\n'));
  for (const char* column :
       {"ca_fraction_upper", "ca_fraction_lower", "ca_mean_radius_class1_m",
        "ca_mean_radius_class2_m", "ca_mean_radius_class3_m", "wall_layer_thickness_m"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
  const double layer = s["wall_layer_thickness_m"].get<double>();
  EXPECT_GE(layer, 0.0);
  EXPECT_LT(layer, 0.05);
}

TEST(PipeWithAggregate, AnAggregateOverAThirdOfThePipeIsRefusedNamingTheKey) {
  ScratchDir scratch("pipe_dpmp_too_large");
  const auto out = scratch / "run";
  const auto result = testing::run_freshflow(
      "run " + write_case(scratch, "[[0.005, 0.010], [0.010, 0.020], [0.020, 0.040]]").string() +
          " --out " + out.string(),
      scratch);
  EXPECT_EQ(result.code, 2) << result.err;
  EXPECT_NE(result.err.find("aggregate.size_classes_m"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("a third of pipe.diameter"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace freshflow
