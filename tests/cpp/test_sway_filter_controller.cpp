// The sway filter as a controller (control/sway_filter_controller.hpp): which speed it filters,
// the simulator running it on a speed drive and on a force drive, its fault policy and its
// configuration errors, and an update() that allocates nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "alloc_counter.hpp"
#include "antisway/control/design.hpp"
#include "antisway/control/sway_filter_controller.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/crane_presets.hpp"
#include "antisway/model/sensors.hpp"
#include "antisway/sim/simulation.hpp"
#include "stop_outcome.hpp"

namespace antisway {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SwayFilterControllerConfig config_for(const CranePreset& p, SwayFilterMode mode) {
  SwayFilterControllerConfig c;
  c.filter.mode = mode;
  c.filter.max_velocity = p.max_velocity;
  c.filter.max_acceleration = p.max_acceleration;
  c.filter.max_jerk = p.max_jerk;
  c.nominal = p.params;
  return c;
}

// The crane's standard move in automatic mode (the durations from its limits), no disturbance.
SimulationConfig move_run(const CranePreset& p, const ActuatorConfig& drive, double duration) {
  SimulationConfig cfg;
  cfg.plant = p.params;
  cfg.reference.start = p.start;
  cfg.reference.limits.max_velocity = p.max_velocity;
  cfg.reference.limits.max_acceleration = p.max_acceleration;
  cfg.reference.limits.max_jerk = p.max_jerk;
  Move mv;
  mv.at = 0.0;
  mv.goal = p.start + Vec2(10.0, 5.0);
  mv.duration = Vec2::Constant(kNaN);
  cfg.reference.moves = {mv};
  cfg.disturbance = Disturbance::none();
  cfg.actuator = drive;
  cfg.duration = duration;
  cfg.substeps = 2;
  return cfg;
}

double largest_swing(const SimulationLog& log, std::int64_t from, std::int64_t to) {
  double m = 0.0;
  for (std::int64_t k = from; k < to; ++k)
    for (int i = 2; i < 6; ++i) m = std::max(m, std::abs(log.q[static_cast<std::size_t>(6 * k + i)]));
  return m;
}

TEST(SwayFilterController, FiltersTheOperatorSpeedWhereGivenAndTheReferenceVelocityElsewhere) {
  const CranePreset p = crane_preset("overhead_10t");
  const SwayFilterControllerConfig cfg = config_for(p, SwayFilterMode::kOpenLoop);
  SwayFilterController ctl(cfg);
  SwayFilter plain(cfg.filter, cfg.nominal);
  ReferenceSample r;
  r.vel = Vec2(0.3, 0.2);
  r.operator_speed = Vec2(1.0, kNaN);  // x jogged by the operator, y on the automatic reference
  Measurement m;
  ControlOutput out;
  SwayFilterOutput expected;
  SwayFilterInput in;
  in.speed = Vec2(1.0, 0.2);
  for (int k = 0; k < 10000; ++k) {  // 20 s: the ramp and the shaper's ~11 s have passed
    const double t = k * cfg.filter.period;
    ASSERT_EQ(ctl.update(m, r, t, out), ControlStatus::kOk);
    plain.update(in, t, expected);
    ASSERT_EQ(out.speed, expected.speed) << "at t = " << t;
  }
  EXPECT_NEAR(out.speed[0], 1.0, 1e-9);  // the jog's 1 m/s, not the reference's 0.3 m/s
  EXPECT_NEAR(out.speed[1], 0.2, 1e-9);
  EXPECT_TRUE(ctl.commands_speed());
  EXPECT_STREQ(ctl.name(), "sway_filter");
}

TEST(SwayFilterController, ClosedLoopFeedsTheMeasuredSwingBackAndSaysSo) {
  const CranePreset p = crane_preset("overhead_10t");
  SwayFilterController ctl(config_for(p, SwayFilterMode::kClosedLoop));
  Measurement m;
  m.q[kTh1] = 0.01;
  m.q[kTh3] = 0.01;
  ControlOutput out;
  ctl.update(m, ReferenceSample{}, 0.0, out);
  EXPECT_EQ(ctl.filter_output().status, SwayFilterStatus::kOk);
  EXPECT_GT(out.speed[0], 0.0);  // the payload ahead of the trolley: the trolley follows it
  EXPECT_EQ(out.speed[1], 0.0);
  EXPECT_GT(out.force[0], 0.0);  // on a force drive, the speed loop pushes the same way
}

TEST(SwayFilterController, MovesWithoutSwingOnTheIndustrialSpeedDrive) {
  const CranePreset p = crane_preset("overhead_10t");
  const SimulationConfig cfg = move_run(p, crane_actuator_preset("industrial_speed", p.params), 40.0);
  for (SwayFilterMode mode : {SwayFilterMode::kOpenLoop, SwayFilterMode::kClosedLoop}) {
    SwayFilterController ctl(config_for(p, mode));
    SimulationLog log(cfg.num_samples(ctl.period()));
    const SimulationSummary sum = simulate(cfg, ctl, log.view());
    ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
    const std::int64_t n = sum.samples;
    // The reference ends by 16.5 s, the filter's output a shaper duration (~11 s) later.
    EXPECT_LT(largest_swing(log, n - 5000, n), 1e-3) << static_cast<int>(mode);
    // A speed path: the trolley ends where the speed's integral takes it, within the drive's
    // tracking of the friction it does not feed forward (its own speed loop closes on it).
    EXPECT_NEAR(log.q[static_cast<std::size_t>(6 * (n - 1))], p.start[0] + 10.0, 0.1);
  }
}

TEST(SwayFilterController, ClosesTheSpeedLoopOnAForceDrive) {
  const CranePreset p = crane_preset("overhead_10t");
  const SimulationConfig cfg = move_run(p, ActuatorConfig{}, 40.0);
  SwayFilterController ctl(config_for(p, SwayFilterMode::kClosedLoop));
  SimulationLog log(cfg.num_samples(ctl.period()));
  const SimulationSummary sum = simulate(cfg, ctl, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
  const std::int64_t n = sum.samples;
  EXPECT_LT(largest_swing(log, n - 5000, n), 1e-3);
  // The nominal friction is fed forward at the commanded speed: the trolley arrives.
  EXPECT_NEAR(log.q[static_cast<std::size_t>(6 * (n - 1))], p.start[0] + 10.0, 0.02);
  EXPECT_NEAR(log.q[static_cast<std::size_t>(6 * (n - 1) + 1)], p.start[1] + 5.0, 0.02);
}

TEST(SwayFilterController, HoldsTheSpeedOverABadSampleAndStopsOnceLatched) {
  const CranePreset p = crane_preset("overhead_10t");
  SwayFilterControllerConfig cfg = config_for(p, SwayFilterMode::kOpenLoop);
  SwayFilterController ctl(cfg);
  ReferenceSample r;
  r.operator_speed = Vec2(1.0, 0.5);
  Measurement m;
  ControlOutput out;
  int k = 0;
  for (; k < 2000; ++k) ctl.update(m, r, k * cfg.filter.period, out);
  const Vec2 held = out.speed;
  ASSERT_GT(held[0], 0.1);
  Measurement bad = m;
  bad.q[kX] = kNaN;
  for (int i = 0; i < cfg.faults.max_hold_samples; ++i, ++k) {
    EXPECT_EQ(ctl.update(bad, r, k * cfg.filter.period, out), ControlStatus::kHoldingForce);
    EXPECT_EQ(out.speed, held);
  }
  EXPECT_EQ(ctl.update(bad, r, k * cfg.filter.period, out), ControlStatus::kFault);
  EXPECT_EQ(out.speed, Vec2::Zero());
  EXPECT_EQ(out.force, Vec2::Zero());
  ++k;
  EXPECT_EQ(ctl.update(m, r, k * cfg.filter.period, out), ControlStatus::kFault);  // latched
  ctl.reset();
  EXPECT_TRUE(ctl.pristine());
  EXPECT_EQ(ctl.update(m, r, 100.0, out), ControlStatus::kOk);
  EXPECT_EQ(out.speed, Vec2::Zero());  // at rest again: the ramp starts from zero at 100 s
}

TEST(SwayFilterController, BadConfigurationNamesTheField) {
  const CranePreset p = crane_preset("overhead_10t");
  SwayFilterControllerConfig cfg = config_for(p, SwayFilterMode::kOpenLoop);
  cfg.speed_loop_time = 0.0;
  try {
    SwayFilterController c(cfg);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("SwayFilterControllerConfig.speed_loop_time"), std::string::npos) << e.what();
  }
  cfg = config_for(p, SwayFilterMode::kOpenLoop);
  cfg.filter.max_rope_length = 5.0;  // the crane's l1 is 8 m
  EXPECT_THROW(SwayFilterController{cfg}, ConfigError);
  cfg = config_for(p, SwayFilterMode::kOpenLoop);
  cfg.faults.max_hold_samples = -1;
  EXPECT_THROW(SwayFilterController{cfg}, ConfigError);
}

TEST(SwayFilterController, UpdateAllocatesNothing) {
  const CranePreset p = crane_preset("overhead_10t");
  SwayFilterController ctl(config_for(p, SwayFilterMode::kClosedLoop));
  ReferenceSample r;
  r.operator_speed = Vec2(1.0, -0.5);
  Measurement m;
  m.rope_length = 6.0;
  ControlOutput out;
  test_support::AllocationCounter count;
  for (int k = 0; k < 500; ++k) {
    m.q[kTh1] = 1e-3 * std::sin(0.01 * k);
    ctl.update(m, r, k * 0.002, out);
  }
  EXPECT_EQ(count.count(), 0u);
}

// The operator of the issue's jog in the simulator: +1 m/s x and +0.5 m/s y from 4 s, stop at
// 12 s, -0.5 m/s x from 20 s to 26 s, written into ReferenceSample::operator_speed (manual mode)
// of every sample the sway-filter controller is given.
class JoggedSwayFilter final : public Controller {
 public:
  explicit JoggedSwayFilter(const SwayFilterControllerConfig& c) : inner_(c) {}
  ControlStatus update(const Measurement& m, const ReferenceSample& reference, double time,
                       ControlOutput& out) noexcept override {
    ReferenceSample r = reference;
    r.operator_speed = time >= 26.0 ? Vec2(0.0, 0.0)
                       : time >= 20.0 ? Vec2(-0.5, 0.0)
                       : time >= 12.0 ? Vec2(0.0, 0.0)
                       : time >= 4.0  ? Vec2(1.0, 0.5)
                                      : Vec2(0.0, 0.0);
    return inner_.update(m, r, time, out);
  }
  void reset() noexcept override { inner_.reset(); }
  double period() const noexcept override { return inner_.period(); }
  const char* name() const noexcept override { return inner_.name(); }
  bool commands_speed() const noexcept override { return true; }

 private:
  SwayFilterController inner_;
};

// The issue's jog target on the industrial chain: industrial sensors (noise, rates, delays), the
// Kalman estimator with its designed noise densities, the industrial speed drive sized for the
// crane; the largest payload swing between 12 and 20 s <= 0.02 rad, the residual after 40 s
// <= 1e-3 rad. "Swing" is the largest of the four true angles.
void issue_jog_on_the_industrial_chain(const char* crane) {
  {
    const CranePreset p = crane_preset(crane);
    SimulationConfig cfg;
    cfg.plant = p.params;
    cfg.disturbance = Disturbance::none();
    cfg.duration = 60.0;
    cfg.substeps = 2;
    cfg.sensors = crane_sensor_preset("industrial", p.params);
    cfg.actuator = crane_actuator_preset("industrial_speed", p.params);
    EstimatorConfig e;
    e.kind = EstimatorKind::kKalman;
    e.input = cfg.sensors.force_measured == Vec2::Ones() ? EstimatorInput::kForce : EstimatorInput::kNone;
    e.nominal = p.params;
    cfg.estimator = with_designed_noise(e);
    JoggedSwayFilter ctl(config_for(p, SwayFilterMode::kClosedLoop));
    SimulationLog log(cfg.num_samples(ctl.period()));
    const SimulationSummary sum = simulate(cfg, ctl, log.view());
    ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << crane << ": " << sum.reason;
    const auto at = [&](double t) { return static_cast<std::int64_t>(std::llround(t / ctl.period())); };
    const double during = largest_swing(log, at(12.0), at(20.0));
    const double residual = largest_swing(log, at(40.0), sum.samples);
    std::printf("%s, industrial chain: swing 12-20 s %.4f rad, residual 40-60 s %.2e rad\n", crane, during, residual);
    EXPECT_LE(during, 0.02) << crane;
    EXPECT_LE(residual, 1e-3) << crane;
    // The trolley travelled what the operator asked: 8 s at 1 m/s, then back 6 s at 0.5 m/s.
    EXPECT_NEAR(log.q[static_cast<std::size_t>(6 * (sum.samples - 1))], 5.0, 0.3) << crane;
  }
}

TEST(SwayFilterController, AnOperatorStopBrakesAtTheLimitsAndMovesBackLeavingNoSwing) {
  // A stop shaped like a jog trails the braking by the shaper's delay (the trolley ran 2.4x the
  // braking distance at the limits from v_max, 3.1x from 0.6 v_max). Braking at the limits from
  // the filter's speed and then the move back that cancels the braking's slow swing keeps the
  // travel within 1.1x and the swing below 5e-3 rad from 10 s after the stop on.
  const CranePreset p = crane_preset("overhead_10t");
  for (double fraction : {1.0, 0.6}) {
    const SimulationConfig c = test_support::industrial_stop_run(p, "industrial", fraction);
    SwayFilterController ctl(config_for(p, SwayFilterMode::kClosedLoop));
    const test_support::StopOutcome o = test_support::operator_stop(p, c, ctl, fraction);
    ASSERT_TRUE(o.completed) << fraction;
    EXPECT_LE(o.travel_ratio, 1.1) << fraction;
    EXPECT_LT(o.swing_after, 5e-3) << fraction;
  }
}

TEST(SwayFilterController, IssueJogOnTheIndustrialChain) { issue_jog_on_the_industrial_chain("overhead_10t"); }
// The same on the gantry: 1.5 s more of the suite, so run on request
// (--gtest_also_run_disabled_tests --gtest_filter='*IssueJogOnTheGantry*').
TEST(SwayFilterController, DISABLED_IssueJogOnTheGantry) { issue_jog_on_the_industrial_chain("gantry_40t"); }

}  // namespace
}  // namespace antisway
