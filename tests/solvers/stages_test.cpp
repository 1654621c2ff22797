// The steps of both methods as named stages with hooks (solvers/stages.hpp): each method lists
// its stages in the order docs/stages.md gives, runs a hook before or after the stage it was
// added to, once a step, and shows it the mid-step state of that point; a stage name it does
// not have is refused.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "cases/column/column.hpp"
#include "cases/container.hpp"
#include "solvers/mps/imps_stepper.hpp"
#include "solvers/sph/tait_eos.hpp"
#include "solvers/sph/wcsph_solver.hpp"

namespace freshflow {
namespace {

constexpr double kSpacing = 0.01;
const ColumnParams kColumn{0.06, 0.06, 0.06};

/// A column at rest; without the pressure predictor unless asked (viscosity, then gravity).
ImpsStepper<2> imps_column(bool pressure_predictor = false) {
  ImpsConfig config;
  config.mps.pressure_predictor = pressure_predictor;
  config.run.spacing = kSpacing;
  config.materials = {Material{1000.0, Newtonian{{10.0}}}};
  config.viscosity_solver.method = linalg::KrylovMethod::ConjugateGradient;
  const int layers =
      wall_layers_for(std::max({config.mps.number_density_radius, config.mps.laplacian_radius,
                                config.mps.pressure_laplacian_radius}));
  return ImpsStepper<2>(config, build_column<2>(kColumn, kSpacing, layers));
}

std::unique_ptr<WcsphSolver<2>> wcsph_column() {
  WcsphConfig config;
  config.run.spacing = kSpacing;
  config.run.time_step = 1e-4;
  config.materials = {Material{1000.0, Newtonian{{10.0}}}};
  config.sound_speed = thesis_sound_speed(config.run.gravity, kColumn.height);
  return std::make_unique<WcsphSolver<2>>(config, build_column<2>(kColumn, kSpacing, 1));
}

struct Call {
  std::string stage;
  HookPoint point;
  long step;
};

TEST(Stages, ImpsListsItsStagesInOrder) {
  auto imps = imps_column();
  const std::vector<std::string> expected{"number_density", "wall_velocities",   "viscosity",
                                          "body_forces",    "predict_positions", "pressure",
                                          "correct",        "wall_guard",        "check"};
  EXPECT_EQ(imps.stage_names(), expected);
  const std::vector<std::string> predicted{"number_density",
                                           "wall_velocities",
                                           "body_forces",
                                           "last_pressure",
                                           "viscosity",
                                           "remove_last_pressure",
                                           "predict_positions",
                                           "pressure",
                                           "correct",
                                           "wall_guard",
                                           "check"};
  EXPECT_EQ(imps_column(true).stage_names(), predicted);
}

TEST(Stages, WcsphListsItsStagesInOrder) {
  const auto sph = wcsph_column();
  const std::vector<std::string> expected{
      "wall_velocities", "neighbors", "shepard_filter", "pressure",   "rates", "slip_walls",
      "accelerations",   "time_step", "advance",        "wall_guard", "check"};
  EXPECT_EQ(sph->stage_names(), expected);
}

TEST(Stages, HooksRunInStageOrderOnceAStepWhateverTheOrderTheyWereAddedIn) {
  auto imps = imps_column();
  std::vector<Call> calls;
  const auto record = [&](const StageContext<2>& c) {
    calls.push_back({std::string(c.stage), c.point, c.step});
  };
  imps.add_hook("check", HookPoint::After, record);
  imps.add_hook("pressure", HookPoint::Before, record);
  imps.add_hook("number_density", HookPoint::Before, record);
  imps.add_hook("pressure", HookPoint::After, record);
  imps.step(1.0);
  imps.step(1.0);
  ASSERT_EQ(calls.size(), 8u);
  const std::vector<std::string> order{"number_density", "pressure", "pressure", "check"};
  for (std::size_t k = 0; k < calls.size(); ++k) {
    EXPECT_EQ(calls[k].stage, order[k % 4]) << k;
    EXPECT_EQ(calls[k].step, static_cast<long>(k / 4 + 1)) << k;
  }
  EXPECT_EQ(calls[1].point, HookPoint::Before);
  EXPECT_EQ(calls[2].point, HookPoint::After);
}

TEST(Stages, AnUnknownStageIsRefusedWithTheStagesThereAre) {
  auto imps = imps_column();
  const auto sph = wcsph_column();
  const auto nothing = [](const StageContext<2>&) {};
  EXPECT_THROW(imps.add_hook("rates", HookPoint::Before, nothing), std::invalid_argument);
  try {
    sph->add_hook("predict_positions", HookPoint::After, nothing);
    FAIL() << "WCSPH has no stage predict_positions";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("accelerations"), std::string::npos) << e.what();
  }
}

/// Before I-MPS's pressure stage the step holds r* = r^n + dt u** apart from the particles'
/// r^n, and u** = dt g for a fluid at rest (viscosity before gravity: the viscous solve of a
/// fluid at rest leaves it at rest). After its correction the working fields are the
/// particles' own again.
TEST(Stages, AnImpsHookBeforeThePressureSeesTheTemporaryPositionsAndVelocities) {
  auto imps = imps_column();
  const double dt = 1e-3;  // RunParams' default step
  const auto& start = imps.particles();
  const std::vector<Vec<2>> x0 = start.position;
  int seen = 0;
  imps.add_hook("pressure", HookPoint::Before, [&](const StageContext<2>& c) {
    ++seen;
    EXPECT_EQ(c.time, 0.0);
    EXPECT_NE(&c.position, &c.particles.position);
    EXPECT_NE(&c.velocity, &c.particles.velocity);
    std::size_t fluid = 0;
    for (std::size_t i = 0; i < c.particles.size(); ++i) {
      if (c.particles.type[i] != ParticleType::Fluid) continue;
      ++fluid;
      EXPECT_EQ(c.particles.position[i], x0[i]);  // r^n untouched
      EXPECT_NEAR(c.velocity[i][0], 0.0, 1e-12);
      EXPECT_NEAR(c.velocity[i][1], -9.81 * dt, 1e-12);
      EXPECT_NEAR((c.position[i] - (x0[i] + dt * c.velocity[i])).norm(), 0.0, 1e-15);
    }
    EXPECT_GT(fluid, 0u);
  });
  imps.add_hook("correct", HookPoint::After, [&](const StageContext<2>& c) {
    ++seen;
    EXPECT_EQ(&c.position, &c.particles.position);
    EXPECT_EQ(&c.velocity, &c.particles.velocity);
  });
  imps.step(1.0);
  EXPECT_EQ(seen, 2);
}

/// WCSPH's symplectic Euler: between the hooks around "advance" each fluid particle moves by
/// dt u^{n+1}, the velocity it has after the stage, dt the step taken.
TEST(Stages, WcsphHooksAroundTheAdvanceSeeTheSymplecticEulerUpdate) {
  auto sph = wcsph_column();
  std::vector<Vec<2>> before, after, velocity;
  sph->add_hook("advance", HookPoint::Before,
                [&](const StageContext<2>& c) { before = c.position; });
  sph->add_hook("advance", HookPoint::After, [&](const StageContext<2>& c) {
    after = c.position;
    velocity = c.velocity;
    EXPECT_EQ(c.step, 1);
  });
  sph->step(1.0);
  const double dt = sph->time_step();
  ASSERT_GT(dt, 0.0);
  const auto& type = sph->particles().type;
  ASSERT_EQ(before.size(), type.size());
  double moved = 0.0;
  for (std::size_t i = 0; i < type.size(); ++i) {
    if (type[i] != ParticleType::Fluid) continue;
    EXPECT_NEAR((after[i] - (before[i] + dt * velocity[i])).norm(), 0.0, 1e-15) << i;
    moved = std::max(moved, (after[i] - before[i]).norm());
  }
  EXPECT_GT(moved, 0.0);  // the step moved something, so the check above is not 0 = 0
}

/// A hook may change the state: one that stops every fluid particle after the correction (a
/// stand-in for a rigid-body update after the fluid step) leaves the step's end state at rest.
TEST(Stages, AHookAfterTheFluidStepChangesWhatTheStepEndsWith) {
  auto imps = imps_column();
  imps.add_hook("correct", HookPoint::After, [](const StageContext<2>& c) {
    for (std::size_t i = 0; i < c.particles.size(); ++i)
      if (c.particles.type[i] == ParticleType::Fluid) c.particles.velocity[i].setZero();
  });
  imps.step(1.0);
  EXPECT_EQ(imps.stats().max_speed, 0.0);
  auto plain = imps_column();
  plain.step(1.0);
  EXPECT_GT(plain.stats().max_speed, 0.0);
}

}  // namespace
}  // namespace freshflow
