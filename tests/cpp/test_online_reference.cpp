// The online reference generator: the paper's move bit for bit, continuity of position,
// velocity and acceleration across every kind of switch, the limits of derived moves and of a
// jog, refused commands, and no allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <cstdio>
#include <limits>

#include <Eigen/LU>

#include "alloc_counter.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/control/reference.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {
using namespace antisway::test;
using test_support::AllocationCounter;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

ReferenceLimits limits(double v, double a, double j = kInf) {
  ReferenceLimits l;
  l.max_velocity = Vec2::Constant(v);
  l.max_acceleration = Vec2::Constant(a);
  l.max_jerk = Vec2::Constant(j);
  return l;
}

// The largest jump of position, velocity and acceleration between the state the old plan
// reaches at t_switch and the state the new plan starts from there.
struct Jump {
  double pos = 0.0, vel = 0.0, acc = 0.0;
};
Jump jump(const ReferenceSample& before, const ReferenceSample& after) {
  Jump j;
  j.pos = (before.pos - after.pos).cwiseAbs().maxCoeff();
  j.vel = (before.vel - after.vel).cwiseAbs().maxCoeff();
  j.acc = (before.acc - after.acc).cwiseAbs().maxCoeff();
  return j;
}

void expect_continuous(const Jump& j, const char* what) {
  EXPECT_LE(j.pos, 1e-9) << what;
  EXPECT_LE(j.vel, 1e-9) << what;
  EXPECT_LE(j.acc, 1e-9) << what;
}

TEST(OnlineReference, FromRestIsThePapersMoveBitForBit) {
  OnlineReference ref;
  ref.reset(Vec2::Zero(), 0.0);
  ASSERT_EQ(ref.set_goal(Vec2(3.0, 3.0), 0.0, Vec2(30.0, 20.0)), ReferenceResult::kOk);
  const QuinticReference paper;
  for (int k = 0; k <= 25000; ++k) {
    const double t = k * kPeriod;
    const ReferenceSample a = ref.sample(t), b = paper.sample(t);
    ASSERT_EQ(a.pos, b.pos) << t;
    ASSERT_EQ(a.vel, b.vel) << t;
    ASSERT_EQ(a.acc, b.acc) << t;
  }
  EXPECT_EQ(ref.mode(0), ReferenceMode::kHold);
  EXPECT_EQ(ref.mode(1), ReferenceMode::kHold);
}

TEST(OnlineReference, NewGoalMidMoveIsContinuousAndArrivesAtRest) {
  OnlineReference ref;
  ref.reset(Vec2::Zero(), 0.0);
  ref.set_goal(Vec2(3.0, 3.0), 0.0, Vec2(30.0, 20.0));
  // The state of the old plan at the switch, computed by the closed form.
  const double t_switch = 12.0;
  const ReferenceSample before = QuinticReference{}.sample(t_switch);
  ref.sample(t_switch - kPeriod);
  ASSERT_EQ(ref.set_goal(Vec2(1.0, 4.0), t_switch, Vec2(60.0, 60.0)), ReferenceResult::kOk);
  const ReferenceSample after = ref.sample(t_switch);
  const Jump j = jump(before, after);
  std::printf("[ switch ] jump at the new goal: pos %.3g m, vel %.3g m/s, acc %.3g m/s^2\n", j.pos, j.vel, j.acc);
  expect_continuous(j, "set_goal mid-move");
  EXPECT_EQ(ref.move_end(0), t_switch + 60.0);
  // Ends at the goal at rest; position, velocity and acceleration agree with each other
  // (central differences of the sampled plan, an independent check of the derivatives).
  const double h = 1e-4;
  double worst_v = 0.0, worst_a = 0.0;
  OnlineReference probe = ref;
  for (double t = t_switch + 0.5; t < t_switch + 59.5; t += 0.731) {
    OnlineReference a = ref, b = ref, c = ref;
    const ReferenceSample m = a.sample(t - h), z = b.sample(t), p = c.sample(t + h);
    worst_v = std::max(worst_v, ((p.pos - m.pos) / (2 * h) - z.vel).cwiseAbs().maxCoeff());
    worst_a = std::max(worst_a, ((p.vel - m.vel) / (2 * h) - z.acc).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_v, 1e-7);
  EXPECT_LT(worst_a, 1e-7);
  const ReferenceSample end = probe.sample(t_switch + 60.0 - 1e-9);
  EXPECT_NEAR(end.pos[0], 1.0, 1e-9);
  EXPECT_NEAR(end.pos[1], 4.0, 1e-9);
  EXPECT_NEAR(end.vel.cwiseAbs().maxCoeff(), 0.0, 1e-9);
  EXPECT_NEAR(end.acc.cwiseAbs().maxCoeff(), 0.0, 1e-9);
  const ReferenceSample held = probe.sample(t_switch + 100.0);
  EXPECT_EQ(held.pos, Vec2(1.0, 4.0));
  EXPECT_EQ(held.vel, Vec2::Zero());
}

TEST(OnlineReference, DerivedDurationsMeetTheLimitsAndOneIsTight) {
  const double vmax = 0.5, amax = 0.2;
  for (double d : {0.01, 0.5, 3.0, -7.0}) {
    OnlineReference ref(limits(vmax, amax));
    ref.reset(Vec2::Zero(), 0.0);
    ASSERT_EQ(ref.set_goal(Vec2(d, 0.5 * d), 0.0), ReferenceResult::kOk);
    double vpeak = 0.0, apeak = 0.0;
    const double end = ref.move_end(0);
    for (double t = 0.0; t <= end; t += end / 20000) {
      const ReferenceSample r = ref.sample(t);
      vpeak = std::max(vpeak, std::abs(r.vel[0]));
      apeak = std::max(apeak, std::abs(r.acc[0]));
    }
    EXPECT_LE(vpeak, vmax * (1 + 1e-12)) << d;
    EXPECT_LE(apeak, amax * (1 + 1e-12)) << d;
    // The shortest such move: one of the two limits is reached (to the sampling's resolution).
    EXPECT_GT(std::max(vpeak / vmax, apeak / amax), 1 - 1e-6) << d;
  }
}

TEST(OnlineReference, DerivedReplanFromMotionMeetsTheLimits) {
  const double vmax = 0.5, amax = 0.2;
  OnlineReference ref(limits(vmax, amax));
  ref.reset(Vec2::Zero(), 0.0);
  ref.set_goal(Vec2(5.0, 5.0), 0.0);
  const double t_switch = 6.0;
  OnlineReference old = ref;
  const ReferenceSample before = old.sample(t_switch);
  ASSERT_GT(before.vel.cwiseAbs().minCoeff(), 0.1);  // in motion
  // Back behind the start: the plan must brake, reverse and stay within both limits.
  ASSERT_EQ(ref.set_goal(Vec2(-1.0, 2.0), t_switch), ReferenceResult::kOk);
  expect_continuous(jump(before, ref.sample(t_switch)), "derived re-plan");
  double vpeak = 0.0, apeak = 0.0;
  const double end = std::max(ref.move_end(0), ref.move_end(1));
  for (double t = t_switch; t <= end + 1.0; t += 1e-3) {
    const ReferenceSample r = ref.sample(t);
    vpeak = std::max(vpeak, r.vel.cwiseAbs().maxCoeff());
    apeak = std::max(apeak, r.acc.cwiseAbs().maxCoeff());
  }
  std::printf("[ replan ] from motion: peaks %.6f m/s (limit %.1f), %.6f m/s^2 (limit %.1f), ends at %.2f s\n", vpeak,
              vmax, apeak, amax, end);
  EXPECT_LE(vpeak, vmax * (1 + 1e-9));
  EXPECT_LE(apeak, amax * (1 + 1e-9));
  // and the shortest such plan: a limit is reached (to the search's 1e-6 and the 1 ms sampling)
  EXPECT_GT(std::max(vpeak / vmax, apeak / amax), 1 - 1e-5);
  EXPECT_EQ(ref.sample(end + 1.0).pos, Vec2(-1.0, 2.0));
}

TEST(OnlineReference, JogRespectsAccelerationAndJerkAndSwitchesContinuously) {
  const double vmax = 0.8, amax = 0.4, jmax = 1.0;
  OnlineReference ref(limits(vmax, amax, jmax));
  ref.reset(Vec2(1.0, -1.0), 0.0);
  ASSERT_EQ(ref.set_velocity(Vec2(0.6, -0.3), 0.0), ReferenceResult::kOk);
  ReferenceSample prev = ref.sample(0.0);
  double apeak = 0.0, jpeak = 0.0;
  for (int k = 1; k <= 5000; ++k) {  // 10 s at 2 ms
    const ReferenceSample r = ref.sample(k * kPeriod);
    apeak = std::max(apeak, r.acc.cwiseAbs().maxCoeff());
    jpeak = std::max(jpeak, ((r.acc - prev.acc) / kPeriod).cwiseAbs().maxCoeff());
    prev = r;
  }
  EXPECT_LE(apeak, amax * (1 + 1e-12));
  EXPECT_LE(jpeak, jmax * (1 + 1e-9));
  EXPECT_NEAR(prev.vel[0], 0.6, 1e-9);
  EXPECT_NEAR(prev.vel[1], -0.3, 1e-9);
  EXPECT_EQ(ref.mode(0), ReferenceMode::kJog);

  // Jog -> goal mid-acceleration, goal -> jog mid-move: continuous both times.
  ref.set_velocity(Vec2(-0.6, 0.3), 10.0);
  ref.sample(10.5);
  OnlineReference copy = ref;
  const ReferenceSample jogging = copy.sample(10.7);
  ASSERT_GT(jogging.acc.cwiseAbs().maxCoeff(), 0.1);
  ASSERT_EQ(ref.set_goal(Vec2(2.0, 2.0), 10.7, Vec2(8.0, 8.0)), ReferenceResult::kOk);
  expect_continuous(jump(jogging, ref.sample(10.7)), "jog -> goal");
  copy = ref;
  const ReferenceSample moving = copy.sample(13.0);
  ASSERT_EQ(ref.set_velocity(Vec2::Zero(), 13.0), ReferenceResult::kOk);
  expect_continuous(jump(moving, ref.sample(13.0)), "goal -> jog");
  ReferenceSample r;
  for (int k = 1; k <= 5000; ++k) r = ref.sample(13.0 + k * kPeriod);
  EXPECT_EQ(r.vel, Vec2::Zero());  // stopped, and stays stopped
  EXPECT_EQ(r.acc, Vec2::Zero());
}

// A jog re-planned mid-ramp to exactly the speed it reaches by ramping its acceleration straight
// to zero (v + a |a| / 2J, the speed at which "up" and "down" meet) is that ramp: acceleration
// a - J tau down to 0, then the speed held. At forty points of a ramp up on both axes (a > 0 on
// x, a < 0 on y), where the rounding of v + a |a| / 2J differs from point to point (from rest,
// v and a |a| / 2J would be the same double, and the sum exact).
TEST(OnlineReference, JogToTheSpeedItReachesByRampingDownIsThatRamp) {
  constexpr double kJerk = 1.3;
  for (int k = 0; k < 40; ++k) {
    // From a held 0.3 m/s (reached long before t = 10 s), a ramp up toward 5 m/s; t1 inside it
    // (acceleration limit 2 reached 1.54 s after t = 10 s).
    const double t1 = 10.3 + 0.031 * k;
    OnlineReference ref(limits(10.0, 2.0, kJerk));
    ref.reset(Vec2::Zero(), 0.0);
    ASSERT_EQ(ref.set_velocity(Vec2(0.3, -0.3), 0.0), ReferenceResult::kOk);
    ASSERT_EQ(ref.set_velocity(Vec2(5.0, -5.0), 10.0), ReferenceResult::kOk);
    const ReferenceSample s = ref.sample(t1);
    Vec2 v_stop;
    for (int i = 0; i < 2; ++i) v_stop[i] = s.vel[i] + s.acc[i] * std::abs(s.acc[i]) / (2.0 * kJerk);
    ASSERT_EQ(ref.set_velocity(v_stop, t1), ReferenceResult::kOk);
    for (const double f : {0.25, 0.5, 0.75, 0.999}) {
      const ReferenceSample r = ref.sample(t1 + f * std::abs(s.acc[0]) / kJerk);
      for (int i = 0; i < 2; ++i) {
        const double a = s.acc[i], tau = f * std::abs(a) / kJerk, sgn = a > 0 ? 1.0 : -1.0;
        EXPECT_NEAR(r.acc[i], a - sgn * kJerk * tau, 1e-12) << "t1 " << t1 << " f " << f << " axis " << i;
        EXPECT_NEAR(r.vel[i], s.vel[i] + a * tau - sgn * 0.5 * kJerk * tau * tau, 1e-12) << "t1 " << t1 << " axis " << i;
      }
    }
    // The ramp ends at |a| / J, within rounding of the phase times (~1e-16 s): a nanosecond
    // later the speed is held exactly. (Planned as "down", rounding can leave a peak of 1e-8 m/s^2
    // past zero to undo, and a ramp ~1e-8 s longer.)
    for (const double after : {1e-9, 3.0}) {
      OnlineReference at = ref;
      const ReferenceSample held = at.sample(t1 + std::max(std::abs(s.acc[0]), std::abs(s.acc[1])) / kJerk + after);
      EXPECT_EQ(held.vel, v_stop) << "t1 " << t1 << " after " << after;
      EXPECT_EQ(held.acc, Vec2::Zero()) << "t1 " << t1 << " after " << after;
    }
  }
}

TEST(OnlineReference, JogPositionIsTheIntegralOfItsVelocity) {
  // The jog's closed-form position against Simpson's rule over its own velocity (exact for the
  // cubic of a constant-jerk phase; the phase boundaries fall on the 1 ms grid only by chance,
  // hence the tolerance). A jerk term of d^3 j / 9 instead of / 6 survived the other jog tests:
  // they check the velocity, acceleration and jerk, not where the trolley is.
  OnlineReference ref(limits(0.8, 0.4, 1.0));
  ref.reset(Vec2(1.0, -1.0), 0.0);
  ASSERT_EQ(ref.set_velocity(Vec2(0.6, -0.3), 0.0), ReferenceResult::kOk);
  const double h = 1e-3;
  Vec2 integral(1.0, -1.0);
  ReferenceSample a = ref.sample(0.0);
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {  // 3 s: ramp-up and the held speed
    const ReferenceSample mid = ref.sample((k + 0.5) * h), b = ref.sample((k + 1) * h);
    integral += h / 6.0 * (a.vel + 4.0 * mid.vel + b.vel);
    worst = std::max(worst, (b.pos - integral).cwiseAbs().maxCoeff());
    a = b;
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(OnlineReference, RefusedCommandsLeaveThePlanAndSayWhy) {
  OnlineReference ref;  // unlimited
  ref.reset(Vec2::Zero(), 0.0);
  ref.set_goal(Vec2(3.0, 3.0), 0.0, Vec2(30.0, 20.0));
  OnlineReference untouched = ref;
  EXPECT_EQ(ref.set_goal(Vec2(kNaN, 1.0), 1.0, Vec2(5.0, 5.0)), ReferenceResult::kNonFinite);
  EXPECT_EQ(ref.set_goal(Vec2(1.0, 1.0), kInf, Vec2(5.0, 5.0)), ReferenceResult::kNonFinite);
  EXPECT_EQ(ref.set_goal(Vec2(1.0, 1.0), 1.0, Vec2(0.0, 5.0)), ReferenceResult::kBadDuration);
  EXPECT_EQ(ref.set_goal(Vec2(1.0, 1.0), 1.0, Vec2(5.0, -kInf)), ReferenceResult::kBadDuration);
  EXPECT_EQ(ref.set_goal(Vec2(1.0, 1.0), 1.0), ReferenceResult::kNoLimits);
  EXPECT_EQ(ref.set_velocity(Vec2(0.1, 0.1), 1.0), ReferenceResult::kNoLimits);
  for (double t : {2.0, 10.0, 25.0}) {
    const ReferenceSample a = ref.sample(t), b = untouched.sample(t);
    EXPECT_EQ(a.pos, b.pos) << t;
  }
  EXPECT_STRNE(to_string(ReferenceResult::kNoLimits), "unknown");

  OnlineReference jog(limits(0.5, 1.0, 2.0));
  jog.reset(Vec2::Zero(), 0.0);
  EXPECT_EQ(jog.set_velocity(Vec2(2.0, -0.1), 0.0), ReferenceResult::kLimited);  // commanded at 0.5
  ReferenceSample r;
  for (int k = 1; k <= 3000; ++k) r = jog.sample(k * kPeriod);
  EXPECT_NEAR(r.vel[0], 0.5, 1e-12);
  EXPECT_NEAR(r.vel[1], -0.1, 1e-12);

  ReferenceLimits bad;
  bad.max_velocity[0] = -1.0;
  EXPECT_THROW(OnlineReference{bad}, ConfigError);
}

TEST(OnlineReference, CommandsAndSamplesDoNotAllocate) {
  OnlineReference ref(limits(0.5, 0.3, 1.0));
  ref.reset(Vec2::Zero(), 0.0);
  AllocationCounter count;
  double acc = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double t = k * kPeriod;
    if (k % 5000 == 0) ref.set_goal(Vec2(k * 1e-4, -k * 1e-4), t);
    if (k % 5000 == 2500) ref.set_velocity(Vec2(0.2, -0.1), t);
    if (k % 7000 == 100) {
      ReferenceCommand c;
      c.value[0] = 1.0;
      ref.apply(c, t);
    }
    acc += ref.sample(t).pos.sum();
  }
  EXPECT_EQ(count.count(), 0u);
  EXPECT_TRUE(std::isfinite(acc));
}

// The peaks of the quintic from (v0, a0) (per second) to rest at p0 + delta in T, computed apart
// from the library: the coefficients c3..c5 from the end conditions by an LU solve, and |p'| and
// |p''| sampled at 2e5 + 1 points (the peaks are flat: the sampling error is ~1e-10 relative).
void sampled_peaks(double v0, double a0, double delta, double T, double& vpeak, double& apeak) {
  const double V = v0 * T, A = a0 * T * T;
  Eigen::Matrix3d M;
  M << 1, 1, 1, 3, 4, 5, 6, 12, 20;
  const Eigen::Vector3d c = M.partialPivLu().solve(Eigen::Vector3d(delta - V - 0.5 * A, -V - A, -A));
  vpeak = apeak = 0.0;
  for (int k = 0; k <= 200000; ++k) {
    const double u = k / 200000.0;
    const double d1 = V + A * u + 3 * c[0] * u * u + 4 * c[1] * u * u * u + 5 * c[2] * u * u * u * u;
    const double d2 = A + 6 * c[0] * u + 12 * c[1] * u * u + 20 * c[2] * u * u * u;
    vpeak = std::max(vpeak, std::abs(d1) / T);
    apeak = std::max(apeak, std::abs(d2) / (T * T));
  }
}

// quintic_duration in motion: the plan meets both limits and is the shortest (a limit reached to
// the search's 1e-6). Cases the mutation run found: a slow start toward a far goal (a grid that
// starts at 0.25 / t_stop instead of 0.25 t_stop returned 50 s here) and a re-plan where a wrong
// Newton derivative in the peak search stopped early (the plan was 1.4e-6 over v_max).
TEST(OnlineReference, QuinticDurationFromMotionIsTheShortestWithinTheLimits) {
  struct Case {
    double v0, a0, delta, vmax, amax;
  };
  const Case cases[] = {
      {0.001, 0.0, 4.0, 0.4, 0.5},
      {-0.6515085101037812, 0.0, -0.2881018031584208, 1.0336026828461065, kInf},
      {0.3, -0.1, -1.0, 0.5, 0.2},
      {-0.2, 0.05, 2.0, kInf, 0.3},
  };
  for (const Case& k : cases) {
    bool met = false;
    const double T = quintic_duration(0.0, k.v0, k.a0, k.delta, k.vmax, k.amax, met);
    ASSERT_TRUE(met) << k.v0;
    double vpeak = 0.0, apeak = 0.0;
    sampled_peaks(k.v0, k.a0, k.delta, T, vpeak, apeak);
    EXPECT_LE(vpeak, k.vmax * (1 + 1e-9)) << k.v0;
    EXPECT_LE(apeak, k.amax * (1 + 1e-9)) << k.v0;
    EXPECT_GT(std::max(vpeak / k.vmax, apeak / k.amax), 1 - 1e-5) << k.v0 << " T " << T;
  }
}

// The same over 300 random re-plans from motion (speeds and accelerations within the limits,
// goals either side; a third with the speed limit alone, a third with the acceleration limit alone): the peak search must find the true extremes wherever the cubic's and the
// quadratic's roots fall, inside [0, 1] or outside it (where they must be ignored).
TEST(OnlineReference, QuinticDurationIsTheShortestWithinTheLimitsOverRandomReplans) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> U(-1.0, 1.0), pos(0.1, 1.0);
  int met_count = 0;
  for (int n = 0; n < 300; ++n) {
    // Both limits, then the speed limit alone, then the acceleration limit alone.
    const double vmax = n % 3 == 2 ? kInf : 2.0 * pos(rng), amax = n % 3 == 1 ? kInf : pos(rng);
    const double v0 = (n % 3 == 2 ? 1.0 : 0.95 * vmax) * U(rng), a0 = (n % 3 == 1 ? 0.3 : 0.95 * amax) * U(rng);
    const double delta = 5.0 * U(rng);
    bool met = false;
    const double T = quintic_duration(0.0, v0, a0, delta, vmax, amax, met);
    if (!met) continue;  // e.g. near v_max and still accelerating: no quintic stays within v_max
    ++met_count;
    double vpeak = 0.0, apeak = 0.0;
    sampled_peaks(v0, a0, delta, T, vpeak, apeak);
    EXPECT_LE(vpeak, vmax * (1 + 1e-9)) << n;
    EXPECT_LE(apeak, amax * (1 + 1e-9)) << n;
    EXPECT_GT(std::max(vpeak / vmax, apeak / amax), 1 - 1e-5) << n << " T " << T;
  }
  EXPECT_GT(met_count, 200);
}

// A derived move with only one limit: the other one is unlimited, not missing (kNoLimits only
// when both are infinite), and the duration from rest is the peak formula of that limit alone.
TEST(OnlineReference, DerivedMoveWithOneLimitUsesThatLimitAlone) {
  ReferenceLimits l;
  l.max_velocity = Vec2(0.5, kInf);
  l.max_acceleration = Vec2(kInf, 0.2);
  OnlineReference ref(l);
  ref.reset(Vec2::Zero(), 1.0);
  ASSERT_EQ(ref.set_goal(Vec2(0.1, 0.1), 1.0), ReferenceResult::kOk);
  EXPECT_DOUBLE_EQ(ref.move_end(0) - 1.0, 15.0 / 8.0 * 0.1 / 0.5);                // 0.375 s
  EXPECT_DOUBLE_EQ(ref.move_end(1) - 1.0, std::sqrt(10.0 / std::sqrt(3.0) * 0.1 / 0.2));  // 1.70 s
  EXPECT_EQ(ref.sample(5.0).pos, Vec2(0.1, 0.1));
}

// A jog commanded at exactly the speed limit is not limited; just above it is, and runs at it.
TEST(OnlineReference, JogAtExactlyTheSpeedLimitIsNotLimited) {
  OnlineReference jog(limits(0.5, 1.0, 2.0));
  jog.reset(Vec2::Zero(), 0.0);
  EXPECT_EQ(jog.set_velocity(Vec2(0.5, -0.5), 0.0), ReferenceResult::kOk);
  EXPECT_EQ(jog.set_velocity(Vec2(std::nextafter(0.5, 1.0), 0.0), 0.0), ReferenceResult::kLimited);
}

// From rest, a move whose derived duration underflows to 0 (a 1e-300 m step under 1e300 limits)
// holds the goal at once, not the start.
TEST(OnlineReference, MoveWithAZeroDerivedDurationHoldsTheGoal) {
  OnlineReference ref(limits(1e300, 1e300));
  ref.reset(Vec2::Zero(), 0.0);
  bool met = false;
  ASSERT_EQ(quintic_duration(0.0, 0.0, 0.0, 1e-300, 1e300, 1e300, met), 0.0);
  ASSERT_EQ(ref.set_goal(Vec2(1e-300, -1e-300), 0.0), ReferenceResult::kOk);
  EXPECT_EQ(ref.mode(0), ReferenceMode::kHold);
  EXPECT_EQ(ref.sample(0.0).pos, Vec2(1e-300, -1e-300));
}

// A move given its own short duration may exceed the limits; a goal without a duration set
// during it starts from that acceleration, which no duration can lower: the re-plan is
// limited, not reported as meeting the limit (the start of the quintic is part of its peak).
TEST(OnlineReference, ReplanFromAboveALimitIsLimited) {
  OnlineReference ref(limits(kInf, 0.5));
  ref.reset(Vec2::Zero(), 0.0);
  ASSERT_EQ(ref.set_goal(Vec2(1.0, 1.0), 0.0, Vec2(1.0, 1.0)), ReferenceResult::kOk);  // peak 5.77 m/s^2
  const ReferenceSample at = ref.sample(0.05);
  ASSERT_GT(at.acc[0], 1.0);  // twice the limit
  EXPECT_EQ(ref.set_goal(Vec2(2.0, 2.0), 0.05), ReferenceResult::kLimited);
  bool met = true;
  quintic_duration(0.0, 0.0, 1.0, 1.0, kInf, 0.5, met);
  EXPECT_FALSE(met);
  quintic_duration(0.0, 0.0, 0.5, 1.0, kInf, 0.5, met);  // at the limit: met
  EXPECT_TRUE(met);
  // Likewise for speed: a start above v_max cannot be planned within it (here 1 m/s, already
  // braking, toward a goal 1 m ahead: the speed falls from the start on, which is its only peak).
  for (const double d : {0.5, 1.0, 2.0}) {
    quintic_duration(0.0, 1.0, -0.1, d, 0.5, kInf, met);
    EXPECT_FALSE(met) << d;
  }
  quintic_duration(0.0, 0.5, 0.0, 5.0, 0.5, kInf, met);
  EXPECT_TRUE(met);
}

// A jog is refused, each for its own reason and per axis: a non-finite speed or time, and a
// missing acceleration or jerk limit on either axis (one finite limit is not enough).
TEST(OnlineReference, JogIsRefusedForEachMissingLimitAndNonFiniteInput) {
  OnlineReference ref(limits(1.0, 0.5, 2.0));
  ref.reset(Vec2::Zero(), 0.0);
  EXPECT_EQ(ref.set_velocity(Vec2(kNaN, 0.1), 1.0), ReferenceResult::kNonFinite);
  EXPECT_EQ(ref.set_velocity(Vec2(0.1, -kInf), 1.0), ReferenceResult::kNonFinite);
  EXPECT_EQ(ref.set_velocity(Vec2(0.1, 0.1), kNaN), ReferenceResult::kNonFinite);
  EXPECT_EQ(ref.mode(0), ReferenceMode::kHold);
  for (int axis = 0; axis < 2; ++axis) {
    for (int which = 0; which < 2; ++which) {  // the acceleration limit, then the jerk limit
      ReferenceLimits l = limits(1.0, 0.5, 2.0);
      (which == 0 ? l.max_acceleration : l.max_jerk)[axis] = kInf;
      OnlineReference one(l);
      one.reset(Vec2::Zero(), 0.0);
      EXPECT_EQ(one.set_velocity(Vec2(0.1, 0.1), 1.0), ReferenceResult::kNoLimits) << axis << " " << which;
      EXPECT_EQ(one.mode(0), ReferenceMode::kHold);
      EXPECT_EQ(one.mode(1), ReferenceMode::kHold);
    }
  }
}

// A move has ended at exactly its end time: the sample there is the goal itself, at rest, and
// the axis holds (from rest and from motion; the polynomial at u = 1 is the goal only up to
// rounding).
TEST(OnlineReference, AtExactlyItsEndTheMoveHoldsTheGoal) {
  OnlineReference ref(limits(1.0, 0.5, 2.0));
  ref.reset(Vec2::Zero(), 0.0);
  ASSERT_EQ(ref.set_goal(Vec2(0.7, -0.3), 0.0, Vec2(2.0, 4.0)), ReferenceResult::kOk);
  ref.sample(1.0);
  const Vec2 goal(1.9, 0.35);
  ASSERT_EQ(ref.set_goal(goal, 1.0, Vec2(3.0, 3.0)), ReferenceResult::kOk);  // from motion on both axes
  OnlineReference from_rest = ref;
  ASSERT_EQ(ref.move_end(0), 4.0);
  const ReferenceSample at = ref.sample(4.0);
  EXPECT_EQ(at.pos, goal);
  EXPECT_EQ(at.vel, Vec2::Zero());
  EXPECT_EQ(at.acc, Vec2::Zero());
  EXPECT_EQ(ref.mode(0), ReferenceMode::kHold);
  EXPECT_EQ(ref.mode(1), ReferenceMode::kHold);
  EXPECT_EQ(ref.move_end(0), -kInf);
  from_rest.reset(Vec2(0.1, 0.2), 10.0);
  ASSERT_EQ(from_rest.set_goal(Vec2(2.0, 2.0), 10.0, Vec2(7.0, 7.0)), ReferenceResult::kOk);
  EXPECT_EQ(from_rest.sample(17.0).pos, Vec2(2.0, 2.0));
  EXPECT_EQ(from_rest.mode(0), ReferenceMode::kHold);
}

// A re-plan from above a limit that no duration can meet gets the shortest duration whose plan
// breaks the limits least (here its peak is the start's own speed, 1.87 x v_max: it brakes at
// once). It used to get the grid's longest candidate, 1.26e6 s, a plan that ran on at the
// start's speed for days (found by test_online_reference_oracle.cpp, a state a short given
// duration had left above v_max).
TEST(OnlineReference, ReplanFromAboveTheSpeedLimitBreaksItLeastAndBrakesAtOnce) {
  const double v0 = 0.59338708017391772, a0 = -0.35814181296355907, delta = 1.3043034699750528;
  const double vmax = 0.31717027692669497, amax = 1.2761271517500343;
  auto excess = [&](double T) {
    double vp = 0.0, ap = 0.0;
    sampled_peaks(v0, a0, delta, T, vp, ap);
    return std::max(vp / vmax, ap / amax);
  };
  bool met = true;
  const double T = quintic_duration(0.0, v0, a0, delta, vmax, amax, met);
  EXPECT_FALSE(met);
  EXPECT_NEAR(excess(T), v0 / vmax, 1e-9);
  // The least excess over 300 durations from 10 ms to 10^4 s, and the shortest that reaches it:
  // the grid's answer is at most one grid ratio (1.25) longer.
  double least = kInf, shortest = 0.0;
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.01 * std::pow(10.0, k / 50.0), e = excess(t);
    if (e < least * (1 - 1e-9)) {
      least = e;
      shortest = t;
    }
  }
  std::printf("[ limited ] duration %.4f s, excess %.6f; least over a scan %.6f, first at %.4f s\n", T, excess(T),
              least, shortest);
  EXPECT_LE(excess(T), least * (1 + 1e-9));
  EXPECT_LE(T, 1.25 * shortest);
  EXPECT_GE(T, shortest / 1.25);
}

// The same over 3000 random starts up to twice beyond each limit (both limits, speed only,
// acceleration only): a limited plan is never longer than 100 s (measured: 44 s at most; the
// grid's longest candidate, which the old rule returned, is 6.5e5 times the grid's start).
TEST(OnlineReference, LimitedReplansNeverRunAway) {
  std::mt19937_64 rng(88);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int limited = 0;
  double longest = 0.0;
  for (int n = 0; n < 3000; ++n) {
    const double vmax = n % 3 == 2 ? kInf : 0.2 + std::abs(U(rng)), amax = n % 3 == 1 ? kInf : 0.2 + std::abs(U(rng));
    const double v0 = 2.0 * (n % 3 == 2 ? 1.0 : vmax) * U(rng), a0 = 2.0 * (n % 3 == 1 ? 1.0 : amax) * U(rng);
    const double delta = 2.0 * U(rng);
    bool met = true;
    const double T = quintic_duration(0.0, v0, a0, delta, vmax, amax, met);
    if (met) continue;
    ++limited;
    longest = std::max(longest, T);
    EXPECT_LE(T, 100.0) << n << ": v0 " << v0 << " a0 " << a0 << " delta " << delta;
  }
  std::printf("[ limited ] %d of 3000 random starts limited; longest plan %.2f s\n", limited, longest);
  EXPECT_GT(limited, 1500);  // most of them: the test is about limited plans
}

// A re-plan from motion never gets a duration below 1 ms, however small the step and however
// generous the limits (the quintic's jerk grows as 1 / T^3).
TEST(OnlineReference, DerivedDurationFromMotionHasAFloorOfOneMillisecond) {
  bool met = false;
  EXPECT_EQ(quintic_duration(0.0, 1e-6, 0.0, 1e-6, 1e3, 1e3, met), 1e-3);
  EXPECT_TRUE(met);
  // At 0.5 m/s 0.1 mm before the goal (speed limit 1 m/s alone) the grid starts at 0.25 s, which
  // meets the limit: the walk down reaches the floor, where the plan still meets it.
  EXPECT_EQ(quintic_duration(0.0, 0.5, 0.0, 1e-4, 1.0, kInf, met), 1e-3);
  EXPECT_TRUE(met);
}

// A jog started while the acceleration is not zero (a move under way) reaches exactly the
// commanded speed and ends at zero acceleration, within the jerk and acceleration limits; the
// ramp's peak acceleration accounts for the acceleration it started with.
TEST(OnlineReference, JogFromAnAcceleratingMoveReachesItsSpeed) {
  OnlineReference ref(limits(2.0, 1.0, 4.0));
  ref.reset(Vec2::Zero(), 0.0);
  ASSERT_EQ(ref.set_goal(Vec2(3.0, -3.0), 0.0, Vec2(6.0, 6.0)), ReferenceResult::kOk);
  const ReferenceSample at = ref.sample(0.5);
  ASSERT_GT(std::abs(at.acc[0]), 0.05);
  const Vec2 target(at.vel[0] + 0.05, at.vel[1] + 0.3);  // small and larger steps up from the current speeds
  ASSERT_EQ(ref.set_velocity(target, 0.5), ReferenceResult::kOk);
  ReferenceSample last = at;
  for (int k = 1; k <= 3000; ++k) {
    const double t = 0.5 + k * 0.001;
    const ReferenceSample s = ref.sample(t);
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(std::abs(s.acc[i]), 1.0 + 1e-12) << t;
      EXPECT_LE(std::abs(s.acc[i] - last.acc[i]), 4.0 * 0.001 + 1e-12) << t;  // jerk
      EXPECT_LE(std::abs(s.vel[i] - last.vel[i]), 1.0 * 0.001 + 1e-12) << t;  // no jump in speed
    }
    last = s;
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(last.vel[i], target[i], 1e-12) << i;
    EXPECT_EQ(last.acc[i], 0.0) << i;
  }
}

// Goals, positions and jog speeds are held to a scenario's ranges (kMaxAbsPosition,
// kMaxAbsRate), whoever commands them at run time: one beyond is refused and the plan kept.
TEST(OnlineReference, CommandsBeyondTheScenarioRangesAreRefusedAndThePlanKept) {
  OnlineReference r(limits(0.5, 0.2, 0.5));
  ASSERT_EQ(r.reset(Vec2(1.0, 2.0), 0.0), ReferenceResult::kOk);
  ASSERT_EQ(r.set_goal(Vec2(3.0, 3.0), 0.0), ReferenceResult::kOk);
  const ReferenceSample before = r.sample(1.0);
  for (const double wild : {1e300, -1e300, 5000.0, std::nextafter(kMaxAbsPosition, kInf)}) {
    EXPECT_EQ(r.set_goal(Vec2(wild, 0.0), 1.0), ReferenceResult::kOutOfRange) << wild;
    EXPECT_EQ(r.set_goal(Vec2(0.0, wild), 1.0, Vec2(10.0, 10.0)), ReferenceResult::kOutOfRange) << wild;
    EXPECT_EQ(r.reset(Vec2(wild, 0.0), 1.0), ReferenceResult::kOutOfRange) << wild;
    EXPECT_EQ(r.apply(ReferenceCommand{ReferenceCommand::Kind::kGoal, {0.0, wild}, {kNaN, kNaN}}, 1.0),
              ReferenceResult::kOutOfRange);
  }
  for (const double wild : {1e300, -150.0, std::nextafter(kMaxAbsRate, kInf)})
    EXPECT_EQ(r.set_velocity(Vec2(0.0, wild), 1.0), ReferenceResult::kOutOfRange) << wild;
  EXPECT_EQ(r.reset(Vec2(kNaN, 0.0), 1.0), ReferenceResult::kNonFinite);
  EXPECT_EQ(r.reset(Vec2(0.0, 0.0), kInf), ReferenceResult::kNonFinite);
  const ReferenceSample after = r.sample(1.0);
  EXPECT_EQ(after.pos, before.pos);
  EXPECT_EQ(after.vel, before.vel);
  EXPECT_EQ(r.mode(0), ReferenceMode::kMove);
  // The bounds themselves are in range.
  EXPECT_EQ(r.set_goal(Vec2(kMaxAbsPosition, -kMaxAbsPosition), 1.0, Vec2(100.0, 100.0)), ReferenceResult::kOk);
  EXPECT_EQ(r.set_velocity(Vec2(kMaxAbsRate, -kMaxAbsRate), 2.0), ReferenceResult::kLimited);
  EXPECT_EQ(r.reset(Vec2(-kMaxAbsPosition, kMaxAbsPosition), 3.0), ReferenceResult::kOk);
}

// A jog short enough that the peak acceleration sqrt(J dv) stays below A: J dv = 0.1 (the
// floor `max(0, ..)` -> `max(1, ..)` survived: every test planned J dv + a0^2/2 > 1). From rest
// to 0.1 m/s with J = 1 m/s^3: ramps of sqrt(0.1) s up and down, peak sqrt(0.1) m/s^2.
TEST(OnlineReference, ShortJogPeaksAtTheSquareRootOfJerkTimesSpeedChange) {
  ReferenceLimits l;
  l.max_velocity = Vec2::Constant(1.0);
  l.max_acceleration = Vec2::Constant(0.4);
  l.max_jerk = Vec2::Constant(1.0);
  auto at = [&](double t) {  // sample() never goes back in time: a fresh generator per instant
    OnlineReference ref(l);
    ref.reset(Vec2::Zero(), 0.0);
    EXPECT_EQ(ref.set_velocity(Vec2(0.1, -0.05), 0.0), ReferenceResult::kOk);
    return ref.sample(t);
  };
  const double tp[2] = {std::sqrt(0.1), std::sqrt(0.05)};
  for (int i = 0; i < 2; ++i) {
    const double sgn = i == 0 ? 1.0 : -1.0;
    EXPECT_NEAR(at(tp[i]).acc[i], sgn * tp[i], 1e-12) << i;  // the peak, at t = sqrt(dv / J)
    EXPECT_NEAR(at(0.5 * tp[i]).acc[i], sgn * 0.5 * tp[i], 1e-12) << i;
    EXPECT_NEAR(at(2 * tp[i]).vel[i], sgn * tp[i] * tp[i], 1e-12) << i;  // arrived
    EXPECT_NEAR(at(2 * tp[i]).acc[i], 0.0, 1e-12) << i;
    EXPECT_NEAR(at(5.0).vel[i], sgn * tp[i] * tp[i], 1e-12) << i;
  }
}

}  // namespace
}  // namespace antisway
