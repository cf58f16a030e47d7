// PLCopen motion blocks on the reference generator (control/motion_blocks.hpp) and their C ABI,
// and the rest of the C ABI's operator section: the sway filter (CApiSwayFilter).
#include <gtest/gtest.h>

#include <cmath>

#include "antisway/antisway.h"
#include "antisway/control/motion_blocks.hpp"
#include "antisway/control/sway_filter.hpp"
#include "antisway/model/crane_presets.hpp"

namespace antisway {
namespace {

constexpr double kT = 0.002;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ReferenceLimits limits() {  // overhead_10t's
  ReferenceLimits l;
  l.max_velocity = Vec2::Constant(1.0);
  l.max_acceleration = Vec2::Constant(0.3);
  l.max_jerk = Vec2::Constant(0.5);
  return l;
}

TEST(MotionAxis, LimitsMustBeFiniteNamingTheField) {
  ReferenceLimits l = limits();
  l.max_jerk[1] = std::numeric_limits<double>::infinity();
  try {
    MotionAxis a(l, 1, 0.0, 0.0);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("ReferenceLimits.max_jerk[1]"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(MotionAxis(l, 0, 0.0, 0.0));
  EXPECT_THROW(MotionAxis(limits(), 2, 0.0, 0.0), ConfigError);
  EXPECT_THROW(MotionAxis(limits(), 0, 2000.0, 0.0), ConfigError);
}

// Rising edge, Busy and Active while moving, Done at the goal held while Execute stays TRUE,
// reset when it falls; Execute held TRUE does not start the move again.
TEST(McMoveAbsolute, DoneAtTheGoalAndResetWhenExecuteFalls) {
  MotionAxis axis(limits(), 0, 0.0, 0.0);
  McMoveAbsolute move;
  double t = 0.0;
  McOutputs o = move.call(axis, true, 5.0, 0.8, 0.2, 0.4, t);
  EXPECT_TRUE(o.busy && o.active && !o.done && !o.error);
  double peak_v = 0.0, peak_a = 0.0;
  int k = 1;
  for (; k < 40000 && !o.done; ++k) {
    t = k * kT;
    o = move.call(axis, true, 5.0, 0.8, 0.2, 0.4, t);
    const MotionAxis::Sample s = axis.sample(t);
    peak_v = std::max(peak_v, std::abs(s.vel));
    peak_a = std::max(peak_a, std::abs(s.acc));
  }
  ASSERT_TRUE(o.done);
  EXPECT_FALSE(o.busy || o.active);
  EXPECT_DOUBLE_EQ(axis.sample(t).pos, 5.0);
  EXPECT_LE(peak_v, 0.8 + 1e-9);
  EXPECT_LE(peak_a, 0.2 + 1e-9);
  o = move.call(axis, true, 5.0, 0.8, 0.2, 0.4, t + kT);  // Execute still TRUE: Done stays, no restart
  EXPECT_TRUE(o.done && !o.busy);
  o = move.call(axis, false, 5.0, 0.8, 0.2, 0.4, t + 2 * kT);
  EXPECT_FALSE(o.done || o.busy || o.error || o.command_aborted);
}

// Done that comes while Execute is already FALSE is shown for one call.
TEST(McMoveAbsolute, DoneAfterExecuteFellIsShownForOneCall) {
  MotionAxis axis(limits(), 0, 0.0, 0.0);
  McMoveAbsolute move;
  move.call(axis, true, 0.5, 1.0, 0.3, 0.5, 0.0);
  McOutputs o;
  int k = 1;
  for (; k < 20000; ++k) {
    o = move.call(axis, false, 0.5, 1.0, 0.3, 0.5, k * kT);  // the move goes on
    if (o.done) break;
    EXPECT_TRUE(o.busy);
  }
  ASSERT_TRUE(o.done);
  o = move.call(axis, false, 0.5, 1.0, 0.3, 0.5, (k + 1) * kT);
  EXPECT_FALSE(o.done);
}

// A later block takes the axis over (buffer mode aborting): the first reports CommandAborted,
// and the reference's position, speed and acceleration stay continuous across the switch.
TEST(McMoveAbsolute, ALaterBlockAbortsTheFirstBumplessly) {
  MotionAxis axis(limits(), 0, 0.0, 0.0);
  McMoveAbsolute first, second;
  MotionAxis::Sample prev = axis.sample(0.0);
  double largest_acc_step = 0.0, largest_vel_step = 0.0;
  for (int k = 0; k < 30000; ++k) {
    const double t = k * kT;
    const McOutputs& a = first.call(axis, true, 10.0, 1.0, 0.3, 0.5, t);
    const McOutputs& b = second.call(axis, k >= 3000, -2.0, 1.0, 0.3, 0.5, t);  // at 6 s, at speed
    if (k == 2999) EXPECT_TRUE(a.busy && !b.busy);
    if (k == 3000) EXPECT_TRUE(b.busy && b.active);
    if (k == 3001) EXPECT_TRUE(a.command_aborted && !a.busy && !a.active);  // seen at its next call
    const MotionAxis::Sample s = axis.sample(t);
    if (k > 0) {
      largest_vel_step = std::max(largest_vel_step, std::abs(s.vel - prev.vel));
      largest_acc_step = std::max(largest_acc_step, std::abs(s.acc - prev.acc));
    }
    prev = s;
  }
  EXPECT_TRUE(second.outputs().done) << prev.pos << " " << prev.vel << " " << second.outputs().busy;
  EXPECT_TRUE(first.outputs().command_aborted);  // Execute still TRUE: it stays set
  EXPECT_NEAR(prev.pos, -2.0, 1e-12);
  EXPECT_LT(largest_vel_step, 0.3 * kT * 1.01);   // no step in speed: at most a period's acceleration
  EXPECT_LT(largest_acc_step, 0.05);              // no step in acceleration beyond the quintic's own
}

TEST(McMoveAbsolute, ErrorsNameTheReasonAndResetWithExecute) {
  MotionAxis axis(limits(), 0, 0.0, 0.0);
  McMoveAbsolute move;
  McOutputs o = move.call(axis, true, 5.0, 2.0, 0.3, 0.5, 0.0);  // above the axis' 1 m/s
  EXPECT_TRUE(o.error && !o.busy);
  EXPECT_EQ(o.error_id, McError::kExceedsAxisLimit);
  o = move.call(axis, false, 5.0, 2.0, 0.3, 0.5, kT);
  EXPECT_FALSE(o.error);
  EXPECT_EQ(o.error_id, McError::kNone);
  o = move.call(axis, true, std::nan(""), 1.0, 0.3, 0.5, 2 * kT);
  EXPECT_EQ(o.error_id, McError::kInvalidParameter);
  move.call(axis, false, 0.0, 1.0, 0.3, 0.5, 3 * kT);
  EXPECT_EQ(move.call(axis, true, 5000.0, 1.0, 0.3, 0.5, 4 * kT).error_id, McError::kOutOfRange);
  move.call(axis, false, 0.0, 1.0, 0.3, 0.5, 5 * kT);
  EXPECT_EQ(move.call(axis, true, 1.0, 1.0, 0.0, 0.5, 6 * kT).error_id, McError::kInvalidParameter);
  EXPECT_EQ(axis.sample(6 * kT).pos, 0.0);  // nothing moved
}

// MoveVelocity reaches InVelocity; a Stop aborts it, is Done at rest, and while its Execute is
// TRUE the axis refuses motion; once it falls the axis moves again.
TEST(McStop, AbortsAJogHoldsTheAxisAndReleasesIt) {
  MotionAxis axis(limits(), 0, 0.0, 0.0);
  McMoveVelocity jog;
  McStop stop;
  McMoveAbsolute move;
  double t = 0.0;
  int k = 0;
  McOutputs j = jog.call(axis, true, 0.8, t);
  for (k = 1; !j.in_velocity && k < 10000; ++k) j = jog.call(axis, true, 0.8, t = k * kT);
  ASSERT_TRUE(j.in_velocity && j.busy);
  EXPECT_DOUBLE_EQ(axis.sample(t).vel, 0.8);
  McOutputs s = stop.call(axis, true, t);
  j = jog.call(axis, true, 0.8, t);
  EXPECT_TRUE(j.command_aborted && !j.busy && !j.in_velocity);
  EXPECT_TRUE(s.busy);
  for (++k; !s.done && k < 20000; ++k) s = stop.call(axis, true, t = k * kT);
  ASSERT_TRUE(s.done);
  EXPECT_EQ(axis.sample(t).vel, 0.0);
  McOutputs m = move.call(axis, true, 3.0, 1.0, 0.3, 0.5, t);
  EXPECT_TRUE(m.error);
  EXPECT_EQ(m.error_id, McError::kAxisStopping);
  move.call(axis, false, 3.0, 1.0, 0.3, 0.5, t += kT);
  stop.call(axis, false, t += kT);  // Execute falls: the axis is free
  m = move.call(axis, true, 3.0, 1.0, 0.3, 0.5, t += kT);
  EXPECT_TRUE(m.busy && !m.error);
}

// An axis built with a crane: MC_MoveVelocity's jog is the operator reference's shaped jog (as
// the simulator gives a tracking law), InVelocity comes once the shaped speed is reached, and
// MC_Stop brakes from the shaped motion to rest.
TEST(McMoveVelocity, OnAShapedAxisTheJogIsTheOperatorReferences) {
  const CraneParams crane = crane_preset("overhead_10t").params;
  MotionAxis axis(limits(), 0, 0.0, 0.0, crane, kT, Vec2::Zero());
  OperatorReference ref(crane, limits(), kT, Vec2::Zero(), OperatorReferenceOptions{true, false});
  ref.reset(Vec2::Zero(), 0.0);
  McMoveVelocity jog;
  McStop stop;
  McOutputs j, s;
  double worst = 0.0, largest_gap = 0.0;
  long in_velocity_at = -1, done_at = -1;
  OnlineReference ramp(limits());
  ramp.reset(Vec2::Zero(), 0.0);
  ramp.set_velocity(Vec2(0.8, 0.0), 0.0);
  for (long k = 0; k < 30000 && done_at < 0; ++k) {
    const double t = k * kT;
    if (k < 15000) j = jog.call(axis, true, 0.8, t);
    else s = stop.call(axis, true, t);
    if (k == 0) ref.jog(Vec2(0.8, 0.0), t);
    if (k == 15000) ref.brake(t);
    const MotionAxis::Sample a = axis.sample(t, kNaN, kNaN);
    const ReferenceSample r = ref.sample(t, kNaN, kNaN);
    worst = std::max(worst, std::abs(a.pos - r.pos[0]) + std::abs(a.vel - r.vel[0]) + std::abs(a.acc - r.acc[0]));
    if (k < 15000) largest_gap = std::max(largest_gap, std::abs(a.vel - ramp.sample(t).vel[0]));
    if (in_velocity_at < 0 && j.in_velocity) in_velocity_at = k;
    if (s.done) done_at = k;
  }
  EXPECT_EQ(worst, 0.0);
  EXPECT_GT(largest_gap, 0.1);  // shaped: not the ramp
  EXPECT_GT(in_velocity_at, 0);
  EXPECT_GT(done_at, 15000);
  EXPECT_EQ(axis.sample(done_at * kT).vel, 0.0);
}

// The C ABI's blocks: the same state machine behind opaque handles, errors through as_status.
TEST(CApiMotion, ACycleOfBlocks) {
  char msg[256] = "";
  as_motion_axis* axis = nullptr;
  EXPECT_EQ(as_motion_axis_create(1.0, 0.3, INFINITY, 0.0, 0.0, &axis, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("max_jerk"), std::string::npos) << msg;
  EXPECT_EQ(axis, nullptr);
  ASSERT_EQ(as_motion_axis_create(1.0, 0.3, 0.5, 0.0, 0.0, &axis, msg, sizeof msg), AS_OK) << msg;
  as_mc_block *move = nullptr, *stop = nullptr;
  ASSERT_EQ(as_mc_create(AS_MC_MOVE_ABSOLUTE, &move), AS_OK);
  ASSERT_EQ(as_mc_create(AS_MC_STOP, &stop), AS_OK);
  as_mc_block* bad = nullptr;
  EXPECT_EQ(as_mc_create(7, &bad), AS_CONFIG_ERROR);
  EXPECT_EQ(bad, nullptr);
  as_mc_status st;
  EXPECT_EQ(as_mc_stop(move, axis, 1, 0.0, &st), AS_WRONG_KIND);
  ASSERT_EQ(as_mc_move_absolute(move, axis, 1, 2.0, 1.0, 0.3, 0.5, 0.0, &st), AS_OK);
  EXPECT_TRUE(st.busy && st.active);
  double pos = 0.0, vel = 0.0, acc = 0.0;
  int k = 1;
  for (; k < 20000 && !st.done; ++k) ASSERT_EQ(as_mc_move_absolute(move, axis, 1, 2.0, 1.0, 0.3, 0.5, k * kT, &st), AS_OK);
  ASSERT_EQ(as_motion_axis_sample(axis, k * kT, &pos, &vel, &acc), AS_OK);
  EXPECT_TRUE(st.done);
  EXPECT_DOUBLE_EQ(pos, 2.0);
  EXPECT_STREQ(as_mc_error_string(AS_MC_ERR_AXIS_STOPPING), "axis_stopping");
  EXPECT_EQ(as_mc_move_absolute(nullptr, axis, 1, 2.0, 1.0, 0.3, 0.5, 0.0, &st), AS_NULL_ARGUMENT);
  EXPECT_GE(as_abi_minor_version(), 2);
  as_mc_destroy(move);
  as_mc_destroy(stop);
  as_motion_axis_destroy(axis);
}

// The C ABI's shaped axis is the C++ one.
TEST(CApiMotion, AShapedAxisIsTheCppOne) {
  const CraneParams crane = crane_preset("overhead_10t").params;
  as_config* c = as_config_create(AS_CONFIG_CRANE);
  char msg[256] = "";
  for (const auto& field : fields<CraneParams>().fields)
    for (int i = 0; i < field.size; ++i)
      ASSERT_EQ(as_config_set(c, field.name, i, field.get(crane, i), msg, sizeof msg), AS_OK) << msg;
  as_motion_axis* axis = nullptr;
  EXPECT_EQ(as_motion_axis_create_shaped(c, 1.0, 0.3, 0.5, 0.0, 0.0, 0.0, nullptr, &axis, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("period"), std::string::npos) << msg;
  ASSERT_EQ(as_motion_axis_create_shaped(c, 1.0, 0.3, 0.5, 0.0, 0.0, kT, nullptr, &axis, msg, sizeof msg), AS_OK) << msg;
  MotionAxis cpp(limits(), 0, 0.0, 0.0, crane, kT, Vec2::Zero());
  as_mc_block* jog = nullptr;
  ASSERT_EQ(as_mc_create(AS_MC_MOVE_VELOCITY, &jog), AS_OK);
  McMoveVelocity cpp_jog;
  as_mc_status st;
  double worst = 0.0;
  for (long k = 0; k < 5000; ++k) {
    const double t = k * kT;
    ASSERT_EQ(as_mc_move_velocity(jog, axis, 1, 0.6, t, &st), AS_OK);
    cpp_jog.call(cpp, true, 0.6, t);
    double pos = 0.0, vel = 0.0, acc = 0.0;
    ASSERT_EQ(as_motion_axis_sample_rope(axis, t, kNaN, kNaN, &pos, &vel, &acc), AS_OK);
    const MotionAxis::Sample s = cpp.sample(t, kNaN, kNaN);
    worst = std::max(worst, std::abs(pos - s.pos) + std::abs(vel - s.vel) + std::abs(acc - s.acc));
  }
  EXPECT_EQ(worst, 0.0);
  as_mc_destroy(jog);
  as_motion_axis_destroy(axis);
  as_config_destroy(c);
}

// The C ABI's sway filter gives what the C++ filter gives for the same crane and inputs; a bad
// configuration is refused naming the field, the crane is read from its configuration handle.
TEST(CApiSwayFilter, MatchesTheCppFilterOnTheSameCrane) {
  const CraneParams crane = crane_preset("overhead_10t").params;
  as_config* c = as_config_create(AS_CONFIG_CRANE);
  ASSERT_NE(c, nullptr);
  char msg[256] = "";
  for (const auto& field : fields<CraneParams>().fields)
    for (int i = 0; i < field.size; ++i)
      ASSERT_EQ(as_config_set(c, field.name, i, field.get(crane, i), msg, sizeof msg), AS_OK) << msg;
  as_sway_filter_config cfg;
  as_sway_filter_config_defaults(&cfg);
  EXPECT_EQ(cfg.period, SwayFilterConfig{}.period);
  cfg.mode = 1;
  cfg.max_acceleration[1] = 0.2;
  as_sway_filter* f = nullptr;
  ASSERT_EQ(as_sway_filter_create(&cfg, c, &f, msg, sizeof msg), AS_OK) << msg;
  SwayFilterConfig cpp;
  cpp.mode = SwayFilterMode::kClosedLoop;
  cpp.max_acceleration[1] = 0.2;
  SwayFilter reference(cpp, crane);
  as_sway_filter_input in{{1.0, -0.5}, 6.0, {0.01, 0.0, 0.012, -0.002}};
  SwayFilterInput cin;
  cin.speed = Vec2(1.0, -0.5);
  cin.rope_length = 6.0;
  cin.angles = Vec4(0.01, 0.0, 0.012, -0.002);
  as_sway_filter_output out;
  SwayFilterOutput expected;
  for (int k = 0; k < 3000; ++k) {
    ASSERT_EQ(as_sway_filter_update(f, &in, k * kT, &out), AS_OK);
    reference.update(cin, k * kT, expected);
    ASSERT_EQ(out.speed[0], expected.speed[0]);
    ASSERT_EQ(out.speed[1], expected.speed[1]);
  }
  EXPECT_EQ(out.status, 0);
  EXPECT_EQ(out.rope_length, 6.0);
  EXPECT_EQ(out.omega[0], expected.omega[0]);
  double delay = 0.0;
  ASSERT_EQ(as_sway_filter_delay(f, 6.0, &delay), AS_OK);
  EXPECT_EQ(delay, reference.delay(6.0));
  EXPECT_EQ(as_sway_filter_reset(f, 10.0), AS_OK);
  in.angles[0] = NAN;
  ASSERT_EQ(as_sway_filter_update(f, &in, 10.0, &out), AS_OK);
  EXPECT_STREQ(as_sway_filter_status_string(out.status), "no_angles");
  EXPECT_STREQ(as_sway_filter_status_string(9), "unknown");
  EXPECT_EQ(as_sway_filter_update(nullptr, &in, 0.0, &out), AS_NULL_ARGUMENT);
  as_sway_filter_destroy(f);
  as_config_destroy(c);
}

TEST(CApiSwayFilter, BadConfigurationIsRefusedNamingTheField) {
  as_sway_filter_config cfg;
  as_sway_filter_config_defaults(&cfg);
  cfg.feedback_damping = 0.9;
  char msg[256] = "";
  as_sway_filter* f = nullptr;
  EXPECT_EQ(as_sway_filter_create(&cfg, nullptr, &f, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("SwayFilterConfig.feedback_damping"), std::string::npos) << msg;
  EXPECT_EQ(f, nullptr);
  as_sway_filter_config_defaults(&cfg);
  cfg.shaper = 7;
  EXPECT_EQ(as_sway_filter_create(&cfg, nullptr, &f, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("shaper"), std::string::npos) << msg;
  as_sway_filter_config_defaults(&cfg);
  cfg.max_rope_length = 0.8;  // the paper's crane hangs on l1 = 1 m
  EXPECT_EQ(as_sway_filter_create(&cfg, nullptr, &f, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("max_rope_length"), std::string::npos) << msg;
  as_config* wrong = as_config_create(AS_CONFIG_FAULT_POLICY);
  as_sway_filter_config_defaults(&cfg);
  EXPECT_EQ(as_sway_filter_create(&cfg, wrong, &f, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("AS_CONFIG_CRANE"), std::string::npos) << msg;
  as_config_destroy(wrong);
  EXPECT_EQ(as_sway_filter_create(nullptr, nullptr, &f, msg, sizeof msg), AS_NULL_ARGUMENT);
}

}  // namespace
}  // namespace antisway
