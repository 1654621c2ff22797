// The stop rule of a yield-stress flow (analysis/stop_rule.hpp, docs/lflow.md): the speed
// quantile of the fluid particles, and the rule on synthetic speed series: nothing before 0.5 s,
// a hold of exactly 0.5 s, a spike of a few particles that does not delay the stop, a motion of
// the body that does, and a checkpoint in the middle of a hold.

#include "analysis/stop_rule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace freshflow {
namespace {

constexpr double kDt = 1e-3;         // s, the thesis's I-MPS step
constexpr double kThreshold = 0.01;  // m/s

/// 100 fluid particles at `slow` m/s, the first `fast` of them at 1 m/s, and a wall particle
/// moving at 5 m/s (not fluid: never counted).
Particles<2> body(int fast, double slow) {
  Particles<2> p;
  for (int i = 0; i < 100; ++i) {
    p.add({Vec<2>(0.01 * i, 0.0)});
    p.velocity.back() = Vec<2>(i < fast ? 0.6 : 0.6 * slow, i < fast ? 0.8 : 0.8 * slow);
  }
  ParticleSeed<2> wall{Vec<2>(0.0, -0.01)};
  wall.type = ParticleType::Wall;
  p.add(wall);
  p.velocity.back() = Vec<2>(5.0, 0.0);
  return p;
}

/// Feeds the rule one speed a step of kDt from the first step to `end` (s); returns it.
StopRule feed(const std::function<double(double)>& speed, double end,
              StopRule rule = StopRule{kThreshold}) {
  for (long k = 1; k * kDt <= end + 1e-12; ++k) rule.observe(k * kDt, speed(k * kDt));
  return rule;
}

TEST(StopRule, ThresholdIsTheThesisCriterion) {
  // Section 3.6.2: dt tau / (rho l0); series 2's mortar (data/thesis.toml) at 10 mm, 1 ms.
  EXPECT_NEAR(stop_speed_threshold(1e-3, 336.6, 2354.0, 0.01), 336.6e-3 / 23.54, 1e-15);
  EXPECT_EQ(stop_speed_threshold(1e-3, 0.0, 1000.0, 0.01), 0.0);
}

TEST(StopRule, QuantileIgnoresUpToFivePerCentAndNonFluid) {
  // Nearest rank: 95 of 100 at 1 mm/s, 5 at 1 m/s -> the 95th percentile is 1 mm/s; with 6 of
  // them fast it is the 95th particle, a fast one. The wall's 5 m/s never counts.
  EXPECT_NEAR(fluid_speed_quantile(body(5, 1e-3), 0.95), 1e-3, 1e-15);
  EXPECT_NEAR(fluid_speed_quantile(body(6, 1e-3), 0.95), 1.0, 1e-15);
  EXPECT_NEAR(fluid_speed_quantile(body(0, 1e-3), 1.0), 1e-3, 1e-15);  // the largest fluid speed
  EXPECT_NEAR(fluid_speed_quantile(body(1, 1e-3), 1.0), 1.0, 1e-15);
  EXPECT_EQ(fluid_speed_quantile(Particles<2>{}, 0.95), 0.0);
}

TEST(StopRule, NothingBeforeHalfASecondAndAHoldOfExactlyHalfASecond) {
  // At rest from the start: the hold begins at 0.5 s, not before, and is complete at 1.0 s.
  const auto at_rest = [](double) { return 0.0; };
  EXPECT_FALSE(feed(at_rest, 0.999).stopped());
  const auto rule = feed(at_rest, 1.0);
  ASSERT_TRUE(rule.stopped());
  EXPECT_NEAR(rule.stop_time(), 0.5, 1e-12);
  // Below from 0.6 s: 0.499 s of hold is not enough, 0.5 s is.
  const auto late = [](double t) { return t < 0.6 - 1e-9 ? 1.0 : 0.5 * kThreshold; };
  EXPECT_FALSE(feed(late, 1.099).stopped());
  const auto held = feed(late, 1.1);
  ASSERT_TRUE(held.stopped());
  EXPECT_NEAR(held.stop_time(), 0.6, 1e-12);
  // Once stopped it stays stopped at that time, whatever follows.
  auto after = held;
  after.observe(1.2, 10.0);
  EXPECT_NEAR(after.stop_time(), 0.6, 1e-12);
}

TEST(StopRule, ASpikeOfAFewParticlesDoesNotDelayTheStopAMotionOfTheBodyDoes) {
  // The body creeps at a tenth of the threshold; from 0.7 to 0.75 s either three particles
  // spike to 1 m/s (a splash) or all of them move at 0.5 m/s (the body flows again).
  const auto quantile = [](int fast_in_window) {
    return [fast_in_window](double t) {
      const bool window = t > 0.7 && t < 0.75;
      return fluid_speed_quantile(body(window ? fast_in_window : 0, 0.1 * kThreshold),
                                  StopRule::kQuantile);
    };
  };
  const auto spike = feed(quantile(3), 1.0);
  ASSERT_TRUE(spike.stopped());
  EXPECT_NEAR(spike.stop_time(), 0.5, 1e-12);
  // The largest speed (today's lflow rule before the percentile) would have restarted the hold.
  const auto largest = [](double t) {
    const bool window = t > 0.7 && t < 0.75;
    return fluid_speed_quantile(body(window ? 3 : 0, 0.1 * kThreshold), 1.0);
  };
  EXPECT_FALSE(feed(largest, 1.0).stopped());
  const auto motion = [](double t) { return t > 0.7 && t < 0.75 ? 0.5 : 0.1 * kThreshold; };
  EXPECT_FALSE(feed(motion, 1.2).stopped());
  const auto moved = feed(motion, 1.25);
  ASSERT_TRUE(moved.stopped());
  EXPECT_NEAR(moved.stop_time(), 0.75, 1e-12);
}

TEST(StopRule, WithoutAYieldStressNothingStops) {
  const auto rule = feed([](double) { return 0.0; }, 2.0, StopRule{0.0});
  EXPECT_FALSE(rule.stopped());
  EXPECT_TRUE(std::isnan(rule.stop_time()));
}

TEST(StopRule, ACheckpointInTheMiddleOfAHoldResumesIt) {
  // Below from 0.6 s; saved at 0.8 s, restored into a rule with another threshold: the restored
  // one must take the saved threshold and hold, and stop at 1.1 s as the uninterrupted one.
  const auto late = [](double t) { return t < 0.6 - 1e-9 ? 1.0 : 0.5 * kThreshold; };
  const auto half = feed(late, 0.8);
  io::ByteWriter out;
  half.save(out);
  StopRule resumed(123.0);
  io::ByteReader in(out.bytes());
  resumed.restore(in);
  EXPECT_EQ(resumed.threshold(), kThreshold);
  for (long k = 801; k <= 1099; ++k) resumed.observe(k * kDt, late(k * kDt));
  EXPECT_FALSE(resumed.stopped());
  resumed.observe(1.1, late(1.1));
  ASSERT_TRUE(resumed.stopped());
  EXPECT_NEAR(resumed.stop_time(), 0.6, 1e-12);
}

}  // namespace
}  // namespace freshflow
