// Bad input to `freshflow run`: one message naming the key and the reason, exit code 2, and no
// run directory left behind.

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "support/cli.hpp"

namespace freshflow {
namespace {

using testing::ScratchDir;

const char* kGoodCase = R"(
[run]
spacing = 0.01
time_step = 0.002
end_time = 0.01
[material]
density = 1000.0
plastic_viscosity = 1.0
[geometry]
kind = "column"
[column]
width = 0.06
height = 0.1
)";

/// A small pipe case with `pipe_keys` as its [pipe] section and `wall_keys` as its [wall].
std::string pipe_case(const std::string& pipe_keys, const std::string& wall_keys =
                                                        "slip = \"tribological\"\n"
                                                        "viscous_constant = 893.0\n"
                                                        "slip_yield_stress = 251.0\n") {
  return "[run]\nspacing = 0.01\ntime_step = 0.001\nend_time = 0.01\n"
         "[material]\ndensity = 2354.0\nrheology = \"bingham\"\nplastic_viscosity = 397.0\n"
         "yield_stress = 190.0\n[geometry]\nkind = \"pipe\"\n[wall]\n" +
         wall_keys + "[pipe]\n" + pipe_keys;
}
const std::string kPipe = "diameter = 0.1\nfill_length = 0.3\n";

/// A small L-flow case with a VGM mortar whose [material.vgm] section is `vgm_keys`.
std::string vgm_case(const std::string& vgm_keys, const std::string& fill = "0.25") {
  return "[run]\nspacing = 0.01\ntime_step = 0.001\nend_time = 0.01\n"
         "[material]\ndensity = 2065.0\nrheology = \"vgm\"\n[material.vgm]\n" +
         vgm_keys + "[geometry]\nkind = \"lflow\"\n[lflow]\nfill_height = " + fill + "\n";
}
const std::string kVgmRest = "mu0 = 85.4\ngamma_dot_f = 0.192\nphi = 0.096\nc_w1 = 198.0\n";

struct BadCase {
  const char* name;
  std::string override_or_file;  ///< a --set assignment, or a whole file when it has a newline
  const char* key;               ///< what the message must name
};

class BadCaseTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadCaseTest, ExitsTwoNamingTheKeyAndWritesNothing) {
  const auto& bad = GetParam();
  ScratchDir scratch(std::string("bad_") + bad.name);
  std::string args;
  if (bad.override_or_file.find('\n') != std::string::npos) {
    args = scratch.write("case.toml", bad.override_or_file).string();
  } else {
    args = scratch.write("case.toml", kGoodCase).string();
    if (!bad.override_or_file.empty()) args += " --set '" + bad.override_or_file + "'";
  }
  const auto out = scratch / "run";
  const auto result = testing::run_freshflow("run " + args + " --out " + out.string(), scratch);
  EXPECT_EQ(result.code, 2) << result.err;
  EXPECT_NE(result.err.find(bad.key), std::string::npos) << "message: " << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "a run directory was left behind";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadCaseTest,
    ::testing::Values(
        BadCase{"negative_density", "material.density=-1000", "material.density"},
        BadCase{"zero_density", "material.density=0", "material.density"},
        BadCase{"coarse_spacing", "run.spacing=0.02", "column.width"},
        BadCase{"zero_time_step", "run.time_step=0", "run.time_step"},
        BadCase{"negative_time_step", "run.time_step=-0.001", "run.time_step"},
        BadCase{"unknown_geometry", "geometry.kind=tower", "geometry.kind"},
        BadCase{"unknown_key", "run.spacng=0.01", "run.spacng"},
        BadCase{"wrong_type", "run.spacing=\"fine\"", "run.spacing"},
        BadCase{"nan", "run.end_time=nan", "run.end_time"},
        BadCase{"huge", "run.dimension=99999999999", "run.dimension"},
        BadCase{"negative_viscosity", "material.plastic_viscosity=-3",
                "material.plastic_viscosity"},
        BadCase{"not_whole_spacings", "column.width=0.065", "column.width"},
        BadCase{"missing_density", "[run]\nspacing = 0.01\ntime_step = 0.001\nend_time = 0.1\n",
                "material.density"},
        BadCase{"syntax_error", "[run\nspacing = 0.01\n", "line 1"},
        BadCase{"empty_file", "\n", "run.spacing"},
        BadCase{"truncated_file", "[run]\nspacing = 0.01\ntime_ste", "line 3"},
        BadCase{"binary_junk",
                std::string("\x7f"
                            "ELF\x02\x01\n\x01\x00junk",
                            13),
                "case.toml"},
        BadCase{"bracket_then_newline", "[run]\nspacing = 0.01\n[\n", "line 3"},
        BadCase{"non_ascii_value", "[run]\nspacing = 0.01 \xc3\xa9\n", "line 2, column 16"},
        BadCase{"huge_spacing", "run.spacing=1e300", "column.width"},
        BadCase{"infinite_end_time", "run.end_time=inf", "run.end_time"},
        BadCase{"negative_gravity", "gravity=-9.81", "gravity"},
        BadCase{"array_for_number", "run.spacing=[0.01]", "run.spacing"},
        BadCase{"string_for_integer", "run.dimension=\"two\"", "run.dimension"},
        BadCase{"real_for_integer", "run.dimension=2.5", "run.dimension"},
        BadCase{"number_for_boolean", "mps.clamp_negative_pressure=1",
                "mps.clamp_negative_pressure"},
        BadCase{"relaxation_and_its_time",
                std::string(kGoodCase) +
                    "[mps]\ndensity_relaxation = 0.5\ndensity_relaxation_time = 0.002\n",
                "mps.density_relaxation_time"},
        BadCase{"zero_relaxation_time", "mps.density_relaxation_time=0",
                "mps.density_relaxation_time"},
        BadCase{"zero_output_interval", "run.output_interval=0", "run.output_interval"},
        BadCase{"threshold_above_one", "run.surface_threshold=1.5", "run.surface_threshold"},
        BadCase{"laplacian_radius_too_large", "mps.laplacian_radius=9", "mps.laplacian_radius"},
        BadCase{"zero_tolerance", "solver.pressure.tolerance=0", "solver.pressure.tolerance"},
        BadCase{"zero_iterations", "solver.viscosity.max_iterations=0",
                "solver.viscosity.max_iterations"},
        BadCase{"unknown_rheology", "material.rheology=honey", "material.rheology"},
        BadCase{"unknown_preconditioner", "solver.pressure.preconditioner=multigrid",
                "solver.pressure.preconditioner"},
        BadCase{"unknown_section", "tower.height=0.1", "tower.height"},
        BadCase{"misspelt_key_of_the_law", "material.plastic_viscosty=2",
                "did you mean "
                "'material.plastic_viscosity'?"},
        BadCase{"misspelt_key_of_another_law", "material.yeild_stress=5",
                "did you mean "
                "'material.yield_stress'?"},
        BadCase{"misspelt_key_of_the_geometry", "column.widht=0.06",
                "did you mean "
                "'column.width'?"},
        BadCase{"cg_with_implicit_ghosts",
                std::string(kGoodCase) +
                    "[mps]\nno_slip_ghosts = \"implicit\"\n[solver.viscosity]\nmethod = \"cg\"\n",
                "solver.viscosity.method"},
        BadCase{"unknown_ghosts", "mps.no_slip_ghosts=explicit", "mps.no_slip_ghosts"},
        BadCase{"time_step_beyond_end", "run.time_step=1", "run.time_step"},
        BadCase{"pipe_zero_flow_rate", pipe_case(kPipe + "flow_rate = 0.0\n"), "pipe.flow_rate"},
        BadCase{"pipe_negative_flow_rate", pipe_case(kPipe + "flow_rate = -1e-3\n"),
                "pipe.flow_rate"},
        BadCase{"pipe_negative_slip_constant",
                pipe_case(kPipe + "flow_rate = 1.5e-3\n",
                          "slip = \"tribological\"\nviscous_constant = -893.0\n"
                          "slip_yield_stress = 251.0\n"),
                "wall.viscous_constant"},
        BadCase{"pipe_short_fill",
                pipe_case("diameter = 0.1\nfill_length = 0.03\nflow_rate = 1.5e-3\n"),
                "pipe.fill_length"},
        BadCase{"pipe_narrow",
                pipe_case("diameter = 0.03\nfill_length = 0.3\nflow_rate = 1.5e-3\n"),
                "pipe.diameter"},
        BadCase{"pipe_probe_outside_fill",
                pipe_case(kPipe + "flow_rate = 1.5e-3\nprobe_heights = [0.5]\n"),
                "pipe.probe_heights"},
        BadCase{"pipe_too_short", pipe_case(kPipe + "flow_rate = 1.5e-3\nlength = 0.2\n"),
                "pipe.length"},
        BadCase{"slip_constant_without_law",
                pipe_case(kPipe + "flow_rate = 1.5e-3\n", "viscous_constant = 893.0\n"),
                "wall.viscous_constant"},
        BadCase{"pipe_horizontal",
                pipe_case(kPipe + "flow_rate = 1.5e-3\norientation = \"horizontal\"\n"),
                "pipe.orientation"},
        BadCase{"unknown_method", "run.method=isph", "run.method"},
        BadCase{"smoothing_length_too_small", "sph.smoothing_length=0.9", "sph.smoothing_length"},
        BadCase{"smoothing_length_too_large", "sph.smoothing_length=2.5", "sph.smoothing_length"},
        BadCase{"tait_gamma_one", "sph.gamma=1", "sph.gamma"},
        BadCase{"tait_gamma_below_one", "sph.gamma=0.5", "sph.gamma"},
        BadCase{"unknown_viscous_integration", "sph.viscous_integration=semi",
                "sph.viscous_integration"},
        BadCase{"unknown_sph_walls", "sph.walls=ghost", "sph.walls"},
        BadCase{"unknown_gradient_normalisation", "sph.gradient_normalisation=full",
                "sph.gradient_normalisation"},
        BadCase{"extrapolated_walls_with_slip",
                "[run]\nmethod = \"wcsph\"\nspacing = 0.01\ntime_step = 0.002\nend_time = 0.01\n"
                "[material]\ndensity = 1000.0\nplastic_viscosity = 1.0\n[geometry]\n"
                "kind = \"column\"\n[column]\nwidth = 0.06\nheight = 0.1\n[sph]\n"
                "walls = \"extrapolated\"\n[wall]\nslip = \"free\"\n",
                "sph.walls"},
        BadCase{"implicit_wcsph_viscosity_by_bicgstab",
                "[run]\nmethod = \"wcsph\"\nspacing = 0.01\ntime_step = 0.002\nend_time = 0.01\n"
                "[material]\ndensity = 1000.0\nplastic_viscosity = 1.0\n[geometry]\n"
                "kind = \"column\"\n[column]\nwidth = 0.06\nheight = 0.1\n[sph]\n"
                "viscous_integration = \"implicit\"\n[solver.viscosity]\nmethod = \"bicgstab\"\n",
                "solver.viscosity"},
        BadCase{"vgm_angle_above_right", vgm_case("kappa = 1.9\ntheta_f = 1.7\n" + kVgmRest),
                "material.vgm.theta_f"},
        BadCase{"vgm_negative_angle", vgm_case("kappa = 1.9\ntheta_f = -0.1\n" + kVgmRest),
                "material.vgm.theta_f"},
        BadCase{"vgm_angles_sum_to_right",
                vgm_case("kappa = 1.9\ntheta_f = 1.0\nmu0 = 85.4\ngamma_dot_f = 0.192\n"
                         "phi = 0.6\nc_w1 = 198.0\n"),
                "material.vgm.phi"},
        BadCase{"vgm_negative_kappa", vgm_case("kappa = -1.9\ntheta_f = 0.132\n" + kVgmRest),
                "material.vgm.kappa"},
        BadCase{"vgm_zero_failure_rate",
                vgm_case("kappa = 1.9\ntheta_f = 0.132\nmu0 = 85.4\ngamma_dot_f = 0.0\n"
                         "phi = 0.096\nc_w1 = 198.0\n"),
                "material.vgm.gamma_dot_f"},
        BadCase{"pipe_frictionless", pipe_case(kPipe + "flow_rate = 1.5e-3\n", "slip = \"free\"\n"),
                "wall.slip"},
        BadCase{"lflow_overfilled", vgm_case("kappa = 1.9\ntheta_f = 0.132\n" + kVgmRest, "0.8"),
                "lflow.fill_height"}),
    [](const auto& info) { return std::string(info.param.name); });

/// Keys of a law or geometry the case did not choose: the run goes on without them, and says
/// which law or geometry they belong to in log.txt and summary.json `warnings`.
struct SetAsideKey {
  const char* name;
  std::string assignment;  ///< --set on the good column case
  std::string warning;     ///< what the warning must say
};

class SetAsideKeyTest : public ::testing::TestWithParam<SetAsideKey> {};

TEST_P(SetAsideKeyTest, RunsAndWarnsNamingItsOwner) {
  const auto& key = GetParam();
  ScratchDir scratch(std::string("aside_") + key.name);
  const auto file = scratch.write("case.toml", kGoodCase);
  const auto out = scratch / "run";
  const auto result = testing::run_freshflow(
      "run " + file.string() + " --set '" + key.assignment + "' --out " + out.string(), scratch);
  ASSERT_EQ(result.code, 0) << result.err;
  const auto summary = testing::read_json(out / "summary.json");
  std::string listed;
  for (const auto& w : summary["warnings"]) listed += w.get<std::string>() + "\n";
  EXPECT_NE(listed.find(key.warning), std::string::npos) << listed;
  EXPECT_NE(testing::slurp(out / "log.txt").find("warning: " + key.warning), std::string::npos);
  const auto resolved = toml::parse_file((out / "case.toml").string());
  const auto name = key.assignment.substr(0, key.assignment.find('='));
  EXPECT_FALSE(resolved.at_path(name)) << name << ": an ignored key is not in the resolved case";
}

INSTANTIATE_TEST_SUITE_P(
    Keys, SetAsideKeyTest,
    ::testing::Values(
        SetAsideKey{"other_geometry", "pipe.diameter=0.1",
                    "pipe.diameter belongs to the geometry \"pipe\", not the chosen \"column\": "
                    "ignored"},
        SetAsideKey{"other_rheology", "material.yield_stress=50",
                    "material.yield_stress belongs to the rheology law \"bingham\", not the "
                    "chosen \"newtonian\": ignored"},
        SetAsideKey{"vgm_constant", "material.vgm.c_w1=198",
                    "material.vgm.c_w1 belongs to the rheology law \"vgm\""}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(BadCase, SwitchingTheLawOfACaseFileWithSeveralLawsRuns) {
  // The thesis's L-flow cases hold Bingham's and VGM's constants; either law runs from them.
  ScratchDir scratch("aside_switch_law");
  const auto result =
      testing::run_freshflow("run " + testing::source_path("cases/thesis/lflow_s1_h25.toml") +
                                 " --set run.dimension=2 --set material.rheology=newtonian --set "
                                 "run.end_time=0.002 --out " +
                                 (scratch / "run").string(),
                             scratch);
  ASSERT_EQ(result.code, 0) << result.err;
  const auto log = testing::slurp(scratch / "run/log.txt");
  EXPECT_NE(log.find("material.yield_stress belongs to the rheology law \"bingham\""),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("material.vgm.c_w1"), std::string::npos) << log;
}

TEST(BadCase, UnreadableFileIsNamed) {
  ScratchDir scratch("bad_missing_file");
  const auto result = testing::run_freshflow(
      "run /nonexistent/case.toml --out " + (scratch / "run").string(), scratch);
  EXPECT_EQ(result.code, 2);
  EXPECT_NE(result.err.find("/nonexistent/case.toml"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(scratch / "run"));
}

TEST(BadCase, ExistingOutputNeedsOverwrite) {
  ScratchDir scratch("bad_existing_out");
  std::filesystem::create_directories(scratch / "run");
  scratch.write("run/keep.txt", "precious");
  const auto file = scratch.write("case.toml", kGoodCase);
  const auto result = testing::run_freshflow(
      "run " + file.string() + " --out " + (scratch / "run").string(), scratch);
  EXPECT_EQ(result.code, 2);
  EXPECT_NE(result.err.find("--overwrite"), std::string::npos) << result.err;
  EXPECT_EQ(testing::slurp(scratch / "run/keep.txt"), "precious");
}

TEST(BadCase, GoodCaseRunsAndWritesTheRunDirectory) {
  ScratchDir scratch("good_case");
  const auto file = scratch.write("case.toml", kGoodCase);
  const auto result = testing::run_freshflow(
      "run " + file.string() + " --out " + (scratch / "run").string(), scratch);
  ASSERT_EQ(result.code, 0) << result.err;
  for (const char* name :
       {"case.toml", "summary.json", "timeseries.csv", "particles.pvd", "log.txt"})
    EXPECT_TRUE(std::filesystem::exists(scratch / "run" / name)) << name;
  const auto summary = testing::read_json(scratch / "run/summary.json");
  for (const char* key :
       {"particles", "fluid_particles", "steps", "time_step_s", "simulated_time_s", "wall_time_s",
        "threads", "warnings", "density_ratio_min", "density_ratio_max"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["steps"], 5);
  // The resolved case holds the defaults that were filled in.
  const auto resolved = toml::parse_file((scratch / "run/case.toml").string());
  EXPECT_EQ(resolved["run"]["surface_threshold"].value<double>(), 0.97);
  EXPECT_EQ(resolved["mps"]["laplacian_radius"].value<double>(), 4.1);
  // The pressure equation's Laplacian follows the viscous one's radius unless given its own.
  EXPECT_EQ(resolved["mps"]["pressure_laplacian_radius"].value<double>(), 4.1);
  EXPECT_EQ(resolved["run"]["spacing"].value<double>(), 0.01);  // exactly what the user wrote
}

}  // namespace
}  // namespace freshflow
