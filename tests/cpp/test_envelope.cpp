// The envelope and its planner: travel limits, no-go zones, lifts over them, soft approach
// (control/envelope.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "antisway/control/controlled_stop.hpp"
#include "antisway/control/envelope.hpp"

namespace antisway {
namespace {

constexpr double kRigging = 1.0;  // l2 of overhead_10t
constexpr double kT = 0.002;

ReferenceLimits trolley_limits() {  // overhead_10t's
  ReferenceLimits l;
  l.max_velocity = Vec2::Constant(1.0);
  l.max_acceleration = Vec2::Constant(0.3);
  l.max_jerk = Vec2::Constant(0.5);
  return l;
}

HoistLimits hoist_limits() {
  HoistLimits h;
  h.max_hoist_velocity = 0.5;
  h.max_hoist_acceleration = 0.3;
  return h;
}

EnvelopeZone zone(double a, double b, double c, double d, double top) {
  EnvelopeZone z;
  z.x = Vec2(a, b);
  z.y = Vec2(c, d);
  z.z_top = top;
  return z;
}

// The issue's zone: over x 4-6 m and all of y, its top 3 m below the rail; the hoist reaches 1 m.
EnvelopeConfig issue_envelope(double z_top = -3.0) {
  EnvelopeConfig e;
  e.x = Vec2(-5.0, 20.0);
  e.y = Vec2(-5.0, 5.0);
  e.rope_length = Vec2(1.0, 10.0);
  e.zones = {zone(4.0, 6.0, -kMaxAbsPosition, kMaxAbsPosition, z_top)};
  return e;
}

std::string message_of(const EnvelopeConfig& e) {
  try {
    EnvelopePlanner p(e, kRigging, trolley_limits(), hoist_limits(), kT);
  } catch (const ConfigError& err) {
    return err.what();
  }
  return "";
}

TEST(EnvelopeConfig, BadValuesAreRefusedNamingTheField) {
  EnvelopeConfig e = issue_envelope();
  e.x = Vec2(5.0, 1.0);
  EXPECT_NE(message_of(e).find("EnvelopeConfig.x must be [min, max] with min < max"), std::string::npos) << message_of(e);
  e = issue_envelope();
  e.zones.push_back(zone(6.0, 4.0, 0.0, 1.0, -1.0));
  EXPECT_NE(message_of(e).find("EnvelopeConfig.zones[1].x"), std::string::npos) << message_of(e);
  e = issue_envelope();
  e.zones[0].z_top = std::nan("");
  EXPECT_NE(message_of(e).find("EnvelopeConfig.zones[0].z_top must be"), std::string::npos) << message_of(e);
  e = issue_envelope();
  e.margin = -0.1;
  EXPECT_NE(message_of(e).find("EnvelopeConfig.margin"), std::string::npos) << message_of(e);
  ReferenceLimits unlimited = trolley_limits();
  unlimited.max_jerk[1] = std::numeric_limits<double>::infinity();
  try {
    EnvelopePlanner p(issue_envelope(), kRigging, unlimited, hoist_limits(), kT);
    FAIL();
  } catch (const ConfigError& err) {
    EXPECT_NE(std::string(err.what()).find("max_jerk[1]"), std::string::npos) << err.what();
  }
}

TEST(PayloadInZone, DepthDiscAndClearance) {
  const EnvelopeZone z = zone(4.0, 6.0, -1.0, 1.0, -3.0);
  // Rope 6 m: the payload 7 m down, its disc of 7 sin(0.05) = 0.35 m.
  EXPECT_TRUE(payload_in_zone(z, Vec2(5.0, 0.0), 6.0, kRigging, 0.05, 0.0));
  EXPECT_TRUE(payload_in_zone(z, Vec2(3.7, 0.0), 6.0, kRigging, 0.05, 0.0));
  EXPECT_FALSE(payload_in_zone(z, Vec2(3.6, 0.0), 6.0, kRigging, 0.05, 0.0));
  EXPECT_TRUE(payload_in_zone(z, Vec2(3.6, 0.0), 6.0, kRigging, 0.05, 0.1));
  EXPECT_FALSE(payload_in_zone(z, Vec2(5.0, 0.0), 1.9, kRigging, 0.05, 0.0));  // 2.9 m down: above its top
  EXPECT_TRUE(payload_in_zone(z, Vec2(5.0, 0.0), 1.9, kRigging, 0.05, 0.2));
}

struct Trace {
  int intrusions = 0, outside = 0;
  double min_rope_over_zone = 1e9;
  ReferenceSample last;
  HoistSample hoist;
  std::vector<EnvelopePhase> phases;
};

Trace run(EnvelopePlanner& p, double from, double to) {
  Trace r;
  const EnvelopeConfig& e = p.envelope();
  for (long long k = std::llround(from / kT); k <= std::llround(to / kT); ++k) {
    const EnvelopeSample s = p.sample(k * kT);
    for (const EnvelopeZone& z : e.zones)
      if (payload_in_zone(z, s.trolley.pos, s.hoist.length, kRigging, e.swing_allowance, 0.0)) ++r.intrusions;
    if (s.trolley.pos[0] < e.x[0] || s.trolley.pos[0] > e.x[1] || s.trolley.pos[1] < e.y[0] || s.trolley.pos[1] > e.y[1])
      ++r.outside;
    if (s.trolley.pos[0] > 3.0 && s.trolley.pos[0] < 7.0) r.min_rope_over_zone = std::min(r.min_rope_over_zone, s.hoist.length);
    if (r.phases.empty() || r.phases.back() != s.phase) r.phases.push_back(s.phase);
    r.last = s.trolley;
    r.hoist = s.hoist;
  }
  return r;
}

// The issue's crossing: 10 m x 0 m, the zone over x 4-6 m, the rope at 6 m: lift, travel, lower.
TEST(EnvelopePlanner, LiftsOverTheIssuesZone) {
  EnvelopePlanner p(issue_envelope(), kRigging, trolley_limits(), hoist_limits(), kT);
  ASSERT_EQ(p.reset(Vec2::Zero(), 6.0, 0.0), EnvelopeResult::kOk);
  const EnvelopePlan plan = p.move_to(Vec2(10.0, 0.0), std::nan(""), 0.0);
  ASSERT_EQ(plan.result, EnvelopeResult::kOk);
  EXPECT_EQ(plan.zone, 0);
  EXPECT_NEAR(plan.rope_length, 3.0 - 0.3 - kRigging, 1e-12);  // the margin above its top
  const Trace r = run(p, 0.0, 80.0);
  EXPECT_EQ(r.intrusions, 0);
  EXPECT_EQ(r.outside, 0);
  EXPECT_NEAR(r.last.pos[0], 10.0, 1e-9);
  EXPECT_NEAR(r.last.pos[1], 0.0, 1e-9);
  EXPECT_NEAR(r.hoist.length, 6.0, 1e-9);
  EXPECT_NEAR(r.min_rope_over_zone, plan.rope_length, 1e-9);
  const std::vector<EnvelopePhase> expected{EnvelopePhase::kLift, EnvelopePhase::kTravel, EnvelopePhase::kLower,
                                            EnvelopePhase::kIdle};
  EXPECT_EQ(r.phases, expected);
  EXPECT_EQ(p.guard_stops(), 0);
}

// The same move planned by the generator alone crosses the zone: the check above can fail.
TEST(EnvelopePlanner, WithoutThePlannerTheMoveEntersTheZone) {
  OnlineReference ref(trolley_limits());
  ref.reset(Vec2::Zero(), 0.0);
  ref.set_goal(Vec2(10.0, 0.0), 0.0);
  const EnvelopeZone z = issue_envelope().zones[0];
  int intrusions = 0;
  for (int k = 0; k < 30000; ++k)
    intrusions += payload_in_zone(z, ref.sample(k * kT).pos, 6.0, kRigging, 0.05, 0.0) ? 1 : 0;
  EXPECT_GT(intrusions, 1000);
}

TEST(EnvelopePlanner, RefusesWithAReasonBeforeItStarts) {
  EnvelopePlanner high(issue_envelope(-1.5), kRigging, trolley_limits(), hoist_limits(), kT);
  ASSERT_EQ(high.reset(Vec2::Zero(), 6.0, 0.0), EnvelopeResult::kOk);
  EnvelopePlan plan = high.move_to(Vec2(10.0, 0.0), std::nan(""), 0.0);
  EXPECT_EQ(plan.result, EnvelopeResult::kCannotClear);
  EXPECT_EQ(plan.zone, 0);
  EXPECT_NEAR(plan.rope_length, 1.5 - 0.3 - kRigging, 1e-12);  // below the hoist's 1 m
  EXPECT_EQ(high.phase(), EnvelopePhase::kIdle);

  EnvelopePlanner p(issue_envelope(), kRigging, trolley_limits(), hoist_limits(), kT);
  ASSERT_EQ(p.reset(Vec2::Zero(), 6.0, 0.0), EnvelopeResult::kOk);
  EXPECT_EQ(p.move_to(Vec2(5.0, 0.0), std::nan(""), 0.0).result, EnvelopeResult::kGoalInZone);
  EXPECT_EQ(p.move_to(Vec2(5.0, 0.0), 1.5, 0.0).result, EnvelopeResult::kOk);  // parked above the zone
  EXPECT_EQ(p.phase(), EnvelopePhase::kLift);
  EXPECT_EQ(p.move_to(Vec2(8.0, 0.0), std::nan(""), 0.1).result, EnvelopeResult::kHoistMoving);
  EXPECT_EQ(p.move_to(Vec2(25.0, 0.0), std::nan(""), 0.1).result, EnvelopeResult::kHoistMoving);
  EnvelopePlanner q(issue_envelope(), kRigging, trolley_limits(), hoist_limits(), kT);
  ASSERT_EQ(q.reset(Vec2::Zero(), 6.0, 0.0), EnvelopeResult::kOk);
  EXPECT_EQ(q.move_to(Vec2(25.0, 0.0), std::nan(""), 0.0).result, EnvelopeResult::kOutsideTravel);
  EXPECT_EQ(q.move_to(Vec2(2.0, 0.0), 0.5, 0.0).result, EnvelopeResult::kOutsideRope);
  EXPECT_EQ(q.move_to(Vec2(std::nan(""), 0.0), 2.0, 0.0).result, EnvelopeResult::kNonFinite);
  EXPECT_EQ(q.reset(Vec2(5.0, 0.0), 6.0, 0.0), EnvelopeResult::kGoalInZone);
}

// A jog at full speed toward the travel limit brakes in time and comes to rest just short of it;
// at every sample at speed, a stop at the limits from the reference's speed ends within the limit.
TEST(EnvelopePlanner, SoftApproachToATravelLimit) {
  EnvelopeConfig e = issue_envelope();
  e.zones.clear();
  EnvelopePlanner p(e, kRigging, trolley_limits(), hoist_limits(), kT);
  ASSERT_EQ(p.reset(Vec2(-4.0, 0.0), 6.0, 0.0), EnvelopeResult::kOk);
  ASSERT_EQ(p.jog(Vec2(1.0, 0.0), 0.0), EnvelopeResult::kOk);
  double worst = 1e9;
  EnvelopeSample s;
  for (int k = 0; k < 40000; ++k) {
    s = p.sample(k * kT);
    if (s.phase == EnvelopePhase::kJog && s.trolley.acc[0] == 0.0)  // at speed, before the guard's stop
      worst = std::min(worst, e.x[1] - s.trolley.pos[0] - braking_distance(s.trolley.vel[0], 0.3, 0.5));
  }
  EXPECT_LT(worst, 0.05);   // it ran at speed until close to the braking point
  EXPECT_GE(worst, 0.0);    // and never beyond it
  EXPECT_LE(s.trolley.pos[0], e.x[1]);
  EXPECT_GT(s.trolley.pos[0], e.x[1] - 0.05);
  EXPECT_EQ(s.trolley.vel[0], 0.0);
  EXPECT_EQ(p.guard_stops(), 1);
}

// A jog toward the zone with the payload hanging below its top stops short of the zone and its
// margin; with the payload lifted above the top the same jog passes over.
TEST(EnvelopePlanner, AJogTowardAZoneStopsShortOfIt) {
  for (double rope : {6.0, 1.5}) {
    EnvelopePlanner p(issue_envelope(), kRigging, trolley_limits(), hoist_limits(), kT);
    ASSERT_EQ(p.reset(Vec2::Zero(), rope, 0.0), EnvelopeResult::kOk);
    ASSERT_EQ(p.jog(Vec2(1.0, 0.3), 0.0), EnvelopeResult::kOk);
    const Trace r = run(p, 0.0, 16.0);
    EXPECT_EQ(r.intrusions, 0);
    if (rope == 6.0) {
      const double edge = 4.0 - (rope + kRigging) * std::sin(0.05) - 0.3;
      EXPECT_LE(r.last.pos[0], edge + 1e-9);
      EXPECT_GT(r.last.pos[0], edge - 0.05);
      EXPECT_EQ(p.guard_stops(), 1);
    } else {
      EXPECT_GT(r.last.pos[0], 8.0);
      EXPECT_EQ(p.guard_stops(), 0);
    }
  }
}

// Random moves and jogs in an envelope with two zones (seeded: the same every run): the
// reference never brings the payload into a zone nor the trolley past a travel limit. Without
// the guard (measured by disabling it) the same commands gave 259 samples in a zone and 195,264
// beyond a limit.
TEST(EnvelopePlanner, RandomMovesAndJogsWithTwoZones) {
  EnvelopeConfig e;
  e.x = Vec2(0.0, 30.0);
  e.y = Vec2(0.0, 15.0);
  e.rope_length = Vec2(1.0, 10.0);
  e.zones = {zone(8.0, 14.0, 0.0, 8.0, -4.0), zone(18.0, 24.0, 7.0, 15.0, -2.5)};
  EnvelopePlanner p(e, kRigging, trolley_limits(), hoist_limits(), kT);
  ASSERT_EQ(p.reset(Vec2(2.0, 2.0), 6.0, 0.0), EnvelopeResult::kOk);
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> ux(0.0, 30.0), uy(0.0, 15.0), urope(1.0, 8.0), uv(-1.0, 1.0), uwait(1.0, 8.0);
  int moves = 0, jogs = 0, refused = 0, intrusions = 0, outside = 0;
  double t = 0.0;  // the time of the next sample: each command is given at it, then sampled on
  for (int command = 0; command < 100; ++command) {
    if (command % 2 == 0) {
      const EnvelopePlan plan = p.move_to(Vec2(ux(rng), uy(rng)), command % 4 == 0 ? std::nan("") : urope(rng), t);
      (plan.result == EnvelopeResult::kOk ? moves : refused) += 1;
    } else {
      (p.jog(Vec2(uv(rng), uv(rng)), t) == EnvelopeResult::kOk ? jogs : refused) += 1;
    }
    const double until = t + std::round(uwait(rng) / kT) * kT;
    const Trace r = run(p, t, until);
    intrusions += r.intrusions;
    outside += r.outside;
    t = until + kT;
  }
  EXPECT_EQ(intrusions, 0);
  EXPECT_EQ(outside, 0);
  EXPECT_GE(moves, 25);
  EXPECT_GE(jogs, 25);
  EXPECT_GT(p.guard_stops(), 0);
  RecordProperty("refused", refused);
}

}  // namespace
}  // namespace antisway
