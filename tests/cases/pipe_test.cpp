// The vertical pipe (geometry `pipe`, cases/thesis/pipe_no1.toml) at a coarse 10 mm over 2 s:
// the solver-dependent numbers against the exact plane-channel theory with slip (the 2 mm
// acceptance runs are under the `slow` label, tests/slow/pipe_2mm_test.cpp; numbers for every
// resolution in docs/pipe.md). At 10 mm the channel is 10 particles wide and the bulk's shear
// (3 % of the flow) is resolved by 2-3 particles, so only the wall balance is held tight here.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support/cli.hpp"

namespace freshflow {
namespace {

using testing::ScratchDir;

class CoarsePipe : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new ScratchDir("pipe_10mm");
    const auto result = testing::run_freshflow(
        "run " + testing::source_path("cases/thesis/pipe_no1.toml") +
            " --set run.spacing=0.01 --set run.end_time=2.0 --out " + (*scratch_ / "run").string(),
        *scratch_);
    ASSERT_EQ(result.code, 0) << result.err;
    summary_ = testing::read_json(*scratch_ / "run" / "summary.json");
  }
  static void TearDownTestSuite() { delete scratch_; }

  static double rel(const char* name) {
    return summary_[name].get<double>() / summary_["theory"][name].get<double>() - 1.0;
  }

  static inline ScratchDir* scratch_ = nullptr;
  static inline nlohmann::json summary_;
};

TEST_F(CoarsePipe, WallBalanceAgainstExactTheory) {
  // Theory for No.1 at 1500 cm3/s (data/thesis.toml): tau_w 415.9 Pa, V_s 0.1847 m/s.
  EXPECT_NEAR(summary_["theory"]["wall_shear_stress_pa"].get<double>(), 415.9, 0.1);
  EXPECT_NEAR(rel("wall_shear_stress_pa"), 0.0, 0.05);
  EXPECT_NEAR(rel("slip_velocity_m_s"), 0.0, 0.03);
  // The piston layer's pressure at 10 mm is +4 % (the 3 % is for 2 mm, where it is
  // met; docs/pipe.md has every resolution). `steady` is not asserted: at 10 mm the 0.5 s
  // moving average of the piston pressure scatters by 2-4 % (docs/pipe.md, "steady").
  EXPECT_NEAR(summary_["piston_pressure_pa"].get<double>() / 9400.0, 1.0, 0.05);
  // The bulk's shear share U - V_s is positive: the bulk shears, it does not slide as a plug.
  EXPECT_GT(summary_["bulk_shear_velocity_m_s"].get<double>(), 0.0);
}

TEST_F(CoarsePipe, ProfilesHaveAPlugAShearZoneAndSlip) {
  std::ifstream in(*scratch_ / "run" / "profiles" / "pipe_h150.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "r_m,u_sim_m_s,u_theory_m_s");
  std::vector<double> r, u, exact;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    double a, b, c;
    char comma;
    row >> a >> comma >> b >> comma >> c;
    r.push_back(a), u.push_back(b), exact.push_back(c);
  }
  ASSERT_EQ(r.size(), 5u);  // bins one spacing wide over the half-width of 50 mm
  const double speed = summary_["piston_speed_m_s"];
  for (std::size_t k = 0; k < r.size(); ++k)
    EXPECT_NEAR(u[k], exact[k], 0.03 * speed) << "r = " << r[k];
  // Plug: the centre bins move together; shear zone: the velocity falls towards the wall, where
  // it is the slip velocity, far from zero.
  EXPECT_NEAR(u[1] / u[0], 1.0, 0.01);
  EXPECT_LT(u.back(), u[0]);
  EXPECT_GT(u.back(), 0.9 * speed);
}

TEST_F(CoarsePipe, AxialPressureFallsToZeroAtTheFreeSurface) {
  std::ifstream in(*scratch_ / "run" / "profiles" / "pipe_axial_pressure.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "z_m,p_sim_pa,p_theory_pa");
  double worst = 0.0;
  int rows = 0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    double z, p, exact;
    char comma;
    row >> z >> comma >> p >> comma >> exact;
    worst = std::max(worst, std::abs(p - exact));
    ++rows;
  }
  EXPECT_GE(rows, 29);
  // Against the piston pressure of 9.4 kPa: the MPS pressure's row-to-row scatter is ~5 %.
  EXPECT_LT(worst, 0.1 * 9400.0);
}

TEST(ShortPipe, ReportsThatItCannotJudgeSteadiness) {
  ScratchDir scratch("pipe_short");
  const auto result = testing::run_freshflow(
      "run " + testing::source_path("cases/thesis/pipe_no1.toml") +
          " --set run.spacing=0.01 --set run.end_time=0.2 --out " + (scratch / "run").string(),
      scratch);
  ASSERT_EQ(result.code, 0) << result.err;
  const auto s = testing::read_json(scratch / "run" / "summary.json");
  EXPECT_FALSE(s["steady"].get<bool>());
  ASSERT_EQ(s["warnings"].size(), 1u);
  EXPECT_NE(s["warnings"][0].get<std::string>().find("steadiness"), std::string::npos);
  EXPECT_NE(testing::slurp(scratch / "run" / "log.txt").find("warning: pipe"), std::string::npos);
}

}  // namespace
}  // namespace freshflow
