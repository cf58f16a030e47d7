// Issue 13 (hardening): the limits checked before a run, a time stamp far ahead bridged like any
// other bad sample, the physical ranges, the plant's chart and step, the interrupt poll.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "antisway/antisway.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {

using test::kPeriod;
using test::paper_move;
using test::paper_ref;

SimulationConfig one_move(double duration) {
  SimulationConfig c;
  c.duration = duration;
  c.moves = {paper_move()};
  return c;
}

std::string rule_of_check(const SimulationConfig& c) {
  AsmcTde ctrl;
  LogView probe;
  probe.capacity = kMaxSamples;
  return check_simulation(c, ctrl, probe).message;
}

TEST(Hardening, TotalRk4StepsAreCappedWithTheEstimate) {
  SimulationConfig c = one_move(1000.0);  // 5e5 samples x 10000 substeps = 5e9 steps
  c.substeps = 10000;
  const std::string m = rule_of_check(c);
  EXPECT_NE(m.find("SimulationConfig.duration"), std::string::npos) << m;
  EXPECT_NE(m.find("RK4 steps"), std::string::npos) << m;
  EXPECT_NE(m.find("5e+09"), std::string::npos) << m;
  c.substeps = 4;
  EXPECT_EQ(rule_of_check(c), "");
}

TEST(Hardening, LogMemoryBudgetIsCheckedWithTheEstimate) {
  // kMaxLogBytes / kLogBytesPerSample samples fit; 7000 s at T = 2 ms (3.5e6 samples) does not.
  const std::string m = rule_of_check(one_move(7000.0));
  EXPECT_NE(m.find("SimulationConfig.duration"), std::string::npos) << m;
  EXPECT_NE(m.find("MiB"), std::string::npos) << m;
  EXPECT_EQ(rule_of_check(one_move(6000.0)), "");
  EXPECT_EQ(kLogBytesPerSample, 314);
}

TEST(Hardening, PlantStepIsCapped) {
  SlidingModeConfig cfg;
  cfg.T = 0.5;  // T / substeps = 0.125 s
  AsmcTde ctrl(cfg);
  SimulationConfig c = one_move(50.0);
  LogView probe;
  probe.capacity = kMaxSamples;
  const ConfigStatus s = check_simulation(c, ctrl, probe);
  EXPECT_EQ(s.field, "substeps") << s.message;
  c.substeps = 50;  // 0.01 s
  EXPECT_TRUE(check_simulation(c, ctrl, probe).ok());
}

TEST(Hardening, GoalsAndInitialStateHavePhysicalRanges) {
  SimulationConfig c = one_move(50.0);
  c.moves[0].goal = Vec2(1e300, 1e300);
  EXPECT_EQ(c.validate().field, "moves[0].goal[0]");
  c = one_move(50.0);
  c.initial.q[kX] = 1e308;
  EXPECT_EQ(c.validate().field, "initial.q[x]");
  c = one_move(50.0);
  c.initial.qd[kTh1] = 1e10;
  EXPECT_EQ(c.validate().field, "initial.qd[th1]");
  c = one_move(50.0);
  c.plant.l1 = 1e308;
  EXPECT_EQ(c.validate().field, "l1");
}

TEST(Hardening, PlantRefusesTheSingularChartAndLongSteps) {
  State s;
  s.q[kTh1] = 1.5707963267948966;
  EXPECT_THROW(Plant(CraneParams{}, s), ConfigError);
  Plant p(CraneParams{}, State{});
  EXPECT_EQ(p.step(Vec2::Zero(), Vec6::Zero(), 10.0), DynamicsStatus::kInvalidStep);
  EXPECT_EQ(p.time(), 0.0);
  EXPECT_EQ(p.step(Vec2::Zero(), Vec6::Zero(), kMaxPlantStep), DynamicsStatus::kOk);
}

// One sample with a time far ahead is rejected as kTimeJump and bridged: the next correct
// sample is accepted (before, the far time was accepted and every correct one after it refused).
TEST(Hardening, OneTimeStampFarAheadIsBridged) {
  for (double bad : {1e308, 10.0}) {
    AsmcTde ctrl;
    ControlOutput out;
    Measurement m;
    double t = 0.0;
    for (int k = 0; k < 50; ++k, t += kPeriod) ctrl.update(m, paper_ref(t), t, out);
    ASSERT_EQ(out.status, ControlStatus::kOk);
    const Vec2 held = out.force;
    ctrl.update(m, paper_ref(t), t + bad, out);
    EXPECT_EQ(out.fault, MeasurementFault::kTimeJump) << bad;
    EXPECT_EQ(out.status, ControlStatus::kHoldingForce);
    EXPECT_EQ(out.force, held);
    t += kPeriod;
    for (int k = 0; k < 20; ++k, t += kPeriod) {
      ctrl.update(m, paper_ref(t), t, out);
      EXPECT_EQ(out.status, ControlStatus::kOk) << "sample " << k << " after the bad one";
    }
  }
}

// The largest step is max_time_step periods with 1e-9 relative slack for the host's rounding:
// exactly 10 T, and 10 T (1 + 0.5e-9), are steps; 10 T (1 + 1.2e-9) is a jump.
TEST(Hardening, TimeStepLimitHasItsStatedSlack) {
  // 1e-9 exactly: the same product the guard forms, (0 + 10) T (1 + 1e-9), so a step exactly at
  // the limit (not beyond it) is accepted.
  for (const double stretch : {0.0, 0.5e-9, 1e-9, 1.2e-9}) {
    AsmcTde ctrl;
    ControlOutput out;
    Measurement m;
    ctrl.update(m, paper_ref(0.0), 0.0, out);
    ASSERT_EQ(out.status, ControlStatus::kOk);
    const double t = 10.0 * kPeriod * (1.0 + stretch);
    ctrl.update(m, paper_ref(t), t, out);
    EXPECT_EQ(out.fault, stretch > 1e-9 ? MeasurementFault::kTimeJump : MeasurementFault::kNone) << stretch;
  }
}

TEST(Hardening, HeldSamplesWidenTheAllowedStep) {
  // After h rejected samples the next good one is h + 1 periods after the last accepted one.
  TdeLqr ctrl;
  ControlOutput out;
  Measurement m, bad;
  bad.q[kX] = std::numeric_limits<double>::quiet_NaN();
  ctrl.update(m, paper_ref(0.0), 0.0, out);
  for (int k = 1; k <= 5; ++k) ctrl.update(bad, paper_ref(k * kPeriod), k * kPeriod, out);
  EXPECT_EQ(out.status, ControlStatus::kHoldingForce);
  ctrl.update(m, paper_ref(6 * kPeriod), 6 * kPeriod, out);
  EXPECT_EQ(out.status, ControlStatus::kOk);
}

TEST(Hardening, FirstSampleAfterResetMayHaveAnyTime) {
  SmcSac ctrl;
  ControlOutput out;
  ctrl.update(Measurement{}, paper_ref(0.0), 1e6, out);
  EXPECT_EQ(out.status, ControlStatus::kOk);
  EXPECT_FALSE(ctrl.pristine());
  ctrl.reset();
  EXPECT_TRUE(ctrl.pristine());
}

struct CountingPoll {
  int calls = 0;
  int stop_at = 0;
  static bool poll(void* self) {
    auto* p = static_cast<CountingPoll*>(self);
    return ++p->calls >= p->stop_at;
  }
};

TEST(Hardening, InterruptPollStopsTheRunAndKeepsTheLog) {
  SimulationConfig c = one_move(50.0);
  AsmcTde ctrl;
  SimulationLog log(c.num_samples(kPeriod));
  CountingPoll poll;
  poll.stop_at = 3;
  const SimulationSummary s = simulate(c, ctrl, log.view(), InterruptPoll{&CountingPoll::poll, &poll});
  EXPECT_EQ(s.status, SimulationStatus::kInterrupted);
  EXPECT_EQ(poll.calls, 3);
  EXPECT_EQ(s.samples, 3 * kInterruptPollSamples);
  EXPECT_NE(std::string(s.reason).find("interrupted"), std::string::npos);
  poll = CountingPoll{};
  poll.stop_at = 1 << 30;
  EXPECT_EQ(simulate(c, ctrl, log.view(), InterruptPoll{&CountingPoll::poll, &poll}).status,
            SimulationStatus::kCompleted);
  EXPECT_EQ(poll.calls, static_cast<int>((c.num_samples(kPeriod) - 1) / kInterruptPollSamples));
}

TEST(Hardening, TableDisturbanceRowsAreCapped) {
  std::vector<double> times(kMaxTableRows + 1), values(6 * (kMaxTableRows + 1), 0.0);
  for (std::size_t k = 0; k < times.size(); ++k) times[k] = static_cast<double>(k);
  const ConfigStatus s = Disturbance::table(times, values).validate();
  EXPECT_EQ(s.field, "times") << s.message;
  times.pop_back();
  values.resize(6 * times.size());
  EXPECT_TRUE(Disturbance::table(times, values).validate().ok());
}

}  // namespace
}  // namespace antisway
