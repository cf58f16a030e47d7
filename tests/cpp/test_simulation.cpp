// simulate() end to end (sim/simulation.hpp): the log's widths and rows, the divergence rule,
// bit-for-bit determinism, runs against their recorded states and an independent RK4, interruption.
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
  // Regenerated for TDE-LQR's weights on the payload's position and its payload-leading
  // reference state (docs/controllers.md), the run that moved these bits on purpose.
  const double want[12] = {0x1.0d9a91276d377p-12,  0x1.494a946e4899dp-9,  -0x1.4afa05c1b77c1p-11,
                           -0x1.5bb636923d6d3p-10, -0x1.5c3a77ff5542dp-11, -0x1.541f9b9029021p-10,
                           0x1.2c1351e39361ap-9,   0x1.e78b1397db488p-8,  -0x1.065e807c19b54p-9,
                           -0x1.7af560b77ee0dp-9,  -0x1.1cb17d3bbb548p-9, -0x1.c5e717b0efa8ep-10};  // q, then qd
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

}  // namespace
}  // namespace antisway
