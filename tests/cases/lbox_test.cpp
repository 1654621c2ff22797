// The concrete L-box (geometry `lbox`, docs/lbox.md): the L-flow's box with a gate that holds
// the concrete for a standing time and is then withdrawn out of every particle's reach, and a
// run's segregation outputs.

#include "cases/lbox/lbox.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/cli.hpp"
#include "support/timeseries.hpp"

namespace freshflow {
namespace {

using testing::ScratchDir;

constexpr int kLayers = 3;
constexpr double kSpacing = 0.01;

std::vector<std::size_t> gate_particles(const Particles<2>& q) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.wall_motion[i] == 0) out.push_back(i);
  return out;
}

// Without a standing time there is no gate (the L-flow's open start); with one, the gate fills
// the `layers` columns next to the vertical room from the floor to the horizontal room's
// ceiling, its first layer facing the fill, and it is a wall motion of its own.
TEST(LBoxGate, StandsBetweenTheRoomsFromFloorToCeiling) {
  LBoxParams p;
  EXPECT_TRUE(gate_particles(build_lflow<2>(p.box, kSpacing, kLayers).particles).empty());
  p.box.gate_open_time = 1.0;
  const auto built = build_lflow<2>(p.box, kSpacing, kLayers);
  const auto& q = built.particles;
  EXPECT_EQ(q.count(ParticleType::Fluid), 12u * 25u);
  ASSERT_EQ(built.motions.size(), 1u);
  const auto gate = gate_particles(q);
  const int rows = static_cast<int>(std::lround(p.box.horizontal_room_height / kSpacing));
  ASSERT_EQ(gate.size(), static_cast<std::size_t>(rows * kLayers));
  for (std::size_t i : gate) {
    const auto& x = q.position[i];
    EXPECT_GT(x[0], p.box.gate_x());
    EXPECT_LT(x[0], p.box.gate_x() + kLayers * kSpacing);
    EXPECT_GT(x[1], 0.0);
    EXPECT_LT(x[1], p.box.horizontal_room_height);
    const int layer = static_cast<int>(std::floor((x[0] - p.box.gate_x()) / kSpacing));
    EXPECT_EQ(q.wall_layer[i], layer);
    EXPECT_EQ(q.type[i], layer == 0 ? ParticleType::Wall : ParticleType::DummyWall);
  }
}

// Before its time the hook leaves everything in place; the first step at or after it moves the
// gate down, farther than the widest operator (4.1 l0) from every other particle and inside
// the domain; later steps leave it there.
TEST(LBoxGate, IsWithdrawnOnceAtItsTimeOutOfEveryParticlesReach) {
  LBoxParams p;
  p.box.gate_open_time = 0.5;
  auto built = build_lflow<2>(p.box, kSpacing, kLayers);
  auto& q = built.particles;
  const auto hook = withdraw_gate<2>(p.box, kSpacing, kLayers);
  const auto before = q.position;
  auto call = [&](double t) {
    hook(StageContext<2>{"number_density", HookPoint::Before, 1, t, 1e-3, q, q.position,
                         q.velocity});
  };
  call(0.499);
  EXPECT_EQ(q.position, before);
  call(0.5);
  const auto gate = gate_particles(q);
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i : gate) {
    EXPECT_TRUE(built.domain.contains(q.position[i]));
    for (std::size_t j = 0; j < q.size(); ++j)
      if (q.wall_motion[j] != 0)
        nearest = std::min(nearest, (q.position[i] - q.position[j]).norm());
  }
  EXPECT_GT(nearest, 4.1 * kSpacing);
  for (std::size_t j = 0; j < q.size(); ++j)
    if (q.wall_motion[j] != 0) EXPECT_EQ(q.position[j], before[j]);
  const auto withdrawn = q.position;
  call(0.7);
  EXPECT_EQ(q.position, withdrawn);
}

std::string one_phase(const std::string& extra) {
  return "--set run.dimension=2 --set run.spacing=0.01 --set run.end_time=0.3 "
         "--set run.output_interval=0.05 --set material.plastic_viscosity=20 " +
         extra;
}

// A fluid concrete (20 Pa s) behind the gate for the whole run does not leave the vertical
// room; without the gate the same concrete runs more than five spacings out in 0.3 s.
TEST(LBoxRun, TheGateHoldsTheConcreteUntilItOpens) {
  ScratchDir held("lbox_held"), open("lbox_open");
  const auto s_held = testing::run_case_summary("cases/thesis/lbox_no1_spmp.toml",
                                                one_phase("--set lbox.standing_time=0.3"), held);
  EXPECT_LT(s_held["final_flow_distance_m"].get<double>(), 0.5 * kSpacing);
  EXPECT_DOUBLE_EQ(s_held["gate_open_time_s"].get<double>(), 0.3);
  const auto s_open =
      testing::run_case_summary("cases/thesis/lbox_no1_spmp.toml", one_phase(""), open);
  EXPECT_GT(s_open["final_flow_distance_m"].get<double>(), 5.0 * kSpacing);
}

// The two-phase case's first steps behind the gate: the packing the thesis asks for (31 % by
// volume, fineness modulus 6.72 within the lattice's rounding), SD of the vertical thirds over
// time and at the end, and the horizontal zones, all empty while the gate is shut.
TEST(LBoxRun, TwoPhasesReportTheirSegregationByZone) {
  ScratchDir scratch("lbox_dpmp");
  const auto s = testing::run_case_summary(
      "cases/thesis/lbox_no1.toml",
      "--set run.end_time=0.02 --set run.output_interval=0.01 --set lbox.standing_time=0.05",
      scratch);
  EXPECT_NEAR(s["ca_volume_fraction_achieved"].get<double>(), 0.31, 0.01);
  EXPECT_NEAR(s["ca_fineness_modulus"].get<double>(), 6.72, 0.05);
  ASSERT_EQ(s["segregation_degree"].size(), 7u);
  for (const auto& v : s["segregation_degree"]) EXPECT_TRUE(v.is_null());
  ASSERT_EQ(s["segregation_degree_vertical_thirds"].size(), 3u);
  for (const auto& v : s["segregation_degree_vertical_thirds"]) {
    EXPECT_GT(v.get<double>(), 0.5);
    EXPECT_LT(v.get<double>(), 1.5);
  }
  const auto top = testing::read_series(scratch / "run" / "timeseries.csv", "sd_vertical_top");
  ASSERT_FALSE(top.empty());
  EXPECT_NEAR(top.back().second, s["segregation_degree_vertical_thirds"][2].get<double>(),
              1e-8);  // timeseries.csv holds 9 significant digits
}

// The one-phase concrete No.1 (Table 4.3: 2385 kg/m3, tau_y 21.3 Pa) spread from the 250 mm x
// 120 mm fill on the no-slip floor: the plane deposit of shallow-layer theory runs out
// x_f = (3A/2)^(2/3) (rho g / (2 tau_y))^(1/3) from the vertical room's back wall, 0.916 m from
// the gate face, beyond the 0.7 m room, and stands 43 mm high at the back wall, under the
// 150 mm opening. In the 100 mm wide box (3D) the side walls hold it more: 0.79 m. The two-phase
// case (not one Bingham fluid) and a slipping floor (which holds less than tau_y) get no theory.
TEST(LBoxRun, TheDepositTheorySaysWhetherTheConcreteCanStopInTheBox) {
  ScratchDir plane("lbox_deposit"), channel("lbox_deposit_3d"), two("lbox_deposit_dpmp"),
      slip("lbox_deposit_slip");
  // Two steps at 10 mm: the theory depends on the box and the material alone.
  const std::string brief =
      "--set run.spacing=0.01 --set run.end_time=0.002 --set run.output_interval=0.001";
  const auto s = testing::run_case_summary("cases/thesis/lbox_no1_spmp.toml", brief, plane);
  const double area = 0.25 * 0.12, rho_g = 2385.0 * 9.81, tau = 21.3;
  const double runout = std::pow(1.5 * area, 2.0 / 3.0) * std::cbrt(rho_g / (2.0 * tau));
  const auto& theory = s["theory"];
  EXPECT_NEAR(theory["final_flow_distance_m"].get<double>(), runout - 0.12, 1e-9);
  EXPECT_NEAR(theory["back_height_m"].get<double>(), std::sqrt(2.0 * tau * runout / rho_g), 1e-9);
  EXPECT_TRUE(theory["reached_end"].get<bool>());
  bool warned = false;
  for (const auto& w : s["warnings"])
    warned = warned || w.get<std::string>().find("cannot stop") != std::string::npos;
  EXPECT_TRUE(warned);

  const auto s3 = testing::run_case_summary("cases/thesis/lbox_no1_spmp.toml",
                                            brief + " --set run.dimension=3", channel);
  const double in_channel = s3["theory"]["final_flow_distance_m"].get<double>();
  EXPECT_LT(in_channel, runout - 0.12);
  EXPECT_NEAR(in_channel, 0.791, 0.001);  // the channel deposit's integrals, evaluated apart

  const auto s2 = testing::run_case_summary(  // at its own 5 mm, the aggregate's smallest size
      "cases/thesis/lbox_no1.toml", "--set run.end_time=0.002 --set run.output_interval=0.001",
      two);
  EXPECT_FALSE(s2.contains("theory") && s2["theory"].contains("final_flow_distance_m"));
  const auto ss = testing::run_case_summary("cases/thesis/lbox_no1_spmp.toml",
                                            brief + " --set wall.slip=free", slip);
  EXPECT_FALSE(ss.contains("theory") && ss["theory"].contains("final_flow_distance_m"));
}

TEST(LBoxRun, AZoneLongerThanTheHorizontalRoomIsBadInput) {
  ScratchDir scratch("lbox_zone");
  const auto r = testing::run_freshflow(
      "run " + testing::source_path("cases/thesis/lbox_no1_spmp.toml") + " --out " +
          (scratch / "run").string() + " --set lbox.zone_length=0.8",
      scratch);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("lbox.zone_length"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(scratch / "run" / "summary.json"));
}

}  // namespace
}  // namespace freshflow
