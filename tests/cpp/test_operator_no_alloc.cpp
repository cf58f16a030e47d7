// The simulator's loop with the operator's commands allocates nothing: jogs with micro-speed,
// inching, the switches manual -> automatic -> manual, an operator stop, a hoist jog, and an
// emergency stop; and inside an envelope the same through its planner and guard, with the sway
// filter's output guarded too. Counted with the malloc hook of the NoAlloc tests
// (alloc_counter.hpp) and, in the EIGEN_RUNTIME_NO_MALLOC build, under Eigen's guard.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "antisway/control/sway_filter_controller.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/model/sensors.hpp"
#include "antisway/sim/closed_loop.hpp"
#include "antisway/sim/simulation.hpp"
#include "eigen_malloc_guard.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {
using namespace antisway::test;

OperatorCommand command_at(double at) {
  OperatorCommand c;
  c.at = at;
  return c;
}

OperatorCommand jog_at(double at, const Vec2& v, double micro_speed = std::nan("")) {
  OperatorCommand c = command_at(at);
  c.velocity = v;
  c.micro_speed = micro_speed;
  return c;
}

// The lab crane hoisting, with jog limits, a move at 0 s and every kind of command after it.
SimulationConfig commanded_run() {
  SimulationConfig cfg;
  cfg.disturbance = Disturbance::none();
  cfg.duration = 14.0;
  ReferenceLimits& l = cfg.reference.limits;
  l.max_velocity = Vec2::Constant(0.5);
  l.max_acceleration = Vec2::Constant(0.5);
  l.max_jerk = Vec2::Constant(2.0);
  l.max_hoist_velocity = 0.2;
  l.max_hoist_acceleration = 0.2;
  cfg.hoist.enabled = true;
  Move mv;
  mv.goal = Vec2(1.5, 0.5);
  cfg.reference.moves = {mv};
  OperatorCommand inch = command_at(4.0);
  inch.inching = Vec2(0.1, -0.05);
  OperatorCommand manual = command_at(6.0);
  manual.mode = OperatorMode::kManual;
  manual.hoist_velocity = 0.1;
  OperatorCommand automatic = command_at(8.0);
  automatic.mode = OperatorMode::kAutomatic;
  OperatorCommand stop = command_at(11.0);
  stop.stop = true;
  OperatorCommand emergency = command_at(13.0);
  emergency.emergency_stop = true;
  cfg.operator_input.commands = {jog_at(1.0, Vec2(0.4, -0.3), 0.5), inch, manual, jog_at(6.5, Vec2(-0.3, 0.2)),
                                 automatic, jog_at(10.0, Vec2(0.2, 0.2)), stop, emergency};
  return cfg;
}

// Inside an envelope (travel limits and a zone), the hoist jog and the emergency stop aside (a
// hoist jog is refused there); the jogs run into the limits so the guards stop them.
SimulationConfig enveloped_run() {
  SimulationConfig cfg = commanded_run();
  cfg.envelope.x = Vec2(-1.0, 2.2);
  cfg.envelope.y = Vec2(-1.0, 1.0);
  cfg.envelope.rope_length = Vec2(0.3, 1.9);
  EnvelopeZone z;
  z.x = Vec2(-0.9, -0.5);
  z.y = Vec2(-5.0, 5.0);
  z.z_top = -0.8;
  cfg.envelope.zones = {z};
  cfg.reference.moves[0].duration = Vec2::Constant(std::nan(""));
  std::vector<OperatorCommand>& c = cfg.operator_input.commands;
  c[2].hoist_velocity = std::nan("");
  c.pop_back();
  c.push_back(jog_at(12.0, Vec2(-0.5, 0.0)));  // toward the zone until the end
  cfg.duration = 18.0;
  return cfg;
}

SwayFilterControllerConfig filter_for(const SimulationConfig& cfg) {
  SwayFilterControllerConfig c;
  c.filter.mode = SwayFilterMode::kClosedLoop;
  c.filter.max_velocity = cfg.reference.limits.max_velocity;
  c.filter.max_acceleration = cfg.reference.limits.max_acceleration;
  c.filter.max_jerk = cfg.reference.limits.max_jerk;
  c.filter.min_rope_length = 0.3;
  c.nominal = cfg.plant;
  return c;
}

// The run's loop, built and checked outside the count; then the allocations of run() alone.
std::uint64_t loop_allocations(const SimulationConfig& cfg, Controller& ctl, SimulationSummary& sum) {
  SimulationLog log(cfg.num_samples(ctl.period()));
  throw_if(check_simulation(cfg, ctl, log.view()));
  ClosedLoop loop(cfg, ctl);
  test_support::AllocationCounter count;
  sum = loop.run(log.view(), {});
  return count.count();
}

TEST(OperatorNoAlloc, CommandsInTheLoopAllocateNothing) {
  SimulationConfig cfg = commanded_run();
  TdeLqr ctl;
  SimulationSummary sum;
  EXPECT_EQ(loop_allocations(cfg, ctl, sum), 0u);
  EXPECT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
  EXPECT_EQ(sum.operator_commands_applied, 8);
  EXPECT_EQ(sum.stop_kind, StopKind::kOperator);
  cfg.sensors = sensor_preset("industrial");
  cfg.estimator.kind = EstimatorKind::kKalman;
  cfg.estimator.nominal = cfg.plant;
  EXPECT_EQ(loop_allocations(cfg, ctl, sum), 0u);
  EXPECT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
}

TEST(OperatorNoAlloc, CommandsInAnEnvelopeAllocateNothing) {
  const SimulationConfig cfg = enveloped_run();
  TdeLqr lqr;
  SwayFilterController filter(filter_for(cfg));
  for (Controller* ctl : {static_cast<Controller*>(&lqr), static_cast<Controller*>(&filter)}) {
    SimulationSummary sum;
    EXPECT_EQ(loop_allocations(cfg, *ctl, sum), 0u) << ctl->name();
    EXPECT_EQ(sum.status, SimulationStatus::kCompleted) << ctl->name() << ": " << sum.reason;
    EXPECT_EQ(sum.operator_commands_applied, 8) << ctl->name();
  }
  EXPECT_GE(filter.guard_stops(), 1);  // the filter's own output was guarded
}

TEST(EigenNoMalloc, OperatorCommandsInTheLoop) {
  if (!kGuardActive) GTEST_SKIP() << "build with -DANTISWAY_EIGEN_NO_MALLOC=ON to run";
  const SimulationConfig plain = commanded_run(), fenced = enveloped_run();
  TdeLqr lqr;
  SwayFilterController filter(filter_for(fenced));
  SimulationLog log(fenced.num_samples(kPeriod));  // the longer run
  for (const SimulationConfig* cfg : {&plain, &fenced}) {
    SimulationLog own(cfg->num_samples(kPeriod));
    ASSERT_TRUE(check_simulation(*cfg, lqr, own.view()).ok());
    ClosedLoop loop(*cfg, lqr);
    ForbidEigenMalloc guard;
    EXPECT_EQ(loop.run(own.view(), {}).status, SimulationStatus::kCompleted);
  }
  ASSERT_TRUE(check_simulation(fenced, filter, log.view()).ok());
  ClosedLoop loop(fenced, filter);
  ForbidEigenMalloc guard;
  EXPECT_EQ(loop.run(log.view(), {}).status, SimulationStatus::kCompleted);
}

}  // namespace
}  // namespace antisway
