// DisturbanceEvaluator (the harmonic disturbance by angle addition at the RK4 stage times)
// against libm and a long-double reference, and force_response against a dense solve.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <random>

#include "antisway/core/config.hpp"
#include "antisway/model/disturbance.hpp"
#include "antisway/model/dynamics.hpp"

namespace antisway {
namespace {

double ulp(double x) { return std::nextafter(std::abs(x), std::numeric_limits<double>::infinity()) - std::abs(x); }

// The stage times the simulator asks for: tj = t_k + j h, then tj + h / 2 and tj + h
// (integrator.hpp); i counts half steps.
template <class F>
void for_each_stage(double T, int substeps, std::int64_t k, F&& f) {
  const double t = static_cast<double>(k) * T, h = T / substeps;
  f(t, 0);
  for (int j = 0; j < substeps; ++j) {
    const double tj = t + j * h;
    f(tj + 0.5 * h, 2 * j + 1);
    f(tj + h, 2 * j + 2);
  }
}

TEST(DisturbanceEvaluator, FirstStageOfAnAnchorPeriodIsBitIdenticalToAt) {
  const Disturbance d = Disturbance::paper_harmonic();
  DisturbanceEvaluator e(d, 0.002, 4);
  for (std::int64_t k = 0; k < 30000; k += 7) {  // skipped periods re-anchor too
    const double t = static_cast<double>(k) * 0.002;
    const Vec6 a = e.at(t, k), b = d.at(t, k);
    for (int c = 0; c < 6; ++c) ASSERT_EQ(a[c], b[c]) << "k = " << k << ", coordinate " << c;
  }
  DisturbanceEvaluator f(d, 0.002, 4);
  for (std::int64_t k = 0; k < 3 * DisturbanceEvaluator::kReanchorPeriods; ++k) {
    const double t = static_cast<double>(k) * 0.002;
    const Vec6 a = f.at(t, k), b = d.at(t, k);
    if (k % DisturbanceEvaluator::kReanchorPeriods == 0)
      for (int c = 0; c < 6; ++c) ASSERT_EQ(a[c], b[c]) << "k = " << k << ", coordinate " << c;
  }
}

// Six coordinates, six distinct (omega, phase) pairs: the most groups the evaluator has; at every
// anchor period it is Disturbance::at bit for bit, as with the paper's two groups.
TEST(DisturbanceEvaluator, SixDistinctHarmonicsAreSixGroups) {
  Vec6 amplitude, omega, phase;
  amplitude << 1.0, 2.0, 0.1, 0.2, 0.3, 0.4;
  omega << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0;
  phase << 0.0, 0.1, 0.2, 0.3, 0.4, 0.5;
  const Disturbance d = Disturbance::harmonic(amplitude, omega, phase);
  DisturbanceEvaluator e(d, 0.002, 4);
  for (std::int64_t k = 0; k < 3 * DisturbanceEvaluator::kReanchorPeriods; ++k) {
    const double t = static_cast<double>(k) * 0.002;
    const Vec6 a = e.at(t, k), b = d.at(t, k);
    if (k % DisturbanceEvaluator::kReanchorPeriods == 0)
      for (int c = 0; c < 6; ++c) ASSERT_EQ(a[c], b[c]) << "k = " << k << ", coordinate " << c;
    for (int c = 0; c < 6; ++c) ASSERT_NEAR(a[c], b[c], 1e-12) << "k = " << k << ", coordinate " << c;
  }
}

// Bound: the evaluator's phase is libm's argument omega t_k0 + phase at the last anchor period k0
// (rounded like Disturbance::at's), advanced by the exact (k - k0) T + i h / 2 through rotations
// accurate to ~1 ulp of the phasor each; libm at a stage time tau rounds omega tau + phase and
// sees tau itself rounded (t_k0 was too). So the difference is bounded by
// A (2 ulp(|omega| tau + |phase|) + 2 |omega| ulp(tau) + 8 eps) (eps terms: the products, sums
// and up to kReanchorPeriods rotations, measured below 2 ulp of 1 here).
// Measured at T = 2 ms, 4 substeps, over 0-50 s and 10^4 s: the largest ratio |difference| / bound
// is printed; the test asserts it is at most 1.
TEST(DisturbanceEvaluator, EveryStageAgreesWithLibmSinWithinTheRoundingOfThePhase) {
  const Disturbance d = Disturbance::paper_harmonic();
  const double eps = std::numeric_limits<double>::epsilon();
  for (double T : {0.001, 0.002, 0.004, 0.01}) {
    for (int substeps : {1, 4, 7}) {
      DisturbanceEvaluator e(d, T, substeps);
      double worst = 0.0, worst_rel = 0.0, worst_rel_50 = 0.0;
      auto check = [&](std::int64_t k) {
        for_each_stage(T, substeps, k, [&](double tau, int) {
          const Vec6 got = e.at(tau, k), ref = d.at(tau, k);
          for (int c = 0; c < 6; ++c) {
            const double A = std::abs(d.amplitude[c]), w = std::abs(d.omega[c]);
            const double bound = A * (2.0 * ulp(w * tau + std::abs(d.phase[c])) + 2.0 * w * ulp(tau) + 8.0 * eps);
            const double diff = std::abs(got[c] - ref[c]);
            worst = std::max(worst, diff / bound);
            worst_rel = std::max(worst_rel, diff / A);
            if (tau <= 50.0) worst_rel_50 = std::max(worst_rel_50, diff / A);
            ASSERT_LE(diff, bound) << "T " << T << " substeps " << substeps << " k " << k << " tau " << tau << " c " << c;
          }
        });
      };
      const std::int64_t n50 = static_cast<std::int64_t>(std::llround(50.0 / T));
      for (std::int64_t k = 0; k <= n50; ++k) check(k);
      const std::int64_t k_far = static_cast<std::int64_t>(std::llround(1e4 / T));
      for (std::int64_t k = k_far; k < k_far + 500; ++k) check(k);
      std::printf("T %g s, %d substeps: max |eval - libm| / bound %.3f, / amplitude %.3g (%.3g up to 50 s)\n", T, substeps,
                  worst, worst_rel, worst_rel_50);
    }
  }
}

// Against the phase in long double at the intended stage time k T + i h / 2 (T the double
// period): the evaluator is as accurate as the rounding of its anchor's libm argument allows,
// A (ulp(|omega| t_k + |phase|) + |omega| ulp(t_k) + 8 eps); libm at the stage time is printed beside.
TEST(DisturbanceEvaluator, EveryStageAgreesWithALongDoubleReference) {
  if (std::numeric_limits<long double>::digits <= std::numeric_limits<double>::digits)
    GTEST_SKIP() << "long double is double here";
  const Disturbance d = Disturbance::paper_harmonic();
  const double eps = std::numeric_limits<double>::epsilon();
  const double T = 0.002;
  const int substeps = 4;
  DisturbanceEvaluator e(d, T, substeps);
  double worst = 0.0, worst_libm = 0.0;
  for (std::int64_t k0 : {0L, 1000L, 12345L, 25000L, 5000000L})
   for (std::int64_t k = k0; k < k0 + 2 * DisturbanceEvaluator::kReanchorPeriods; ++k) {
    const double t = static_cast<double>(k) * T;
    for_each_stage(T, substeps, k, [&](double tau, int i) {
      const Vec6 got = e.at(tau, k), libm = d.at(tau, k);
      for (int c = 0; c < 6; ++c) {
        const long double phase = static_cast<long double>(d.omega[c]) *
                                      (static_cast<long double>(k) * T + static_cast<long double>(i) * T / (2.0L * substeps)) +
                                  static_cast<long double>(d.phase[c]);
        const double ref = static_cast<double>(d.amplitude[c] * std::sin(phase));
        const double A = std::abs(d.amplitude[c]);
        const double bound = A * (ulp(std::abs(d.omega[c]) * t + std::abs(d.phase[c])) + std::abs(d.omega[c]) * ulp(t) + 8.0 * eps);
        worst = std::max(worst, std::abs(got[c] - ref) / bound);
        worst_libm = std::max(worst_libm, std::abs(libm[c] - ref) / bound);
        ASSERT_LE(std::abs(got[c] - ref), bound) << "k " << k << " stage " << i << " coordinate " << c;
      }
    });
  }
  std::printf("max |error| / bound: evaluator %.3f, libm at the stage time %.3f\n", worst, worst_libm);
}

TEST(DisturbanceEvaluator, OtherTimesAndKindsAreDisturbanceAt) {
  const Disturbance h = Disturbance::paper_harmonic();
  DisturbanceEvaluator e(h, 0.002, 4);
  // Not a half step of period 0: between two, or past the period's last stage (t_1 = 0.002; the
  // half steps of period 1, asked for as period 0's, are not in its cache).
  for (double tau : {0.0011, 0.00125 + 1e-7, 3.3, 0.00225, 0.0025, 0.00275, 0.003}) {
    const Vec6 a = e.at(tau, 0), b = h.at(tau, 0);
    for (int c = 0; c < 6; ++c) EXPECT_EQ(a[c], b[c]) << tau;
  }
  const Disturbance noise = Disturbance::white_noise(Vec6::Constant(0.3), 7);
  std::vector<double> times{0.0, 1.0};
  std::vector<double> values(12);
  for (int i = 0; i < 12; ++i) values[i] = i;
  const Disturbance table = Disturbance::table(times, values);
  for (const Disturbance* d : {&noise, &table}) {
    DisturbanceEvaluator ev(*d, 0.002, 4);
    for (std::int64_t k = 0; k < 600; k += 13)
      for_each_stage(0.002, 4, k, [&](double tau, int) {
        const Vec6 a = ev.at(tau, k), b = d->at(tau, k);
        for (int c = 0; c < 6; ++c) ASSERT_EQ(a[c], b[c]);
      });
  }
}

TEST(DisturbanceEvaluator, BadPeriodOrSubstepsIsAConfigError) {
  const Disturbance d = Disturbance::paper_harmonic();
  EXPECT_THROW(DisturbanceEvaluator(d, 0.0, 4), ConfigError);
  EXPECT_THROW(DisturbanceEvaluator(d, std::numeric_limits<double>::quiet_NaN(), 4), ConfigError);
  EXPECT_THROW(DisturbanceEvaluator(d, 0.002, 0), ConfigError);
}

// force_response is the nominal model's qdd(F) = X_F F + qdd_0 by the structured solve; checked
// against a dense Cholesky solve of compute_terms' M and against forward_dynamics (1e-12 relative).
TEST(ForceResponse, AgreesWithADenseSolveAndForwardDynamics) {
  const CraneParams p;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ang(-1.2, 1.2), rate(-2.0, 2.0), pos(-5.0, 5.0), force(-50.0, 50.0);
  for (int trial = 0; trial < 200; ++trial) {
    Vec6 q, qd;
    q << pos(rng), pos(rng), ang(rng), ang(rng), ang(rng), ang(rng);
    for (int i = 0; i < 6; ++i) qd[i] = rate(rng);
    Eigen::Matrix<double, 6, 2> X_F;
    Vec6 qdd_0;
    ASSERT_EQ(force_response(p, q, qd, X_F, qdd_0), DynamicsStatus::kOk);
    DynamicsTerms t;
    compute_terms(p, q, qd, t);
    const Eigen::LLT<Mat6> llt(t.M);
    Eigen::Matrix<double, 6, 2> E = Eigen::Matrix<double, 6, 2>::Zero();
    E(kX, 0) = 1.0;
    E(kY, 1) = 1.0;
    const Eigen::Matrix<double, 6, 2> X_ref = llt.solve(E);
    const Vec6 x0_ref = -llt.solve(Vec6(t.c + t.G + t.Uf));
    EXPECT_LE((X_F - X_ref).norm(), 1e-12 * X_ref.norm());
    EXPECT_LE((qdd_0 - x0_ref).norm(), 1e-12 * (x0_ref.norm() + 1.0));
    const Vec2 F(force(rng), force(rng));
    Vec6 qdd;
    ASSERT_EQ(forward_dynamics(p, q, qd, F, Vec6::Zero(), qdd), DynamicsStatus::kOk);
    EXPECT_LE((X_F * F + qdd_0 - qdd).norm(), 1e-12 * (qdd.norm() + 1.0));
  }
  Vec6 q = Vec6::Zero(), qd = Vec6::Zero();
  q[kTh2] = 1.5707963267948966;  // the chart's singularity
  Eigen::Matrix<double, 6, 2> X_F = Eigen::Matrix<double, 6, 2>::Constant(7.0);
  Vec6 qdd_0 = Vec6::Constant(7.0);
  EXPECT_NE(force_response(p, q, qd, X_F, qdd_0), DynamicsStatus::kOk);
  EXPECT_EQ(X_F(0, 0), 7.0);  // untouched on failure
  q[kTh2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(force_response(p, q, qd, X_F, qdd_0), DynamicsStatus::kNonFinite);
}

}  // namespace
}  // namespace antisway
