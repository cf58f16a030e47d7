// The jog of a tracking law shaped on the swing modes (control/jog_shaper.hpp): continuous with
// the motion it starts from, within the ramp's limits, and at rest where the ramp is at rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "antisway/control/jog_shaper.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/model/crane_presets.hpp"

namespace antisway {
namespace {

constexpr double kT = 0.002;

ReferenceLimits limits_of(const CranePreset& p) {
  ReferenceLimits l;
  l.max_velocity = p.max_velocity;
  l.max_acceleration = p.max_acceleration;
  l.max_jerk = p.max_jerk;
  return l;
}

struct Peaks {
  double vel = 0.0, acc = 0.0, jerk = 0.0;
};

// Runs the shaped jog from `t0` to `t1`, the ramp given `speed` at t0 and zero at t_zero;
// the largest speed, acceleration and jerk (from the acceleration's steps) of the output.
Peaks run(JogShaper& s, OnlineReference& ramp, double t0, double t_zero, double t1, const Vec2& speed) {
  Peaks pk;
  s.begin(ramp.sample(t0), t0);
  ramp.set_velocity(speed, t0);
  ReferenceSample prev = s.output();
  for (long k = std::lround(t0 / kT); k <= std::lround(t1 / kT); ++k) {
    const double t = k * kT;
    if (k == std::lround(t_zero / kT)) ramp.set_velocity(Vec2::Zero(), t);
    const ReferenceSample r = s.shape(ramp.sample(t), t, std::numeric_limits<double>::quiet_NaN(), 0.0);
    pk.vel = std::max(pk.vel, r.vel.cwiseAbs().maxCoeff());
    pk.acc = std::max(pk.acc, r.acc.cwiseAbs().maxCoeff());
    pk.jerk = std::max(pk.jerk, (r.acc - prev.acc).cwiseAbs().maxCoeff() / kT);
    prev = r;
  }
  return pk;
}

TEST(JogShaper, FromRestItKeepsTheLimitsAndEndsWhereTheRampEnds) {
  const CranePreset p = crane_preset("overhead_10t");
  const ReferenceLimits l = limits_of(p);
  JogShaper s(p.params, l, kT, Vec2::Zero());
  OnlineReference ramp(l);
  ramp.reset(Vec2(1.0, 2.0), 0.0);
  const Peaks pk = run(s, ramp, 0.0, 8.0, 30.0, Vec2(1.0, -0.5));
  EXPECT_LE(pk.vel, 1.0 + 1e-12);
  EXPECT_LE(pk.acc, 0.3 + 1e-12);
  EXPECT_LE(pk.jerk, 0.5 * (1.0 + 1e-6));
  // the ramp: 8 s at the speed (its ramps up and down alike), so 8 m and -4 m from the start
  EXPECT_NEAR(s.output().pos[0], 9.0, 1e-9);
  EXPECT_NEAR(s.output().pos[1], -2.0, 1e-9);
  EXPECT_EQ(s.output().vel, Vec2::Zero());
  // the shaper's delay: one damped period of the slow mode (ZVD), about 2 pi sqrt(9 m / g)
  EXPECT_NEAR(s.shaper().delay(), 2.0 * M_PI * std::sqrt(9.0 / 9.81), 0.5);
}

TEST(JogShaper, FromMotionItStartsOnTheStateItIsGiven) {
  // Entering manual mode in the middle of a move: the law's reference continues in position,
  // velocity and acceleration (steps of one period within v T, a T and j T).
  const CranePreset p = crane_preset("overhead_10t");
  const ReferenceLimits l = limits_of(p);
  JogShaper s(p.params, l, kT, Vec2::Zero());
  OnlineReference ramp(l);
  ramp.reset(Vec2::Zero(), 0.0);
  ramp.set_velocity(Vec2(1.0, 0.5), 0.0);
  const double t0 = 1.0;  // still accelerating at the switch
  const ReferenceSample from = ramp.sample(t0);
  ASSERT_GT(from.acc[0], 0.2);
  s.begin(from, t0);
  ramp.set_velocity(Vec2(-0.5, 0.0), t0);
  const ReferenceSample first = s.shape(ramp.sample(t0), t0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_NEAR((first.pos - from.pos).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  EXPECT_NEAR((first.vel - from.vel).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  EXPECT_NEAR((first.acc - from.acc).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  ReferenceSample prev = first;
  double jerk = 0.0;
  for (int k = 1; k < 20000; ++k) {
    const double t = t0 + k * kT;
    const ReferenceSample r = s.shape(ramp.sample(t), t, std::numeric_limits<double>::quiet_NaN(), 0.0);
    jerk = std::max(jerk, (r.acc - prev.acc).cwiseAbs().maxCoeff() / kT);
    EXPECT_LE((r.vel - prev.vel).cwiseAbs().maxCoeff(), 0.3 * kT * (1.0 + 1e-6)) << t;
    prev = r;
  }
  EXPECT_LE(jerk, 0.5 * (1.0 + 1e-6));
  EXPECT_NEAR(prev.vel[0], -0.5, 1e-12);  // the joystick's speed, held
  EXPECT_NEAR(prev.acc[0], 0.0, 1e-12);
}

TEST(JogShaper, TheGeneratorContinuesFromTheShapedState) {
  // OnlineReference::rebase: a stop planned right after it starts from the given state.
  ReferenceLimits l;
  l.max_velocity = Vec2::Constant(1.0);
  l.max_acceleration = Vec2::Constant(0.3);
  l.max_jerk = Vec2::Constant(0.5);
  OnlineReference ref(l);
  ref.reset(Vec2::Zero(), 0.0);
  ReferenceSample state;
  state.pos = Vec2(3.0, -1.0);
  state.vel = Vec2(0.8, -0.2);
  state.acc = Vec2(0.1, 0.05);
  ASSERT_EQ(ref.rebase(state, 2.0), ReferenceResult::kOk);
  const ReferenceSample at = ref.sample(2.0);
  EXPECT_EQ(at.pos, state.pos);
  EXPECT_EQ(at.vel, state.vel);
  EXPECT_EQ(at.acc, state.acc);
  ref.set_velocity(Vec2::Zero(), 2.0);
  const ReferenceSample rest = ref.sample(60.0);
  EXPECT_EQ(rest.vel, Vec2::Zero());
  state.vel[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ref.rebase(state, 3.0), ReferenceResult::kNonFinite);
  OnlineReference unlimited;
  state.vel[0] = 0.0;
  EXPECT_EQ(unlimited.rebase(state, 3.0), ReferenceResult::kNoLimits);
}

// The linear double pendulum of one axis (hook, payload) under a trolley acceleration a, written
// out here from the Lagrangian at rest (independent of pendulum_axis_model):
//   M th'' + D th' + K th = -m_a a,  M = [[mA l1^2, m2 l1 l2], [m2 l1 l2, m2 l2^2]],
//   K = diag(mA g l1, m2 g l2), m_a = (mA l1, m2 l2), mA = m1 + m2; RK4 with a held.
struct Pendulum {
  CraneParams p;
  Vec4 x = Vec4::Zero();  // hook, payload, their rates (axis x: d_1, d_3)
  Vec4 rate(const Vec4& s, double a) const {
    const double mA = p.m1 + p.m2;
    Mat2 M;
    M << mA * p.l1 * p.l1, p.m2 * p.l1 * p.l2, p.m2 * p.l1 * p.l2, p.m2 * p.l2 * p.l2;
    const Vec2 th = s.head<2>(), thd = s.tail<2>();
    const Vec2 f = -Vec2(mA * p.l1, p.m2 * p.l2) * a - Vec2(mA * p.g * p.l1 * th[0], p.m2 * p.g * p.l2 * th[1]) -
                   Vec2(p.d_1 * thd[0], p.d_3 * thd[1]);
    Vec4 d;
    d << thd, M.inverse() * f;
    return d;
  }
  void step(double a, double T, int n) {
    const double h = T / n;
    for (int k = 0; k < n; ++k) {
      const Vec4 k1 = rate(x, a), k2 = rate(x + 0.5 * h * k1, a), k3 = rate(x + 0.5 * h * k2, a), k4 = rate(x + h * k3, a);
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
};

TEST(JogShaper, ItCarriesTheSwingTheShapedMotionImposes) {
  // A law that follows the swing reference (TDE-LQR) is given the pendulum's response to the
  // shaped motion, so that it does not fight the swing that motion must impose; the shaper
  // cancels both damped modes, so the swing ends with the shaped motion.
  const CranePreset p = crane_preset("overhead_10t");
  const ReferenceLimits l = limits_of(p);
  JogShaper s(p.params, l, kT, Vec2::Zero());
  OnlineReference ramp(l);
  ramp.reset(Vec2::Zero(), 0.0);
  s.begin(ramp.sample(0.0), 0.0);
  ramp.set_velocity(Vec2(1.0, 0.5), 0.0);
  Pendulum pend{p.params};
  double peak = 0.0, error = 0.0, acc = 0.0;
  ReferenceSample r;
  for (int k = 0; k <= 15000; ++k) {
    const double t = k * kT;
    if (k == 4000) ramp.set_velocity(Vec2::Zero(), t);
    if (k > 0) pend.step(acc, kT, 20);  // the acceleration of the previous sample, held
    r = s.shape(ramp.sample(t), t, std::numeric_limits<double>::quiet_NaN(), 0.0);
    acc = r.acc[0];
    peak = std::max(peak, std::abs(r.swing_angle[2]));
    error = std::max(error, (Vec4(r.swing_angle[0], r.swing_angle[2], r.swing_rate[0], r.swing_rate[2]) - pend.x)
                                .cwiseAbs().maxCoeff());
  }
  EXPECT_GT(peak, 0.25 * p.max_acceleration[0] / p.params.g);  // the shaped motion swings the payload
  EXPECT_LT(error, 1e-6 * peak);
  EXPECT_LT(r.swing_angle.cwiseAbs().maxCoeff(), 1e-3 * peak);  // at rest once the motion is
  EXPECT_LT(r.swing_rate.cwiseAbs().maxCoeff(), 1e-3 * peak);
}

TEST(JogShaper, OverARopeRangeItGivesNoSwingReference) {
  // With the hoist the pendulum changes with the rope length: the swing reference stays zero.
  const CranePreset p = crane_preset("overhead_10t");
  const ReferenceLimits l = limits_of(p);
  JogShaper s(p.params, l, kT, Vec2(4.0, 12.0));
  OnlineReference ramp(l);
  ramp.reset(Vec2::Zero(), 0.0);
  s.begin(ramp.sample(0.0), 0.0);
  ramp.set_velocity(Vec2(1.0, 0.5), 0.0);
  for (int k = 0; k <= 3000; ++k) {
    const ReferenceSample r = s.shape(ramp.sample(k * kT), k * kT, 9.0, 0.0);
    ASSERT_EQ(r.swing_angle, Vec4::Zero()) << k;
    ASSERT_EQ(r.swing_rate, Vec4::Zero()) << k;
  }
}

}  // namespace
}  // namespace antisway
