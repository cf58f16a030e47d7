// The time-delay-estimation buffer (tde.hpp, eq. 12 of the paper): first-sample behaviour,
// exactness on polynomial motion (also across rejected samples), and the lumped-term estimate
// f_hat = F_{k-1} - M_const qdd_est on a toy plant that is exactly M_const qdd + f(t) = F.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/sim/simulation.hpp"
#include "antisway/control/tde.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {
using namespace antisway::test;

constexpr double kT = 0.002;

TEST(TdeBuffer, FirstSampleGivesZeroEstimateAndZeroPreviousForce) {
  for (AccelerationEstimate method :
       {AccelerationEstimate::kVelocityDifference, AccelerationEstimate::kPositionSecondDifference}) {
    TdeBuffer tde(kT, method);
    EXPECT_FALSE(tde.primed());
    EXPECT_EQ(tde.previous_force(), Vec2::Zero());  // F_{-1} = 0
    EXPECT_EQ(tde.period(), kT);
    EXPECT_EQ(tde.method(), method);
    Measurement m;
    m.q << 1.0, -2.0, 0.1, 0.2, -0.3, 0.05;
    m.qd << 0.5, 0.7, -0.1, 0.3, 0.2, -0.4;
    EXPECT_EQ(tde.estimate(m), Vec6::Zero());
    tde.commit(m, Vec2(3.0, -4.0));
    EXPECT_TRUE(tde.primed());
    EXPECT_EQ(tde.previous_force(), Vec2(3.0, -4.0));
    // The same sample again: the velocity difference is zero; the position difference assumes a
    // resting start (q_{-1} = q_0), so it is zero too.
    EXPECT_EQ(tde.estimate(m), Vec6::Zero());
    // reset() forgets everything, F_{-1} = 0 again.
    tde.reset();
    EXPECT_FALSE(tde.primed());
    EXPECT_EQ(tde.previous_force(), Vec2::Zero());
    Measurement m2 = m;
    m2.qd[kX] += 1.0;
    m2.q[kX] += 1.0;
    EXPECT_EQ(tde.estimate(m2), Vec6::Zero());
    // Skips before the first sample do not matter.
    tde.skip();
    tde.skip();
    tde.commit(m, Vec2::Zero());
    Measurement m3 = m;
    m3.qd[kY] += 0.002 * 4.0;  // acceleration 4 over one period
    if (method == AccelerationEstimate::kVelocityDifference) {
      EXPECT_NEAR(tde.estimate(m3)[kY], 4.0, 1e-12);
    }
  }
}

// q(t) = q0 + v0 t + a t^2 / 2 per coordinate: both estimates are exact for it (the velocity
// difference because qd is linear, the three-point second difference because q is quadratic),
// on the regular grid and across gaps left by skip().
Measurement quadratic_motion(double t) {
  Vec6 q0, v0, a;
  q0 << 1.0, -0.5, 0.02, -0.03, 0.04, 0.01;
  v0 << 0.3, -0.2, 0.1, 0.05, -0.07, 0.02;
  a << 0.8, -1.1, 2.5, -0.4, 0.9, -3.0;
  Measurement m;
  m.q = q0 + v0 * t + 0.5 * a * t * t;
  m.qd = v0 + a * t;
  return m;
}

Vec6 quadratic_acceleration() { return quadratic_motion(1.0).qd - quadratic_motion(0.0).qd; }

TEST(TdeBuffer, ExactOnQuadraticMotionAlsoAcrossSkippedSamples) {
  const Vec6 a = quadratic_acceleration();
  for (AccelerationEstimate method :
       {AccelerationEstimate::kVelocityDifference, AccelerationEstimate::kPositionSecondDifference}) {
    TdeBuffer tde(kT, method);
    // Accepted samples at k = 0, 1, 2, (3, 4, 5 rejected), 6, 7, (8 rejected), 9, 10.
    const std::vector<int> accepted = {0, 1, 2, 6, 7, 9, 10};
    int next = 0;
    for (int k = 0; k <= 10; ++k) {
      const double t = 10.0 + k * kT;  // t_k = 10 s + k T: the buffer counts periods, not time
      const Measurement m = quadratic_motion(t);
      if (k != accepted[static_cast<std::size_t>(next)]) {
        tde.skip();
        continue;
      }
      const Vec6 est = tde.estimate(m);
      const bool meaningful = method == AccelerationEstimate::kVelocityDifference ? next >= 1 : next >= 2;
      if (meaningful) {
        // Rounding: the differences of q (|q| ~ 30, divided by (gap T)^2 ~ 4e-6) and qd.
        const double tol = method == AccelerationEstimate::kVelocityDifference ? 1e-9 : 1e-6;
        for (int i = 0; i < 6; ++i) EXPECT_NEAR(est[i], a[i], tol * std::max(1.0, std::abs(a[i]))) << "k " << k << " i " << i;
      }
      tde.commit(m, Vec2(k, -k));
      ++next;
      if (next == static_cast<int>(accepted.size())) break;
    }
  }
}

TEST(TdeBuffer, UnevenGridSecondDifferenceFormula) {
  // Accepted samples at t_0, t_1 and (after two skips) t_4: the estimate must be the three-point
  // second difference with spacings h_prev = T and h = 3T, written out here by hand.
  TdeBuffer tde(kT, AccelerationEstimate::kPositionSecondDifference);
  Measurement m0, m1, m4;
  m0.q << 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  m1.q << 1e-3, -2e-3, 3e-4, 0.0, -1e-4, 5e-5;
  m4.q << 5e-3, -4e-3, 1e-3, 2e-4, -2e-4, 0.0;
  tde.commit(m0, Vec2::Zero());
  tde.commit(m1, Vec2::Zero());
  tde.skip();
  tde.skip();
  const Vec6 est = tde.estimate(m4);
  const double h = 3 * kT, hp = kT;
  for (int i = 0; i < 6; ++i) {
    const double expected = ((m4.q[i] - m1.q[i]) / h - (m1.q[i] - m0.q[i]) / hp) * 2.0 / (h + hp);
    EXPECT_NEAR(est[i], expected, 1e-12 * std::max(1.0, std::abs(expected))) << i;
  }
  // The velocity difference over the same gap divides by 3T.
  TdeBuffer vel(kT, AccelerationEstimate::kVelocityDifference);
  m1.qd << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0;
  m4.qd << 1.6, 1.4, 3.3, 4.0, 4.1, 6.6;
  vel.commit(m1, Vec2::Zero());
  vel.skip();
  vel.skip();
  const Vec6 ev = vel.estimate(m4);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(ev[i], (m4.qd[i] - m1.qd[i]) / (3 * kT), 1e-10) << i;
}

// ---------------------------------------------------------------- toy plant
//
// Two decoupled axes, M_const qdd_a + f(t) = F with F held over each period (zero-order hold),
// f_i(t) = c_i + A_i sin(w_i t + p_i) slowly varying. Integrated exactly per period:
//   qd(b) = qd(a) + (F T - I1) / M,        I1 = int_a^b f
//   q(b)  = q(a) + qd(a) T + (F T^2/2 - I2) / M,   I2 = int_a^b int_a^t f
// The measurement has zero angles, so only the actuated part of the estimate matters.
struct ToyPlant {
  Vec2 M = Vec2(0.7, 0.7);
  Vec2 c = Vec2(1.0, -0.5), A = Vec2(2.0, 1.5), w = Vec2(0.8, 1.3), p = Vec2(0.3, -0.7);

  double f(int i, double t) const { return c[i] + A[i] * std::sin(w[i] * t + p[i]); }
  double max_df(int i) const { return A[i] * w[i]; }
  double max_d2f(int i) const { return A[i] * w[i] * w[i]; }
  double I1(int i, double a, double b) const {
    return c[i] * (b - a) + A[i] / w[i] * (std::cos(w[i] * a + p[i]) - std::cos(w[i] * b + p[i]));
  }
  double I2(int i, double a, double b) const {
    const double h = b - a;
    return 0.5 * c[i] * h * h +
           A[i] / w[i] * (h * std::cos(w[i] * a + p[i]) - (std::sin(w[i] * b + p[i]) - std::sin(w[i] * a + p[i])) / w[i]);
  }
  // Mean of f over [a, b]: c + A sin(w mid + p) sinc(w h / 2).
  double mean(int i, double a, double b) const {
    const double x = 0.5 * w[i] * (b - a);
    return c[i] + A[i] * std::sin(w[i] * 0.5 * (a + b) + p[i]) * std::sin(x) / x;
  }
  // (1/T^2) int_{m-T}^{m+T} (T - |t - m|) f(t) dt = c + A sin(w m + p) sinc^2(w T / 2).
  double triangle_mean(int i, double m, double h) const {
    const double x = 0.5 * w[i] * h, sinc = std::sin(x) / x;
    return c[i] + A[i] * std::sin(w[i] * m + p[i]) * sinc * sinc;
  }
  // The applied force: slowly varying too, and close to f so that the velocity stays bounded.
  static double force(int i, double t) { return (i == 0 ? 1.0 : -0.5) + 1.8 * std::sin(0.9 * t + 0.2 * i) + 0.4 * std::sin(0.5 * t); }
  static double max_dforce() { return 1.8 * 0.9 + 0.4 * 0.5; }

  void step(Measurement& m, const Vec2& F, double a, double b) const {
    for (int i = 0; i < 2; ++i) {
      const double h = b - a;
      m.q[i] += m.qd[i] * h + (F[i] * h * h / 2 - I2(i, a, b)) / M[i];
      m.qd[i] += (F[i] * h - I1(i, a, b)) / M[i];
    }
  }
};

TEST(TdeBuffer, VelocityDifferenceRecoversTheLumpedTerm) {
  // f_hat_k = F_{k-1} - M (qd_k - qd_{k-1}) / T equals the mean of f over [t_{k-1}, t_k] (the
  // interval on which F_{k-1} acted), i.e. f(t_k) - T/2 f'(t_k) + O(T^2): the tracking error is
  // bounded by T/2 max|f'| + T^2/6 max|f''|, and after removing the half-period delay by
  // T^2/6 max|f''|. Every 100 samples three samples are rejected (skip(); the held force keeps
  // acting): then f_hat is the mean of f over the whole gap.
  const ToyPlant plant;
  TdeBuffer tde(kT, AccelerationEstimate::kVelocityDifference);
  Measurement m;  // q = qd = 0 at t = 0, angles zero throughout
  Vec2 F_held = Vec2::Zero();
  double t_last = 0.0;
  int checked = 0, checked_gap = 0;
  double worst_track = 0.0;
  for (int k = 0; k <= 5000; ++k) {
    const double t = k * kT;
    if (k > 0) plant.step(m, F_held, (k - 1) * kT, t);
    const bool rejected = k % 100 >= 97;
    if (rejected) {
      tde.skip();
      continue;  // F_held keeps acting
    }
    const Vec6 qdd = tde.estimate(m);
    for (int i = kTh1; i <= kTh4; ++i) EXPECT_EQ(qdd[i], 0.0);
    if (k == 0) {
      EXPECT_EQ(qdd, Vec6::Zero());
      EXPECT_EQ(tde.previous_force(), Vec2::Zero());
    } else {
      EXPECT_EQ(tde.previous_force(), F_held);
      for (int i = 0; i < 2; ++i) {
        const double f_hat = tde.previous_force()[i] - plant.M[i] * qdd[i];
        // Against the exact mean over the interval since the last accepted sample (rounding of
        // the velocity difference: |qd| < 3, eps |qd| M / T ~ 1e-12).
        EXPECT_NEAR(f_hat, plant.mean(i, t_last, t), 1e-9) << "k " << k << " axis " << i;
        const double gap = t - t_last;
        const double bound = gap / 2 * plant.max_df(i) + gap * gap / 6 * plant.max_d2f(i);
        const double err = std::abs(f_hat - plant.f(i, t));
        EXPECT_LE(err, bound) << "k " << k;
        if (gap < 1.5 * kT) {
          worst_track = std::max(worst_track, err / (kT * plant.max_df(i)));
          const double df = plant.A[i] * plant.w[i] * std::cos(plant.w[i] * t + plant.p[i]);
          EXPECT_NEAR(f_hat, plant.f(i, t) - kT / 2 * df, kT * kT / 6 * plant.max_d2f(i) + 1e-9) << "k " << k;
          ++checked;
        } else {
          ++checked_gap;
        }
      }
    }
    const Vec2 F(ToyPlant::force(0, t), ToyPlant::force(1, t));
    tde.commit(m, F);
    F_held = F;
    t_last = t;
  }
  EXPECT_GT(checked, 9000);
  EXPECT_GT(checked_gap, 90);
  // The error is a real half-period delay (0.5 T max|f'| at worst), not a coincidence of zero.
  EXPECT_GT(worst_track, 0.45);
  EXPECT_LE(worst_track, 0.5 + 1e-6);
}

TEST(TdeBuffer, PositionSecondDifferenceRecoversTheLumpedTerm) {
  // (q_k - 2 q_{k-1} + q_{k-2}) / T^2 = ((F_{k-2} + F_{k-1}) / 2 - tri_{k-1}) / M, with tri the
  // triangle-weighted mean of f around t_{k-1}; so
  //   f_hat_k = F_{k-1} - M qdd_est = (F_{k-1} - F_{k-2}) / 2 + tri_{k-1}
  // exactly: a lag of one period, |f_hat - f(t_k)| <= T max|f'| + T/2 max|F'| + T^2 max|f''|.
  const ToyPlant plant;
  TdeBuffer tde(kT, AccelerationEstimate::kPositionSecondDifference);
  Measurement m;
  Vec2 F_prev = Vec2::Zero(), F_prev2 = Vec2::Zero();
  for (int k = 0; k <= 5000; ++k) {
    const double t = k * kT;
    if (k > 0) plant.step(m, F_prev, (k - 1) * kT, t);
    const Vec6 qdd = tde.estimate(m);
    for (int i = 0; i < 2; ++i) {
      const double f_hat = tde.previous_force()[i] - plant.M[i] * qdd[i];
      if (k == 0) {
        EXPECT_EQ(f_hat, 0.0);
      } else if (k == 1) {
        // Startup sample: not checked here (see PositionDifferenceAfterResetInMotion below).
      } else {
        // Rounding: |q| < 10, eps |q| M / T^2 ~ 4e-10.
        EXPECT_NEAR(f_hat, 0.5 * (F_prev[i] - F_prev2[i]) + plant.triangle_mean(i, t - kT, kT), 2e-8)
            << "k " << k << " axis " << i;
        const double bound = kT * plant.max_df(i) + kT / 2 * ToyPlant::max_dforce() + kT * kT * plant.max_d2f(i) + 2e-8;
        EXPECT_LE(std::abs(f_hat - plant.f(i, t)), bound) << "k " << k;
      }
    }
    const Vec2 F(ToyPlant::force(0, t), ToyPlant::force(1, t));
    tde.commit(m, F);
    F_prev2 = F_prev;
    F_prev = F;
  }
}

// LIBRARY BUG (exposed by this test, cpp/src/tde.cpp, TdeBuffer::commit, lines ~14-18, and
// TdeBuffer::estimate): on the first commit the position history is set to q_prev2 = q_prev = q_0
// ("a resting start"), so the second sample's position second difference is
// (q_1 - q_0) / T^2 = v / T for a crane moving at speed v: a fabricated acceleration of
// 0.3 / 0.002 = 150 m/s^2 at 0.3 m/s. Controller::reset() promises that "the next update() is
// treated as the first sample", and reset() is the only way out of a latched kFault, i.e.
// typically mid-motion after a sensor glitch. Measured with AsmcTde (kPositionSecondDifference,
// trolley at 0.3 m/s, reset): f_hat_1 = -146.4 N instead of -41.4 N, F_1 = -187.9 N instead of
// -82.9 N (the velocity-difference reading): a 105 N kick for one period, which the TDE then
// carries forward until the plant's response is measured. The velocity difference has no such
// problem (its first difference is over two real samples). Proposed fix: for
// kPositionSecondDifference return a zero estimate until two samples have been committed (count
// the commits; primed for this method after the second one), so that f_hat_1 = F_0 like the
// velocity method's first estimate; do not guess q_{-1}.
TEST(TdeBuffer, PositionDifferenceAfterResetInMotion) {
  TdeBuffer tde(kT, AccelerationEstimate::kPositionSecondDifference);
  auto moving = [](int k) {  // constant velocity: the true acceleration is zero
    Measurement m;
    m.q << 1.0 + 0.3 * kT * k, 2.0 - 0.2 * kT * k, 0.0, 0.0, 0.0, 0.0;
    m.qd << 0.3, -0.2, 0.0, 0.0, 0.0, 0.0;
    return m;
  };
  for (int k = 0; k < 10; ++k) {
    if (k >= 2) EXPECT_NEAR(tde.estimate(moving(k))[kX], 0.0, 1e-6) << k;  // in steady use: fine
    tde.commit(moving(k), Vec2::Zero());
  }
  tde.reset();
  EXPECT_EQ(tde.estimate(moving(10)), Vec6::Zero());
  tde.commit(moving(10), Vec2::Zero());
  const Vec6 est = tde.estimate(moving(11));
  EXPECT_NEAR(est[kX], 0.0, 1e-6) << "invented acceleration after reset() in motion (v / T = 150 m/s^2)";
  EXPECT_NEAR(est[kY], 0.0, 1e-6) << "invented acceleration after reset() in motion (v / T = -100 m/s^2)";
}

TEST(TdeBuffer, ErrorShrinksLinearlyWithThePeriod) {
  // The O(T df/dt) claim: halving T halves the worst tracking error of f_hat against f(t_k).
  const ToyPlant plant;
  double worst[2] = {0.0, 0.0};
  const double periods[2] = {0.004, 0.002};
  for (int n = 0; n < 2; ++n) {
    const double T = periods[n];
    TdeBuffer tde(T, AccelerationEstimate::kVelocityDifference);
    Measurement m;
    Vec2 F_held = Vec2::Zero();
    const int steps = static_cast<int>(std::lround(8.0 / T));
    for (int k = 0; k <= steps; ++k) {
      const double t = k * T;
      if (k > 0) plant.step(m, F_held, (k - 1) * T, t);
      const Vec6 qdd = tde.estimate(m);
      if (k > 0)
        for (int i = 0; i < 2; ++i)
          worst[n] = std::max(worst[n], std::abs(tde.previous_force()[i] - plant.M[i] * qdd[i] - plant.f(i, t)));
      F_held = Vec2(ToyPlant::force(0, t), ToyPlant::force(1, t));
      tde.commit(m, F_held);
    }
  }
  EXPECT_NEAR(worst[0] / worst[1], 2.0, 0.01);
}

}  // namespace
}  // namespace antisway

namespace antisway {
namespace {

// A host that misses deadlines never delivers some samples: the time stamps, not only the
// rejected samples, must set the span of the difference (review finding: the estimate was 3x
// too large for samples at 0, 2 and 8 ms).
TEST(TdeBuffer, MissedDeadlinesWidenTheDifferenceByTheElapsedTime) {
  const double T = 0.002, a = 1.0;
  for (auto method : {AccelerationEstimate::kVelocityDifference, AccelerationEstimate::kPositionSecondDifference}) {
    TdeBuffer tde(T, method);
    auto at = [&](double t) {
      Measurement m;
      m.q[kX] = 0.5 * a * t * t;
      m.qd[kX] = a * t;
      return m;
    };
    for (double t : {0.0, 0.002, 0.004}) {
      tde.observe_time(t);
      tde.commit(at(t), Vec2::Zero(), t);
    }
    tde.observe_time(0.010);  // 0.006 and 0.008 never arrived
    EXPECT_NEAR(tde.estimate(at(0.010))[kX], a, 1e-9) << static_cast<int>(method);
    // Less than 1.5 periods of jitter does not change the grid.
    TdeBuffer jitter(T, method);
    jitter.commit(at(0.0), Vec2::Zero(), 0.0);
    jitter.commit(at(0.002), Vec2::Zero(), 0.002);
    jitter.observe_time(0.0045);
    const Measurement m = at(0.004);
    EXPECT_NEAR(jitter.estimate(m)[kX], a, 1e-9);
  }
}

// The grid's edges: one missed sample (2 periods) is a gap of 2; 1.5 periods exactly is still
// jitter. A period of 0.25 s makes every time and ratio exact.
TEST(TdeBuffer, OneMissedSampleIsAGapAndOneAndAHalfPeriodsIsJitter) {
  const double T = 0.25;
  auto at = [](double t) {
    Measurement m;
    m.qd[kX] = t;  // constant acceleration 1
    return m;
  };
  for (const double elapsed : {2.0, 1.5, 2.75}) {
    TdeBuffer tde(T, AccelerationEstimate::kVelocityDifference);
    tde.commit(at(0.0), Vec2::Zero(), 0.0);
    tde.observe_time(elapsed * T);
    const double h = elapsed == 1.5 ? T : std::round(elapsed) * T;  // the span the estimate divides by
    EXPECT_EQ(tde.estimate(at(elapsed * T))[kX], elapsed * T / h) << elapsed;
  }
}

TEST(TdeBuffer, ControllerUsesTheTimeStampsAcrossMissedSamples) {
  // Constant trolley acceleration, samples at 0, 2 and 8 ms: the ASMC-TDE estimate is 1, not 3.
  AsmcTde c;
  ControlOutput out;
  auto at = [](double t) {
    Measurement m;
    m.q[kX] = 0.5 * t * t;
    m.qd[kX] = t;
    return m;
  };
  c.update(at(0.0), paper_ref(0.0), 0.0, out);
  c.update(at(0.002), paper_ref(0.002), 0.002, out);
  c.update(at(0.008), paper_ref(0.008), 0.008, out);
  EXPECT_NEAR(out.qdd_est[kX], 1.0, 1e-9);
}

// The force that acted: the drive's report where it is given (per axis), the commanded F_{k-1}
// where it is NaN (the paper's eq. 12).
TEST(TdeBuffer, ActingForceIsTheReportWhereGivenAndTheCommandElsewhere) {
  TdeBuffer tde(kT);
  Measurement m;
  tde.commit(m, Vec2(3.0, -4.0), 0.0);
  EXPECT_EQ(tde.acting_force(m), Vec2(3.0, -4.0));  // default: not reported
  m.applied_force = Vec2(1.5, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(tde.acting_force(m), Vec2(1.5, -4.0));
  m.applied_force = Vec2(-0.25, 2.0);
  EXPECT_EQ(tde.acting_force(m), Vec2(-0.25, 2.0));
}

// TDE-LQR models its drive (ActuatorLimit.rate_limit and lag) as the other TDE laws do: a
// command far beyond what the drive follows within a period is kept within drive_band of the
// drive's force (the same law without the drive model commands beyond it).
TEST(TdeBuffer, TdeLqrKeepsItsCommandWithinTheBandItsDriveFollows) {
  TdeLqrConfig c;
  c.limit.rate_limit = Vec2::Constant(100.0);
  c.limit.lag = Vec2::Constant(0.02);
  const double band = drive_band(0.02, 100.0, c.T);
  TdeLqr ideal{TdeLqrConfig{}}, driven{c};
  ReferenceSample r;
  r.pos = Vec2(0.5, -0.5);
  Measurement m;
  ControlOutput free_out, out;
  ideal.update(m, r, 0.0, free_out);
  driven.update(m, r, 0.0, out);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(std::abs(free_out.force[i]), 2.0 * band) << "axis " << i;
    EXPECT_LE(std::abs(out.force[i]), band + 1e-12) << "axis " << i;
  }
}

// Every TDE-based law computes f_hat from the reported force: the same sample with a report
// differing by dF from the commanded force gives f_hat (and the force) shifted by exactly w dF:
// w = 1 for every law, each told of an ideal drive, whose prediction is the command: the whole
// shortfall.
TEST(TdeBuffer, EveryTdeLawTakesTheReportedForceInFHat) {
  AsmcTde asmc;
  TdeLqr lqr;
  ShapedAsmcTde shaped{asmc_tde_defaults(), ShaperConfig{}};
  const std::vector<std::pair<Controller*, Vec2>> laws{
      {&asmc, Vec2::Ones()}, {&lqr, Vec2::Ones()}, {&shaped, Vec2::Ones()}};
  const Vec2 dF(2.0, -1.0);
  for (const auto& [c, w] : laws) {
    ASSERT_GT(w.minCoeff(), 0.0);
    ReferenceSample r;
    Measurement m;
    m.q[kTh1] = 0.05;
    ControlOutput first, plain, reported;
    c->reset();
    c->update(m, r, 0.0, first);
    m.qd[kX] = 0.01;
    c->update(m, r, kT, plain);  // the commanded F_0 stands for the applied force
    c->reset();
    c->update(Measurement{m.q, Vec6::Zero()}, r, 0.0, first);
    m.applied_force = first.force + dF;
    c->update(m, r, kT, reported);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(reported.f_hat[i] - plain.f_hat[i], w[i] * dF[i], 1e-12) << c->name() << " axis " << i;
      EXPECT_NEAR(reported.unclipped[i] - plain.unclipped[i], w[i] * dF[i], 1e-12) << c->name() << " axis " << i;
    }
  }
}

// An infinite report is a non-finite sample (NaN is "not reported").
TEST(TdeBuffer, AnInfiniteForceReportIsANonFiniteSample) {
  AsmcTde asmc;
  Measurement m;
  m.applied_force = Vec2(std::numeric_limits<double>::infinity(), 0.0);
  ControlOutput out;
  asmc.update(m, ReferenceSample{}, 0.0, out);
  EXPECT_EQ(out.fault, MeasurementFault::kNonFinite);
}

// The paper's Scenario 1 (exact state) on a drive whose only imperfection is a 2,000 N/s rate
// limit: with the commanded force in f_hat (force_measured 0) ASMC-TDE diverges; with the
// drive's report it completes (docs/controllers.md, "TDE on the applied force").
TEST(TdeBuffer, AsmcTdeOnTheReportedForceSurvivesARateLimitedDrive) {
  for (const double reported : {0.0, 1.0}) {
    AsmcTde asmc;
    SimulationConfig cfg;
    cfg.reference.moves = {paper_move()};
    cfg.initial.q << 0, 0, 0.052, 0.052, 0.052, 0.052;
    cfg.disturbance = Disturbance::paper_harmonic();
    cfg.actuator.rate_limit = Vec2::Constant(2000.0);
    cfg.sensors.force_measured = Vec2::Constant(reported);
    SimulationLog log(cfg.num_samples(kT));
    const SimulationSummary sum = simulate(cfg, asmc, log.view());
    if (reported == 0.0) {
      EXPECT_EQ(sum.status, SimulationStatus::kDiverged);
    } else {
      EXPECT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
    }
  }
}

// The controller's drive model (drive_response): an ideal drive gives the command exactly; a lag
// alone the closed form of the exponential; a large step a ramp at the rate limit.
TEST(DriveResponse, IdealLagAndRampCases) {
  const DriveResponse ideal = drive_response(3.0, 7.25, 0.0, std::numeric_limits<double>::infinity(), kT);
  EXPECT_EQ(ideal.mean, 7.25);
  EXPECT_EQ(ideal.end, 7.25);
  const double lag = 0.02, decay = 1.0 - std::exp(-kT / lag);
  const DriveResponse lagged = drive_response(0.0, 10.0, lag, std::numeric_limits<double>::infinity(), kT);
  EXPECT_NEAR(lagged.end, 10.0 * decay, 1e-12);
  EXPECT_NEAR(lagged.mean, 10.0 * (1.0 - lag / kT * decay), 1e-12);
  const DriveResponse ramp = drive_response(1.0, 1000.0, lag, 2000.0, kT);  // gap 999 N >> 2000 N/s x 20 ms
  EXPECT_NEAR(ramp.end, 1.0 + 2000.0 * kT, 1e-12);
  EXPECT_NEAR(ramp.mean, 1.0 + 2000.0 * kT / 2.0, 1e-12);
  EXPECT_EQ(drive_band(lag, 2000.0, kT), 2000.0 * (lag + kT));
}

// The model is the simulated drive's own response (Actuator, lag then rate limit per RK4 step):
// the mean over a period and the end force agree to the fine plant step's discretisation, in the
// linear, the rate-limited and the mixed regime (the ramp ends within the period).
TEST(DriveResponse, PredictsTheSimulatedDrive) {
  ActuatorConfig a;
  a.lag = Vec2(0.02, 0.0);
  a.rate_limit = Vec2(2000.0, 2000.0);
  const int substeps = 400;
  for (const double command : {10.0, 41.0, 43.0, 300.0, -5.0}) {
    Actuator drive(a, kT, substeps);
    drive.command(Vec2::Constant(command), Vec2::Zero());
    for (int k = 0; k < substeps; ++k) drive.step(Vec2::Zero());
    for (int i = 0; i < 2; ++i) {
      const DriveResponse r = drive_response(0.0, command, a.lag[i], a.rate_limit[i], kT);
      EXPECT_NEAR(r.mean, drive.mean_force()[i], 0.01) << "command " << command << " axis " << i;
      EXPECT_NEAR(r.end, drive.force()[i], 0.01) << "command " << command << " axis " << i;
    }
  }
}

// With a drive model the TDE starts from F_{k-1} + (report - predicted): a report equal to the
// model's prediction leaves the command (the force in flight is delivered later), a shortfall
// is taken off whole; without a report, F_{k-1}.
TEST(TdeBuffer, DriveModelTakesOffWhatTheDriveDidNotDeliverAsPredicted) {
  TdeBuffer tde(kT);
  tde.set_drive(Vec2::Constant(2000.0), Vec2::Constant(0.02));
  Measurement m;
  tde.commit(m, Vec2(10.0, -300.0), 0.0);
  const DriveResponse x = drive_response(0.0, 10.0, 0.02, 2000.0, kT), y = drive_response(0.0, -300.0, 0.02, 2000.0, kT);
  EXPECT_EQ(tde.acting_force(m), Vec2(10.0, -300.0));  // not reported
  m.applied_force = Vec2(x.mean, y.mean);
  EXPECT_EQ(tde.acting_force(m), Vec2(10.0, -300.0));
  m.applied_force = Vec2(x.mean - 1.5, y.mean + 2.0);
  EXPECT_NEAR(tde.acting_force(m)[0], 10.0 - 1.5, 1e-12);
  EXPECT_NEAR(tde.acting_force(m)[1], -300.0 + 2.0, 1e-12);
  // The drive's force the model holds is corrected by the same report.
  EXPECT_NEAR(tde.drive_force(m)[0], x.end - 1.5, 1e-12);
}

// admissible() keeps the command within rate (lag + T) of the drive's force, so that the command
// the TDE integrates is one the drive follows (no windup against its rate limit).
TEST(TdeBuffer, AdmissibleKeepsTheCommandWithinTheDriveBand) {
  TdeBuffer tde(kT);
  Measurement m;
  EXPECT_EQ(tde.admissible(m, Vec2(1e6, -1e6)), Vec2(1e6, -1e6));  // no drive model
  tde.set_drive(Vec2(2000.0, std::numeric_limits<double>::infinity()), Vec2(0.02, 0.02));
  tde.commit(m, Vec2::Zero(), 0.0);
  const Vec2 f = tde.admissible(m, Vec2(1e6, -1e6));
  EXPECT_NEAR(f[0], drive_band(0.02, 2000.0, kT), 1e-12);
  EXPECT_EQ(f[1], -1e6);  // no rate limit on y
}

// The law's switching on a rate-limited drive: a boundary layer of at least m Lambda^2 / R per
// axis; on an ideal drive the configuration's switching unchanged (sign on the paper's crane).
TEST(SlidingMode, DriveSwitchingLayerFollowsTheRateLimit) {
  SlidingModeConfig c = smc_sac_defaults();
  SwitchingLaw law = drive_switching(c);
  EXPECT_EQ(law.kind, Switching::kSign);
  EXPECT_EQ(law.boundary_layer, c.boundary_layer);
  c.limit.rate_limit = Vec2(std::numeric_limits<double>::infinity(), 2000.0);
  law = drive_switching(c);
  EXPECT_EQ(law.kind, Switching::kSaturation);
  EXPECT_EQ(law.boundary_layer[0], 0.0);  // sat with a zero layer: sign(s) on x
  EXPECT_NEAR(law.boundary_layer[1], moving_mass(c.nominal, 1) * 13.0 * 13.0 / 2000.0, 1e-12);
  EXPECT_EQ(switching_term(Vec2(0.0, 0.0), law.kind, law.boundary_layer), Vec2(0.0, 0.0));
  EXPECT_EQ(switching_term(Vec2(-1e-9, 0.0), law.kind, law.boundary_layer)[0], -1.0);
  c.limit.lag = Vec2(0.02, 0.05);  // 1 / (4 lag) = 12.5 and 5 1/s: x gets 10 / (12.5 - 5), y none
  law = drive_switching(c);
  EXPECT_NEAR(law.boundary_layer[0], 10.0 / 7.5, 1e-12);
  EXPECT_EQ(law.boundary_layer[1], std::numeric_limits<double>::infinity());
  EXPECT_EQ(switching_term(Vec2(1.0, 1.0), law.kind, law.boundary_layer), Vec2(0.75, 0.0));
}

// Through the TDE (ASMC-TDE) the whole surface loop K + Lambda / phi is held to the drive's
// limit min(1 / (4 lag), R / (m Lambda)); the direct rules (SMC-SAC) hold only the switching's
// own rate Lambda / phi to R / (m Lambda).
TEST(SlidingMode, ThroughTheTdeTheWholeSurfaceLoopIsHeldToTheDrive) {
  SlidingModeConfig c = asmc_tde_defaults();
  c.limit.rate_limit = Vec2(2000.0, 2000.0);
  const double mx = moving_mass(c.nominal, 0), my = moving_mass(c.nominal, 1);
  const Vec2 limit = drive_surface_limit(c);
  EXPECT_NEAR(limit[0], 2000.0 / (mx * 1.5), 1e-12);
  EXPECT_NEAR(limit[1], 2000.0 / (my * 2.5), 1e-12);
  const SwitchingLaw law = drive_switching(c, SurfaceLoop::kThroughTde);
  EXPECT_EQ(law.kind, Switching::kSaturation);
  EXPECT_NEAR(law.boundary_layer[0], 1.5 / (limit[0] - 5.0), 1e-12);
  EXPECT_NEAR(law.boundary_layer[1], 2.5 / (limit[1] - 10.0), 1e-12);
  const Vec2 k = surface_rate(c, SurfaceLoop::kThroughTde), direct = surface_rate(c);
  EXPECT_NEAR(k[0], limit[0], 1e-9);
  EXPECT_NEAR(k[1], limit[1], 1e-9);
  EXPECT_NEAR(direct[1], 10.0 + 2000.0 / (my * 2.5), 1e-9);  // K + R / (m Lambda): above the limit
  c.limit.lag = Vec2(0.04, 0.04);  // 1 / (4 lag) = 6.25 1/s: K_y = 10 alone exceeds it, no switching
  const SwitchingLaw lagged = drive_switching(c, SurfaceLoop::kThroughTde);
  EXPECT_NEAR(lagged.boundary_layer[0], 1.5 / (6.25 - 5.0), 1e-12);
  EXPECT_EQ(lagged.boundary_layer[1], std::numeric_limits<double>::infinity());
  // the ideal drive: the configuration's switching (the paper's sign)
  EXPECT_EQ(drive_switching(asmc_tde_defaults(), SurfaceLoop::kThroughTde).kind, Switching::kSign);
}

// Scenario 1's initial swing and disturbance (exact state, no move) on the industrial drive (20 ms
// lag and 2,000 N/s): SMC-SAC (model) diverges on it; told its drive, it completes.
TEST(SlidingMode, SmcSacModelKnowingItsDriveSurvivesTheIndustrialDrive) {
  for (const bool told : {false, true}) {
    SlidingModeConfig c = smc_sac_defaults();
    if (told) {
      c.limit.rate_limit = Vec2::Constant(2000.0);
      c.limit.lag = Vec2::Constant(0.02);
    }
    SmcSac law(SmcSacReading::kModel, c);
    SimulationConfig cfg;  // no move: the initial swing damped at the start
    cfg.duration = 6.0;
    cfg.initial.q << 0, 0, 0.052, 0.052, 0.052, 0.052;
    cfg.disturbance = Disturbance::paper_harmonic();
    cfg.actuator.rate_limit = Vec2::Constant(2000.0);
    cfg.actuator.lag = Vec2::Constant(0.02);
    SimulationLog log(cfg.num_samples(kT));
    const SimulationSummary sum = simulate(cfg, law, log.view());
    EXPECT_EQ(sum.status, told ? SimulationStatus::kCompleted : SimulationStatus::kDiverged) << "told " << told;
  }
}

}  // namespace
}  // namespace antisway
