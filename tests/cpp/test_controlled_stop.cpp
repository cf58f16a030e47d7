// The controlled stop: the reference ramped to rest within its limits from any state
// (control/controlled_stop.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

#include "antisway/control/controlled_stop.hpp"
#include "antisway/control/sway_filter.hpp"

namespace antisway {
namespace {

constexpr double kT = 0.002;

ReferenceLimits limits(double v, double a, double j) {
  ReferenceLimits l;
  l.max_velocity = Vec2::Constant(v);
  l.max_acceleration = Vec2::Constant(a);
  l.max_jerk = Vec2::Constant(j);
  return l;
}

// A stop from full speed by the generator itself ends exactly at the braking distance at the
// limits, in both regimes (with and without an acceleration plateau).
TEST(ControlledStop, FromFullSpeedTheDistanceIsTheBrakingDistance) {
  for (double v : {1.0, 0.1}) {  // 1 m/s > A^2 / J = 0.18 m/s > 0.1 m/s
    OnlineReference ref(limits(1.0, 0.3, 0.5));
    ref.reset(Vec2::Zero(), 0.0);
    ref.set_velocity(Vec2(v, -v), 0.0);
    ref.sample(30.0);  // at speed
    const ReferenceSample before = ref.sample(30.0);
    ASSERT_EQ(controlled_stop(ref, 30.0), ReferenceResult::kOk);
    const ReferenceSample rest = ref.sample(30.0 + braking_time(v, 0.3, 0.5) + kT);
    EXPECT_NEAR(rest.pos[0] - before.pos[0], braking_distance(v, 0.3, 0.5), 1e-9) << v;
    EXPECT_NEAR(rest.pos[1] - before.pos[1], -braking_distance(v, 0.3, 0.5), 1e-9) << v;
    EXPECT_EQ(rest.vel[0], 0.0);
  }
  EXPECT_NEAR(braking_distance(1.0, 0.3, 0.5), 0.5 * (1.0 / 0.3 + 0.3 / 0.5), 1e-15);
  EXPECT_NEAR(braking_distance(0.1, 0.3, 0.5), 0.1 * std::sqrt(0.1 / 0.5), 1e-15);
  EXPECT_TRUE(std::isinf(braking_distance(1.0, 0.0, 0.5)));
  EXPECT_TRUE(std::isnan(braking_distance(std::nan(""), 0.3, 0.5)));
}

// From random states of the reference (in a move, a jog, a re-planned move), the stop keeps the
// acceleration and jerk within the limits (or brings an acceleration beyond them down), comes to
// rest where predict_stop said, passes only positions within its predicted span, and needs no
// the distance of the stop at the limits from its speed and acceleration.
// The distance of the time-optimal stop from speed v and acceleration a (|a| <= A), written
// independently of the generator: accelerating (a v >= 0) the stop is the acceleration ramped to
// zero at the jerk limit (over |a| / J) and then the braking at the limits from the speed reached
// then; decelerating, it is at most the braking distance from v (the deceleration has begun).
double expected_distance(double v, double a, double A, double J) {
  if (a * v < 0.0) return std::min(std::abs(v) * 1e9, braking_distance(v, A, J));
  const double s = v != 0.0 ? (v > 0.0 ? 1.0 : -1.0) : (a >= 0.0 ? 1.0 : -1.0);
  const double tau = std::abs(a) / J;
  const double ramp = v * tau + 0.5 * a * tau * tau - s * J * tau * tau * tau / 6.0;
  return std::abs(ramp) + braking_distance(v + a * std::abs(a) / (2.0 * J), A, J);
}

TEST(ControlledStop, FromAnyStateWithinTheLimits) {
  const ReferenceLimits l = limits(1.0, 0.3, 0.5);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> goal(-20.0, 20.0), speed(-1.0, 1.0), when(0.0, 12.0);
  for (int trial = 0; trial < 60; ++trial) {
    OnlineReference ref(l);
    ref.reset(Vec2::Zero(), 0.0);
    if (trial % 3 == 0) ref.set_velocity(Vec2(speed(rng), speed(rng)), 0.0);
    else ref.set_goal(Vec2(goal(rng), goal(rng)), 0.0);
    const double t1 = std::round(when(rng) / kT) * kT;
    if (trial % 3 == 2) {
      ref.sample(t1 / 2);
      ref.set_goal(Vec2(goal(rng), goal(rng)), std::round(t1 / 2 / kT) * kT);
    }
    const ReferenceSample s0 = ref.sample(t1);
    const StopPrediction predicted = predict_stop(ref, t1);
    ASSERT_EQ(controlled_stop(ref, t1), ReferenceResult::kOk);
    ReferenceSample prev = s0, r;
    const double horizon = 2.0 * (1.0 / 0.3 + 2.0 * 0.3 / 0.5) + 1.0;  // beyond any stop within the limits
    for (int k = 1; k * kT < horizon; ++k) {
      r = ref.sample(t1 + k * kT);
      for (int i = 0; i < 2; ++i) {
        EXPECT_LE(std::abs(r.acc[i]), std::max(0.3, std::abs(s0.acc[i])) + 1e-9);
        EXPECT_LE(std::abs(r.acc[i] - prev.acc[i]), 0.5 * kT + 1e-9);
        EXPECT_GE(r.pos[i], predicted.low[i] - 1e-6);
        EXPECT_LE(r.pos[i], predicted.high[i] + 1e-6);
      }
      prev = r;
    }
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(r.vel[i], 0.0);
      EXPECT_NEAR(r.pos[i], predicted.rest[i], 1e-9);
      const double expected = expected_distance(s0.vel[i], s0.acc[i], 0.3, 0.5);
      if (s0.acc[i] * s0.vel[i] >= 0.0) EXPECT_NEAR(std::abs(predicted.distance[i]), expected, 1e-9) << trial;
      else EXPECT_LE(std::abs(predicted.distance[i]), expected + 1e-9) << trial;
    }
  }
}

TEST(ControlledStop, NeedsFiniteLimits) {
  OnlineReference ref(limits(1.0, 0.3, std::numeric_limits<double>::infinity()));
  ref.reset(Vec2::Zero(), 0.0);
  EXPECT_TRUE(std::isnan(predict_stop(ref, 0.0).rest[0]));
  EXPECT_EQ(controlled_stop(ref, 0.0), ReferenceResult::kNoLimits);
}

// A prediction at a time that is no time says so (NaN), instead of "at rest where it started"
// while the reference moves.
TEST(ControlledStop, APredictionAtANonFiniteTimeIsNaN) {
  OnlineReference ref(limits(1.0, 0.3, 0.5));
  ref.reset(Vec2::Zero(), 0.0);
  ASSERT_EQ(ref.set_goal(Vec2(5.0, 0.0), 0.0), ReferenceResult::kOk);
  for (const double t : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity()}) {
    const StopPrediction p = predict_stop(ref, t);
    EXPECT_TRUE(std::isnan(p.rest[0]) && std::isnan(p.distance[1]) && std::isnan(p.low[0]) && std::isnan(p.high[1])) << t;
  }
  EXPECT_GT(predict_stop(ref, 2.0).rest[0], 0.0);
}

TEST(ControlledStop, TheMoveBackCancelsTheBrakingsSlowSwingBehindItsRestPoint) {
  // overhead_10t's limits and pendulum (l1 = 8 m, hook 200 kg, payload 5 t, l2 = 1 m): braking
  // from 1 m/s leaves the slow mode at (w / g) |S| = 0.059 rad; braking plus the planned move
  // back, played through the reference generator, leaves a hundredth of it, stays within the
  // limits, and never passes the braking's rest point.
  ReferenceLimits l;
  l.max_velocity = Vec2::Constant(1.0);
  l.max_acceleration = Vec2::Constant(0.3);
  l.max_jerk = Vec2::Constant(0.5);
  const double g = 9.81, w = pendulum_modes(8.0, 1.0, 200.0, 5000.0, g)[0];
  OnlineReference ref(l);
  ref.reset(Vec2::Zero(), 0.0);
  ref.set_velocity(Vec2(1.0, 0.0), 0.0);
  ref.sample(10.0);
  controlled_stop(ref, 10.0);
  const StopBackPlan plan = plan_stop_back(ref, 10.0, w);
  ASSERT_TRUE(plan.axis[0]);
  EXPECT_FALSE(plan.axis[1]);  // no travel, no swing: no move
  EXPECT_LT(plan.goal[0], plan.rest[0]);
  EXPECT_GE(plan.at[0], plan.rest_time);
  std::complex<double> braking = 0.0, total = 0.0;
  bool started = false;
  double highest = -1e9;
  constexpr double dt = 1e-3;
  for (int k = 0; k < 25000; ++k) {
    const double t = 10.0 + k * dt;
    if (!started && t >= plan.at[0]) {
      ref.set_goal(Vec2(plan.goal[0], 0.0), t, Vec2(plan.duration[0], 1.0));
      started = true;
    }
    const ReferenceSample r = ref.sample(t);
    const std::complex<double> da = r.acc[0] * std::polar(1.0, w * t) * dt;
    total += da;
    if (!started) braking += da;
    highest = std::max(highest, r.pos[0]);
    EXPECT_LE(std::abs(r.vel[0]), l.max_velocity[0] * (1.0 + 1e-9));
    EXPECT_LE(std::abs(r.acc[0]), l.max_acceleration[0] * (1.0 + 1e-9));
  }
  EXPECT_GT(std::abs(braking) * w / g, 0.05);
  EXPECT_LT(std::abs(total), 0.01 * std::abs(braking));
  EXPECT_LE(highest, plan.rest[0] + 1e-9);
  EXPECT_NEAR(ref.sample(35.0).pos[0], plan.goal[0], 1e-9);
  EXPECT_LE(60.0 * std::abs(plan.goal[0] - plan.rest[0]) / std::pow(plan.duration[0], 3), l.max_jerk[0] * (1.0 + 1e-9));
}

}  // namespace
}  // namespace antisway
