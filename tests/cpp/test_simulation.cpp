// The closed loop (simulation.hpp): ASMC-TDE reaching the goal, SMC-SAC with an exact model
// holding the sliding surface, divergence handling with a partial log, the precondition checks,
// and bit-for-bit determinism.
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
#include "test_support.hpp"

namespace antisway {
namespace {
using namespace antisway::test;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double row_max_abs(const std::vector<double>& v, int cols, std::int64_t k0, std::int64_t k1, int c0, int c1) {
  double m = 0.0;
  for (std::int64_t k = k0; k < k1; ++k)
    for (int c = c0; c < c1; ++c) m = std::max(m, std::abs(v[static_cast<std::size_t>(k * cols + c)]));
  return m;
}

// ---------------------------------------------------------------- ASMC-TDE reaches the goal

TEST(ClosedLoop, AsmcTdeConvergesToTheGoalWithoutDisturbance) {
  // Table 1 initial swing (0.052 rad on every angle), no disturbance, default plant, 120 s.
  // On the surface (s = 0, e = 0) the trolley follows x = x_d + q_lu (eq. 15): it keeps moving
  // with the swing, which decays only through the weak air damping d_i = 0.05 (the zero
  // dynamics of eq. 19 are barely damped). So the honest checks are: s and e small, the trolley
  // within the residual swing of the goal, and the swing decaying.
  // Measured (this build): over the last 10 s max|s| = 4.99e-3 (the sign-switching band,
  // Lambda T = 3e-3 / 5e-3), max|e| = 5.3e-5, max|x - 3| = 2.62e-2, max|y - 3| = 2.43e-2,
  // max|th| = 2.26e-2 (2.95e-2 over 25-35 s); at t = 120 s x = 2.98364, y = 2.98735.
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.duration = 120.0;
  cfg.initial.q << 0.0, 0.0, 0.052, 0.052, 0.052, 0.052;
  cfg.disturbance = Disturbance::none();
  SimulationLog log(cfg.num_samples(kPeriod));
  AsmcTde asmc;
  const SimulationSummary sum = simulate(cfg, asmc, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
  ASSERT_EQ(sum.samples, cfg.num_samples(kPeriod));
  EXPECT_EQ(sum.faulty_samples, 0);
  EXPECT_DOUBLE_EQ(sum.t_end, 120.0);
  const std::int64_t n = sum.samples, last10 = n - 5000;
  const double s_max = row_max_abs(log.s, 2, last10, n, 0, 2);
  const double e_max = row_max_abs(log.e, 2, last10, n, 0, 2);
  double dx = 0.0, dy = 0.0, lu_max = 0.0;
  for (std::int64_t k = last10; k < n; ++k) {
    const double* q = &log.q[static_cast<std::size_t>(6 * k)];
    dx = std::max(dx, std::abs(q[0] - 3.0));
    dy = std::max(dy, std::abs(q[1] - 3.0));
    lu_max = std::max({lu_max, std::abs(q[2] + 0.2 * q[4]), std::abs(q[3] + 0.2 * q[5])});
  }
  const double th_late = row_max_abs(log.q, 6, last10, n, 2, 6);
  const double th_mid = row_max_abs(log.q, 6, 12500, 17500, 2, 6);  // 25 .. 35 s
  std::printf("[ asmc  ] last 10 s: max|s| %.3e, max|e| %.3e, max|x-3| %.3e, max|y-3| %.3e, max|th| %.3e "
              "(25-35 s: %.3e); x(120) = %.6f, y(120) = %.6f\n",
              s_max, e_max, dx, dy, th_late, th_mid, log.q[static_cast<std::size_t>(6 * (n - 1))],
              log.q[static_cast<std::size_t>(6 * (n - 1) + 1)]);
  EXPECT_LT(s_max, 1e-2);      // ~ the sign-switching band
  EXPECT_LT(e_max, 5e-4);
  EXPECT_LT(dx, 0.035);        // the residual swing q_lu is the whole story:
  EXPECT_LT(dy, 0.035);
  EXPECT_LE(dx, lu_max + e_max);  // |x - 3| <= |q_lu| + |e| once q_r = 3
  EXPECT_LE(dy, lu_max + e_max);
  EXPECT_LT(th_late, 0.9 * th_mid);  // the swing decays
  EXPECT_LT(th_late, 0.052);
}

// ---------------------------------------------------------------- SMC-SAC with an exact model

struct ExactModelRun {
  SimulationSummary sum;
  SimulationLog log;
  SlidingModeConfig ctrl;
  explicit ExactModelRun(std::int64_t rows) : log(rows) {}
};

ExactModelRun run_exact_model(Switching switching, const CraneParams& plant) {
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.duration = 32.0;
  cfg.substeps = 8;  // plant step T/8: the RK4 error is far below the effects measured here
  cfg.plant = plant;
  cfg.disturbance = Disturbance::none();
  // All-zero initial state and the reference at rest at t = 0: s(0) = 0.
  SlidingModeConfig ctrl = smc_sac_defaults();
  ctrl.switching = switching;
  ctrl.nominal = CraneParams{};  // the controller's model: the default plant
  ExactModelRun run(cfg.num_samples(kPeriod));
  run.ctrl = ctrl;
  SmcSac c(SmcSacReading::kModel, ctrl);
  run.sum = simulate(cfg, c, run.log.view());
  return run;
}

// Per-period drift of s beyond what the reaching law commands:
//   delta_k = s_{k+1} - (s_k - T (Lambda sw(s_k) + K s_k)).
double max_drift(const ExactModelRun& r) {
  double d = 0.0;
  const SlidingModeConfig& c = r.ctrl;
  for (std::int64_t k = 0; k + 1 < r.sum.samples; ++k) {
    const Vec2 s(r.log.s[static_cast<std::size_t>(2 * k)], r.log.s[static_cast<std::size_t>(2 * k + 1)]);
    const Vec2 s1(r.log.s[static_cast<std::size_t>(2 * k + 2)], r.log.s[static_cast<std::size_t>(2 * k + 3)]);
    const Vec2 sw = switching_term(s, c.switching, c.boundary_layer);
    const Vec2 pred = s - c.T * (c.Lambda.cwiseProduct(sw) + c.K.cwiseProduct(s));
    d = std::max(d, (s1 - pred).cwiseAbs().maxCoeff());
  }
  return d;
}

// The summary counts each sample once by its status: none saturated or faulty in the paper's
// move; with a force limit of 5 N the first seconds saturate, and a saturated sample is not a
// faulty one.
TEST(ClosedLoop, SummaryCountsSaturatedAndFaultySamplesApart) {
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.duration = 4.0;
  const std::int64_t n = cfg.num_samples(kPeriod);
  SimulationLog log(n);
  AsmcTde free_run;
  const SimulationSummary a = simulate(cfg, free_run, log.view());
  ASSERT_EQ(a.status, SimulationStatus::kCompleted);
  EXPECT_EQ(a.samples, n);
  EXPECT_EQ(a.saturated_samples, 0);
  EXPECT_EQ(a.faulty_samples, 0);
  SlidingModeConfig c = asmc_tde_defaults();
  c.limit.max_force = Vec2::Constant(5.0);
  AsmcTde limited(c);
  const SimulationSummary b = simulate(cfg, limited, log.view());
  ASSERT_EQ(b.status, SimulationStatus::kCompleted);
  std::int64_t saturated = 0;
  for (std::int64_t k = 0; k < n; ++k) saturated += log.status[static_cast<std::size_t>(k)] == static_cast<std::uint8_t>(ControlStatus::kSaturated);
  EXPECT_GT(b.saturated_samples, 0);
  EXPECT_EQ(b.saturated_samples, saturated);
  EXPECT_EQ(b.faulty_samples, 0);
}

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

// Every log array has its documented width per row: 6 for the plant's coordinates, the sensor
// readings and the estimates, 2 for the per-axis signals, 1 for the time and the statuses.
TEST(Simulation, LogArraysHaveTheirDocumentedWidths) {
  const std::int64_t rows = 7;
  const SimulationLog log(rows);
  const std::size_t n = static_cast<std::size_t>(rows);
  EXPECT_EQ(log.t.size(), n);
  for (const auto* v : {&log.q, &log.qd, &log.disturbance, &log.qdd, &log.reading, &log.q_est, &log.qd_est})
    EXPECT_EQ(v->size(), 6 * n);
  for (const auto* v : {&log.q_ref, &log.qd_ref, &log.qdd_ref, &log.force, &log.s, &log.e, &log.f_hat, &log.applied})
    EXPECT_EQ(v->size(), 2 * n);
  EXPECT_EQ(log.status.size(), n);
  EXPECT_EQ(log.fault.size(), n);
  EXPECT_EQ(log.estimator_status.size(), n);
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

// The divergence rule on its own: each coordinate and speed non-finite alone (NaN, +-inf), each
// swing angle beyond the limit alone (either sign), and an angle exactly at the limit, which is
// not beyond it. A run reaches the non-finite case only when a step's final RK4 sum overflows
// (every stage is checked finite before), so the rule is tested here rather than through a run.
TEST(Simulation, DivergedIsANonFiniteStateOrAnAngleBeyondTheLimit) {
  constexpr double kLimit = 0.75;
  const State calm{Vec6::Constant(0.5), Vec6::Constant(-3.0)};
  EXPECT_FALSE(diverged(calm, kLimit));
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (int i = 0; i < 6; ++i) {
    for (const double b : bad) {
      State s = calm;
      s.q[i] = b;
      EXPECT_TRUE(diverged(s, kLimit)) << "q[" << i << "] = " << b;
      s = calm;
      s.qd[i] = b;
      EXPECT_TRUE(diverged(s, kLimit)) << "qd[" << i << "] = " << b;
    }
    for (const double sign : {1.0, -1.0}) {
      State s = calm;
      s.q[i] = sign * kLimit;
      EXPECT_FALSE(diverged(s, kLimit)) << "q[" << i << "] at the limit";
      s.q[i] = sign * std::nextafter(kLimit, 1.0);
      EXPECT_EQ(diverged(s, kLimit), i >= kTh1) << "q[" << i << "] just beyond the limit";
    }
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

// A move is given at the first sample at or after its time, within 1e-9 T of rounding: one at
// t = 0.1 s + 1e-7 s (50 periods plus 5e-5 T) starts at sample 51, not 50.
TEST(Simulation, AMoveBetweenSamplesStartsAtTheNextSample) {
  SimulationConfig cfg;
  cfg.duration = 0.2;
  Move mv = paper_move();
  mv.at = 0.1 + 1e-7;
  cfg.reference.moves = {mv};
  AsmcTde asmc;
  SimulationLog log(cfg.num_samples(kPeriod));
  ASSERT_EQ(simulate(cfg, asmc, log.view()).status, SimulationStatus::kCompleted);
  for (std::int64_t k = 0; k <= 51; ++k)
    EXPECT_EQ(log.q_ref[static_cast<std::size_t>(2 * k)], cfg.initial.q[kX]) << k;  // planned at t_51: still there
  EXPECT_NE(log.q_ref[2 * 52], cfg.initial.q[kX]);
  // On a sample, or within 1e-9 T after it (exactly that: the same product the loop forms),
  // starts there; 1.2e-9 T after it waits for the next sample.
  for (const double late : {0.0, 1e-9, 1.2e-9}) {
    mv.at = 50.0 * kPeriod + late * kPeriod;
    cfg.reference.moves = {mv};
    ASSERT_EQ(simulate(cfg, asmc, log.view()).status, SimulationStatus::kCompleted);
    const std::size_t first = late > 1e-9 ? 52 : 51;  // the first sample the reference has moved
    EXPECT_EQ(log.q_ref[2 * (first - 1)], cfg.initial.q[kX]) << late;
    EXPECT_NE(log.q_ref[2 * first], cfg.initial.q[kX]) << late;
  }
}

// The summary's estimator counts are the log's: every coasting sample and every fault sample
// of a run through dropping, stalling sensors, and nothing else.
TEST(Simulation, EstimatorCountsAreTheLogsStatuses) {
  SimulationConfig cfg;
  cfg.duration = 3.0;
  cfg.reference.moves = {paper_move()};
  cfg.sensors.dropout_fraction.setConstant(0.2);
  cfg.sensors.dropout_length = 30;  // bursts of 60 ms: beyond max_coast = 50 ms below, a fault
  cfg.estimator.kind = EstimatorKind::kKalman;
  cfg.estimator.max_coast = 0.05;
  TdeLqr ctl;
  SimulationLog log(cfg.num_samples(kPeriod));
  const SimulationSummary sum = simulate(cfg, ctl, log.view());
  // simulated to the end (the stale channels may latch the controller's fault) or diverged
  ASSERT_TRUE(sum.status == SimulationStatus::kCompleted || sum.status == SimulationStatus::kCompletedWithFaults ||
              sum.status == SimulationStatus::kFaulted || sum.status == SimulationStatus::kDiverged)
      << sum.reason;
  std::int64_t coasting = 0, faults = 0;
  for (std::int64_t k = 0; k < sum.samples; ++k) {
    const auto st = static_cast<EstimatorStatus>(log.estimator_status[static_cast<std::size_t>(k)]);
    coasting += st == EstimatorStatus::kCoasting;
    faults += st == EstimatorStatus::kFault;
  }
  EXPECT_GT(coasting, 0);
  EXPECT_GT(faults, 0);
  EXPECT_EQ(sum.estimator_coasting, coasting);
  EXPECT_EQ(sum.estimator_faults, faults);
  std::int64_t dropped = 0;  // every channel is read every period here: a NaN reading is a dropped one
  for (std::int64_t k = 0; k < sum.samples; ++k)
    for (int i = 0; i < 6; ++i) dropped += std::isnan(log.reading[static_cast<std::size_t>(6 * k + i)]);
  EXPECT_GT(sum.dropped_readings, 0);
  EXPECT_EQ(sum.dropped_readings, dropped);
}

// With a drive between controller and plant, the log holds the force the drive applied, one
// row per sample: it lags the command and never changes faster than the rate limit.
TEST(Simulation, TheAppliedForceIsLoggedThroughTheDrive) {
  SimulationConfig cfg;
  cfg.duration = 0.5;
  cfg.reference.moves = {paper_move()};
  cfg.actuator = actuator_preset("industrial");
  AsmcTde asmc;
  const std::int64_t n = cfg.num_samples(kPeriod);
  SimulationLog log(n);
  ASSERT_EQ(simulate(cfg, asmc, log.view()).status, SimulationStatus::kCompleted);
  ASSERT_EQ(log.applied.size(), static_cast<std::size_t>(2 * n));
  double fastest = 0.0, lag = 0.0;
  for (std::int64_t k = 1; k < n; ++k)
    for (int i = 0; i < 2; ++i) {
      const std::size_t at = static_cast<std::size_t>(2 * k + i);
      fastest = std::max(fastest, std::abs(log.applied[at] - log.applied[at - 2]));
      lag = std::max(lag, std::abs(log.applied[at] - log.force[at]));
    }
  EXPECT_LE(fastest, cfg.actuator.rate_limit[0] * kPeriod * (1 + 1e-12));
  EXPECT_GT(fastest, 0.0);
  EXPECT_GT(lag, 0.0);
}

// A run that starts on the singular chart (|th2| one ulp below pi/2, moving away from it) fails
// at its first step, for that reason: the first stage's failure is reported as it is, not as
// the non-finite state a stage after it would see.
TEST(ClosedLoop, AStartOnTheSingularChartIsAPlantFailureForThatReason) {
  SimulationConfig cfg;
  cfg.duration = 0.1;
  cfg.divergence_angle = 1.5707963267948966;
  cfg.initial.q[kTh2] = std::nextafter(cfg.divergence_angle, 0.0);
  cfg.initial.qd[kTh2] = -1.0;
  ASSERT_EQ(cfg.validate().message, "");
  AsmcTde asmc;
  SimulationLog log(cfg.num_samples(kPeriod));
  const SimulationSummary sum = simulate(cfg, asmc, log.view());
  EXPECT_EQ(sum.status, SimulationStatus::kPlantFailure);
  EXPECT_NE(std::string(sum.reason).find("singular mass matrix"), std::string::npos) << sum.reason;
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

TEST(ClosedLoop, SmcSacExactModelFirstPeriodDriftIsTheReferenceOnly) {
  // At t = 0 the state is zero, the reference at rest, s = 0 and sign(0) = 0: the model's force
  // is exactly zero, the plant stays exactly at rest, and s(T) = -(qd_r(T) + Gamma q_r(T)) with
  // qd_r(T) = 30 span T^2/T_r^3 + O(T^3): an O(T^2) drift (1.3e-8, 4.5e-8).
  const ExactModelRun r = run_exact_model(Switching::kSaturation, CraneParams{});
  ASSERT_EQ(r.sum.status, SimulationStatus::kCompleted) << r.sum.reason;
  EXPECT_EQ(r.log.s[0], 0.0);
  EXPECT_EQ(r.log.s[1], 0.0);
  EXPECT_EQ(r.log.force[0], 0.0);
  EXPECT_EQ(r.log.force[1], 0.0);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(r.log.q[static_cast<std::size_t>(6 + j)], 0.0);
  const double T = 0.002, span = 3.0, Tr[2] = {30.0, 20.0}, G[2] = {12.0, 15.0};
  for (int i = 0; i < 2; ++i) {
    const double tau = T / Tr[i];
    const double pos = span * (10 * tau * tau * tau - 15 * tau * tau * tau * tau + 6 * std::pow(tau, 5));
    const double vel = span / Tr[i] * (30 * tau * tau - 60 * tau * tau * tau + 30 * std::pow(tau, 4));
    EXPECT_NEAR(r.log.s[static_cast<std::size_t>(2 + i)], -(vel + G[i] * pos), 1e-12 * vel);
    // Leading order: -30 span T^2 / T_r^3; the Gamma q_r part adds Gamma T / 3 (0.8 %, 1 %).
    EXPECT_NEAR(r.log.s[static_cast<std::size_t>(2 + i)], -30 * span * T * T / std::pow(Tr[i], 3), 0.02 * vel);
  }
}

TEST(ClosedLoop, SmcSacExactModelKeepsTheSurfaceWithSaturation) {
  // With controller nominal == plant and no disturbance, the only error left is the zero-order
  // hold: the model solves for the accelerations at t_k, the force is then held over T while
  // the state moves, so s drifts by delta_k = O(T^2) per period beyond what the reaching law
  // commands. Inside the boundary layer the law is linear, s_{k+1} = (1 - T a) s_k + delta_k with
  // a = Lambda/phi + K = (205, 270), 0 < T a < 1, so from s(0) = 0:
  //   |s_k| <= max|delta| / (T a_min).
  // Measured: max|delta| = 8.53e-7 = 0.213 T^2 (the same 0.213 T^2 at T = 1, 2, 4 ms, and with 1
  // or 8 substeps: the bound comes from the hold, not from the solver), max|s| = 2.07e-6.
  // A 20 % wrong payload mass in the plant raises the drift to 1.56 T^2 (checked below).
  const ExactModelRun r = run_exact_model(Switching::kSaturation, CraneParams{});
  ASSERT_EQ(r.sum.status, SimulationStatus::kCompleted) << r.sum.reason;
  const double T = r.ctrl.T;
  const double a_min = std::min(r.ctrl.Lambda[0] / r.ctrl.boundary_layer[0] + r.ctrl.K[0],
                                r.ctrl.Lambda[1] / r.ctrl.boundary_layer[1] + r.ctrl.K[1]);
  const double delta = max_drift(r);
  const double s_max = row_max_abs(r.log.s, 2, 0, r.sum.samples, 0, 2);
  std::printf("[ smc   ] exact model, saturation: max drift %.3e = %.3f T^2, max|s| %.3e (bound %.3e)\n", delta,
              delta / (T * T), s_max, delta / (T * a_min));
  EXPECT_LT(delta, 0.5 * T * T);
  EXPECT_LE(s_max, delta / (T * a_min) * (1 + 1e-6));
  EXPECT_LT(s_max, 5e-6);
  // And the trolley arrives: |x - 3|, |y - 3| < 2e-3 at the end (measured 1.5e-4, 1.1e-3).
  const std::size_t last = static_cast<std::size_t>(6 * (r.sum.samples - 1));
  EXPECT_NEAR(r.log.q[last], 3.0, 2e-3);
  EXPECT_NEAR(r.log.q[last + 1], 3.0, 2e-3);

  // The bound is sharp enough to see a wrong model: payload 6 kg in the plant, 5 kg nominal.
  CraneParams heavier;
  heavier.m2 = 6.0;
  const ExactModelRun w = run_exact_model(Switching::kSaturation, heavier);
  ASSERT_EQ(w.sum.status, SimulationStatus::kCompleted) << w.sum.reason;
  EXPECT_GT(max_drift(w), 1.0 * T * T);
}

TEST(ClosedLoop, SmcSacExactModelWithSignSwitchingStaysInTheLambdaTBand) {
  // With sign switching the first non-zero s flips the switching term: each period moves s by
  // -T Lambda sign(s) (plus -T K s), so s chatters in a band of width Lambda T around zero. The
  // extra drift within a period is Gamma ed' T^2/2 ~ Gamma Lambda T^2 / 2 (ed changes at rate
  // ~Lambda while the force is held): |s_i| <= Lambda_i T (1 + Gamma_i T) = (0.0205, 0.0268).
  // Measured: max|s| = (0.01973, 0.02613), drift 100 T^2 ~ Gamma_y Lambda_y / 2 = 97.5.
  const ExactModelRun r = run_exact_model(Switching::kSign, CraneParams{});
  ASSERT_EQ(r.sum.status, SimulationStatus::kCompleted) << r.sum.reason;
  const SlidingModeConfig& c = r.ctrl;
  double smax[2] = {0.0, 0.0};
  for (std::int64_t k = 0; k < r.sum.samples; ++k)
    for (int i = 0; i < 2; ++i) smax[i] = std::max(smax[i], std::abs(r.log.s[static_cast<std::size_t>(2 * k + i)]));
  std::printf("[ smc   ] exact model, sign: max|s| = (%.5f, %.5f), Lambda T = (%.4f, %.4f)\n", smax[0], smax[1],
              c.Lambda[0] * c.T, c.Lambda[1] * c.T);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(smax[i], c.Lambda[i] * c.T * (1 + c.Gamma[i] * c.T)) << i;
    EXPECT_GE(smax[i], 0.9 * c.Lambda[i] * c.T) << i;  // it does chatter across the band
  }
  EXPECT_LT(max_drift(r), 0.6 * c.Gamma.cwiseProduct(c.Lambda).maxCoeff() * c.T * c.T);
}

// ---------------------------------------------------------------- divergence

// Pushes a constant, destabilising force whatever it measures.
class ConstantForce final : public Controller {
 public:
  explicit ConstantForce(const Vec2& f) : f_(f) {}
  ControlStatus update(const Measurement&, const ReferenceSample& r, double, ControlOutput& out) noexcept override {
    out = ControlOutput{};
    out.force = f_;
    out.unclipped = f_;
    out.reference = r;
    ++calls_;
    return ControlStatus::kOk;
  }
  void reset() noexcept override { calls_ = 0; }
  double period() const noexcept override { return 0.002; }
  const char* name() const noexcept override { return "constant_force"; }
  int calls() const { return calls_; }

 private:
  Vec2 f_;
  int calls_ = 0;
};

void fill(SimulationLog& log, double v) {
  for (auto* vec : {&log.t, &log.q, &log.qd, &log.q_ref, &log.qd_ref, &log.qdd_ref, &log.force, &log.s, &log.e,
                    &log.f_hat, &log.disturbance, &log.qdd})
    std::fill(vec->begin(), vec->end(), v);
}

TEST(ClosedLoop, DivergenceStopsWithAReasonAndKeepsThePartialLog) {
  // 1e5 N on the 25 kg x-axis: ~4000 m/s^2, the hook swings past pi/2 within a few hundredths
  // of a second.
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.duration = 5.0;
  SimulationLog log(cfg.num_samples(kPeriod));
  fill(log, kNaN);
  ConstantForce push(Vec2(1e5, 0.0));
  const SimulationSummary sum = simulate(cfg, push, log.view());
  EXPECT_EQ(sum.status, SimulationStatus::kDiverged);
  EXPECT_STREQ(to_string(sum.status), "diverged");
  const std::string reason = sum.reason;
  std::printf("[ diverge ] %lld samples, t_end %.3f s: %s\n", static_cast<long long>(sum.samples), sum.t_end, sum.reason);
  EXPECT_NE(reason.find("diverged at t ="), std::string::npos) << reason;
  EXPECT_NE(reason.find("swing angle"), std::string::npos) << reason;
  ASSERT_GT(sum.samples, 2);
  ASSERT_LT(sum.samples, cfg.num_samples(kPeriod));
  EXPECT_EQ(push.calls(), sum.samples);
  EXPECT_DOUBLE_EQ(sum.t_end, (sum.samples - 1) * kPeriod);
  // Every written row is complete and finite; the rows after it are untouched.
  const QuinticReference paper;
  for (std::int64_t k = 0; k < sum.samples; ++k) {
    EXPECT_EQ(log.t[static_cast<std::size_t>(k)], k * kPeriod);
    for (int j = 0; j < 6; ++j) EXPECT_TRUE(std::isfinite(log.q[static_cast<std::size_t>(6 * k + j)]));
    EXPECT_EQ(log.force[static_cast<std::size_t>(2 * k)], 1e5);
    // The logged reference is the one the generator gave this cycle (the paper's move).
    EXPECT_EQ(log.q_ref[static_cast<std::size_t>(2 * k)], paper.sample(k * kPeriod).pos[0]);
    for (int j = 2; j < 6; ++j) EXPECT_LE(std::abs(log.q[static_cast<std::size_t>(6 * k + j)]), cfg.divergence_angle);
  }
  EXPECT_GT(row_max_abs(log.q, 6, sum.samples - 1, sum.samples, 2, 6), 1.0);  // it was on its way out
  for (std::int64_t k = sum.samples; k < cfg.num_samples(kPeriod); ++k) {
    EXPECT_TRUE(std::isnan(log.t[static_cast<std::size_t>(k)]));
    EXPECT_TRUE(std::isnan(log.q[static_cast<std::size_t>(6 * k)]));
  }
}

// The reason's time is the end of the plant step that diverged: with one RK4 step per period,
// the sample after the last logged one.
TEST(ClosedLoop, DivergenceReasonGivesTheTimeItsStepEnded) {
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.duration = 5.0;
  cfg.substeps = 1;
  SimulationLog log(cfg.num_samples(kPeriod));
  ConstantForce push(Vec2(1e5, 0.0));
  const SimulationSummary sum = simulate(cfg, push, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kDiverged) << sum.reason;
  char want[64];
  std::snprintf(want, sizeof want, "diverged at t = %.6f s:", sum.t_end + kPeriod);
  EXPECT_EQ(std::string(sum.reason).rfind(want, 0), 0u) << sum.reason << " (wanted " << want << ")";
}

TEST(ClosedLoop, LargeInitialSwingBeyondTheDivergenceAngle) {
  // No force at all, a hook started at 1.2 rad spinning at 6 rad/s: it goes over the top.
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.duration = 5.0;
  cfg.initial.q[kTh1] = 1.2;
  cfg.initial.qd[kTh1] = 6.0;
  cfg.divergence_angle = 1.5;
  SimulationLog log(cfg.num_samples(kPeriod));
  ConstantForce none(Vec2::Zero());
  const SimulationSummary sum = simulate(cfg, none, log.view());
  EXPECT_EQ(sum.status, SimulationStatus::kDiverged) << sum.reason;
  EXPECT_NE(std::string(sum.reason).find("1.5000 rad"), std::string::npos) << sum.reason;
  EXPECT_LT(sum.samples, cfg.num_samples(kPeriod));
}

TEST(ClosedLoop, NonFiniteForceIsAPlantFailure) {
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.duration = 1.0;
  SimulationLog log(cfg.num_samples(kPeriod));
  ConstantForce broken(Vec2(kNaN, 0.0));
  const SimulationSummary sum = simulate(cfg, broken, log.view());
  EXPECT_EQ(sum.status, SimulationStatus::kPlantFailure);
  EXPECT_EQ(sum.samples, 1);
  EXPECT_NE(std::string(sum.reason).find("plant step failed at t = 0.000000 s"), std::string::npos) << sum.reason;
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

// ---------------------------------------------------------------- determinism

SimulationConfig noisy_config(std::uint64_t seed) {
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.duration = 3.0;
  cfg.initial.q << 0.0, 0.0, 0.052, 0.052, 0.052, 0.052;
  Vec6 sd;
  sd << 2.0, 2.0, 0.1, 0.1, 0.1, 0.1;
  cfg.disturbance = Disturbance::white_noise(sd, seed);
  return cfg;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool same_log(const SimulationLog& a, const SimulationLog& b) {
  return same_bytes(a.t, b.t) && same_bytes(a.q, b.q) && same_bytes(a.qd, b.qd) && same_bytes(a.q_ref, b.q_ref) &&
         same_bytes(a.qd_ref, b.qd_ref) && same_bytes(a.qdd_ref, b.qdd_ref) && same_bytes(a.force, b.force) &&
         same_bytes(a.s, b.s) && same_bytes(a.e, b.e) && same_bytes(a.f_hat, b.f_hat) &&
         same_bytes(a.disturbance, b.disturbance) && same_bytes(a.qdd, b.qdd) && same_bytes(a.status, b.status) &&
         same_bytes(a.fault, b.fault);
}

TEST(Simulation, DeterministicBitForBit) {
  const SimulationConfig cfg = noisy_config(2024);
  SimulationLog a(cfg.num_samples(kPeriod)), b(cfg.num_samples(kPeriod)), c(cfg.num_samples(kPeriod));
  fill(a, 0.0);
  fill(b, 1.0);  // different garbage beforehand: every byte must be written
  AsmcTde ctrl;
  simulate(cfg, ctrl, a.view());
  simulate(cfg, ctrl, b.view());  // the same controller object again: simulate() resets it
  EXPECT_TRUE(same_log(a, b));
  AsmcTde other;
  simulate(cfg, other, c.view());
  EXPECT_TRUE(same_log(a, c));
  // The logged disturbance is the seeded generator's, interval k for row k.
  for (std::int64_t k : {0, 1, 700, 1500}) {
    const std::size_t row = static_cast<std::size_t>(6 * k);
    EXPECT_EQ(a.disturbance[row], 2.0 * noise::gaussian(2024, static_cast<std::uint64_t>(6 * k)));
    EXPECT_EQ(a.disturbance[row + 5], 0.1 * noise::gaussian(2024, static_cast<std::uint64_t>(6 * k + 5)));
  }
  // A different seed: a different run.
  SimulationLog d(cfg.num_samples(kPeriod));
  AsmcTde third;
  simulate(noisy_config(2025), third, d.view());
  EXPECT_FALSE(same_bytes(a.disturbance, d.disturbance));
  EXPECT_FALSE(same_bytes(a.q, d.q));
  EXPECT_FALSE(same_bytes(a.force, d.force));
  EXPECT_TRUE(same_bytes(a.t, d.t));
  EXPECT_TRUE(same_bytes(a.q_ref, d.q_ref));
}

TEST(Simulation, LogRowsAreConsistent) {
  // t_k = k T exactly; the logged reference is the controller's; the logged acceleration is the
  // plant's under F_k and D(t_k); the logged state is what the controller measured.
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.duration = 1.0;
  cfg.initial.q << 0.1, -0.2, 0.052, 0.052, 0.052, 0.052;
  cfg.disturbance = Disturbance::paper_harmonic();
  SimulationLog log(cfg.num_samples(kPeriod));
  AsmcTde asmc;
  const SimulationSummary sum = simulate(cfg, asmc, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted);
  const QuinticReference ref;
  for (std::int64_t k = 0; k < sum.samples; k += 16) {
    const std::size_t k2 = static_cast<std::size_t>(2 * k), k6 = static_cast<std::size_t>(6 * k);
    const double t = static_cast<double>(k) * 0.002;
    EXPECT_EQ(log.t[static_cast<std::size_t>(k)], t);
    const ReferenceSample r = ref.sample(t);
    EXPECT_EQ(log.q_ref[k2], r.pos[0]);
    EXPECT_EQ(log.qd_ref[k2 + 1], r.vel[1]);
    EXPECT_EQ(log.qdd_ref[k2], r.acc[0]);
    // D(t_k) is the DisturbanceEvaluator's: Disturbance::at to a few ulp of the phase (1e-11 of
    // the amplitude here, t <= 1 s; tests/cpp/test_disturbance_eval.cpp), the same bits at an
    // anchor period.
    const Vec6 d_at = cfg.disturbance.at(t, k);
    Vec6 d;
    for (int j = 0; j < 6; ++j) {
      d[j] = log.disturbance[k6 + static_cast<std::size_t>(j)];
      EXPECT_NEAR(d[j], d_at[j], 1e-11 * std::abs(cfg.disturbance.amplitude[j]));
      if (k % DisturbanceEvaluator::kReanchorPeriods == 0) EXPECT_EQ(d[j], d_at[j]);
    }
    Vec6 q, qd, qdd;
    for (int j = 0; j < 6; ++j) {
      q[j] = log.q[k6 + static_cast<std::size_t>(j)];
      qd[j] = log.qd[k6 + static_cast<std::size_t>(j)];
    }
    ASSERT_EQ(forward_dynamics(cfg.plant, q, qd, Vec2(log.force[k2], log.force[k2 + 1]), d, qdd), DynamicsStatus::kOk);
    for (int j = 0; j < 6; ++j) EXPECT_EQ(log.qdd[k6 + static_cast<std::size_t>(j)], qdd[j]);
    // The surface the controller logged is the one of eq. 7-8 for the logged state.
    const double e0 = q[0] - r.pos[0] - (q[2] + 0.2 * q[4]);
    EXPECT_NEAR(log.e[k2], e0, 1e-15);
    EXPECT_EQ(log.status[static_cast<std::size_t>(k)], static_cast<std::uint8_t>(ControlStatus::kOk));
  }
  EXPECT_EQ(log.q[0], 0.1);
  EXPECT_EQ(log.q[2], 0.052);
}

// ---------------------------------------------------------------- the loop's phases (closed_loop.hpp)

// A constant command, for the phases' tests.
class FixedForce final : public Controller {
 public:
  ControlStatus update(const Measurement&, const ReferenceSample& r, double, ControlOutput& out) noexcept override {
    out = ControlOutput{};
    out.force = Vec2(10.0, -5.0);
    out.unclipped = out.force;
    out.reference = r;
    return ControlStatus::kOk;
  }
  void reset() noexcept override {}
  double period() const noexcept override { return kPeriod; }
  const char* name() const noexcept override { return "fixed_force"; }
};

TEST(ClosedLoopPhases, DueMovesAreGivenAtTheFirstSampleAtOrAfterTheirTime) {
  SimulationConfig cfg;
  cfg.duration = 0.01;
  Move a = paper_move(), b = paper_move();
  a.at = 0.0;
  b.at = 0.003;
  cfg.reference.moves = {a, b, b};
  FixedForce c;
  ClosedLoop loop(cfg, c);
  loop.reset();
  loop.apply_due_moves(0.0);
  EXPECT_EQ(loop.summary().moves_applied, 1);
  loop.apply_due_moves(0.002);
  EXPECT_EQ(loop.summary().moves_applied, 1);
  loop.apply_due_moves(0.004);
  EXPECT_EQ(loop.summary().moves_applied, 3);
  loop.reset();
  EXPECT_EQ(loop.summary().moves_applied, 0);
}

TEST(ClosedLoopPhases, MeasureGivesTheExactStateWithoutAnEstimatorAndTheEstimateWithOne) {
  SimulationConfig cfg;
  cfg.duration = 0.01;
  cfg.initial.q << 0.1, 0.2, 0.01, 0.02, 0.03, 0.04;
  FixedForce c;
  ClosedLoop exact(cfg, c);
  exact.reset();
  const Measurement& m = exact.measure(0);
  EXPECT_EQ(m.q, cfg.initial.q);
  EXPECT_EQ(m.qd, cfg.initial.qd);
  EXPECT_EQ(exact.reading(), cfg.initial.q);

  cfg.sensors = sensor_preset("industrial");
  cfg.estimator.kind = EstimatorKind::kKalman;
  ClosedLoop sensed(cfg, c);
  sensed.reset();
  SensorChain sensors(cfg.sensors, kPeriod);  // the same chain, seed and schedule
  sensors.reset(cfg.initial.q);
  SensorReading expected;
  sensors.sample(0, cfg.initial.q, expected);
  const Measurement& e = sensed.measure(0);
  for (int i = 0; i < 6; ++i) {
    const double got = sensed.reading()[i], want = expected.value[i];
    EXPECT_TRUE(got == want || (std::isnan(got) && std::isnan(want))) << i;
  }
  EXPECT_TRUE(e.q.allFinite());
  EXPECT_NE(e.q, cfg.initial.q);  // the estimate of noisy readings, not the state
}

TEST(ClosedLoopPhases, ControlAppliesTheCommandOrTheDrivesResponseToIt) {
  SimulationConfig cfg;
  cfg.duration = 0.01;
  FixedForce c;
  ClosedLoop ideal(cfg, c);
  ideal.reset();
  ideal.measure(0);
  EXPECT_EQ(ideal.control(0.0), Vec2(10.0, -5.0));
  EXPECT_EQ(ideal.output().force, Vec2(10.0, -5.0));

  cfg.actuator = actuator_preset("industrial");
  ClosedLoop driven(cfg, c);
  driven.reset();
  driven.measure(0);
  Actuator drive(cfg.actuator, kPeriod, cfg.substeps);
  drive.reset(cfg.initial.qd.head<2>());
  drive.command(Vec2(10.0, -5.0), Vec2::Constant(kNaN));
  const Vec2 want = drive.step(cfg.initial.qd.head<2>());
  EXPECT_EQ(driven.control(0.0), want);
  EXPECT_NE(want, Vec2(10.0, -5.0));  // the drive's lag and rate limit act
}

TEST(ClosedLoopPhases, EvaluatePlantGivesTheDisturbanceAndTheTrueAcceleration) {
  SimulationConfig cfg;
  cfg.duration = 0.01;
  cfg.disturbance = Disturbance::paper_harmonic();
  cfg.initial.q << 0.0, 0.0, 0.05, 0.05, 0.05, 0.05;
  FixedForce c;
  ClosedLoop loop(cfg, c);
  loop.reset();
  loop.measure(0);
  loop.control(0.0);
  loop.evaluate_plant(0, 0.0, false);
  DisturbanceEvaluator d(cfg.disturbance, kPeriod, cfg.substeps);
  const Vec6 d0 = d.at(0.0, 0);
  EXPECT_EQ(loop.disturbance_now(), d0);
  EXPECT_TRUE(loop.qdd().array().isNaN().all());  // not asked for
  loop.evaluate_plant(0, 0.0, true);
  Vec6 qdd;
  ASSERT_EQ(forward_dynamics(cfg.plant, cfg.initial.q, cfg.initial.qd, Vec2(10.0, -5.0), d0, qdd), DynamicsStatus::kOk);
  EXPECT_EQ(loop.qdd(), qdd);
}

TEST(ClosedLoopPhases, LogWritesEverySignalOfTheTableIntoItsRowAndCountsTheSample) {
  SimulationConfig cfg;
  cfg.duration = 0.01;
  cfg.initial.q << 0.1, 0.2, 0.01, 0.02, 0.03, 0.04;
  FixedForce c;
  ClosedLoop loop(cfg, c);
  loop.reset();
  loop.measure(1);
  loop.control(0.002);
  loop.evaluate_plant(1, 0.002, true);
  SimulationLog log(3);
  loop.log(log.view(), 1, 0.002);
  EXPECT_EQ(log.t[1], 0.002);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(log.q[6 + i], cfg.initial.q[i]);
    EXPECT_EQ(log.q_est[6 + i], cfg.initial.q[i]);
    EXPECT_EQ(log.reading[6 + i], cfg.initial.q[i]);
    EXPECT_EQ(log.qdd[6 + i], loop.qdd()[i]);
    EXPECT_EQ(log.q[i], 0.0);  // the other rows untouched
    EXPECT_EQ(log.q[12 + i], 0.0);
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(log.force[2 + i], loop.output().force[i]);
    EXPECT_EQ(log.applied[2 + i], loop.applied()[i]);
    EXPECT_EQ(log.q_ref[2 + i], loop.reference().pos[i]);
  }
  EXPECT_EQ(log.status[1], static_cast<std::uint8_t>(ControlStatus::kOk));
  EXPECT_EQ(loop.summary().samples, 2);
  EXPECT_EQ(loop.summary().t_end, 0.002);
  // Every signal of the table has its row in a SimulationLog and costs its bytes.
  std::int64_t bytes = 0;
#define ANTISWAY_TEST_SIGNAL_BYTES(name, type, width, ...) \
  EXPECT_EQ(log.name.size(), static_cast<std::size_t>(3 * width)) << #name; \
  bytes += static_cast<std::int64_t>(sizeof(type)) * width;
  ANTISWAY_LOG_SIGNALS(ANTISWAY_TEST_SIGNAL_BYTES)
#undef ANTISWAY_TEST_SIGNAL_BYTES
  EXPECT_EQ(bytes, kLogBytesPerSample + kSensingLogBytesPerSample + kHoistLogBytesPerSample);
}

TEST(ClosedLoopPhases, AdvancePlantIsSubstepsRk4StepsUnderTheHeldForce) {
  SimulationConfig cfg;
  cfg.duration = 0.01;
  cfg.initial.q << 0.0, 0.0, 0.05, -0.05, 0.05, -0.05;
  FixedForce c;
  ClosedLoop loop(cfg, c);
  loop.reset();
  loop.measure(0);
  loop.control(0.0);
  loop.evaluate_plant(0, 0.0, true);
  ASSERT_TRUE(loop.advance_plant(0, 0.0));
  State s = cfg.initial;
  const double h = kPeriod / cfg.substeps;
  for (int j = 0; j < cfg.substeps; ++j)
    ASSERT_EQ(rk4_step(cfg.plant, s, h, Vec2(10.0, -5.0), Vec6::Zero()), DynamicsStatus::kOk);
  EXPECT_EQ(loop.state().q, s.q);  // bit for bit
  EXPECT_EQ(loop.state().qd, s.qd);
}

TEST(ClosedLoopPhases, AdvancePlantStopsAtADivergenceWithItsTime) {
  SimulationConfig cfg;
  cfg.duration = 0.01;
  cfg.divergence_angle = 0.01;
  cfg.initial.q << 0.0, 0.0, 0.0099, 0.0, 0.0, 0.0;
  cfg.initial.qd << 0.0, 0.0, 5.0, 0.0, 0.0, 0.0;  // beyond 0.01 rad within the first RK4 step
  FixedForce c;
  ClosedLoop loop(cfg, c);
  loop.reset();
  loop.measure(0);
  loop.control(0.0);
  loop.evaluate_plant(0, 0.0, false);
  EXPECT_FALSE(loop.advance_plant(0, 0.0));
  EXPECT_EQ(loop.summary().status, SimulationStatus::kDiverged);
  EXPECT_NE(std::string(loop.summary().reason).find("diverged at t = 0.000500 s"), std::string::npos)
      << loop.summary().reason;
}

TEST(ClosedLoopPhases, RunAsksTheInterruptPollEveryKInterruptPollSamples) {
  SimulationConfig cfg;
  cfg.duration = 3.0 * kInterruptPollSamples * kPeriod;
  FixedForce c;
  cfg.initial.q.setZero();
  struct Count {
    int calls = 0;
    static bool poll(void* self) { return ++static_cast<Count*>(self)->calls == 2; }
  } count;
  ClosedLoop loop(cfg, c);
  SimulationLog log(loop.samples());
  const SimulationSummary sum = loop.run(log.view(), InterruptPoll{&Count::poll, &count});
  EXPECT_EQ(count.calls, 2);
  EXPECT_EQ(sum.status, SimulationStatus::kInterrupted);
  EXPECT_EQ(sum.samples, 2 * kInterruptPollSamples);
}

}  // namespace
}  // namespace antisway

namespace antisway {
namespace {
using namespace antisway::test;

// 0.4 s of the paper's move under its harmonic disturbance, plant step T/4: the run of the two
// tests below.
SimulationConfig short_harmonic_run() {
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.duration = 0.4;
  cfg.substeps = 4;
  cfg.disturbance = Disturbance::paper_harmonic();
  return cfg;
}

// The summary counts the moves given and, of those, the limited ones: the paper's move has
// its durations and meets no limit (counting the moves that were *not* limited survived).
TEST(Simulation, SummaryCountsAMoveThatMeetsItsLimitsAsNotLimited) {
  const SimulationConfig cfg = short_harmonic_run();
  SimulationLog log(cfg.num_samples(kPeriod));
  AsmcTde ctrl;
  const SimulationSummary sum = simulate(cfg, ctrl, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted);
  EXPECT_EQ(sum.moves_applied, 1);
  EXPECT_EQ(sum.moves_limited, 0);
}

// One control period of a run with the paper's harmonic disturbance, integrated here by an
// RK4 of its own (the logged force held, D evaluated at t_k + j h, + h/2, + h of each sub-step)
// from the logged state, against the logged next state (a sub-step time `t + j h` -> `t + j / h`
// survived the ctest run: no C++ test had a time-varying disturbance in a simulation).
TEST(Simulation, HarmonicDisturbanceRunMatchesAnIndependentRk4) {
  const SimulationConfig cfg = short_harmonic_run();
  const std::int64_t n = cfg.num_samples(kPeriod);
  SimulationLog log(n);
  AsmcTde ctrl;
  ASSERT_EQ(simulate(cfg, ctrl, log.view()).status, SimulationStatus::kCompleted);
  const double h = kPeriod / cfg.substeps;
  auto f = [&](double t, const Vec6& q, const Vec6& qd, const Vec2& F, Vec6& qdd) {
    ASSERT_EQ(forward_dynamics(cfg.plant, q, qd, F, cfg.disturbance.at(t, 0), qdd), DynamicsStatus::kOk);
  };
  auto row = [](const std::vector<double>& v, std::int64_t k, int w) {
    return Eigen::Map<const Eigen::VectorXd>(v.data() + k * w, w);
  };
  double worst_q = 0.0, worst_qd = 0.0;
  for (std::int64_t k = 0; k + 1 < n; ++k) {
    Vec6 q = row(log.q, k, 6), qd = row(log.qd, k, 6);
    const Vec2 F = row(log.force, k, 2);
    for (int j = 0; j < cfg.substeps; ++j) {
      const double t = k * kPeriod + j * h;
      Vec6 a1, a2, a3, a4;
      f(t, q, qd, F, a1);
      const Vec6 q2 = q + 0.5 * h * qd, qd2 = qd + 0.5 * h * a1;
      f(t + 0.5 * h, q2, qd2, F, a2);
      const Vec6 q3 = q + 0.5 * h * qd2, qd3 = qd + 0.5 * h * a2;
      f(t + 0.5 * h, q3, qd3, F, a3);
      const Vec6 q4 = q + h * qd3, qd4 = qd + h * a3;
      f(t + h, q4, qd4, F, a4);
      q += h / 6 * (qd + 2 * qd2 + 2 * qd3 + qd4);
      qd += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    }
    worst_q = std::max(worst_q, (q - row(log.q, k + 1, 6)).cwiseAbs().maxCoeff());
    worst_qd = std::max(worst_qd, (qd - row(log.qd, k + 1, 6)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_q, 1e-13);
  EXPECT_LT(worst_qd, 1e-11);
}

// The run above, bit for bit: the state at 0.4 s as recorded from this build (the determinism
// the Python golden test pins through whole logs, checked here in the C++ suite). Rounding-level
// changes passed every tolerance: the disturbance's cached stage values replaced by direct
// evaluation (a wrong stage index), the fast sin/cos of small angles replaced by libm.
// Regenerate deliberately (print with %a) only when a change of results is intended.
TEST(Simulation, ShortHarmonicRunIsBitIdenticalToItsRecordedState) {
  const SimulationConfig cfg = short_harmonic_run();
  const std::int64_t n = cfg.num_samples(kPeriod);
  SimulationLog log(n);
  AsmcTde ctrl;
  ASSERT_EQ(simulate(cfg, ctrl, log.view()).status, SimulationStatus::kCompleted);
  const double want[12] = {0x1.02d80676547f7p-17, 0x1.9461af7b0666ap-14, -0x1.a69015b14723p-13,
                           -0x1.28c4a3963620bp-12, 0x1.a254753767397p-11, 0x1.83cc45ec74721p-11,
                           0x1.6566de084b416p-10, -0x1.a10e2ee815909p-11, -0x1.8728548cfe4bbp-9,
                           -0x1.696427229b18p-11, 0x1.f48c8d47ed0ffp-7, 0x1.df8f705601d8ep-7};  // q, then qd
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(log.q[static_cast<std::size_t>((n - 1) * 6 + i)], want[i]) << "q " << i;
    EXPECT_EQ(log.qd[static_cast<std::size_t>((n - 1) * 6 + i)], want[6 + i]) << "qd " << i;
  }
}

// The same, through the whole sensing chain: the industrial sensors (latency, sample periods,
// quantisation, noise, dropouts), the Kalman estimator and the industrial drive under TDE-LQR,
// 1 s of the paper's move. Pins what no tolerance sees: the estimator's periodic Riccati solution
// (its stopping rule), the noise and dropout draws, the drive's rounding. Regenerate deliberately.
// The bits are x86-64's: on ARM the estimator goes through Eigen's scalar path, not its SSE2
// packets, and differs in the last bits (docs/platforms.md), so there the state is held to the
// golden logs' cross-platform bound instead.
TEST(Simulation, IndustrialChainRunIsBitIdenticalToItsRecordedState) {
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.duration = 1.0;
  cfg.sensors = sensor_preset("industrial");
  cfg.estimator.kind = EstimatorKind::kKalman;
  cfg.actuator = actuator_preset("industrial");
  const std::int64_t n = cfg.num_samples(kPeriod);
  SimulationLog log(n);
  TdeLqr ctrl;
  ASSERT_EQ(simulate(cfg, ctrl, log.view()).status, SimulationStatus::kCompleted);
  // Regenerated for the drive's force report (the industrial sensors report it; the TDE and the
  // Kalman filter take it) and for TDE-LQR's model of its drive (here the default: ideal).
  const double want[12] = {0x1.e08f0d3126597p-13,  0x1.514bb30c6600cp-11, -0x1.4797bd801eccp-12,
                           -0x1.d24da2d43c03dp-12, -0x1.548bfd1f3857ep-12, -0x1.ba9589806c13ep-12,
                           0x1.2ec53c561cda2p-10,  0x1.94ee33547c1a8p-9,  -0x1.779459a5e0a96p-11,
                           -0x1.0bb509109e0c8p-9,  -0x1.94c89b844e161p-10, -0x1.aff4f7bc08eb7p-11};  // q, then qd
  for (int i = 0; i < 12; ++i) {
    const double got = i < 6 ? log.q[static_cast<std::size_t>((n - 1) * 6 + i)]
                             : log.qd[static_cast<std::size_t>((n - 1) * 6 + i - 6)];
#if defined(__x86_64__)
    EXPECT_EQ(got, want[i]) << (i < 6 ? "q " : "qd ") << i % 6 << ": " << std::hexfloat << got;
#else
    EXPECT_NEAR(got, want[i], 1e-9 * std::abs(want[i])) << (i < 6 ? "q " : "qd ") << i % 6;
#endif
  }
}

// simulate() writes exactly num_samples rows: in a log with one row more, that row is untouched.
TEST(Simulation, SimulateWritesExactlyItsSamples) {
  SimulationConfig cfg;
  cfg.duration = 0.1;
  const std::int64_t n = cfg.num_samples(kPeriod);
  SimulationLog log(n + 1);
  log.t[static_cast<std::size_t>(n)] = -1.0;
  log.force[static_cast<std::size_t>(2 * n)] = -1.0;
  AsmcTde ctrl;
  const SimulationSummary sum = simulate(cfg, ctrl, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted);
  EXPECT_EQ(log.t[static_cast<std::size_t>(n - 1)], static_cast<double>(n - 1) * kPeriod);
  EXPECT_EQ(log.t[static_cast<std::size_t>(n)], -1.0);
  EXPECT_EQ(log.force[static_cast<std::size_t>(2 * n)], -1.0);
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

// A swing angle exactly at divergence_angle is not beyond it: the run goes on (stopping there,
// `>` -> `>=`, passed every other test). A one-period run from a swing rate: the angle it ends
// at is read from a first run and made the bound of a second, which must complete as well.
TEST(Simulation, AngleExactlyAtTheDivergenceBoundIsNotDiverged) {
  SimulationConfig cfg;
  cfg.reference.moves = {};
  cfg.duration = kPeriod;
  cfg.substeps = 1;
  cfg.initial.qd[kTh1] = 0.5;
  AsmcTde ctrl;
  ASSERT_EQ(cfg.num_samples(kPeriod), 2);  // the start and the end of the one period
  SimulationLog first(cfg.num_samples(kPeriod));
  ASSERT_EQ(simulate(cfg, ctrl, first.view()).status, SimulationStatus::kCompleted);
  double reached = 0.0;
  for (int i = kTh1; i <= kTh4; ++i) reached = std::max(reached, std::abs(first.q[6 + i]));
  ASSERT_GT(reached, 5e-4);
  cfg.divergence_angle = reached;
  AsmcTde again;
  SimulationLog second(cfg.num_samples(kPeriod));
  const SimulationSummary s = simulate(cfg, again, second.view());
  EXPECT_EQ(s.status, SimulationStatus::kCompleted) << s.reason;
}

SimulationConfig one_move(double duration) {
  SimulationConfig c;
  c.duration = duration;
  c.reference.moves = {paper_move()};
  return c;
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

struct CountingPoll {
  int calls = 0;
  int stop_at = 0;
  static bool poll(void* self) {
    auto* p = static_cast<CountingPoll*>(self);
    return ++p->calls >= p->stop_at;
  }
};

TEST(Simulation, InterruptPollStopsTheRunAndKeepsTheLog) {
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


// ---------------------------------------------------------------- a fault is never a success

// A constant force (zero by default) with a scripted controller status: kHoldingForce on
// samples [hold_from, hold_to), kFault from latch_from on (negative: never).
class ScriptedStatus final : public Controller {
 public:
  ScriptedStatus(std::int64_t hold_from, std::int64_t hold_to, std::int64_t latch_from, Vec2 force = Vec2::Zero())
      : hold_from_(hold_from), hold_to_(hold_to), latch_from_(latch_from), force_(force) {}
  ControlStatus update(const Measurement&, const ReferenceSample& r, double, ControlOutput& out) noexcept override {
    out = ControlOutput{};
    out.reference = r;
    out.force = force_;
    const std::int64_t k = calls_++;
    out.status = latch_from_ >= 0 && k >= latch_from_      ? ControlStatus::kFault
                 : k >= hold_from_ && k < hold_to_ ? ControlStatus::kHoldingForce
                                                           : ControlStatus::kOk;
    return out.status;
  }
  void reset() noexcept override { calls_ = 0; }
  double period() const noexcept override { return 0.002; }
  const char* name() const noexcept override { return "scripted_status"; }

 private:
  std::int64_t hold_from_, hold_to_, latch_from_;
  Vec2 force_;
  std::int64_t calls_ = 0;
};

SimulationSummary run_scripted(std::int64_t hold_from, std::int64_t hold_to, std::int64_t latch_from) {
  SimulationConfig cfg;
  cfg.duration = 1.0;  // 501 samples at 2 ms
  cfg.disturbance = Disturbance::none();
  SimulationLog log(cfg.num_samples(kPeriod));
  ScriptedStatus c(hold_from, hold_to, latch_from);
  return simulate(cfg, c, log.view());
}

TEST(ClosedLoop, ARunWithoutFaultySamplesIsCompleted) {
  const SimulationSummary s = run_scripted(0, 0, -1);
  EXPECT_EQ(s.status, SimulationStatus::kCompleted);
  EXPECT_STREQ(s.reason, "");
  EXPECT_EQ(s.faulty_samples, 0);
  EXPECT_EQ(s.holding_samples, 0);
  EXPECT_EQ(s.fault_latched_samples, 0);
  EXPECT_TRUE(std::isnan(s.fault_latched_at));
}

TEST(ClosedLoop, HeldSamplesWithoutALatchAreCompletedWithFaultsAndCounted) {
  const SimulationSummary s = run_scripted(100, 107, -1);
  EXPECT_EQ(s.status, SimulationStatus::kCompletedWithFaults);
  EXPECT_STREQ(to_string(s.status), "completed with faults");
  EXPECT_EQ(s.samples, 501);
  EXPECT_EQ(s.faulty_samples, 7);
  EXPECT_EQ(s.holding_samples, 7);
  EXPECT_EQ(s.fault_latched_samples, 0);
  EXPECT_STREQ(s.reason, "completed with 7 of 501 samples holding the last valid force");
}

TEST(ClosedLoop, ALatchedFaultIsFaultedWithItsTimeAndCounts) {
  // 5 samples held (k = 195..199), then latched from k = 200 (t = 0.4 s) to the end (k = 500).
  const SimulationSummary s = run_scripted(195, 200, 200);
  EXPECT_EQ(s.status, SimulationStatus::kFaulted);
  EXPECT_STREQ(to_string(s.status), "faulted");
  EXPECT_EQ(s.samples, 501);  // the run goes on to the end with zero force
  EXPECT_EQ(s.holding_samples, 5);
  EXPECT_EQ(s.fault_latched_samples, 301);
  EXPECT_EQ(s.faulty_samples, 306);
  EXPECT_DOUBLE_EQ(s.fault_latched_at, 200 * 0.002);
  EXPECT_STREQ(s.reason, "controller fault latched at t = 0.400000 s; 306 of 501 samples faulty");
}

TEST(ClosedLoop, ALatchedRunThatDivergesStaysDivergedWithItsFaultsCounted) {
  // A run that stops early keeps the status that stopped it; the faulty samples are counted.
  SimulationConfig cfg;
  cfg.duration = 5.0;
  SimulationLog log(cfg.num_samples(kPeriod));
  ScriptedStatus push(0, 0, 0, Vec2(1e5, 0.0));  // latched from the first sample, pushing hard
  const SimulationSummary s = simulate(cfg, push, log.view());
  EXPECT_EQ(s.status, SimulationStatus::kDiverged);
  EXPECT_LT(s.samples, cfg.num_samples(kPeriod));
  EXPECT_EQ(s.fault_latched_samples, s.samples);
  EXPECT_DOUBLE_EQ(s.fault_latched_at, 0.0);
}

}  // namespace
}  // namespace antisway
