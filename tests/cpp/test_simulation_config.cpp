// The checks a run makes before it starts (sim/simulation_config.cpp): moves and their order, the
// sample, RK4 and log budgets, the sensing periods, the ranges of the initial state and the goals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/model/integrator.hpp"
#include "antisway/model/noise.hpp"
#include "antisway/sim/closed_loop.hpp"
#include "antisway/sim/simulation.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "sim_test_support.hpp"
#include "test_support.hpp"


namespace antisway {
namespace {
using namespace antisway::test;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A run may be kMaxSamples - 1 control periods long, not longer: at exactly that duration the
// check passes the duration and stops at the (too small) log; one period more is refused for
// its duration.
TEST(ClosedLoop, DurationOfExactlyTheSampleLimitIsAccepted) {
  AsmcTde asmc;
  SimulationConfig c;
  c.duration = static_cast<double>(kMaxSamples - 1) * kPeriod;
  ASSERT_EQ(c.duration / kPeriod, static_cast<double>(kMaxSamples - 1));  // the division is exact here
  SimulationLog log(10);
  const ConfigStatus at = check_simulation(c, asmc, log.view());
  ASSERT_FALSE(at.ok());
  EXPECT_EQ(at.message.find("control periods"), std::string::npos) << at.message;
  c.duration = static_cast<double>(kMaxSamples) * kPeriod;
  const ConfigStatus above = check_simulation(c, asmc, log.view());
  EXPECT_NE(above.message.find("control periods"), std::string::npos) << above.message;
}

// A run of exactly kMaxPlantSteps RK4 steps is allowed (duration / T x substeps = 1e6 x 1000):
// the check passes it and stops at the (too small) log; one period more is refused for its steps.
TEST(ClosedLoop, ExactlyTheRk4StepLimitIsAccepted) {
  AsmcTde asmc;
  SimulationConfig c;
  c.substeps = 1000;
  c.duration = 1e6 * kPeriod;
  ASSERT_EQ(static_cast<double>(c.num_samples(kPeriod) - 1) * c.substeps, kMaxPlantSteps);
  SimulationLog log(10);
  const ConfigStatus at = check_simulation(c, asmc, log.view());
  EXPECT_NE(at.message.find("LogView.capacity"), std::string::npos) << at.message;
  c.duration = (1e6 + 1) * kPeriod;
  const ConfigStatus above = check_simulation(c, asmc, log.view());
  EXPECT_NE(above.message.find("RK4 steps in total"), std::string::npos) << above.message;
}

// A scenario holds at most kMaxMoves moves: exactly that many validate, one more is refused by
// that rule (each move given a duration, one 10 ms after the other).
TEST(Simulation, AtMostKMaxMovesAreAccepted) {
  SimulationConfig c;
  c.duration = 200.0;
  for (int k = 0; k < kMaxMoves; ++k) c.reference.moves.push_back(Move{0.01 * k, Vec2(0.1, 0.1), Vec2(1.0, 1.0)});
  EXPECT_TRUE(c.validate().ok()) << c.validate().message;
  c.reference.moves.push_back(Move{0.01 * kMaxMoves, Vec2(0.1, 0.1), Vec2(1.0, 1.0)});
  const ConfigStatus st = c.validate();
  EXPECT_EQ(st.field, "reference.moves");
  EXPECT_NE(st.message.find("at most 10000 moves"), std::string::npos) << st.message;
}

// Moves in order of time: a third move before the second is refused as that move's time, and
// the rule names the move it must follow.
TEST(Simulation, AMoveBeforeThePreviousOneNamesBoth) {
  SimulationConfig c;
  c.reference.moves = {Move{0.0, Vec2(1.0, 1.0), Vec2(5.0, 5.0)}, Move{10.0, Vec2(2.0, 2.0), Vec2(5.0, 5.0)},
             Move{9.0, Vec2(3.0, 3.0), Vec2(5.0, 5.0)}};
  const ConfigStatus st = c.validate();
  EXPECT_EQ(st.field, "reference.moves[2].at");
  EXPECT_NE(st.message.find("must be >= reference.moves[1].at (moves in order of time)"), std::string::npos) << st.message;
  c.reference.moves[2].at = 10.0;  // at the same time as the previous one: allowed
  EXPECT_TRUE(c.validate().ok()) << c.validate().message;
}

// check_sensing reports the sensors' period rule and the drive's, each when it alone is broken
// (neither hides the other), before any estimator is designed.
TEST(Simulation, CheckSensingReportsSensorsAndDriveEachAlone) {
  SimulationConfig c;
  c.estimator.kind = EstimatorKind::kDifference;
  EXPECT_TRUE(check_sensing(c, 0.002, false).ok()) << check_sensing(c, 0.002, false).message;
  SimulationConfig bad_sensors = c;
  bad_sensors.sensors.latency[kTh1] = 0.003;  // 1.5 periods
  EXPECT_EQ(check_sensing(bad_sensors, 0.002, false).field, "latency[th1]") << check_sensing(bad_sensors, 0.002, false).message;
  SimulationConfig bad_drive = c;
  bad_drive.actuator.dead_time = 0.003;
  EXPECT_EQ(check_sensing(bad_drive, 0.002, false).field, "dead_time") << check_sensing(bad_drive, 0.002, false).message;
}

// The refusal of a run longer than the log's rows names the limit in periods and in seconds.
TEST(Simulation, TooManySamplesNamesTheLimitInPeriodsAndSeconds) {
  SimulationConfig c;
  c.duration = 20000.0;  // 1e7 periods of 2 ms, one more than the log's 1e7 rows allow
  AsmcTde ctrl;
  EXPECT_EQ(check_simulation(c, ctrl, LogView{}).message,
            "SimulationConfig.duration must be <= 9999999 control periods of 0.002 s (19999.998 s) (got 20000)");
}

// The log's memory budget counts the sensing columns (161 bytes a row more) when the controller
// is given estimates or the drive is not ideal, and only then: 5000 s at 2 ms (2.5e6 rows) fits
// at 314 bytes a row (749 MiB), not at 475 (1132 MiB).
TEST(Simulation, LogBudgetCountsTheSensingColumnsWhenTheyAreLogged) {
  AsmcTde ctrl;
  SimulationConfig plain;
  plain.duration = 5000.0;
  const ConfigStatus fits = check_simulation(plain, ctrl, LogView{}, false);
  EXPECT_EQ(fits.message.find("memory budget"), std::string::npos) << fits.message;
  SimulationConfig estimated = plain, driven = plain;
  estimated.estimator.kind = EstimatorKind::kDifference;
  driven.actuator.lag = Vec2::Constant(0.05);
  for (const SimulationConfig* c : {&estimated, &driven}) {
    const ConfigStatus s = check_simulation(*c, ctrl, LogView{}, false);
    EXPECT_NE(s.message.find("(491 bytes per sample; this run needs 1171 MiB)"), std::string::npos) << s.message;
  }
}

// The initial state's bounds are inclusive where the table says closed, and each is refused
// with its own rule: a trolley 1 km out and a rate of 100 m/s or rad/s are allowed, one step
// beyond is not; an angle is refused from divergence_angle on, and a huge angle is refused for
// that reason (not for the trolley's position range).
TEST(Simulation, InitialStateBoundsAreInclusiveAndNamedByTheirOwnRule) {
  const SimulationConfig ok;
  auto message = [](const SimulationConfig& c) { return c.validate().message; };
  SimulationConfig c = ok;
  c.initial.q[kX] = kMaxAbsPosition;
  c.initial.q[kY] = -kMaxAbsPosition;
  EXPECT_EQ(message(c), "");
  c.initial.q[kY] = std::nextafter(-kMaxAbsPosition, -kInf);
  EXPECT_NE(message(c).find("initial.q[y]"), std::string::npos) << message(c);
  EXPECT_NE(message(c).find(Range::closed(-kMaxAbsPosition, kMaxAbsPosition).describe()), std::string::npos);
  c = ok;
  c.initial.qd << kMaxAbsInitialRate, -kMaxAbsInitialRate, kMaxAbsInitialRate, 0, 0, -kMaxAbsInitialRate;
  EXPECT_EQ(message(c), "");
  c.initial.qd[kTh4] = std::nextafter(-kMaxAbsInitialRate, -kInf);
  EXPECT_NE(message(c).find("initial.qd[th4]"), std::string::npos) << message(c);
  c = ok;
  c.initial.q[kTh1] = std::nextafter(ok.divergence_angle, 0.0);
  EXPECT_EQ(message(c), "");
  for (const double angle : {ok.divergence_angle, -ok.divergence_angle, 2.0 * kMaxAbsPosition}) {
    c.initial.q[kTh1] = angle;
    EXPECT_NE(message(c).find("initial.q[th1]"), std::string::npos) << angle;
    EXPECT_NE(message(c).find("below divergence_angle"), std::string::npos) << angle << ": " << message(c);
  }
}

// simulate() runs every cheap check before it designs the estimator (a Kalman design can take a
// while): with a log too small and an estimator that cannot be built, the log is what it reports.
TEST(Simulation, CheapChecksComeBeforeTheEstimatorDesign) {
  SimulationConfig cfg;
  cfg.duration = 1.0;
  cfg.sensors.measured[kX] = 0.0;  // no trolley position: the Kalman filter refuses
  cfg.estimator.kind = EstimatorKind::kKalman;
  TdeLqr ctl;
  SimulationLog small(10);
  try {
    simulate(cfg, ctl, small.view());
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("LogView.capacity"), std::string::npos) << e.what();
  }
  SimulationLog log(cfg.num_samples(kPeriod));
  try {
    simulate(cfg, ctl, log.view());
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("SensorConfig.measured[x]"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------- preconditions

void expect_refused(const SimulationConfig& cfg, Controller& c, const LogView& v, const char* word) {
  const ConfigStatus st = check_simulation(cfg, c, v);
  ASSERT_FALSE(st.ok()) << word;
  EXPECT_NE(st.message.find(word), std::string::npos) << st.message;
  try {
    simulate(cfg, c, v);
    ADD_FAILURE() << "simulate() ran with: " << st.message;
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), st.message);
  }
}

TEST(Simulation, PreconditionsAreCheckedBeforeRunning) {
  AsmcTde asmc;
  SimulationConfig ok;
  ok.reference.moves = {paper_move()};
  ok.duration = 1.0;
  EXPECT_EQ(ok.num_samples(kPeriod), 501);
  SimulationLog log(ok.num_samples(kPeriod));
  EXPECT_TRUE(check_simulation(ok, asmc, log.view()).ok()) << check_simulation(ok, asmc, log.view()).message;

  SimulationConfig c = ok;
  c.duration = 1e6;  // 5e8 periods of 2 ms: beyond kMaxSamples
  expect_refused(c, asmc, log.view(), "control periods");

  SimulationLog small(ok.num_samples(kPeriod) - 1);
  expect_refused(ok, asmc, small.view(), "LogView.capacity");

  c = ok;
  c.substeps = 0;
  expect_refused(c, asmc, log.view(), "substeps");

  for (double d : {0.0, -1.0, kNaN}) {
    c = ok;
    c.duration = d;
    expect_refused(c, asmc, log.view(), "duration");
  }

  c = ok;
  c.disturbance = Disturbance::white_noise(Vec6::Constant(0.1), 1);
  EXPECT_TRUE(check_simulation(c, asmc, log.view()).ok());
  c.disturbance.stddev[3] = -0.1;
  expect_refused(c, asmc, log.view(), "Disturbance.stddev[3]");

  c = ok;
  c.reference.moves = {paper_move(), paper_move()};
  EXPECT_TRUE(check_simulation(c, asmc, log.view()).ok());
  c.reference.moves[1].at = -1.0;
  expect_refused(c, asmc, log.view(), "reference.moves[1].at");
  c.reference.moves[1].at = 5.0;
  c.reference.moves[0].at = 6.0;
  expect_refused(c, asmc, log.view(), "in order of time");
  c.reference.moves[0].at = 0.0;
  c.reference.moves[1].duration[1] = std::numeric_limits<double>::quiet_NaN();
  expect_refused(c, asmc, log.view(), "reference.limits");
  c.reference.limits.max_acceleration[1] = 0.5;
  EXPECT_TRUE(check_simulation(c, asmc, log.view()).ok());
  c.reference.moves[1].goal[0] = kNaN;
  expect_refused(c, asmc, log.view(), "reference.moves[1].goal[0]");

  c = ok;
  c.initial.q[kTh2] = 1.6;
  expect_refused(c, asmc, log.view(), "initial.q[th2]");
  c = ok;
  c.initial.qd[kY] = kNaN;
  expect_refused(c, asmc, log.view(), "initial");
  c = ok;
  c.plant.l1 = 0.0;
  expect_refused(c, asmc, log.view(), "l1");
  c = ok;
  c.divergence_angle = 2.0;
  expect_refused(c, asmc, log.view(), "divergence_angle");
}

// The reference's start may lie exactly at the position bound (|x| <= 1000 m), not beyond it.
TEST(Simulation, ReferenceStartAtThePositionBoundIsAllowed) {
  SimulationConfig cfg;
  cfg.reference.start = Vec2(kMaxAbsPosition, -kMaxAbsPosition);
  EXPECT_TRUE(cfg.validate().ok()) << cfg.validate().message;
  cfg.reference.start = Vec2(std::nextafter(kMaxAbsPosition, 2e3), 0.0);
  EXPECT_EQ(cfg.validate().field, "reference.start[0]");
}

// SimulationConfig.substeps is 1 .. 10000 inclusive (a lower bound of 1.5 refused one RK4 step per
// period and passed every other test).
TEST(Simulation, OneSubstepPerPeriodIsAllowed) {
  SimulationConfig cfg;
  cfg.substeps = 1;
  EXPECT_TRUE(cfg.validate().ok()) << cfg.validate().message;
  cfg.substeps = 0;
  EXPECT_EQ(cfg.validate().field, "substeps");
  cfg.substeps = 10000;
  EXPECT_TRUE(cfg.validate().ok()) << cfg.validate().message;
  cfg.substeps = 10001;
  EXPECT_EQ(cfg.validate().field, "substeps");
}

// The log's memory refusal states the budget and the need in MiB (a MiB of 2^21 bytes passed).
TEST(Simulation, LogBudgetRefusalCountsMebibytes) {
  SimulationConfig cfg;
  cfg.duration = 8000.0;  // 4e6 samples of 314 bytes: 1198 MiB > 1024 MiB
  AsmcTde ctrl;
  const ConfigStatus s = check_simulation(cfg, ctrl, LogView{});
  EXPECT_EQ(s.message,
            "SimulationConfig.duration must be short enough for the log's memory budget of 1024 MiB (314 bytes per "
            "sample; this run needs 1198 MiB) (got 8000)");
}

std::string rule_of_check(const SimulationConfig& c) {
  AsmcTde ctrl;
  LogView probe;
  probe.capacity = kMaxSamples;
  return check_simulation(c, ctrl, probe).message;
}

TEST(Simulation, TotalRk4StepsAreCappedWithTheEstimate) {
  SimulationConfig c = one_move(1000.0);  // 5e5 samples x 10000 substeps = 5e9 steps
  c.substeps = 10000;
  const std::string m = rule_of_check(c);
  EXPECT_NE(m.find("SimulationConfig.duration"), std::string::npos) << m;
  EXPECT_NE(m.find("RK4 steps"), std::string::npos) << m;
  EXPECT_NE(m.find("5e+09"), std::string::npos) << m;
  c.substeps = 4;
  EXPECT_EQ(rule_of_check(c), "");
}

TEST(Simulation, LogMemoryBudgetIsCheckedWithTheEstimate) {
  // kMaxLogBytes / kLogBytesPerSample samples fit; 7000 s at T = 2 ms (3.5e6 samples) does not.
  const std::string m = rule_of_check(one_move(7000.0));
  EXPECT_NE(m.find("SimulationConfig.duration"), std::string::npos) << m;
  EXPECT_NE(m.find("MiB"), std::string::npos) << m;
  EXPECT_EQ(rule_of_check(one_move(6000.0)), "");
  EXPECT_EQ(kLogBytesPerSample, 314);
}

TEST(Simulation, PlantStepIsCapped) {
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

TEST(Simulation, GoalsAndInitialStateHavePhysicalRanges) {
  SimulationConfig c = one_move(50.0);
  c.reference.moves[0].goal = Vec2(1e300, 1e300);
  EXPECT_EQ(c.validate().field, "reference.moves[0].goal[0]");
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

}  // namespace
}  // namespace antisway
