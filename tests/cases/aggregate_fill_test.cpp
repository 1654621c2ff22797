// A geometry's mortar filled with coarse aggregate (cases/aggregate_fill.hpp): the column of
// cases/examples/column_dpmp.toml, the thesis's concrete No.2 (Tables 4.2-4.4).

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support/cli.hpp"

namespace freshflow {
namespace {

using testing::ScratchDir;

testing::CliResult run_column(const ScratchDir& scratch, const std::string& extra) {
  return testing::run_freshflow("run " + testing::source_path("cases/examples/column_dpmp.toml") +
                                    " --out " + (scratch / "run").string() +
                                    " --threads 1 --set run.end_time=0.01 " + extra,
                                scratch);
}

// The fill reaches the concrete's 34.6 % within 0.01 and each class its share within 0.02
// (the generator's own tolerances, docs/aggregate.md), the grading's fineness modulus 6.72
// (4.4.3), and the log prints the CA system's constants of Table 4.3 (1005.9 Pa s, 21.8 Pa).
TEST(AggregateFill, TheColumnOfConcreteNo2HasItsGradingAndTable43Constants) {
  ScratchDir scratch("aggregate_fill");
  const auto result = run_column(scratch, "");
  ASSERT_EQ(result.code, 0) << result.err;
  const auto s = testing::read_json(scratch / "run" / "summary.json");
  EXPECT_NEAR(s["ca_volume_fraction_achieved"].get<double>(), 0.346, 0.01);
  const std::vector<double> shares{0.28, 0.36, 0.36};
  const double total = s["ca_volume_fraction_achieved"];
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(s["ca_volume_fraction_per_class"][k].get<double>() / total, shares[k], 0.02);
  EXPECT_NEAR(s["ca_fineness_modulus"].get<double>(), 6.72, 0.01);
  EXPECT_GT(s["ca_count"].get<int>(), 100);
  EXPECT_EQ(s["segregation_degree_thirds"].size(), 3u);
  std::ifstream log(scratch / "run" / "log.txt");
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_NE(text.str().find("plastic viscosity 1005.9 Pa s, yield stress 21.77"), std::string::npos)
      << text.str();
  // The snapshots carry the local mean viscosity (4.10); the time series the segregation
  // velocity of each of the three classes.
  std::ifstream vtu(scratch / "run" / "vtk" / "particles_000000.vtu");
  std::stringstream snapshot;
  snapshot << vtu.rdbuf();
  EXPECT_NE(snapshot.str().find("Name=\"mean_viscosity\""), std::string::npos);
  std::ifstream csv(scratch / "run" / "timeseries.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find("segregation_velocity_vertical_class3_m_s"), std::string::npos) << header;
  // The same seed gives the same packing; another seed another one.
  ScratchDir again("aggregate_fill_again");
  ASSERT_EQ(run_column(again, "").code, 0);
  EXPECT_EQ(testing::read_json(again / "run" / "summary.json")["ca_count_per_class"],
            s["ca_count_per_class"]);
  ScratchDir other("aggregate_fill_other");
  ASSERT_EQ(run_column(other, "--set run.seed=7").code, 0);
  EXPECT_NE(testing::read_json(other / "run" / "summary.json")["segregation_degree_thirds"],
            s["segregation_degree_thirds"]);
}

TEST(AggregateFill, AFractionAtTheMaximumPackingIsRefusedNamingTheKey) {
  ScratchDir scratch("aggregate_fill_bad");
  const auto result = run_column(scratch, "--set aggregate.volume_fraction=0.6");
  EXPECT_EQ(result.code, 2);
  EXPECT_NE(result.err.find("aggregate.volume_fraction"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace freshflow
