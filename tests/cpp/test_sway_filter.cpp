// The sway filter: operator speed in, sway-free speed reference out (control/sway_filter.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "antisway/antisway.h"
#include "antisway/control/controlled_stop.hpp"
#include "antisway/control/input_shaper.hpp"
#include "antisway/control/sway_filter.hpp"
#include "antisway/model/crane_presets.hpp"
#include "alloc_counter.hpp"
#include "jog_loop.hpp"

namespace antisway {
namespace {

SwayFilterConfig limits_of(const CranePreset& p, SwayFilterMode mode) {
  SwayFilterConfig c;
  c.mode = mode;
  c.max_velocity = p.max_velocity;
  c.max_acceleration = p.max_acceleration;
  c.max_jerk = p.max_jerk;
  return c;
}

// A crane named nowhere (a 3 t workshop crane on a long rope, a light hook).
CraneParams workshop_crane() {
  CraneParams p;
  p.M1 = 900.0;
  p.M2 = 3500.0;
  p.m1 = 60.0;
  p.m2 = 2500.0;
  p.l1 = 14.0;
  p.l2 = 0.6;
  return with_scaled_losses(p, 0.01, 0.012);
}

TEST(PendulumModes, MatchTheEigenvaluesOfTheLinearisedSwing) {
  for (const CraneParams& p : {crane_preset("overhead_10t").params, crane_preset("gantry_40t").params, workshop_crane()}) {
    const std::array<double, 2> w = pendulum_modes(p.l1, p.l2, p.m1, p.m2, p.g);
    const std::array<SwingMode, 2> eig = swing_modes(p, 0);
    EXPECT_NEAR(w[0], eig[0].omega, 1e-3 * eig[0].omega);
    EXPECT_NEAR(w[1], eig[1].omega, 1e-2 * eig[1].omega);
  }
}

TEST(PendulumModes, SingleRopeLimitAndBadInput) {
  // A payload far heavier than the hook on a short rigging swings as one pendulum of l1 + l2.
  const std::array<double, 2> w = pendulum_modes(9.0, 1e-3, 1.0, 1e4, 9.81);
  EXPECT_NEAR(w[0], std::sqrt(9.81 / 9.001), 1e-4);
  EXPECT_TRUE(std::isnan(pendulum_modes(-1.0, 1.0, 1.0, 1.0, 9.81)[0]));
  EXPECT_TRUE(std::isnan(pendulum_modes(1.0, 1.0, 1.0, std::nan(""), 9.81)[1]));
}

TEST(SwayFilterConfig, BadValuesAreRefusedNamingTheField) {
  const CraneParams crane = crane_preset("overhead_10t").params;
  SwayFilterConfig c;
  c.max_rope_length = c.min_rope_length;
  try {
    SwayFilter f(c, crane);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("max_rope_length"), std::string::npos) << e.what();
  }
  c = SwayFilterConfig{};
  c.max_rope_length = 5.0;  // the crane's l1 is 8 m
  EXPECT_THROW(SwayFilter(c, crane), ConfigError);
  c = SwayFilterConfig{};
  c.max_acceleration[1] = 0.0;
  try {
    SwayFilter f(c, crane);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("max_acceleration[1]"), std::string::npos) << e.what();
  }
  c = SwayFilterConfig{};
  c.feedback_damping = 0.9;
  EXPECT_THROW(SwayFilter(c, crane), ConfigError);
}

// A speed step: the output is the ramp convolved with the shaper, so it reaches the command
// exactly when the ramp has, plus the shaper's duration at the current rope length.
TEST(SwayFilter, ReachesTheCommandOneShaperDurationAfterTheRamp) {
  const CranePreset p = crane_preset("overhead_10t");
  SwayFilter f(limits_of(p, SwayFilterMode::kOpenLoop), p.params);
  for (double l1 : {3.0, 8.0, 20.0}) {
    f.reset(0.0);
    SwayFilterInput in;
    in.speed = Vec2(1.0, 0.0);
    in.rope_length = l1;
    const double ramp = 1.0 / 0.3 + 0.3 / 0.5;  // v / a + a / j: 3.33 s + 0.6 s
    double reached = -1.0;
    SwayFilterOutput out;
    for (int k = 0; k < 40000; ++k) {
      const double t = k * 0.002;
      EXPECT_EQ(f.update(in, t, out), SwayFilterStatus::kOk);
      if (reached < 0.0 && out.speed[0] >= 1.0 - 1e-12) reached = t;
      EXPECT_LE(out.speed[0], 1.0 + 1e-12);
    }
    EXPECT_NEAR(reached, ramp + f.delay(l1), 0.05) << l1;
    EXPECT_GT(f.delay(20.0), f.delay(3.0));
  }
}

// A rope length that changes while the speed changes re-times the impulses from the same
// buffer: the output stays continuous (no restart), and the delay follows the new length.
TEST(SwayFilter, AStopBrakesAtTheLimitsThenMovesBackAndCancelsTheSlowSwing) {
  // Open loop on a crane no preset names: at full speed, a stop. The output brakes at the limits
  // from the shaped speed (continuous, no farther than the braking distance), then moves back;
  // the slow swing mode driven by the output's acceleration (SlowSwingReference, the linear
  // pendulum under the imposed trolley motion) is left with less than 2 % of the braking's.
  const CraneParams crane = workshop_crane();
  SwayFilterConfig c;
  c.max_velocity = Vec2(0.8, 0.5);
  c.max_acceleration = Vec2(0.25, 0.2);
  c.max_jerk = Vec2(0.5, 0.4);
  SwayFilter f(c, crane);
  SlowSwingReference slow;
  slow.begin(crane, crane.l1, 0.0);
  const double T = c.period;
  SwayFilterInput in;
  SwayFilterOutput out;
  Vec2 v_prev = Vec2::Zero(), travel = Vec2::Zero(), furthest = Vec2::Zero();
  double largest = 0.0, amplitude = 0.0, largest_step = 0.0;
  const long long k_stop = 40000, k_end = 80000;
  Vec2 at_stop = Vec2::Zero();
  test_support::AllocationCounter allocations;
  for (long long k = 0; k <= k_end; ++k) {
    const double t = k * T;
    in.speed = c.max_velocity;
    in.stop = k >= k_stop;
    f.update(in, t, out);
    ReferenceSample r;
    slow.advance((out.speed - v_prev) / T, t, r);
    amplitude = 0.0;
    for (int i = 0; i < 2; ++i)
      amplitude = std::max(amplitude, std::hypot(r.swing_angle[i], r.swing_rate[i] / slow.frequency()));
    if (k >= k_stop) {
      largest_step = std::max(largest_step, (out.speed - v_prev).cwiseAbs().maxCoeff());
      travel += T * out.speed;
      furthest = furthest.cwiseMax(travel);
      largest = std::max(largest, amplitude);
    }
    if (k == k_stop - 1) at_stop = out.speed;
    v_prev = out.speed;
  }
  EXPECT_EQ(allocations.count(), 0u);  // the stop, its plan and the move back allocate nothing
  EXPECT_LT((at_stop - c.max_velocity).norm(), 1e-12);  // at full speed when the stop came
  EXPECT_EQ(out.speed, Vec2::Zero());
  EXPECT_LE(largest_step, c.max_acceleration.maxCoeff() * T * (1.0 + 1e-9));
  for (int i = 0; i < 2; ++i) {
    const double d = braking_distance(c.max_velocity[i], c.max_acceleration[i], c.max_jerk[i]);
    EXPECT_LE(furthest[i], d + c.max_velocity[i] * T) << i;
    EXPECT_LT(travel[i], furthest[i]) << i;  // it moved back
  }
  std::printf("slow swing amplitude: largest in the stop %.3e rad, at the end %.3e rad\n", largest, amplitude);
  EXPECT_LT(amplitude, 0.02 * largest);
  // Released, the filter continues from rest: a new speed is ramped and shaped from zero.
  in.stop = false;
  in.speed = Vec2(-0.4, 0.0);
  f.update(in, (k_end + 1) * T, out);
  EXPECT_EQ(out.speed, Vec2::Zero());
  for (long long k = k_end + 2; k < k_end + 40000; ++k) f.update(in, k * T, out);
  EXPECT_NEAR(out.speed[0], -0.4, 1e-12);
}

TEST(SwayFilter, TheCAbisStopIsTheFiltersStop) {
  // as_sway_filter_stop sets SwayFilterInput::stop for the updates that follow, until cleared.
  as_sway_filter_config cfg;
  as_sway_filter_config_defaults(&cfg);
  as_sway_filter* f = nullptr;
  ASSERT_EQ(as_sway_filter_create(&cfg, nullptr, &f, nullptr, 0), AS_OK);
  SwayFilter reference(SwayFilterConfig{}, CraneParams{});
  as_sway_filter_input in{{0.5, -0.3}, 1.0, {NAN, NAN, NAN, NAN}};
  SwayFilterInput cin;
  cin.speed = Vec2(0.5, -0.3);
  cin.rope_length = 1.0;
  as_sway_filter_output out;
  SwayFilterOutput expected;
  const double T = cfg.period;
  for (int k = 0; k < 6000; ++k) {
    cin.stop = k >= 2000 && k < 4000;
    if (k == 2000 || k == 4000) ASSERT_EQ(as_sway_filter_stop(f, cin.stop ? 1 : 0), AS_OK);
    ASSERT_EQ(as_sway_filter_update(f, &in, k * T, &out), AS_OK);
    reference.update(cin, k * T, expected);
    ASSERT_EQ(out.speed[0], expected.speed[0]) << k;
    ASSERT_EQ(out.speed[1], expected.speed[1]) << k;
  }
  EXPECT_EQ(as_sway_filter_stop(nullptr, 1), AS_NULL_ARGUMENT);
  as_sway_filter_destroy(f);
}

TEST(SwayFilter, ALengthChangeRetimesWithoutRestartingTheBuffer) {
  const CranePreset p = crane_preset("overhead_10t");
  SwayFilter f(limits_of(p, SwayFilterMode::kOpenLoop), p.params);
  SwayFilterInput in;
  in.speed = Vec2(1.0, 0.5);
  SwayFilterOutput out;
  Vec2 last = Vec2::Zero();
  double largest_step = 0.0;
  for (int k = 0; k < 10000; ++k) {
    const double t = k * 0.002;
    in.rope_length = 8.0 - 4.0 * std::min(1.0, t / 10.0);  // hoisting 8 -> 4 m in 10 s
    f.update(in, t, out);
    largest_step = std::max(largest_step, (out.speed - last).cwiseAbs().maxCoeff());
    last = out.speed;
  }
  // At most the ramp's own step per period (0.3 m/s^2 x 2 ms) and a little for the re-timing.
  EXPECT_LT(largest_step, 1.2 * 0.3 * 0.002);
  EXPECT_NEAR(out.rope_length, 4.0, 1e-12);
  EXPECT_NEAR(out.speed[0], 1.0, 1e-12);
}

TEST(SwayFilter, FaultsAreReportedNotHidden) {
  const CranePreset p = crane_preset("overhead_10t");
  SwayFilter f(limits_of(p, SwayFilterMode::kClosedLoop), p.params);
  SwayFilterInput in;
  SwayFilterOutput out;
  in.speed = Vec2(0.5, 0.0);
  EXPECT_EQ(f.update(in, 0.0, out), SwayFilterStatus::kNoAngles);  // closed loop, no angles
  in.angles.setZero();
  EXPECT_EQ(f.update(in, 0.002, out), SwayFilterStatus::kOk);
  in.speed = Vec2(3.0, 0.0);
  EXPECT_EQ(f.update(in, 0.004, out), SwayFilterStatus::kSpeedLimited);
  in.rope_length = 50.0;
  EXPECT_EQ(f.update(in, 0.006, out), SwayFilterStatus::kRopeOutOfRange);
  EXPECT_EQ(out.rope_length, f.config().max_rope_length);
  in.rope_length = std::nan("");
  in.speed = Vec2(std::nan(""), 0.0);
  EXPECT_EQ(f.update(in, 0.008, out), SwayFilterStatus::kNonFiniteSpeed);
  EXPECT_TRUE(out.speed.allFinite());
  EXPECT_EQ(out.rope_length, p.params.l1);
}

// A measured angle no swing has (1e300, pi/2) is no reading: the closed loop runs open loop and
// says so, as for NaN, instead of feeding sin(1e300) back with status OK.
TEST(SwayFilter, AnAngleAtOrBeyondHalfPiIsNoReading) {
  const CranePreset p = crane_preset("overhead_10t");
  for (const double wild : {1e300, -1e300, std::acos(0.0), std::numeric_limits<double>::infinity()}) {
    SwayFilter f(limits_of(p, SwayFilterMode::kClosedLoop), p.params);
    SwayFilterInput in;
    SwayFilterOutput out;
    in.speed = Vec2(0.5, 0.0);
    in.angles.setZero();
    in.angles[2] = wild;
    EXPECT_EQ(f.update(in, 0.0, out), SwayFilterStatus::kNoAngles) << wild;
    EXPECT_EQ(out.correction, Vec2::Zero()) << wild;
  }
}

double swing_between(const jog::Trace& tr, double a, double b) { return jog::largest_swing(tr, a, b); }

// The issue's jog on overhead_10t with the industrial speed drive: the largest swing between
// 12 and 20 s <= 0.02 rad and the residual after 40 s <= 1e-3 rad, in both modes; an unfiltered
// jog misses both (the test can fail).
TEST(SwayFilterClosedLoop, IssueJogOnOverhead10t) {
  const CranePreset p = crane_preset("overhead_10t");
  const ActuatorConfig drive = crane_actuator_preset("industrial_speed", p.params);
  for (SwayFilterMode mode : {SwayFilterMode::kOpenLoop, SwayFilterMode::kClosedLoop}) {
    const jog::Trace tr = jog::run(p.params, drive, limits_of(p, mode), jog::issue_profile(), 45.0);
    ASSERT_TRUE(tr.plant_ok);
    EXPECT_EQ(tr.filter_faults, 0);
    EXPECT_LE(swing_between(tr, 12.0, 20.0), 0.02) << static_cast<int>(mode);
    EXPECT_LE(swing_between(tr, 40.0, 45.0), 1e-3) << static_cast<int>(mode);
  }
  SwayFilterConfig unshaped = limits_of(p, SwayFilterMode::kOpenLoop);
  unshaped.shaper = ShaperKind::kNone;
  const jog::Trace raw = jog::run(p.params, drive, unshaped, jog::issue_profile(), 45.0);
  EXPECT_GT(swing_between(raw, 12.0, 20.0), 0.02);
  EXPECT_GT(swing_between(raw, 40.0, 45.0), 1e-3);
}

// The same jog on a crane no preset names, with a rope almost twice as long.
TEST(SwayFilterClosedLoop, IssueJogOnAnUnnamedCrane) {
  const CraneParams crane = workshop_crane();
  SwayFilterConfig c;
  c.mode = SwayFilterMode::kClosedLoop;
  const jog::Trace tr = jog::run(crane, crane_actuator_preset("industrial_speed", crane), c, jog::issue_profile(), 45.0);
  ASSERT_TRUE(tr.plant_ok);
  EXPECT_LE(swing_between(tr, 12.0, 20.0), 0.02);
  EXPECT_LE(swing_between(tr, 40.0, 45.0), 1e-3);
}

// The measured angles correct what the model misses: a hook block three times and a rigging
// 2.5 times the filter's, so the shaper is timed for the wrong frequencies; closed loop leaves less residual than open loop.
TEST(SwayFilterClosedLoop, FeedbackCorrectsAModelError) {
  const CranePreset p = crane_preset("overhead_10t");
  CraneParams plant = p.params;
  plant.m1 = 3.0 * p.params.m1;  // a heavier hook block: both frequencies move
  plant.l2 = 2.5 * p.params.l2;
  const ActuatorConfig drive = crane_actuator_preset("industrial_speed", plant);
  double residual[2];
  for (int m = 0; m < 2; ++m) {
    const SwayFilterConfig c = limits_of(p, m == 0 ? SwayFilterMode::kOpenLoop : SwayFilterMode::kClosedLoop);
    // The filter is built for the nominal crane, the plant is another.
    SwayFilter nominal(c, p.params);
    Actuator a(drive, c.period, 2);
    State s;
    s.q.setZero();
    s.qd.setZero();
    SwayFilterInput in;
    SwayFilterOutput out;
    residual[m] = 0.0;
    for (int k = 0; k <= 20000; ++k) {
      const double t = k * c.period;
      in.speed = t >= 4.0 && t < 12.0 ? Vec2(1.0, 0.5) : Vec2::Zero();
      in.angles = s.q.segment<4>(2);
      nominal.update(in, t, out);
      if (t >= 30.0) residual[m] = std::max(residual[m], jog::largest_angle(s.q));
      a.command(Vec2::Zero(), out.speed);
      for (int j = 0; j < 2; ++j) ASSERT_EQ(rk4_step(plant, s, c.period / 2, a.step(s.qd.head<2>()), Vec6::Zero()), DynamicsStatus::kOk);
    }
  }
  EXPECT_LT(residual[1], 0.5 * residual[0]) << residual[0] << " " << residual[1];
}

}  // namespace
}  // namespace antisway
