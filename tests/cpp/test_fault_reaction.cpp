// The fault reaction at plant level with a real fault: the swing sensor of the first rope drops
// out for longer than the estimator may coast, mid-move, so the estimate is a fault, the
// controller holds and latches, and the reaction follows. `controlled_stop` ramps the reference
// to rest within its limits and the re-armed controller damps the swing once the sensor is back;
// `hold_then_zero` (the paper's) holds the last force, then zero force for the rest of the run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "antisway/control/controlled_stop.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/sim/simulation.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {
using namespace antisway::test;

// The lab crane moving 3 m along x at 0.5 m/s, 0.5 m/s^2, 2 m/s^3; the swing channel th1 drops
// out in bursts of 0.4 s (beyond the estimator's 0.1 s coast) a few times a minute; Kalman.
SimulationConfig failing_sensor_run(FaultReaction reaction, std::int64_t seed) {
  SimulationConfig cfg;
  cfg.disturbance = Disturbance::none();
  cfg.duration = 30.0;
  ReferenceLimits& l = cfg.reference.limits;
  l.max_velocity = Vec2::Constant(0.5);
  l.max_acceleration = Vec2::Constant(0.5);
  l.max_jerk = Vec2::Constant(2.0);
  Move mv;
  mv.goal = Vec2(3.0, 0.0);
  cfg.reference.moves = {mv};
  cfg.sensors.dropout_fraction[kTh1] = 0.01;
  cfg.sensors.dropout_length = 200;
  cfg.sensors.seed = seed;
  cfg.estimator.kind = EstimatorKind::kKalman;
  cfg.estimator.nominal = cfg.plant;
  cfg.operator_input.reaction = reaction;
  return cfg;
}

// With seed 11 th1 drops out from 5.2 s to 5.6 s (the estimate a fault from 5.3 s), while the
// trolley moves at 0.5 m/s; the only burst of the run.
constexpr std::int64_t kSeed = 11;

std::size_t row(double t) { return static_cast<std::size_t>(std::llround(t / kPeriod)); }

// The largest |angle| of the four swing coordinates over [from, to) [rad].
double largest_swing(const SimulationLog& log, double from, double to) {
  double m = 0.0;
  for (std::size_t k = row(from); k < row(to); ++k)
    for (int i = 2; i < 6; ++i) m = std::max(m, std::abs(log.q[6 * k + i]));
  return m;
}

struct FaultRun {
  SimulationConfig cfg;
  SimulationLog log;
  SimulationSummary sum;
  explicit FaultRun(FaultReaction r) : cfg(failing_sensor_run(r, kSeed)), log(cfg.num_samples(kPeriod)) {
    TdeLqr ctl;
    sum = simulate(cfg, ctl, log.view());
  }
  double x(double t) const { return log.q[6 * row(t)]; }
  double x_ref(double t) const { return log.q_ref[2 * row(t)]; }
  double v_ref(double t) const { return log.qd_ref[2 * row(t)]; }
};

TEST(FaultReaction, ControlledStopBringsTheCraneToRestWithinTheLimitsAndDampsTheSwing) {
  const FaultRun r(FaultReaction::kControlledStop);
  const SimulationSummary& s = r.sum;
  ASSERT_EQ(s.stop_kind, StopKind::kFault) << s.reason;
  const double t0 = s.stop_at, end = r.cfg.duration - kPeriod;
  const double v0 = r.v_ref(t0), stop = braking_distance(v0, 0.5, 2.0);
  const double allowance = (r.cfg.plant.l1 + r.cfg.plant.l2) * 0.5 / r.cfg.plant.g;  // the payload's offset at 0.5 m/s^2
  double x_max = 0.0;
  for (std::size_t k = row(t0); k < row(end); ++k) x_max = std::max(x_max, r.log.q[6 * k]);
  std::printf("[ fault ] controlled stop at %.3f s from %.3f m/s: reference rest %.4f m after %.4f m (braking %.4f m), "
              "trolley max %.4f m, end %.4f m; swing at the fault +2 s %.4f rad, last 5 s %.2e rad; %lld re-arms\n",
              t0, v0, r.x_ref(end), r.x_ref(end) - r.x_ref(t0), stop, x_max, r.x(end),
              largest_swing(r.log, t0, t0 + 2.0), largest_swing(r.log, end - 5.0, end),
              static_cast<long long>(s.controller_rearms));
  EXPECT_GT(v0, 0.4);   // mid-move
  EXPECT_EQ(r.v_ref(end), 0.0);  // the reference at rest
  // Within 1.1x the braking distance at the limits (the operator issue's stop target; the
  // reference was still accelerating a little when it stopped).
  EXPECT_LE(r.x_ref(end) - r.x_ref(t0), 1.1 * stop);
  EXPECT_LT(r.x_ref(end), 3.0 - 0.5);  // short of the goal
  // The trolley beyond the reference's rest by at most the payload's offset at the braking
  // deceleration plus the run it made blind (at v0 while the estimate was a fault).
  const double blind = static_cast<double>(s.estimator_faults) * kPeriod;
  EXPECT_LE(x_max - r.x_ref(end), allowance + v0 * blind);
  EXPECT_NEAR(r.x(end), r.x_ref(end), 1e-3);         // at rest where the reference is
  EXPECT_LT(std::abs(r.log.qd[6 * row(end)]), 1e-3);
  EXPECT_GE(s.controller_rearms, 1);
  EXPECT_LT(largest_swing(r.log, end - 5.0, end), 1e-3);  // the swing damped
}

TEST(FaultReaction, HoldThenZeroLatchesZeroForceAndLeavesTheCraneCoasting) {
  const FaultRun r(FaultReaction::kHoldThenZero);
  const SimulationSummary& s = r.sum;
  ASSERT_EQ(s.stop_kind, StopKind::kNone) << s.reason;
  ASSERT_GT(s.fault_latched_samples, 0);
  const double end = r.cfg.duration - kPeriod;
  double largest_force = 0.0;
  for (std::size_t k = row(s.fault_latched_at); k < row(end); ++k)
    largest_force = std::max({largest_force, std::abs(r.log.force[2 * k]), std::abs(r.log.force[2 * k + 1])});
  std::printf("[ fault ] hold then zero: latched at %.3f s, %lld latched samples, force after it %.3g N, trolley at "
              "the end %.4f m moving %.4f m/s, swing last 5 s %.4f rad\n",
              s.fault_latched_at, static_cast<long long>(s.fault_latched_samples), largest_force, r.x(end),
              r.log.qd[6 * row(end)], largest_swing(r.log, end - 5.0, end));
  EXPECT_GT(s.holding_samples, 0);  // the last force held first
  EXPECT_EQ(largest_force, 0.0);    // then zero force from the latch to the end
  EXPECT_EQ(s.controller_rearms, 0);
  EXPECT_EQ(r.x_ref(end), 3.0);   // the reference went on to the goal
  const double t0 = s.fault_latched_at;
  // Not positioned: the trolley coasted on past where a controlled stop from its speed ends,
  // short of the goal, and the load still swings 20 s later.
  EXPECT_GT(r.x(end) - r.x(t0), 1.1 * braking_distance(r.log.qd[6 * row(t0)], 0.5, 2.0));
  EXPECT_LT(r.x(end), 3.0 - 0.5);
  EXPECT_GT(largest_swing(r.log, end - 5.0, end), 1e-3);
}

}  // namespace
}  // namespace antisway
