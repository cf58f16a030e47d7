// The simulator's loop (sim/closed_loop.hpp): ASMC-TDE reaching the goal, SMC-SAC with an exact
// model holding the sliding surface, divergence with a partial log, each phase of the loop alone,
// and the classification of a run by its faults.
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
