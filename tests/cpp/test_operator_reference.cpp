// The operator's reference path as one component (control/operator_reference.hpp): the jog
// shaped for a tracking law, continuous switches, micro-speed, inching, the stop and its move
// back; no allocation after construction.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "alloc_counter.hpp"
#include "antisway/control/operator_reference.hpp"
#include "antisway/model/crane_presets.hpp"

namespace antisway {
namespace {

constexpr double kT = 0.002;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

#ifdef EIGEN_RUNTIME_NO_MALLOC
struct ForbidEigenMalloc {
  ForbidEigenMalloc() { Eigen::internal::set_is_malloc_allowed(false); }
  ~ForbidEigenMalloc() { Eigen::internal::set_is_malloc_allowed(true); }
};
#else
struct ForbidEigenMalloc {};
#endif

ReferenceLimits jog_limits() {
  ReferenceLimits l;
  l.max_velocity = Vec2::Constant(1.0);
  l.max_acceleration = Vec2::Constant(0.3);
  l.max_jerk = Vec2::Constant(1.0);
  return l;
}

CraneParams crane() { return crane_preset("overhead_10t").params; }

OperatorReference make(bool shape, bool back) {
  OperatorReference r(crane(), jog_limits(), kT, Vec2::Zero(), OperatorReferenceOptions{shape, back});
  r.reset(Vec2::Zero(), 0.0);
  return r;
}

long step(double t) { return std::lround(t / kT); }

TEST(OperatorReference, ATrackingLawsJogIsTheRampShapedByTheJogShaper) {
  OperatorReference ref = make(true, false);
  OnlineReference ramp(jog_limits());
  ramp.reset(Vec2::Zero(), 0.0);
  JogShaper shaper(crane(), jog_limits(), kT, Vec2::Zero());
  double worst = 0.0, largest_gap = 0.0;
  for (long k = 0; k < step(20.0); ++k) {
    const double t = k * kT;
    if (k == step(1.0)) {
      EXPECT_EQ(ref.jog(Vec2(1.0, 0.5), t), ReferenceResult::kOk);
      shaper.begin(ramp.sample(t), t);
      ramp.set_velocity(Vec2(1.0, 0.5), t);
    }
    const ReferenceSample r = ref.sample(t, kNaN, kNaN);
    const ReferenceSample raw = ramp.sample(t);
    const ReferenceSample s = shaper.active() ? shaper.shape(raw, t, kNaN, kNaN) : raw;
    worst = std::max(worst, (r.pos - s.pos).cwiseAbs().maxCoeff() + (r.acc - s.acc).cwiseAbs().maxCoeff());
    largest_gap = std::max(largest_gap, (r.pos - raw.pos).cwiseAbs().maxCoeff());
    if (k >= step(1.0)) EXPECT_EQ(r.operator_speed, Vec2(1.0, 0.5)) << t;
    else EXPECT_TRUE(std::isnan(r.operator_speed[0])) << t;
  }
  EXPECT_EQ(worst, 0.0);
  EXPECT_GT(largest_gap, 0.5);  // shaped: the law's reference trails the ramp by the shaper's delay
  EXPECT_TRUE(ref.shaping());
}

TEST(OperatorReference, ALawThatShapesItsOwnReferenceGetsTheRamp) {
  OperatorReference ref = make(false, false);
  OnlineReference ramp(jog_limits());
  ramp.reset(Vec2::Zero(), 0.0);
  ref.jog(Vec2(1.0, 0.0), 0.0);
  ramp.set_velocity(Vec2(1.0, 0.0), 0.0);
  for (long k = 0; k < step(8.0); ++k) EXPECT_EQ(ref.sample(k * kT, kNaN, kNaN).pos, ramp.sample(k * kT).pos);
}

TEST(OperatorReference, LeavingTheShapedJogIsContinuousInPositionVelocityAndAcceleration) {
  OperatorReference ref = make(true, false);
  ref.jog(Vec2(1.0, 0.5), 0.0);
  ReferenceSample before;
  for (long k = 0; k <= step(3.0); ++k) before = ref.sample(k * kT, kNaN, kNaN);
  const double t = step(3.0) * kT + kT;
  ref.set_goal(Vec2(10.0, 5.0), t);
  EXPECT_FALSE(ref.shaping());
  const ReferenceSample after = ref.sample(t, kNaN, kNaN);
  // One period of the shaped motion's own change, no step: within what its jerk limit allows.
  EXPECT_LT((after.acc - before.acc).cwiseAbs().maxCoeff(), 1.0 * kT * 1.01);
  EXPECT_LT((after.vel - before.vel).cwiseAbs().maxCoeff(), 0.3 * kT * 1.01);
  EXPECT_TRUE(std::isnan(after.operator_speed[0]));  // automatic again
}

TEST(OperatorReference, MicroSpeedScalesTheJogAndARefusedScaleKeepsThePrevious) {
  OperatorReference ref = make(false, false);
  EXPECT_EQ(ref.set_micro_speed(0.25), ReferenceResult::kOk);
  EXPECT_EQ(ref.set_micro_speed(1.5), ReferenceResult::kOutOfRange);
  EXPECT_EQ(ref.set_micro_speed(0.0), ReferenceResult::kOutOfRange);
  EXPECT_EQ(ref.set_micro_speed(kNaN), ReferenceResult::kNonFinite);
  EXPECT_EQ(ref.micro_speed(), 0.25);
  ref.jog(Vec2(0.8, -0.4), 0.0);
  const ReferenceSample r = ref.sample(20.0, kNaN, kNaN);
  EXPECT_DOUBLE_EQ(r.vel[0], 0.2);
  EXPECT_DOUBLE_EQ(r.vel[1], -0.1);
  EXPECT_EQ(r.operator_speed, Vec2(0.2, -0.1));
}

TEST(OperatorReference, InchingMovesByTheStepFromTheReferencesPosition) {
  OperatorReference ref = make(true, false);
  EXPECT_EQ(ref.inch(Vec2(0.1, -0.05), 0.0), ReferenceResult::kOk);
  const ReferenceSample r = ref.sample(30.0, kNaN, kNaN);
  EXPECT_NEAR(r.pos[0], 0.1, 1e-12);
  EXPECT_NEAR(r.pos[1], -0.05, 1e-12);
}

// Runs a jog at full speed to t_stop, then the operator stop, to t_end; the largest |swing
// reference| seen and the last sample.
ReferenceSample jog_then_stop(OperatorReference& ref, double t_stop, double t_end, double& largest_swing) {
  largest_swing = 0.0;
  ReferenceSample r;
  ref.jog(Vec2(1.0, 0.0), 0.0);
  for (long k = 0; k <= step(t_end); ++k) {
    const double t = k * kT;
    if (k == step(t_stop)) EXPECT_EQ(ref.stop(t), ReferenceResult::kOk);
    r = ref.sample(t, kNaN, kNaN);
    // from the stop on (before it, the shaped jog carries its own swing: JogShaper)
    if (k >= step(t_stop)) largest_swing = std::max(largest_swing, r.swing_angle.cwiseAbs().maxCoeff());
  }
  return r;
}

TEST(OperatorReference, AnOperatorStopMovesBackForALawThatFollowsTheSwingReference) {
  double swing_back = 0.0, swing_plain = 0.0;
  OperatorReference back = make(true, true);
  OperatorReference plain = make(true, false);
  const ReferenceSample end_back = jog_then_stop(back, 10.0, 40.0, swing_back);
  const ReferenceSample end_plain = jog_then_stop(plain, 10.0, 40.0, swing_plain);
  EXPECT_EQ(end_back.vel, Vec2::Zero());
  EXPECT_EQ(end_plain.vel, Vec2::Zero());
  EXPECT_LT(end_back.pos[0], end_plain.pos[0]);  // it moved back from the braking's rest point
  EXPECT_GT(swing_back, 0.01);                   // the swing the braking imposes, as the reference
  EXPECT_EQ(swing_plain, 0.0);
  EXPECT_LT(end_back.swing_angle.cwiseAbs().maxCoeff(), 0.01 * swing_back);  // cancelled by the move back
}

TEST(OperatorReference, ACommandEndsThePendingMoveBackAndBrakeHasNone) {
  OperatorReference ref = make(true, true);
  ref.jog(Vec2(1.0, 0.0), 0.0);
  for (long k = 0; k < step(10.0); ++k) ref.sample(k * kT, kNaN, kNaN);
  ref.stop(10.0);
  EXPECT_TRUE(ref.stop_back().axis[0]);
  EXPECT_TRUE(ref.moving_back());
  ref.jog(Vec2(0.5, 0.0), 10.5);
  EXPECT_FALSE(ref.stop_back().axis[0]);
  EXPECT_FALSE(ref.moving_back());
  ref.brake(11.0);
  EXPECT_FALSE(ref.stop_back().axis[0]);
  EXPECT_FALSE(ref.moving_back());
}

TEST(OperatorReference, ShapingWithoutJogLimitsIsRefusedNamingTheOption) {
  ReferenceLimits l;
  try {
    OperatorReference r(crane(), l, kT, Vec2::Zero(), OperatorReferenceOptions{true, false});
    FAIL() << "no limits accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("shape_jogs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("max_jerk"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(OperatorReference(crane(), l, kT, Vec2::Zero(), OperatorReferenceOptions{}));
}

TEST(EigenNoMalloc, TheOperatorReferencesCommandsAndSamplesAllocateNothing) {
  OperatorReference ref = make(true, true);
  test_support::AllocationCounter count;
  {
    ForbidEigenMalloc guard;
    ref.set_micro_speed(0.5);
    for (long k = 0; k <= step(40.0); ++k) {
      const double t = k * kT;
      if (k == step(1.0)) ref.jog(Vec2(1.0, 0.5), t);
      if (k == step(8.0)) ref.stop(t);
      if (k == step(25.0)) ref.inch(Vec2(0.1, 0.1), t);
      if (k == step(28.0)) ref.jog(Vec2(-0.5, 0.0), t);
      if (k == step(32.0)) ref.set_goal(Vec2(3.0, 1.0), t);
      if (k == step(38.0)) ref.brake(t);
      ref.sample(t, 9.0, 0.0);
    }
  }
  EXPECT_EQ(count.count(), 0u);
}

}  // namespace
}  // namespace antisway
