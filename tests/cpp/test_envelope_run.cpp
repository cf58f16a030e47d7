// The envelope in the simulator (sim/envelope_run.hpp): with SimulationConfig::envelope in use
// the moves go through the envelope planner, so the real payload (the plant's, with its swing)
// lifts over a zone and stays out of it; a move the planner refuses stops the run at
// configuration time naming the move and the zone; the default envelope changes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "alloc_counter.hpp"
#include "antisway/control/sway_filter_controller.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/model/sensors.hpp"
#include "antisway/sim/closed_loop.hpp"
#include "antisway/sim/envelope_run.hpp"
#include "antisway/sim/simulation.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {
using namespace antisway::test;

// The crossing scaled to the lab crane (l1 = 1 m, l2 = 0.2 m): 3 m along x, a zone over
// x 1.2-1.8 m and y -5..5 m with its top 0.8 m below the rail, so the payload (1.2 m down) hangs
// below it; the hoist can shorten the rope to 0.3 m.
SimulationConfig crossing_run(double z_top = -0.8) {
  SimulationConfig cfg;
  cfg.disturbance = Disturbance::none();
  cfg.duration = 32.0;
  Move mv;
  mv.goal = Vec2(3.0, 0.0);
  cfg.reference.moves = {mv};
  ReferenceLimits& l = cfg.reference.limits;
  l.max_velocity = Vec2::Constant(0.5);
  l.max_acceleration = Vec2::Constant(0.5);
  l.max_jerk = Vec2::Constant(2.0);
  l.max_hoist_velocity = 0.2;
  l.max_hoist_acceleration = 0.2;
  cfg.hoist.enabled = true;
  cfg.envelope.x = Vec2(-1.0, 4.0);
  cfg.envelope.y = Vec2(-2.0, 2.0);
  cfg.envelope.rope_length = Vec2(0.3, 1.9);
  cfg.envelope.margin = 0.1;
  EnvelopeZone z;
  z.x = Vec2(1.2, 1.8);
  z.y = Vec2(-5.0, 5.0);
  z.z_top = z_top;
  cfg.envelope.zones = {z};
  return cfg;
}

struct PayloadTrace {
  std::int64_t in_zone = 0;     // samples with the payload inside the zone (no margin)
  double clearance = 1e9;       // smallest height of the payload above the zone's top over its footprint [m]
  double final_error = 0.0;     // horizontal distance of the trolley from the goal at the end [m]
};

// The payload from the logged coordinates and rope length (docs/model.md, "Kinematics").
PayloadTrace trace_payload(const SimulationLog& log, std::int64_t n, const SimulationConfig& cfg) {
  const EnvelopeZone& z = cfg.envelope.zones[0];
  const double l2 = cfg.plant.l2;
  PayloadTrace tr;
  for (std::int64_t k = 0; k < n; ++k) {
    const double* q = &log.q[static_cast<std::size_t>(k * 6)];
    const double l1 = log.rope_length[static_cast<std::size_t>(k)];
    const double px = q[0] + l1 * std::sin(q[2]) * std::cos(q[3]) + l2 * std::sin(q[4]) * std::cos(q[5]);
    const double py = q[1] + l1 * std::sin(q[3]) + l2 * std::sin(q[5]);
    const double pz = -l1 * std::cos(q[2]) * std::cos(q[3]) - l2 * std::cos(q[4]) * std::cos(q[5]);
    if (px < z.x[0] || px > z.x[1] || py < z.y[0] || py > z.y[1]) continue;
    tr.clearance = std::min(tr.clearance, pz - z.z_top);
    if (pz < z.z_top) ++tr.in_zone;
  }
  const double* q = &log.q[static_cast<std::size_t>((n - 1) * 6)];
  tr.final_error = std::hypot(q[0] - cfg.reference.moves[0].goal[0], q[1] - cfg.reference.moves[0].goal[1]);
  return tr;
}

TEST(EnvelopeRun, TheDefaultEnvelopeIsNotInUse) {
  EXPECT_FALSE(envelope_in_use(EnvelopeConfig{}));
  EXPECT_TRUE(envelope_in_use(crossing_run().envelope));
  EnvelopeConfig e;
  e.x = Vec2(-10.0, 10.0);
  EXPECT_TRUE(envelope_in_use(e));
}

TEST(EnvelopeRun, ThePayloadLiftsOverTheZoneAndReachesTheGoal) {
  const SimulationConfig cfg = crossing_run();
  SimulationLog log(cfg.num_samples(kPeriod));
  TdeLqr ctl;
  const SimulationSummary sum = simulate(cfg, ctl, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
  EXPECT_EQ(sum.moves_applied, 1);
  const PayloadTrace tr = trace_payload(log, sum.samples, cfg);
  std::printf("[ envelope ] crossing: %lld samples in the zone, clearance %.4f m, rope min %.4f m, goal error %.2e m\n",
              static_cast<long long>(tr.in_zone), tr.clearance,
              *std::min_element(log.rope_length.begin(), log.rope_length.begin() + sum.samples), tr.final_error);
  EXPECT_EQ(tr.in_zone, 0);
  EXPECT_GT(tr.clearance, 0.0);
  EXPECT_LT(tr.final_error, 0.01);
  // Lowered back to the start's length after the travel.
  EXPECT_NEAR(log.rope_length_ref[static_cast<std::size_t>(sum.samples - 1)], cfg.plant.l1, 1e-9);
}

TEST(EnvelopeRun, WithoutTheEnvelopeTheSameMoveEntersTheZone) {
  SimulationConfig cfg = crossing_run();
  const SimulationConfig with = cfg;
  cfg.envelope = EnvelopeConfig{};
  SimulationLog log(cfg.num_samples(kPeriod));
  TdeLqr ctl;
  const SimulationSummary sum = simulate(cfg, ctl, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
  EXPECT_GT(trace_payload(log, sum.samples, with).in_zone, 0);
}

TEST(EnvelopeRun, AMoveThatCannotClearAZoneIsRefusedNamingIt) {
  const SimulationConfig cfg = crossing_run(-0.5);  // needs a rope of 0.2 m, the range ends at 0.3 m
  SimulationLog log(cfg.num_samples(kPeriod));
  TdeLqr ctl;
  const ConfigStatus s = check_simulation(cfg, ctl, log.view());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("reference.moves[0]"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("envelope.zones[0]"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("0.2 m"), std::string::npos) << s.message;
  EXPECT_THROW(simulate(cfg, ctl, log.view()), ConfigError);
}

TEST(EnvelopeRun, ALiftWithoutAHoistIsRefused) {
  SimulationConfig cfg = crossing_run();
  cfg.hoist.enabled = false;
  SimulationLog log(cfg.num_samples(kPeriod));
  TdeLqr ctl;
  const ConfigStatus s = check_simulation(cfg, ctl, log.view());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("reference.moves[0]"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("no hoist"), std::string::npos) << s.message;
}

TEST(EnvelopeRun, BadStartsAndMovesNameTheirField) {
  SimulationLog log(crossing_run().num_samples(kPeriod));
  TdeLqr ctl;
  SimulationConfig cfg = crossing_run();
  cfg.reference.moves[0].goal = Vec2(5.0, 0.0);  // beyond envelope.x
  EXPECT_NE(check_simulation(cfg, ctl, log.view()).message.find("travel limits"), std::string::npos);
  cfg = crossing_run();
  cfg.reference.moves[0].goal = Vec2(1.5, 0.0);  // in the zone
  EXPECT_NE(check_simulation(cfg, ctl, log.view()).message.find("envelope.zones[0]"), std::string::npos);
  cfg = crossing_run();
  cfg.reference.moves[0].duration = Vec2(20.0, 20.0);
  EXPECT_NE(check_simulation(cfg, ctl, log.view()).message.find("duration"), std::string::npos);
  cfg = crossing_run();
  cfg.plant.l1 = 1.95;  // within the hoist's range, outside the envelope's
  cfg.hoist.params.max_rope_length = 2.0;
  EXPECT_NE(check_simulation(cfg, ctl, log.view()).message.find("plant.l1"), std::string::npos);
  cfg = crossing_run();
  cfg.envelope.zones[0].x = Vec2(2.0, 1.0);
  EXPECT_NE(check_simulation(cfg, ctl, log.view()).message.find("zones[0].x"), std::string::npos);
  cfg = crossing_run();
  cfg.reference.limits.max_jerk = Vec2::Constant(std::numeric_limits<double>::infinity());
  EXPECT_NE(check_simulation(cfg, ctl, log.view()).message.find("max_jerk"), std::string::npos);
}

// With sensors that are not ideal the planner widens the margin by the payload's uncertainty
// (bias, half the resolution and 3 sigma of the noise of each channel, the angles' times their
// lengths), so the lift goes higher than with the exact state.
TEST(EnvelopeRun, TheSensorsUncertaintyCountsTowardTheMargin) {
  SimulationConfig exact = crossing_run();
  exact.duration = 8.0;  // the lift is over by then
  SimulationConfig sensed = exact;
  sensed.sensors = sensor_preset("industrial");
  sensed.estimator.kind = EstimatorKind::kDifference;
  double lift[2] = {0.0, 0.0};
  int i = 0;
  for (const SimulationConfig* cfg : {&exact, &sensed}) {
    SimulationLog log(cfg->num_samples(kPeriod));
    TdeLqr ctl;
    const SimulationSummary sum = simulate(*cfg, ctl, log.view());
    ASSERT_EQ(sum.samples, cfg->num_samples(kPeriod)) << sum.reason;  // the plan is the config's, whatever the plant does
    lift[i++] = *std::min_element(log.rope_length_ref.begin(), log.rope_length_ref.begin() + sum.samples);
  }
  std::printf("[ envelope ] lifted to %.4f m with the exact state, %.4f m with the industrial sensors\n", lift[0],
              lift[1]);
  EXPECT_NEAR(lift[0], 0.5, 1e-9);  // 0.8 - margin 0.1 - l2 0.2
  EXPECT_LT(lift[1], lift[0] - 1e-3);
}

// The trolley may run past its reference by the payload's quasi-static offset (l1 + l2) a / g
// while the controller damps the swing: the planner keeps that much inside the travel limits
// (here (1.9 + 0.2) 0.5 / 9.8 = 0.107 m, 1.9 m the longest rope of the envelope).
TEST(EnvelopeRun, TheTrolleysStopAllowanceIsKeptInsideTheTravelLimits) {
  SimulationConfig cfg = crossing_run();
  SimulationLog log(cfg.num_samples(kPeriod));
  TdeLqr ctl;
  cfg.reference.moves[0].goal = Vec2(3.95, 0.0);  // 5 cm inside x = 4, within the allowance
  const ConfigStatus s = check_simulation(cfg, ctl, log.view());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("stop allowance (-0.89"), std::string::npos) << s.message;
  cfg.reference.moves[0].goal = Vec2(3.89, 0.0);  // just inside 4 - 0.107
  const SimulationSummary sum = simulate(cfg, ctl, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
  double x_max = -1e9;
  for (std::int64_t k = 0; k < sum.samples; ++k) x_max = std::max(x_max, log.q[static_cast<std::size_t>(k * 6)]);
  std::printf("[ envelope ] goal 3.89 m: the trolley's largest x %.4f m (limit 4)\n", x_max);
  EXPECT_LE(x_max, cfg.envelope.x[1]);
  cfg.envelope.x = Vec2(3.0, 3.2);  // narrower than twice the allowance
  cfg.reference.start = Vec2(3.1, 0.0);
  EXPECT_NE(check_simulation(cfg, ctl, log.view()).message.find("envelope.x must be wider"), std::string::npos);
}

TEST(EnvelopeRun, TheLoopAllocatesNothing) {
  SimulationConfig cfg = crossing_run();
  cfg.duration = 8.0;  // into the lift and the start of the travel
  SimulationLog log(cfg.num_samples(kPeriod));
  TdeLqr ctl;
  throw_if(check_simulation(cfg, ctl, log.view()));
  ClosedLoop loop(cfg, ctl);
  test_support::AllocationCounter count;
  const SimulationSummary sum = loop.run(log.view(), {});
  EXPECT_EQ(count.count(), 0u);
  EXPECT_EQ(sum.samples, cfg.num_samples(kPeriod));
}

// The sway filter on the run's crane and limits, closed loop (the simulator gives it the angles).
SwayFilterControllerConfig filter_for(const SimulationConfig& cfg) {
  SwayFilterControllerConfig c;
  c.filter.mode = SwayFilterMode::kClosedLoop;
  c.filter.max_velocity = cfg.reference.limits.max_velocity;
  c.filter.max_acceleration = cfg.reference.limits.max_acceleration;
  c.filter.max_jerk = cfg.reference.limits.max_jerk;
  c.filter.min_rope_length = cfg.envelope.rope_length[0];
  c.nominal = cfg.plant;
  return c;
}

OperatorCommand jog_at(double at, const Vec2& velocity) {
  OperatorCommand c;
  c.at = at;
  c.velocity = velocity;
  return c;
}

// The largest x and y the trolley reaches between samples from and to.
Vec2 trolley_max(const SimulationLog& log, std::int64_t from, std::int64_t to) {
  Vec2 m = Vec2::Constant(-1e9);
  for (std::int64_t k = from; k < to; ++k)
    m = m.cwiseMax(Vec2(log.q[static_cast<std::size_t>(k * 6)], log.q[static_cast<std::size_t>(k * 6 + 1)]));
  return m;
}

// The sway filter commands its own speed, so the planner guards its output: a jog held toward
// a corner of the travel limits stops short of both (at the nearer, y, as the planner's own
// guard stops its reference), and the jog back is taken at once.
TEST(EnvelopeRun, TheSwayFiltersJogStopsShortOfTheTravelLimits) {
  SimulationConfig cfg = crossing_run();
  cfg.reference.moves.clear();
  cfg.envelope.zones.clear();
  cfg.operator_input.commands = {jog_at(1.0, Vec2(0.5, 0.3)), jog_at(20.0, Vec2(-0.5, 0.0))};
  cfg.duration = 26.0;
  SimulationLog log(cfg.num_samples(kPeriod));
  SwayFilterController ctl(filter_for(cfg));
  const SimulationSummary sum = simulate(cfg, ctl, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
  const Vec2 held = trolley_max(log, 0, static_cast<std::int64_t>(20.0 / kPeriod));
  const double end_x = log.q[static_cast<std::size_t>((sum.samples - 1) * 6)];
  std::printf("[ envelope ] sway filter jog: largest x %.4f m (limit 4), y %.4f m (limit 2), %lld guard stops, "
              "x %.4f m at the end\n", held[0], held[1], static_cast<long long>(ctl.guard_stops()), end_x);
  EXPECT_LE(held[0], cfg.envelope.x[1]);
  EXPECT_LE(held[1], cfg.envelope.y[1]);
  EXPECT_GT(held[1], cfg.envelope.y[1] - 0.2);  // it went most of the way (y, the nearer limit, stops both axes)
  EXPECT_GE(ctl.guard_stops(), 1);
  EXPECT_LT(end_x, held[0] - 1.0);  // the jog away from the limit moved it
}

// A jog toward a zone the payload hangs below the top of: the filter stops the trolley so that
// the payload with its swing keeps out of the zone.
TEST(EnvelopeRun, TheSwayFiltersJogStopsShortOfAZone) {
  SimulationConfig cfg = crossing_run();
  cfg.reference.moves.clear();
  cfg.operator_input.commands = {jog_at(1.0, Vec2(0.5, 0.0))};
  cfg.duration = 16.0;
  SimulationLog log(cfg.num_samples(kPeriod));
  SwayFilterController ctl(filter_for(cfg));
  const SimulationSummary sum = simulate(cfg, ctl, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
  const PayloadTrace tr = trace_payload(log, sum.samples, cfg);
  const Vec2 reached = trolley_max(log, 0, sum.samples);
  std::printf("[ envelope ] sway filter jog toward the zone at x 1.2: largest x %.4f m\n", reached[0]);
  EXPECT_EQ(tr.in_zone, 0);
  EXPECT_LT(reached[0], cfg.envelope.zones[0].x[0]);
  EXPECT_GT(reached[0], 0.5);
}

}  // namespace
}  // namespace antisway
