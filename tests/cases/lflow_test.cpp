// The L-flow box (geometry `lflow`, docs/lflow.md): its lattice walls follow the L, the probe's
// stop rule ends the run, and the walls' resistance orders the run-out (no-slip < Murata's slip
// < frictionless) as the physics demands.

#include "cases/lflow/lflow.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/cli.hpp"
#include "support/timeseries.hpp"

namespace freshflow {
namespace {

using testing::ScratchDir;

/// Is x (a point of the 2D box) inside the L: the vertical room or the horizontal room?
bool inside_l(const LFlowParams& p, const Vec<2>& x) {
  const bool vertical = x[0] > 0 && x[0] < p.vertical_room_length && x[1] > 0;
  const bool horizontal = x[0] > 0 && x[0] < p.gate_x() + p.horizontal_room_length && x[1] > 0 &&
                          x[1] < p.horizontal_room_height;
  return vertical || horizontal;
}

TEST(LFlowBox, WallsFollowTheLAndTheFluidFillsTheVerticalRoom) {
  const LFlowParams p;  // the thesis's box, filled 25 cm
  const double l0 = 0.01;
  const int layers = 5;
  const auto built = build_lflow<2>(p, l0, layers);
  const auto& q = built.particles;
  EXPECT_EQ(q.count(ParticleType::Fluid), 12u * 25u);
  double top = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto& x = q.position[i];
    if (q.type[i] == ParticleType::Fluid) {
      EXPECT_TRUE(x[0] < p.vertical_room_length && x[1] < p.fill_height) << x.transpose();
      continue;
    }
    EXPECT_FALSE(inside_l(p, x)) << "a wall particle inside the box at " << x.transpose();
    top = std::max(top, x[1]);
    // Layer k lies (k + 1/2) l0 outside the inside along its worst axis: the first layer touches.
    if (q.wall_layer[i] == 0) {
      bool touches = false;
      for (const Vec<2>& d : {Vec<2>(l0, 0), Vec<2>(-l0, 0), Vec<2>(0, l0), Vec<2>(0, -l0),
                              Vec<2>(l0, l0), Vec<2>(-l0, l0), Vec<2>(l0, -l0), Vec<2>(-l0, -l0)})
        touches = touches || inside_l(p, x + d);
      EXPECT_TRUE(touches) << "first layer not at the surface: " << x.transpose();
    }
  }
  EXPECT_NEAR(top, p.fill_height + p.wall_height_above_fill - 0.5 * l0, 1e-9);  // walls' top
  // The ceiling: above the horizontal room, layers deep, from the gate to the end wall.
  int ceiling = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
    ceiling += q.type[i] != ParticleType::Fluid && q.position[i][0] > 0.2 &&
               q.position[i][0] < 0.7 && q.position[i][1] > p.horizontal_room_height &&
               q.position[i][1] < p.horizontal_room_height + layers * l0;
  EXPECT_EQ(ceiling, 50 * layers);
}

struct LFlowResult {
  nlohmann::json summary;
  std::vector<std::pair<double, double>> distance;  ///< flow_distance_m over time
  std::vector<std::pair<double, double>> speed;     ///< max_speed_m_s over time
};

/// Series `series` filled 25 cm, in 2D, with `extra` settings.
LFlowResult run_series(int series, const std::string& name, const std::string& extra) {
  ScratchDir scratch("lflow_" + name);
  const auto result = testing::run_freshflow(
      "run " + testing::source_path("cases/thesis/lflow_s" + std::to_string(series) + "_h25.toml") +
          " --set run.dimension=2 --threads 1 --out " + (scratch / "run").string() + " " + extra,
      scratch);
  EXPECT_EQ(result.code, 0) << result.err;
  return {testing::read_json(scratch / "run" / "summary.json"),
          testing::read_series(scratch / "run" / "timeseries.csv", "flow_distance_m"),
          testing::read_series(scratch / "run" / "timeseries.csv", "max_speed_m_s")};
}

/// The flow distance at time t; a run that stopped earlier ended there, with its last distance.
double distance_at(const LFlowResult& r, double t) {
  return r.distance.back().first < t - 1e-6 ? r.distance.back().second
                                            : testing::at_time(r.distance, t - 1e-6);
}

/// Series 1, the stiffest mortar.
LFlowResult run_series1(const std::string& name, const std::string& extra) {
  return run_series(1, name, extra);
}

TEST(LFlowRun, NoSlipStopsAndTheRunEndsThere) {
  const auto s = run_series1("noslip", "--set wall.slip=none").summary;
  ASSERT_FALSE(s["stop_time_s"].is_null()) << "the stiff mortar between no-slip walls must stop";
  const double stop = s["stop_time_s"].get<double>();
  EXPECT_GE(stop, 0.5);  // the stop rule (docs/lflow.md): looked for after 0.5 s ...
  // ... and held 0.5 s, after which the run ends (within a step).
  EXPECT_NEAR(s["simulated_time_s"].get<double>(), stop + 0.5, 1.5e-3);
  EXPECT_LT(s["final_flow_distance_m"].get<double>(), 0.1);
  EXPECT_FALSE(s["reached_end"].get<bool>());
}

/// Series 1 until `t` between no-slip, Murata's and frictionless walls (with `extra` settings):
/// the flow distances must grow in that order, each by more than `margin`.
void expect_walls_order(const std::string& name, const std::string& extra, double t,
                        double margin) {
  const std::string until = extra + fmt::format(" --set run.end_time={} ", t);
  const auto none = run_series1(name + "_none", until + "--set wall.slip=none");
  const auto murata = run_series1(name + "_murata", until);
  const auto free = run_series1(name + "_free", until + "--set wall.slip=free");
  EXPECT_LT(distance_at(none, t) + margin, distance_at(murata, t));
  EXPECT_LT(distance_at(murata, t) + margin, distance_at(free, t));
}

TEST(LFlowRun, TheWallsResistanceOrdersTheFlowDistance) {
  // At 1.5 s: between no-slip walls the mortar shears at the walls with its yield stress
  // (1112.6 Pa), with Murata's slip it slides at 7.1 Pa + 1315.7 Pa s/m V, and between
  // frictionless walls nothing holds it: the distance must grow in that order.
  expect_walls_order("order", "", 1.5, 0.02);
}

TEST(LFlowRun, TheWallsResistanceOrdersTheFlowDistanceUnderWcsphToo) {
  // The same order under WCSPH (its corners held, its viscosity implicit as in the case files),
  // at 1 s, apart by more than a spacing (measured: 0.001 / 0.108 / 0.132 m).
  expect_walls_order("wcsph_order", "--set run.method=wcsph", 1.0, 0.01);
}

TEST(LFlowRun, ABlockBelowItsYieldLimitStandsBetweenFrictionlessWalls) {
  // 10 cm of mortar with tau_y = 2000 Pa against a frictionless wall, on a frictionless floor,
  // its face free. sigma_zz = -rho g (h - z), sigma_xx = sigma_xz = 0 is in equilibrium, meets
  // every boundary condition and shears at most rho g h / 2 = 1000 Pa < tau_y: by the lower-bound
  // theorem the block is rigid. The regularized law lets it creep at about
  // 1000 Pa / (tau_y beta) = 0.005 1/s (0.6 mm/s at its 12 cm face), and the start from zero
  // pressure drops it by a few mm: one spacing in 1 s bounds both. Without the pressure
  // predictor (mps.pressure_predictor) each step's projection makes a dam-break flow of the
  // gravity kick, whose shear rate the regularized law reads as yielding: 71 mm, still at
  // 0.06 m/s (docs/imps.md).
  const auto r = run_series1("block",
                             "--set wall.slip=free --set lflow.fill_height=0.1 "
                             "--set material.yield_stress=2000 --set run.end_time=1");
  EXPECT_LT(r.summary["final_flow_distance_m"].get<double>(), 0.01);
  for (const auto& [t, v] : r.speed)  // and it has stopped creeping fast: 8x the creep above
    if (t > 0.5) {
      EXPECT_LT(v, 0.005) << "at t = " << t << " s";
    }
}

TEST(LFlowRun, WcsphHoldsTheBoxsCornersWithSlippingWalls) {
  // WCSPH with Murata's or frictionless walls: one normal per particle pushed the particles at
  // the gate's top corner into the wall at the first step (296 m/s after it, out of the box at
  // 0.87 ms). With the corners' pair forces (solvers/sph/slip_wall.hpp) the first 50 ms must be
  // a collapse under gravity: no particle faster than free fall over the whole drop could make
  // it, sqrt(2 g H) = 2.2 m/s for the 25 cm fill, and the density within the 0.5 % that
  // (3.31)'s sound speed allows, with some margin for the splash.
  for (const std::string slip : {"murata", "free"}) {
    const auto r =
        run_series(2, "wcsph_corners_" + slip,
                   "--set run.method=wcsph --set run.end_time=0.05 --set wall.slip=" + slip);
    ASSERT_EQ(r.summary["status"], "finished") << slip;
    for (const auto& [t, v] : r.speed) EXPECT_LT(v, 2.2) << slip << " at t = " << t << " s";
    EXPECT_GT(r.summary["density_ratio_min"].get<double>(), 0.99) << slip;
    EXPECT_LT(r.summary["density_ratio_max"].get<double>(), 1.01) << slip;
    EXPECT_GT(r.distance.back().second, 0.0) << slip << ": the mortar must leave the gate";
  }
}

TEST(LFlowRun, WcsphImplicitViscosityFollowsTheExplicitStepAtTheCflStep) {
  // Series 2 (plateau mu_b + tau_b beta = 29 700 Pa s) with Murata's walls for 0.1 s: the
  // explicit viscous term needs dt <= 0.125 h^2 rho / mu = 1.2e-6 s on the plateau, the implicit
  // one runs at the CFL step of (3.26)-(3.28) (about 5e-5 s). The collapse must be the same
  // within 2 mm (a fifth of a spacing; measured 0.8 mm) and take at least ten times fewer steps.
  const std::string until = "--set run.method=wcsph --set run.end_time=0.1 ";
  const auto explicit_run =
      run_series(2, "wcsph_explicit", until + "--set sph.viscous_integration=explicit");
  const auto implicit_run =
      run_series(2, "wcsph_implicit", until + "--set sph.viscous_integration=implicit");
  EXPECT_NEAR(implicit_run.distance.back().second, explicit_run.distance.back().second, 0.002);
  EXPECT_GT(explicit_run.distance.back().second, 0.02);  // it has flowed out of the gate
  EXPECT_GT(implicit_run.summary["time_step_s"].get<double>(),
            10.0 * explicit_run.summary["time_step_s"].get<double>());
}

}  // namespace
}  // namespace freshflow
