// The operator in the closed loop (sim/operator_commands.hpp): joystick speeds and the
// manual/automatic switch (bumpless, the operator's speed in the reference sample), micro-speed
// and inching, the operator stop and the emergency stop, the fault reaction, and the checks of
// the commands at configuration time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "antisway/control/controlled_stop.hpp"
#include "antisway/control/design.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/crane_presets.hpp"
#include "antisway/model/sensors.hpp"
#include "antisway/sim/closed_loop.hpp"
#include "antisway/sim/simulation.hpp"
#include "stop_outcome.hpp"

namespace antisway {
namespace {

constexpr double kT = 0.002;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Records what it is given and commands zero force; reports `fault_status` over [fault_from,
// fault_to) to stand for an invalid measurement.
class Recorder final : public Controller {
 public:
  ControlStatus update(const Measurement&, const ReferenceSample& r, double t, ControlOutput& out) noexcept override {
    out = ControlOutput{};
    out.reference = r;
    out.status = t >= fault_from && t < fault_to ? fault_status : ControlStatus::kOk;
    if (static_cast<std::size_t>(calls) < operator_speed.size()) operator_speed[calls] = r.operator_speed;
    ++calls;
    return out.status;
  }
  void reset() noexcept override { ++resets; }
  double period() const noexcept override { return kT; }
  const char* name() const noexcept override { return "recorder"; }

  std::vector<Vec2> operator_speed = std::vector<Vec2>(100000);
  long calls = 0, resets = 0;
  double fault_from = 1e9, fault_to = 1e9;
  ControlStatus fault_status = ControlStatus::kHoldingForce;
};

// The lab crane with jog limits: 0.5 m/s, 0.5 m/s^2, 1 m/s^3.
SimulationConfig lab_run(double duration) {
  SimulationConfig c;
  c.duration = duration;
  c.disturbance = Disturbance::none();
  c.reference.limits.max_velocity = Vec2::Constant(0.5);
  c.reference.limits.max_acceleration = Vec2::Constant(0.5);
  c.reference.limits.max_jerk = Vec2::Constant(1.0);
  return c;
}

OperatorCommand jog(double at, Vec2 v) {
  OperatorCommand c;
  c.at = at;
  c.velocity = v;
  return c;
}

OperatorCommand with_mode(double at, OperatorMode m) {
  OperatorCommand c;
  c.at = at;
  c.mode = m;
  return c;
}

Move move_to(double at, Vec2 goal) {
  Move m;
  m.at = at;
  m.goal = goal;
  return m;
}

// The largest change of the reference's position, velocity and acceleration between two samples.
struct Steps {
  double pos = 0.0, vel = 0.0, acc = 0.0;
};
Steps largest_steps(const SimulationLog& log, std::int64_t n) {
  Steps s;
  for (std::int64_t k = 1; k < n; ++k)
    for (int i = 0; i < 2; ++i) {
      const auto at = [&](const std::vector<double>& v, std::int64_t r) { return v[static_cast<std::size_t>(2 * r + i)]; };
      s.pos = std::max(s.pos, std::abs(at(log.q_ref, k) - at(log.q_ref, k - 1)));
      s.vel = std::max(s.vel, std::abs(at(log.qd_ref, k) - at(log.qd_ref, k - 1)));
      s.acc = std::max(s.acc, std::abs(at(log.qdd_ref, k) - at(log.qdd_ref, k - 1)));
    }
  return s;
}

TEST(OperatorCommands, SwitchesBetweenManualAndAutomaticAreBumpless) {
  // manual (jog) -> automatic (a move) -> manual (a jog against it) -> automatic (resume), each
  // during motion: position, velocity and acceleration of the reference stay continuous (steps
  // of one period within v_max T, a_max T and j_max T).
  SimulationConfig c = lab_run(30.0);
  c.reference.moves = {move_to(4.0, Vec2(3.0, 1.0))};
  c.operator_input.commands = {jog(1.0, Vec2(0.4, -0.3)), jog(6.0, Vec2(-0.3, 0.2)),
                               with_mode(8.0, OperatorMode::kAutomatic)};
  Recorder rec;
  SimulationLog log(c.num_samples(kT));
  const SimulationSummary s = simulate(c, rec, log.view());
  // The recorder applies no force, so the trolley stays where it was and the run ends "did not
  // arrive" (diverged) after its whole duration; what is checked here is the reference.
  ASSERT_EQ(s.samples, c.num_samples(kT)) << s.reason;
  EXPECT_EQ(s.status, SimulationStatus::kDiverged);
  EXPECT_NE(std::string(s.reason).find("did not arrive"), std::string::npos) << s.reason;
  EXPECT_EQ(s.operator_commands_applied, 3);
  EXPECT_EQ(s.moves_applied, 1);
  const Steps st = largest_steps(log, s.samples);
  EXPECT_LE(st.pos, 0.5 * kT * 1.001);
  // a quintic re-planned from motion may exceed the jog's jerk limit, but not by a step
  EXPECT_LE(st.vel, 0.5 * kT * 1.5);
  EXPECT_LE(st.acc, 0.02);
  // resumed: the goal of the move reached and held
  const std::size_t last = static_cast<std::size_t>(2 * (s.samples - 1));
  EXPECT_NEAR(log.q_ref[last], 3.0, 1e-12);
  EXPECT_NEAR(log.q_ref[last + 1], 1.0, 1e-12);
}

TEST(OperatorCommands, TheOperatorSpeedReachesTheControllerInManualModeOnly) {
  SimulationConfig c = lab_run(12.0);
  c.reference.moves = {move_to(0.0, Vec2(1.0, 0.0)), move_to(9.0, Vec2(2.0, 0.0))};
  OperatorCommand micro;
  micro.at = 3.0;
  micro.micro_speed = 0.25;
  c.operator_input.commands = {jog(2.0, Vec2(0.4, 0.2)), micro, jog(4.0, Vec2(0.4, 0.2))};
  Recorder rec;
  SimulationLog log(c.num_samples(kT));
  simulate(c, rec, log.view());
  const auto at = [&](double t) { return rec.operator_speed[static_cast<std::size_t>(std::llround(t / kT))]; };
  EXPECT_TRUE(at(1.0).array().isNaN().all());  // automatic
  EXPECT_EQ(at(2.5), Vec2(0.4, 0.2));          // the joystick
  EXPECT_EQ(at(3.5), Vec2(0.4, 0.2));          // micro-speed acts on the next speed command
  EXPECT_EQ(at(5.0), Vec2(0.1, 0.05));
  EXPECT_TRUE(at(10.0).array().isNaN().all());  // a move: automatic again
  // the jog at micro-speed runs at a quarter of the joystick (once the ramp and the shaper of
  // the swing modes are through)
  const std::size_t k5 = static_cast<std::size_t>(2 * std::llround(8.9 / kT));
  EXPECT_NEAR(log.qd_ref[k5], 0.1, 1e-12);
}

TEST(OperatorCommands, InchingIsAShortMoveFromTheReferencePosition) {
  SimulationConfig c = lab_run(10.0);
  c.reference.moves = {move_to(0.0, Vec2(1.0, 0.5))};
  OperatorCommand inch;
  inch.at = 6.0;
  inch.inching = Vec2(0.02, -0.01);
  c.operator_input.commands = {inch};
  Recorder rec;
  SimulationLog log(c.num_samples(kT));
  const SimulationSummary s = simulate(c, rec, log.view());
  const std::size_t last = static_cast<std::size_t>(2 * (s.samples - 1));
  EXPECT_NEAR(log.q_ref[last], 1.02, 1e-12);
  EXPECT_NEAR(log.q_ref[last + 1], 0.49, 1e-12);
  EXPECT_TRUE(rec.operator_speed[static_cast<std::size_t>(std::llround(8.0 / kT))].array().isNaN().all());
}

TEST(OperatorCommands, AnOperatorStopFromFullSpeedTakesTheBrakingDistance) {
  SimulationConfig c = lab_run(12.0);
  OperatorCommand stop;
  stop.at = 5.0;
  stop.stop = true;
  c.operator_input.commands = {jog(0.0, Vec2(1.0, -1.0)), stop};  // beyond v_max: jogs at it
  Recorder rec;
  SimulationLog log(c.num_samples(kT));
  const SimulationSummary s = simulate(c, rec, log.view());
  EXPECT_EQ(s.stop_kind, StopKind::kOperator);
  EXPECT_DOUBLE_EQ(s.stop_at, 5.0);
  EXPECT_EQ(s.moves_limited, 1);
  const std::size_t k_stop = static_cast<std::size_t>(2 * std::llround(5.0 / kT));
  const std::size_t last = static_cast<std::size_t>(2 * (s.samples - 1));
  const double d = braking_distance(0.5, 0.5, 1.0);
  EXPECT_NEAR(log.q_ref[last] - log.q_ref[k_stop], d, 1e-9);
  EXPECT_NEAR(log.q_ref[k_stop + 1] - log.q_ref[last + 1], d, 1e-9);
  EXPECT_EQ(log.qd_ref[last], 0.0);
}

TEST(OperatorCommands, AStopDuringAShapedJogBrakesAtTheLimitsFromTheShapedMotion) {
  // The stop comes while the shaped jog is still changing speed: the reference continues from
  // the shaped motion (steps within the limits) and rests where the controlled stop of that
  // motion rests, not where the ramp's would (the ramp is ahead of it).
  SimulationConfig c = lab_run(12.0);
  OperatorCommand stop;
  stop.at = 1.5;
  stop.stop = true;
  c.operator_input.commands = {jog(0.0, Vec2(0.5, -0.3)), stop};
  Recorder rec;
  SimulationLog log(c.num_samples(kT));
  const SimulationSummary s = simulate(c, rec, log.view());
  const Steps st = largest_steps(log, s.samples);
  EXPECT_LE(st.pos, 0.5 * kT * 1.001);
  EXPECT_LE(st.vel, 0.5 * kT * 1.001);
  EXPECT_LE(st.acc, 1.0 * kT * 1.001);
  const std::size_t k = static_cast<std::size_t>(2 * std::llround(1.5 / kT));
  ReferenceSample shaped;
  shaped.pos = Vec2(log.q_ref[k], log.q_ref[k + 1]);  // the law's reference at the stop
  shaped.vel = Vec2(log.qd_ref[k], log.qd_ref[k + 1]);
  shaped.acc = Vec2(log.qdd_ref[k], log.qdd_ref[k + 1]);
  ASSERT_LT(shaped.vel[0], 0.45);  // still speeding up
  OnlineReference from(c.reference.limits);
  from.rebase(shaped, 1.5);
  const StopPrediction p = predict_stop(from, 1.5);
  const std::size_t last = static_cast<std::size_t>(2 * (s.samples - 1));
  EXPECT_NEAR(log.q_ref[last], p.rest[0], 1e-9);
  EXPECT_NEAR(log.q_ref[last + 1], p.rest[1], 1e-9);
}

TEST(OperatorCommands, AnEmergencyStopBrakesTheTrolleyAndIgnoresLaterCommands) {
  SimulationConfig c = lab_run(12.0);
  OperatorCommand estop;
  estop.at = 4.0;
  estop.emergency_stop = true;
  c.operator_input.commands = {jog(0.0, Vec2(0.5, 0.0)), estop, jog(6.0, Vec2(0.5, 0.0))};
  c.reference.moves = {move_to(7.0, Vec2(0.0, 0.0))};
  TdeLqr ctl;
  SimulationLog log(c.num_samples(ctl.period()));
  const SimulationSummary s = simulate(c, ctl, log.view());
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.reason;
  EXPECT_EQ(s.stop_kind, StopKind::kEmergency);
  EXPECT_EQ(s.commands_ignored, 2);
  // 1 m/s^2 of brake on the whole moving mass: at rest about 0.5 s after the stop, within
  // v^2 / 2a = 0.125 m, and kept there; near rest the brake is viscous (mass / time constant,
  // 2,500 N s/m here), so the swinging load's few newtons let it creep by millimetres a second.
  const auto row = [&](double t) { return static_cast<std::size_t>(6 * std::llround(t / kT)); };
  EXPECT_GT(log.qd[row(3.9)], 0.4);
  EXPECT_LT(std::abs(log.qd[row(6.0)]), 0.01);
  EXPECT_LT(std::abs(log.qd[row(11.9)]), 0.01);
  EXPECT_LT(log.q[row(6.0)] - log.q[row(4.0)], 0.125 * 1.2);
}

TEST(OperatorCommands, TheFaultReactionStopsTheReferenceOrLeavesItToTheLatch) {
  SimulationConfig c = lab_run(20.0);
  c.reference.moves = {move_to(0.0, Vec2(4.0, 0.0))};
  Recorder rec;
  rec.fault_from = 3.0;
  rec.fault_to = 3.0 + 3 * kT;  // three held samples
  SimulationLog log(c.num_samples(kT));
  for (FaultReaction r : {FaultReaction::kHoldThenZero, FaultReaction::kControlledStop}) {
    c.operator_input.reaction = r;
    const SimulationSummary s = simulate(c, rec, log.view());
    const double x_end = log.q_ref[static_cast<std::size_t>(2 * (s.samples - 1))];
    if (r == FaultReaction::kHoldThenZero) {
      EXPECT_EQ(s.stop_kind, StopKind::kNone);
      EXPECT_DOUBLE_EQ(x_end, 4.0);
    } else {
      EXPECT_EQ(s.stop_kind, StopKind::kFault);
      EXPECT_DOUBLE_EQ(s.stop_at, 3.0);
      EXPECT_LT(x_end, 4.0 - 0.5);  // at rest short of the goal
      const std::size_t k = static_cast<std::size_t>(2 * std::llround(3.0 / kT));
      EXPECT_LE(x_end - log.q_ref[k], braking_distance(log.qd_ref[k], 0.5, 1.0) + 1e-9 + 0.5 * 0.5 * 0.5);
    }
  }
}

TEST(OperatorCommands, ALatchedControllerIsReArmedDuringTheFaultStop) {
  SimulationConfig c = lab_run(10.0);
  c.reference.moves = {move_to(0.0, Vec2(2.0, 0.0))};
  c.operator_input.reaction = FaultReaction::kControlledStop;
  Recorder rec;
  rec.fault_from = 3.0;
  rec.fault_to = 3.0 + kT;
  rec.fault_status = ControlStatus::kFault;
  SimulationLog log(c.num_samples(kT));
  const SimulationSummary s = simulate(c, rec, log.view());
  EXPECT_EQ(s.controller_rearms, 1);
  EXPECT_EQ(rec.resets, 2);  // simulate()'s own reset, then the re-arm
  c.operator_input.reaction = FaultReaction::kHoldThenZero;
  EXPECT_EQ(simulate(c, rec, log.view()).controller_rearms, 0);
}

TEST(OperatorCommands, TheDefaultReactionIsTheControlledStopForADriveThatIsNotIdeal) {
  SimulationConfig c = lab_run(10.0);
  EXPECT_FALSE(stops_on_fault(c));
  c.actuator = actuator_preset("industrial");
  EXPECT_TRUE(stops_on_fault(c));
  c.reference.limits.max_jerk = Vec2::Constant(std::numeric_limits<double>::infinity());
  EXPECT_FALSE(stops_on_fault(c));  // no jog limits: the stop cannot be planned
}

// A crane preset on the industrial chain: the operator targets' set-up (stop_outcome.hpp).
SimulationConfig industrial_run(const CranePreset& p, double duration) {
  return test_support::industrial_run(p.params, test_support::preset_limits(p), duration);
}

double largest_swing(const SimulationLog& log, double from, double to, double T, int first_angle = 2) {
  double m = 0.0;
  for (std::int64_t k = std::llround(from / T); k < std::llround(to / T); ++k)
    for (int i = first_angle; i < 6; ++i) m = std::max(m, std::abs(log.q[static_cast<std::size_t>(6 * k + i)]));
  return m;
}

TEST(OperatorCommands, ATrackingLawsJogIsShapedOnTheSwingModes) {
  // The jog (+1 m/s x, +0.5 m/s y from 4 s, the joystick at zero at 12 s) for TDE-LQR on
  // overhead_10t: the ramp alone brakes at a = 0.3 m/s^2, which holds the payload at a / g =
  // 0.031 rad, and the law tracking it swung 0.043 rad between 12 and 20 s. Shaped (ZVD), the
  // 3.9 s ramp lasts longer than half a swing period, so two consecutive impulses (1/4 and 1/2)
  // overlap: the shaped acceleration holds the load at most at 3/4 a / g.
  const CranePreset p = crane_preset("overhead_10t");
  SimulationConfig c = industrial_run(p, 24.0);
  c.operator_input.commands = {jog(4.0, Vec2(1.0, 0.5)), jog(12.0, Vec2(0.0, 0.0))};
  TdeLqr ctl(design_controllers(p.params, 0.002, c.actuator).tde_lqr);
  SimulationLog log(c.num_samples(ctl.period()));
  const SimulationSummary s = simulate(c, ctl, log.view());
  ASSERT_EQ(s.samples, c.num_samples(ctl.period())) << s.reason;
  const double swing = largest_swing(log, 12.0, 20.0, ctl.period(), 4);
  std::printf("overhead_10t, TDE-LQR, shaped jog: payload swing 12-20 s %.4f rad\n", swing);
  EXPECT_LE(swing, 0.75 * p.max_acceleration[0] / p.params.g);
  // the shaped jog ends where the operator's ramp ends: 8 s at 1 m/s and 0.5 m/s
  const std::size_t last = static_cast<std::size_t>(2 * (s.samples - 1));
  EXPECT_NEAR(log.q_ref[last], 8.0, 1e-9);
  EXPECT_NEAR(log.q_ref[last + 1], 4.0, 1e-9);
  EXPECT_EQ(log.qd_ref[last], 0.0);
}

// A stop of TDE-LQR on overhead_10t from a jog at `fraction` of v_max on both axes (the
// operator targets' stop): the trolley's largest travel past the stop point per axis over the
// braking distance at the limits, and the largest angle from 10 s after the stop on.
struct StopOutcome {
  double travel_ratio = 0.0, swing_after = 0.0;
};

StopOutcome tde_lqr_stop(double fraction) {
  const CranePreset p = crane_preset("overhead_10t");
  SimulationConfig c = industrial_run(p, 30.0);
  OperatorCommand stop;
  stop.at = 14.0;
  stop.stop = true;
  c.operator_input.commands = {jog(1.0, fraction * p.max_velocity), stop};
  TdeLqr ctl(design_controllers(p.params, 0.002, c.actuator).tde_lqr);
  SimulationLog log(c.num_samples(ctl.period()));
  const SimulationSummary s = simulate(c, ctl, log.view());
  EXPECT_EQ(s.samples, c.num_samples(ctl.period())) << s.reason;
  const std::int64_t k_stop = std::llround(s.stop_at / ctl.period());
  StopOutcome o;
  for (int i = 0; i < 2; ++i) {
    const double v = fraction * p.max_velocity[i];
    const double d = braking_distance(v, p.max_acceleration[i], p.max_jerk[i]);
    const double x0 = log.q[static_cast<std::size_t>(6 * k_stop + i)];
    double travel = 0.0;
    for (std::int64_t k = k_stop; k < s.samples; ++k) travel = std::max(travel, log.q[static_cast<std::size_t>(6 * k + i)] - x0);
    o.travel_ratio = std::max(o.travel_ratio, travel / d);
  }
  o.swing_after = largest_swing(log, s.stop_at + 10.0, c.duration, ctl.period());
  std::printf("overhead_10t, TDE-LQR, stop at %.1f v_max: largest travel %.3f x the braking distance, swing from "
              "10 s after %.2e rad\n", fraction, o.travel_ratio, o.swing_after);
  return o;
}

TEST(OperatorCommands, AStopFromFullSpeedStaysWithinTheBrakingDistanceAndLeavesNoSwing) {
  // Braking at the limits leaves the slow mode swinging (0.06 rad at 1 m/s); the law damping it
  // pulled the trolley 1.19x the braking distance on and the swing lasted 11 s. The move back
  // cancels it within the limits behind the braking's rest point, and the law follows the swing
  // of that planned motion instead of chasing the payload.
  for (double fraction : {1.0, 0.6}) {
    const StopOutcome o = tde_lqr_stop(fraction);
    EXPECT_LE(o.travel_ratio, 1.1) << fraction;
    EXPECT_LT(o.swing_after, 5e-3) << fraction;
  }
}

TEST(OperatorCommands, ALawThatShapesItsReferenceGetsTheJogRampOnce) {
  // ZVD-PD shapes what it is given: the simulator hands it the ramp (shaped twice, a jog would
  // end twice the shaper's delay late), and a law that does not shape (TDE-LQR, a plain PD) the
  // shaped jog. At 2.5 s the ramp is at the joystick's 0.5 m/s, the shaped jog still short of it.
  SimulationConfig c = lab_run(3.0);
  c.operator_input.commands = {jog(0.0, Vec2(0.5, 0.0))};
  const auto speed_at = [&](Controller& ctl, double t) {
    SimulationLog log(c.num_samples(ctl.period()));
    simulate(c, ctl, log.view());
    return log.qd_ref[static_cast<std::size_t>(2 * std::llround(t / ctl.period()))];
  };
  ShapedPd zvd;
  EXPECT_EQ(speed_at(zvd, 2.5), 0.5);
  ShapedPdConfig plain_cfg;
  plain_cfg.shaper.kind = ShaperKind::kNone;
  ShapedPd plain(plain_cfg);
  EXPECT_LT(speed_at(plain, 2.5), 0.45);
  TdeLqr tde;
  EXPECT_LT(speed_at(tde, 2.5), 0.45);
}

std::string refusal(const SimulationConfig& c) { return c.validate().message; }

TEST(OperatorCommands, CommandsAreCheckedAtConfigurationTime) {
  SimulationConfig c = lab_run(10.0);
  OperatorCommand bad = jog(1.0, Vec2(0.1, 0.1));
  bad.mode = OperatorMode::kAutomatic;
  c.operator_input.commands = {bad};
  EXPECT_NE(refusal(c).find("operator.commands[0].mode"), std::string::npos) << refusal(c);
  c.operator_input.commands = {with_mode(1.0, OperatorMode::kAutomatic)};
  EXPECT_NE(refusal(c).find("a reference.moves entry must come at or before it"), std::string::npos) << refusal(c);
  c.operator_input.commands = {jog(2.0, Vec2(0.1, 0.1)), jog(1.0, Vec2(0.1, 0.1))};
  EXPECT_NE(refusal(c).find("operator.commands[1].at"), std::string::npos) << refusal(c);
  c.operator_input.commands = {jog(1.0, Vec2(0.1, kNaN))};
  EXPECT_NE(refusal(c).find("both trolley axes"), std::string::npos) << refusal(c);
  c.operator_input.commands = {jog(1.0, Vec2(200.0, 0.0))};
  EXPECT_NE(refusal(c).find("operator.commands[0].velocity[0]"), std::string::npos) << refusal(c);
  OperatorCommand micro;
  micro.micro_speed = 1.5;
  c.operator_input.commands = {micro};
  EXPECT_NE(refusal(c).find("operator.commands[0].micro_speed"), std::string::npos) << refusal(c);
  c.operator_input.commands = {jog(1.0, Vec2(0.1, 0.1))};
  c.reference.limits.max_jerk = Vec2::Constant(std::numeric_limits<double>::infinity());
  EXPECT_NE(refusal(c).find("max_jerk must be finite"), std::string::npos) << refusal(c);
  c.operator_input.commands.clear();
  c.operator_input.reaction = FaultReaction::kControlledStop;
  EXPECT_NE(refusal(c).find("operator.reaction"), std::string::npos) << refusal(c);
  c.operator_input.reaction = FaultReaction::kAuto;
  EXPECT_EQ(refusal(c), "");
}

}  // namespace
}  // namespace antisway
