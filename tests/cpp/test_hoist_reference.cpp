// The rope-length reference: derived moves within the limits, continuity of length, speed and
// acceleration at every re-plan and switch, the jog (rate-limited, braking at the rope limit,
// bumpless back to a goal), refusals, and no allocation after construction.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "alloc_counter.hpp"
#include "antisway/control/hoist_reference.hpp"
#include "antisway/control/online_reference.hpp"

namespace antisway {
namespace {

constexpr double kVmax = 0.08, kAmax = 0.1, kDt = 1e-3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

HoistParams rope_range() {
  HoistParams h;
  h.min_rope_length = 0.3;
  h.max_rope_length = 1.6;
  return h;
}

HoistReference make_reference() {
  HoistLimits limits;
  limits.max_hoist_velocity = kVmax;
  limits.max_hoist_acceleration = kAmax;
  HoistReference ref(rope_range(), limits);
  EXPECT_EQ(ref.reset(0.6, 0.0), HoistReferenceResult::kOk);
  return ref;
}

// The state at t before and after a command issued at t: equal up to rounding.
void expect_same_state(const HoistSample& a, const HoistSample& b) {
  EXPECT_NEAR(a.length, b.length, 1e-12);
  EXPECT_NEAR(a.rate, b.rate, 1e-12);
  EXPECT_NEAR(a.acc, b.acc, 1e-12);
}

// Samples [t0, t1] every kDt: within the limits and the rope range, and no jump of length,
// speed or acceleration larger than the limits allow over one step (acceleration: `max_jerk`).
struct Sweep {
  double peak_rate = 0.0, peak_acc = 0.0, lo = 1e9, hi = -1e9;
  HoistSample last;
};
Sweep sweep(HoistReference& ref, double t0, double t1, double max_jerk) {
  Sweep s;
  s.last = ref.sample(t0);
  for (double t = t0 + kDt; t <= t1 + 1e-12; t += kDt) {
    const HoistSample r = ref.sample(t);
    EXPECT_LE(std::abs(r.length - s.last.length), kVmax * kDt * (1 + 1e-9)) << "t = " << t;
    EXPECT_LE(std::abs(r.rate - s.last.rate), kAmax * kDt * (1 + 1e-9)) << "t = " << t;
    EXPECT_LE(std::abs(r.acc - s.last.acc), max_jerk * kDt) << "t = " << t;
    s.peak_rate = std::max(s.peak_rate, std::abs(r.rate));
    s.peak_acc = std::max(s.peak_acc, std::abs(r.acc));
    s.lo = std::min(s.lo, r.length);
    s.hi = std::max(s.hi, r.length);
    s.last = r;
  }
  return s;
}

TEST(HoistReference, DerivedMoveIsTheShortestWithinTheLimitsAndEndsAtRest) {
  HoistReference ref = make_reference();
  ASSERT_EQ(ref.set_goal(1.4, 0.0), HoistReferenceResult::kOk);
  // From rest: max(15/8 d / v, sqrt(10/sqrt(3) d / a)) = max(18.75, 6.80) s for d = 0.8 m.
  EXPECT_NEAR(ref.move_end(), 1.875 * 0.8 / kVmax, 1e-9);
  const Sweep s = sweep(ref, 0.0, 25.0, 1.0);
  EXPECT_LE(s.peak_rate, kVmax * (1 + 1e-9));
  EXPECT_GT(s.peak_rate, kVmax * 0.999);  // the shortest: the speed limit is reached
  EXPECT_LE(s.peak_acc, kAmax);
  EXPECT_EQ(ref.mode(), ReferenceMode::kHold);
  EXPECT_DOUBLE_EQ(s.last.length, 1.4);
  EXPECT_EQ(s.last.rate, 0.0);
  EXPECT_EQ(s.last.acc, 0.0);
}

TEST(HoistReference, ReplanMidMoveKeepsLengthSpeedAndAccelerationContinuous) {
  HoistReference ref = make_reference();
  ASSERT_EQ(ref.set_goal(1.4, 0.0), HoistReferenceResult::kOk);
  for (double ts : {2.0, 7.5}) {  // accelerating, then at speed
    const double goal = ts < 5.0 ? 1.0 : 0.5;  // a shorter goal, then a reversal (lift)
    const HoistSample before = ref.sample(ts);
    ASSERT_LE(ref.set_goal(goal, ts), HoistReferenceResult::kLimited);
    expect_same_state(before, ref.sample(ts));
    const Sweep s = sweep(ref, ts, ts + 0.5, 1.0);
    EXPECT_LE(s.peak_acc, kAmax * (1 + 1e-9));
  }
  const Sweep s = sweep(ref, 8.0, 60.0, 1.0);
  EXPECT_LE(s.peak_rate, kVmax * (1 + 1e-9));
  EXPECT_LE(s.peak_acc, kAmax * (1 + 1e-9));
  EXPECT_DOUBLE_EQ(s.last.length, 0.5);
  EXPECT_GE(s.lo, 0.3);
}

TEST(HoistReference, RunsIndependentlyOfTheTrolleyReference) {
  ReferenceLimits tl;
  tl.max_velocity = Vec2(0.5, 0.5);
  tl.max_acceleration = Vec2(0.3, 0.3);
  OnlineReference trolley(tl);
  trolley.reset(Vec2::Zero(), 0.0);
  trolley.set_goal(Vec2(3.0, 2.0), 0.0);
  HoistReference hoist = make_reference();
  ASSERT_EQ(hoist.set_goal(1.4, 1.0, 5.0), HoistReferenceResult::kLimited);  // 5 s is too short
  EXPECT_DOUBLE_EQ(hoist.move_end(), 6.0);
  EXPECT_GT(trolley.move_end(0), hoist.move_end());  // lowering ends during the travel
  for (double t = 0.0; t < 6.5; t += 0.01) trolley.sample(t);
  EXPECT_EQ(hoist.sample(6.5).length, 1.4);
  EXPECT_EQ(trolley.mode(0), ReferenceMode::kMove);
}

TEST(HoistReference, JogIsRateLimitedAndBumpless) {
  HoistReference ref = make_reference();
  ASSERT_EQ(ref.set_velocity(0.05, 1.0), HoistReferenceResult::kOk);
  // From rest the speed change takes 1.5 dv / a_max = 0.75 s.
  Sweep s = sweep(ref, 1.0, 1.75, 1.0);
  EXPECT_NEAR(s.last.rate, 0.05, 1e-12);
  EXPECT_LE(s.peak_acc, kAmax * (1 + 1e-9));
  EXPECT_GT(s.peak_acc, kAmax * 0.999);
  s = sweep(ref, 1.75, 3.0, 1.0);
  EXPECT_EQ(s.last.acc, 0.0);
  // Reversed mid-change, then back to a goal: no step anywhere.
  const HoistSample before = ref.sample(3.3);
  ASSERT_EQ(ref.set_velocity(-0.07, 3.3), HoistReferenceResult::kOk);
  expect_same_state(before, ref.sample(3.3));
  sweep(ref, 3.3, 3.6, 1.0);
  const HoistSample mid = ref.sample(3.6);
  EXPECT_LT(mid.acc, 0.0);
  ASSERT_LE(ref.set_goal(0.8, 3.6), HoistReferenceResult::kLimited);
  expect_same_state(mid, ref.sample(3.6));
  s = sweep(ref, 3.6, 40.0, 1.0);
  EXPECT_DOUBLE_EQ(s.last.length, 0.8);
  EXPECT_EQ(ref.set_velocity(0.5, 40.0), HoistReferenceResult::kLimited);  // beyond max_hoist_velocity
  EXPECT_NEAR(ref.sample(45.0).rate, kVmax, 1e-12);
}

TEST(HoistReference, JogBrakesToRestAtTheRopeLimit) {
  for (double rate : {0.08, -0.08}) {
    HoistReference ref = make_reference();
    ASSERT_EQ(ref.set_velocity(rate, 0.0), HoistReferenceResult::kOk);
    const Sweep s = sweep(ref, 0.0, 40.0, 1.0);
    const double limit = rate > 0.0 ? 1.6 : 0.3;
    EXPECT_LE(s.hi, 1.6 + 1e-12);
    EXPECT_GE(s.lo, 0.3 - 1e-12);
    EXPECT_NEAR(s.last.length, limit, 1e-12);
    EXPECT_EQ(s.last.rate, 0.0);
    EXPECT_LE(s.peak_acc, kAmax * (1 + 1e-9));
    EXPECT_EQ(ref.mode(), ReferenceMode::kHold);
    // Jogging on into the limit: refused by a move to it that is already done.
    EXPECT_EQ(ref.set_velocity(rate, 40.0), HoistReferenceResult::kLimited);
    EXPECT_NEAR(ref.sample(41.0).length, limit, 1e-12);
  }
}

TEST(HoistReference, JogFromAMoveReachesTheAccelerationLimitAndNoMore) {
  EXPECT_NEAR(hoist_jog_duration(0.0, 0.0, 0.06, kAmax), 0.9, 1e-9);  // 1.5 dv / a_max
  EXPECT_EQ(hoist_jog_duration(0.03, 0.03, 0.03, kAmax), 1e-3);        // dv = 0: the 1 ms floor
  HoistReference ref = make_reference();
  ASSERT_EQ(ref.set_goal(1.4, 0.0), HoistReferenceResult::kOk);
  const HoistSample before = ref.sample(3.0);  // accelerating
  ASSERT_GT(before.acc, 0.01);
  ASSERT_EQ(ref.set_velocity(-0.05, 3.0), HoistReferenceResult::kOk);
  expect_same_state(before, ref.sample(3.0));
  const double T = hoist_jog_duration(before.rate, before.acc, -0.05, kAmax);
  const Sweep s = sweep(ref, 3.0, 3.0 + T + 0.2, 1.0);
  EXPECT_LE(s.peak_acc, kAmax * (1 + 1e-9));
  EXPECT_GT(s.peak_acc, kAmax * (1 - 1e-6));  // the shortest change: the limit is reached
  EXPECT_NEAR(s.last.rate, -0.05, 1e-12);
}

TEST(HoistReference, RefusesWhatItCannotDoAndKeepsThePlan) {
  HoistReference ref = make_reference();
  ASSERT_EQ(ref.set_goal(1.0, 0.0), HoistReferenceResult::kOk);
  const double end = ref.move_end();
  EXPECT_EQ(ref.set_goal(1.7, 1.0), HoistReferenceResult::kOutOfRange);  // beyond max_rope_length
  EXPECT_EQ(ref.set_goal(0.2, 1.0), HoistReferenceResult::kOutOfRange);  // below min_rope_length
  EXPECT_EQ(ref.set_goal(kNaN, 1.0), HoistReferenceResult::kNonFinite);
  EXPECT_EQ(ref.set_goal(1.2, 1.0, -1.0), HoistReferenceResult::kBadDuration);
  EXPECT_EQ(ref.set_velocity(200.0, 1.0), HoistReferenceResult::kOutOfRange);
  EXPECT_EQ(ref.reset(2.0, 1.0), HoistReferenceResult::kOutOfRange);
  EXPECT_EQ(ref.move_end(), end);
  EXPECT_DOUBLE_EQ(ref.sample(30.0).length, 1.0);
  HoistReference unlimited(rope_range());
  EXPECT_EQ(unlimited.set_goal(1.0, 0.0), HoistReferenceResult::kNoLimits);
  EXPECT_EQ(unlimited.set_velocity(0.1, 0.0), HoistReferenceResult::kNoLimits);
  EXPECT_EQ(unlimited.set_goal(1.0, 0.0, 4.0), HoistReferenceResult::kOk);
  EXPECT_STREQ(to_string(HoistReferenceResult::kLeavesRange),
               "refused: from the current motion the plan would pass a rope-length limit");
  EXPECT_STREQ(to_string(HoistReferenceResult::kOutOfRange),
               "refused: rope length outside [min_rope_length, max_rope_length] or hoist speed beyond 100 m/s");
}

// A command late in a jog toward max_rope_length, given to the reference and to a twin whose
// rope range is wide: refused as leaving the range exactly when the twin's plan passes 1.6 m,
// and otherwise the same motion as the twin's.
TEST(HoistReference, PlansThatWouldPassARopeLimitAreRefusedAndTheJogGoesOn) {
  HoistParams wide;
  wide.min_rope_length = 0.05;
  wide.max_rope_length = 100.0;
  HoistLimits limits;
  limits.max_hoist_velocity = kVmax;
  limits.max_hoist_acceleration = kAmax;
  int refused = 0, accepted = 0;
  for (int kind = 0; kind < 4; ++kind) {
    for (double tc = 10.0; tc < 12.45; tc += 0.1) {
      HoistReference ref = make_reference(), twin(wide, limits);
      twin.reset(0.6, 0.0);
      ref.set_velocity(kVmax, 0.0);
      twin.set_velocity(kVmax, 0.0);
      auto command = [&](HoistReference& r) {
        return kind == 0 ? r.set_goal(1.0, tc) : kind == 1 ? r.set_goal(1.6, tc)
                         : kind == 2 ? r.set_velocity(-kVmax, tc) : r.set_velocity(0.0, tc);
      };
      const HoistReferenceResult result = command(ref);
      ASSERT_NE(command(twin), HoistReferenceResult::kLeavesRange);
      double twin_max = 0.0, gap = 0.0;
      for (double t = tc; t < tc + 12.0; t += kDt) {
        const double a = ref.sample(t).length, b = twin.sample(t).length;
        twin_max = std::max(twin_max, b);
        gap = std::max(gap, std::abs(a - b));
        EXPECT_LE(a, 1.6 + 1e-12);
      }
      if (result == HoistReferenceResult::kLeavesRange) {
        ++refused;
        EXPECT_GT(twin_max, 1.6 - 1e-6) << "kind " << kind << ", t " << tc;
        EXPECT_NEAR(ref.sample(tc + 30.0).length, 1.6, 1e-12);  // the jog braked at the limit
      } else {
        ++accepted;
        EXPECT_LE(twin_max, 1.6 + 1e-9) << "kind " << kind << ", t " << tc;
        EXPECT_LE(gap, 1e-12) << "kind " << kind << ", t " << tc;
      }
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(accepted, 0);
}

TEST(HoistReference, BadConfigurationThrowsNamingTheField) {
  HoistLimits limits;
  limits.max_hoist_acceleration = -1.0;
  try {
    HoistReference ref(rope_range(), limits);
    FAIL() << "accepted a negative max_hoist_acceleration";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.status().field, "max_hoist_acceleration");
  }
  HoistParams h = rope_range();
  h.min_rope_length = 2.0;
  EXPECT_THROW(HoistReference(h, HoistLimits{}), ConfigError);
}

TEST(HoistReference, CommandsAndSamplesDoNotAllocate) {
  HoistReference ref = make_reference();
  test_support::AllocationCounter count;
  ref.set_goal(1.4, 0.0);
  ref.sample(3.0);
  ref.set_velocity(-0.05, 3.0);
  ref.sample(4.0);
  ref.set_goal(0.9, 4.0);
  for (double t = 4.0; t < 30.0; t += 0.5) ref.sample(t);
  EXPECT_EQ(count.count(), 0u);
}

}  // namespace
}  // namespace antisway
