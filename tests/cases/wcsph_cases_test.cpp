// The verification cases under WCSPH (docs/wcsph.md): the hydrostatic column's bottom
// pressure, the water dam break against Martin & Moyce (1952), the applicability warning of
// thesis (3.34), and the adaptive step landing on the output times.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "support/cli.hpp"
#include "support/timeseries.hpp"

namespace freshflow {
namespace {

using testing::ScratchDir;

nlohmann::json run_wcsph(const std::string& file, const std::string& extra,
                         const ScratchDir& scratch) {
  return testing::run_case_summary(file, "--set run.method=wcsph " + extra, scratch);
}

TEST(WcsphColumn, BottomPressureWithinTwoPercentAndStepsLandOnOutputs) {
  // 2D, l0 = 10 mm, 1 s, the extrapolated walls that "auto" takes (docs/wcsph.md: +0.97 %).
  ScratchDir scratch("wcsph_column");
  const auto s =
      run_wcsph("cases/verification/hydrostatic_column.toml", "--set run.end_time=1.0", scratch);
  ASSERT_EQ(s["status"], "finished");
  const double p = s["bottom_pressure_pa"], theory = s["theory"]["bottom_pressure_pa"];
  EXPECT_NEAR(p, theory, 0.02 * theory);
  EXPECT_EQ(s["simulated_time_s"].get<double>(), 1.0);
  const double mean = s["time_step_s"], smallest = s["time_step_min_s"];
  EXPECT_LE(smallest, mean);
  EXPECT_LE(mean, 0.002);  // run.time_step is only the upper bound
  EXPECT_NEAR(mean, 1.0 / s["steps"].get<double>(), 1e-15);
  EXPECT_GT(s["density_ratio_max"].get<double>(), 1.0);
  EXPECT_LT(s["density_ratio_max"].get<double>(), 1.01);
  // Snapshots at t = 0, 0.1, ..., 1.0 exactly (21 of them).
  const std::string pvd = testing::slurp(scratch / "run" / "particles.pvd");
  EXPECT_NE(pvd.find("timestep=\"0.5\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("timestep=\"1\""), std::string::npos) << pvd;
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(scratch / "run" / "vtk"),
                          std::filesystem::directory_iterator{}),
            11);
}

TEST(WcsphColumn, AnotherSizeHoldsItsBottomPressureFromHalfASecondOn) {
  // A column of 0.1 x 0.2 m (the case's is 0.06 x 0.3 m), 2 s: every step from 0.5 s on within
  // 2 % of rho g (H - l0/2) (measured +0.91 .. +0.96 % over 5 s; with the thesis's repulsive
  // wall the same column swings from -6 % to +19 %, docs/wcsph.md). The drift stays under half a
  // spacing (0.34 spacings after 5 s).
  ScratchDir scratch("wcsph_column_other");
  const auto s =
      run_wcsph("cases/verification/hydrostatic_column.toml",
                "--set run.end_time=2.0 --set column.width=0.1 --set column.height=0.2", scratch);
  ASSERT_EQ(s["status"], "finished");
  const double theory = s["theory"]["bottom_pressure_pa"];
  EXPECT_NEAR(theory, 2065.0 * 9.81 * 0.195, 1e-6 * theory);
  const auto range = testing::range_from(
      testing::read_series(scratch / "run" / "timeseries.csv", "bottom_pressure_pa"), 0.5);
  EXPECT_NEAR(range.min, theory, 0.02 * theory);
  EXPECT_NEAR(range.max, theory, 0.02 * theory);
  EXPECT_GT(range.rows, 1000);
  EXPECT_LT(s["max_drift_spacings"].get<double>(), 0.5);
}

TEST(WcsphDamBreak, WaterFrontFollowsMartinAndMoyceAndWarns) {
  // 2D, l0 = 10 mm (a/10), the extrapolated walls that "auto" takes. Measured (docs/wcsph.md):
  // Z_sim - Z within +0.04 .. +0.25 for T <= 3.0 (at 5 mm: +0.03 .. +0.35 up to T = 3.35, as
  // I-MPS's +0.16 .. +0.32). Tolerance 0.3 a: the experiment's release lag (+0.1 to +0.3 a,
  // docs/dam_break.md) and one spacing (0.1 a) of front resolution. After T = 3 the 10 mm
  // tongue is one particle thick and may break up, so it is not compared.
  ScratchDir scratch("wcsph_dam_break");
  const auto s =
      run_wcsph("cases/verification/dam_break_water.toml", "--set run.spacing=0.01", scratch);
  ASSERT_EQ(s["status"], "finished");
  const double a = 0.1, scale = std::sqrt(2.0 * 9.81 / a);
  const auto front = testing::read_series(scratch / "run" / "timeseries.csv", "front_position_m");
  std::ifstream in(testing::source_path("cases/reference/martin_moyce_1952.csv"));
  int compared = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("a_1.125in,", 0) != 0 && line.rfind("a_2.25in,", 0) != 0) continue;
    std::stringstream fields(line.substr(line.find(',') + 1));
    double big_t, z;
    char comma;
    fields >> big_t >> comma >> z;
    if (big_t > 3.0) continue;
    EXPECT_NEAR(testing::at_time(front, big_t / scale) / a, z, 0.3) << line;
    ++compared;
  }
  EXPECT_GE(compared, 6);
  // Water from 0.2 m breaks (3.34) by far, and its fastest particles pass 0.1 c0.
  const auto& w = s["warnings"];
  ASSERT_EQ(w.size(), 2u) << w.dump();
  EXPECT_NE(w[0].get<std::string>().find("(3.34)"), std::string::npos);
  EXPECT_NE(w[1].get<std::string>().find("Mach"), std::string::npos);
  EXPECT_FALSE(s["wcsph"]["criterion_3_34_satisfied"].get<bool>());
  EXPECT_NE(testing::slurp(scratch / "run" / "log.txt").find("warning: WCSPH is outside"),
            std::string::npos);
}

TEST(WcsphApplicability, NoWarningForTheViscousDamBreak) {
  // Concrete (2354 kg/m3, 397 Pa s) from 0.2 m: (3.33) gives 1.16 m/s, under sqrt(2 g L) =
  // 1.98 m/s. The case's 4 mm, 2 ms (about 120 steps).
  ScratchDir scratch("wcsph_viscous");
  const auto s =
      run_wcsph("cases/verification/dam_break_viscous.toml", "--set run.end_time=0.002", scratch);
  ASSERT_EQ(s["status"], "finished");
  EXPECT_TRUE(s["warnings"].empty()) << s["warnings"].dump();
  EXPECT_TRUE(s["wcsph"]["criterion_3_34_satisfied"].get<bool>());
  EXPECT_TRUE(s["wcsph"]["max_speed_within_limit"].get<bool>());
  EXPECT_NEAR(s["wcsph"]["u_max_estimate_m_s"].get<double>(), 1.16, 0.01);
  EXPECT_NEAR(s["wcsph"]["mach_limit_speed_m_s"].get<double>(), 1.98, 0.01);
  // The viscous limit decides the step: 0.125 h^2 rho / mu = 1.71e-5 s at h = 1.2 x 4 mm, below
  // (3.26)'s 0.1 h / c0 = 2.4e-5 s.
  const double viscous = 0.125 * 0.0048 * 0.0048 * 2354 / 397;
  EXPECT_NEAR(s["time_step_s"].get<double>(), viscous, 0.02 * viscous);
}

TEST(WcsphTaylorCouette, TheInnerCylinderDragsTheFluid) {
  // The thesis's cell at 10 mm for 0.1 s under WCSPH: a smoke test of a closed domain with
  // moving extrapolated walls (c0 = 10 x the inner wall's 0.05 m/s). docs/wcsph.md has the 5 mm
  // numbers and why one wall layer transmits too little shear.
  ScratchDir scratch("wcsph_couette");
  const auto s = run_wcsph("cases/thesis/taylor_couette.toml",
                           "--set run.spacing=0.01 --set run.end_time=0.1", scratch);
  ASSERT_EQ(s["status"], "finished");
  EXPECT_NEAR(s["wcsph"]["sound_speed_m_s"].get<double>(), 0.5, 1e-12);
  EXPECT_GT(s["torque_per_length_n_m"].get<double>(), 0.0);
  EXPECT_LT(s["velocity_profile_rel_l2_error"].get<double>(), 0.6);
  EXPECT_LT(s["density_ratio_max"].get<double>(), 1.01);
}

TEST(WcsphViscosityCap, CapsOnlyTheYieldPartAndSaysSo) {
  // Bingham, tau_b = 100 Pa, beta = 100 s: 10100 Pa s at rest, capped at 1000 Pa s.
  ScratchDir scratch("wcsph_cap");
  const auto s = run_wcsph("cases/verification/taylor_couette_bingham.toml",
                           "--set run.spacing=0.01 --set run.end_time=0.01 "
                           "--set sph.viscosity_cap=1000",
                           scratch);
  ASSERT_EQ(s["status"], "finished");
  ASSERT_EQ(s["warnings"].size(), 1u) << s["warnings"].dump();
  EXPECT_NE(s["warnings"][0].get<std::string>().find("capped at 1000 Pa s"), std::string::npos);
  // The viscous limit at the cap: 0.125 h^2 rho / 1000 Pa s = 4.14e-5 s.
  EXPECT_NEAR(s["time_step_s"].get<double>(), 0.125 * 0.012 * 0.012 * 2300 / 1000, 2e-6);
  // A cap below the plastic viscosity (100 Pa s) caps nothing.
  ScratchDir low("wcsph_cap_low");
  const auto t = run_wcsph("cases/verification/taylor_couette_bingham.toml",
                           "--set run.spacing=0.01 --set run.end_time=0.001 "
                           "--set sph.viscosity_cap=10",
                           low);
  EXPECT_LE(t["time_step_s"].get<double>(), 0.125 * 0.012 * 0.012 * 2300 / 100);
  ASSERT_EQ(t["warnings"].size(), 1u);
  EXPECT_NE(t["warnings"][0].get<std::string>().find("capped at 100 Pa s"), std::string::npos);
}

}  // namespace
}  // namespace freshflow
