// The controllers of section 3 (ASMC-TDE, eq. 7-12) and the SMC-SAC baseline (eq. 25): sign
// conventions of e and s on hand-made measurements, the control laws against forces computed by
// hand from the equations, the switching functions, the fault policy and the actuator limit.
//
// "By hand" means: the expected values are computed here from the paper's equations with plain
// scalar arithmetic and the Table 1 gains written as literals, never with the library's helpers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/design.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {
using namespace antisway::test;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Table 1.
constexpr double kT = 0.002;
constexpr double kGamma[2] = {12.0, 15.0};
constexpr double kM = 0.7;
constexpr double kLambda[2] = {1.5, 2.5};
constexpr double kK[2] = {5.0, 10.0};
constexpr double kLambdaS[2] = {10.0, 13.0};  // SMC-SAC
constexpr double kKS[2] = {5.0, 10.0};
constexpr double kL1 = 1.0, kL2 = 0.2;        // nominal lengths (section 4)

double sgn(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }

// Eq. 23-24 from (0, 0) to (3, 3), T_x = 30 s, T_y = 20 s, written out monomial by monomial.
struct HandRef {
  double pos[2], vel[2], acc[2];
};
HandRef hand_reference(double t) {
  HandRef r{};
  const double xd[2] = {3.0, 3.0}, Tr[2] = {30.0, 20.0};
  for (int i = 0; i < 2; ++i) {
    const double tau = t / Tr[i];
    if (tau >= 1.0) {
      r.pos[i] = xd[i];
      continue;
    }
    r.pos[i] = xd[i] * (10 * tau * tau * tau - 15 * tau * tau * tau * tau + 6 * tau * tau * tau * tau * tau);
    r.vel[i] = xd[i] / Tr[i] * (30 * tau * tau - 60 * tau * tau * tau + 30 * tau * tau * tau * tau);
    r.acc[i] = xd[i] / (Tr[i] * Tr[i]) * (60 * tau - 180 * tau * tau + 120 * tau * tau * tau);
  }
  return r;
}

// e, ed, s of eq. 7-8 for axis i (x: th1, th3; y: th2, th4).
struct HandSurface {
  double e, ed, s, e_a;
};
HandSurface hand_surface(const Measurement& m, const HandRef& r, int i, double l1 = kL1, double l2 = kL2,
                         const double* gamma = kGamma) {
  HandSurface h;
  const double q_lu = l1 * m.q[2 + i] + l2 * m.q[4 + i];
  const double qd_lu = l1 * m.qd[2 + i] + l2 * m.qd[4 + i];
  h.e_a = m.q[i] - r.pos[i];
  h.e = m.q[i] - r.pos[i] - q_lu;
  h.ed = m.qd[i] - r.vel[i] - qd_lu;
  h.s = h.ed + gamma[i] * h.e;
  return h;
}

void expect_rel(double actual, double expected, double rel, const char* what) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << what;
  EXPECT_NE(expected, 0.0) << what << ": choose inputs that make this non-zero";
}

// Two successive measurements with every coordinate moving (chosen by hand).
Measurement meas0() {
  Measurement m;
  m.q << 0.40, 1.60, 0.020, -0.015, 0.030, -0.010;
  m.qd << 0.10, 0.20, 0.05, -0.02, 0.08, 0.01;
  return m;
}
Measurement meas1() {
  Measurement m;
  m.q << 0.4002, 1.6004, 0.0201, -0.01504, 0.03016, -0.00998;
  m.qd << 0.1012, 0.1985, 0.0470, -0.0190, 0.0750, 0.0125;
  return m;
}
constexpr double kT0 = 7.0, kT1 = 7.0 + kT;  // mid-motion on both axes, qdd_r != 0

// ---------------------------------------------------------------- eq. 7-8

TEST(SlidingSurface, SignConventionsOnAHandMadeMeasurement) {
  // l1 = 1.3, l2 = 0.4 (distinct, so that swapping them is caught), Gamma = (12, 15).
  Measurement m;
  m.q << 1.0, 2.0, 0.1, -0.2, 0.3, 0.05;
  m.qd << 0.5, -0.25, 0.2, 0.1, -0.3, 0.4;
  ReferenceSample r;
  r.pos = Vec2(0.6, 1.5);
  r.vel = Vec2(0.3, -0.1);
  r.acc = Vec2(7.0, 8.0);  // not part of e or s
  // q_lu  = (1.3*0.1 + 0.4*0.3, 1.3*(-0.2) + 0.4*0.05) = (0.25, -0.24)
  // e_a   = (1.0 - 0.6, 2.0 - 1.5)                     = (0.4, 0.5)
  // e     = e_a - q_lu                                  = (0.15, 0.74)
  // qd_lu = (1.3*0.2 + 0.4*(-0.3), 1.3*0.1 + 0.4*0.4)   = (0.14, 0.29)
  // ed    = (0.5 - 0.3 - 0.14, -0.25 + 0.1 - 0.29)      = (0.06, -0.44)
  // s     = ed + Gamma e = (0.06 + 12*0.15, -0.44 + 15*0.74) = (1.86, 10.66)
  const SurfaceTerms st = sliding_surface(m, r, Vec2(12.0, 15.0), 1.3, 0.4);
  EXPECT_NEAR(st.e_a[0], 0.4, 1e-15);
  EXPECT_NEAR(st.e_a[1], 0.5, 1e-15);
  EXPECT_NEAR(st.e[0], 0.15, 1e-15);
  EXPECT_NEAR(st.e[1], 0.74, 1e-15);
  EXPECT_NEAR(st.ed[0], 0.06, 1e-15);
  EXPECT_NEAR(st.ed[1], -0.44, 1e-15);
  EXPECT_NEAR(st.s[0], 1.86, 1e-14);
  EXPECT_NEAR(st.s[1], 10.66, 1e-14);
  const Vec2 qlu = lumped_swing(m.q, 1.3, 0.4);
  EXPECT_NEAR(qlu[0], 0.25, 1e-15);
  EXPECT_NEAR(qlu[1], -0.24, 1e-15);
}

TEST(SlidingSurface, ControllerReportsTheSameTermsAndPushesTowardsThePayload) {
  // A trolley exactly on its reference at rest (t < 0 holds the start) with the payload swung
  // towards +x and +y: q_lu > 0 so e = -q_lu < 0 and s = Gamma e < 0, and eq. 10 commands a
  // positive force on both axes (move under the load). A trolley ahead of the reference with no
  // swing: e > 0, s > 0, negative force.
  AsmcTde c;
  ControlOutput out;
  Measurement m;
  m.q << 0.0, 0.0, 0.05, 0.04, 0.06, 0.02;
  c.update(m, paper_ref(0.0), 0.0, out);
  EXPECT_LT(out.e[0], 0.0);
  EXPECT_LT(out.e[1], 0.0);
  EXPECT_NEAR(out.e[0], -(kL1 * 0.05 + kL2 * 0.06), 1e-16);
  EXPECT_NEAR(out.e[1], -(kL1 * 0.04 + kL2 * 0.02), 1e-16);
  EXPECT_EQ(out.e_a, Vec2::Zero());
  EXPECT_NEAR(out.s[0], kGamma[0] * out.e[0], 1e-16);
  EXPECT_NEAR(out.s[1], kGamma[1] * out.e[1], 1e-16);
  EXPECT_GT(out.force[0], 0.0);
  EXPECT_GT(out.force[1], 0.0);
  c.reset();
  Measurement ahead;
  ahead.q << 0.3, 0.2, 0.0, 0.0, 0.0, 0.0;
  c.update(ahead, paper_ref(0.0), 0.0, out);
  EXPECT_GT(out.s[0], 0.0);
  EXPECT_GT(out.s[1], 0.0);
  EXPECT_LT(out.force[0], 0.0);
  EXPECT_LT(out.force[1], 0.0);
}

// ---------------------------------------------------------------- eq. 10-12 by hand

TEST(AsmcTde, DefaultsAreTable1) {
  const SlidingModeConfig c = asmc_tde_defaults();
  EXPECT_EQ(c.Gamma, Vec2(12.0, 15.0));
  EXPECT_EQ(c.M_const, Vec2(0.7, 0.7));
  EXPECT_EQ(c.Lambda, Vec2(1.5, 2.5));
  EXPECT_EQ(c.K, Vec2(5.0, 10.0));
  EXPECT_EQ(c.T, 0.002);
  EXPECT_EQ(c.switching, Switching::kSign);
  const SlidingModeConfig s = smc_sac_defaults();
  EXPECT_EQ(s.Lambda, Vec2(10.0, 13.0));
  EXPECT_EQ(s.K, Vec2(5.0, 10.0));
  EXPECT_EQ(s.Gamma, Vec2(12.0, 15.0));
  EXPECT_EQ(s.M_const, Vec2(0.7, 0.7));
}

TEST(AsmcTde, TwoUpdatesMatchEquations10To12ByHand) {
  AsmcTde c;
  ControlOutput out;
  const Measurement m0 = meas0(), m1 = meas1();
  const HandRef r0 = hand_reference(kT0), r1 = hand_reference(kT1);

  // Sample 0: no history, qdd_est = 0, F_{-1} = 0 -> f_hat = 0, qdd_lu = 0.
  ASSERT_EQ(c.update(m0, paper_ref(kT0), kT0, out), ControlStatus::kOk);
  double F0[2];
  for (int i = 0; i < 2; ++i) {
    const HandSurface h = hand_surface(m0, r0, i);
    const double qdd_ac = r0.acc[i] + 0.0 - kGamma[i] * h.ed;
    F0[i] = 0.0 + kM * (qdd_ac - kLambda[i] * sgn(h.s) - kK[i] * h.s);
    expect_rel(out.force[i], F0[i], 1e-12, "F0");
    expect_rel(out.unclipped[i], F0[i], 1e-12, "unclipped F0");
    expect_rel(out.s[i], h.s, 1e-12, "s0");
    expect_rel(out.e[i], h.e, 1e-12, "e0");
    expect_rel(out.e_a[i], h.e_a, 1e-12, "e_a0");
    EXPECT_EQ(out.f_hat[i], 0.0);
    expect_rel(out.reference.pos[i], r0.pos[i], 1e-13, "x_r");
    expect_rel(out.reference.vel[i], r0.vel[i], 1e-13, "xd_r");
    expect_rel(out.reference.acc[i], r0.acc[i], 1e-13, "xdd_r");
  }
  EXPECT_EQ(out.qdd_est, Vec6::Zero());

  // Sample 1: qdd_est = (qd_1 - qd_0) / T; f_hat = F_0 - M qdd_a; qdd_lu from the angular part.
  ASSERT_EQ(c.update(m1, paper_ref(kT1), kT1, out), ControlStatus::kOk);
  double qdd[6];
  for (int j = 0; j < 6; ++j) {
    qdd[j] = (m1.qd[j] - m0.qd[j]) / kT;
    expect_rel(out.qdd_est[j], qdd[j], 1e-12, "qdd_est");
  }
  for (int i = 0; i < 2; ++i) {
    const HandSurface h = hand_surface(m1, r1, i);
    const double f_hat = F0[i] - kM * qdd[i];                       // eq. 12
    const double qdd_lu = kL1 * qdd[2 + i] + kL2 * qdd[4 + i];
    const double qdd_ac = r1.acc[i] + qdd_lu - kGamma[i] * h.ed;    // eq. 9
    const double F1 = f_hat + kM * (qdd_ac - kLambda[i] * sgn(h.s) - kK[i] * h.s);  // eq. 10
    expect_rel(out.f_hat[i], f_hat, 1e-12, "f_hat1");
    expect_rel(out.force[i], F1, 1e-12, "F1");
    expect_rel(out.s[i], h.s, 1e-12, "s1");
    expect_rel(out.e[i], h.e, 1e-12, "e1");
  }
}

TEST(AsmcTde, PositionSecondDifferenceThirdUpdateByHand) {
  SlidingModeConfig cfg = asmc_tde_defaults();
  cfg.acceleration = AccelerationEstimate::kPositionSecondDifference;
  AsmcTde c(cfg);
  ControlOutput out;
  Measurement m2 = meas1();
  m2.q << 0.40041, 1.60079, 0.02019, -0.015075, 0.03031, -0.009955;
  const Measurement ms[3] = {meas0(), meas1(), m2};
  double F_prev[2] = {0.0, 0.0};
  for (int k = 0; k < 3; ++k) {
    const double t = kT0 + k * kT;
    ASSERT_EQ(c.update(ms[k], paper_ref(t), t, out), ControlStatus::kOk);
    if (k == 1) {
      // The startup estimate is not checked here (see TdeBuffer.PositionDifferenceAfterResetInMotion);
      // sample 2 below uses the force the controller actually applied at sample 1.
      for (int i = 0; i < 2; ++i) F_prev[i] = out.force[i];
      continue;
    }
    double qdd[6];
    for (int j = 0; j < 6; ++j) {
      qdd[j] = k == 0 ? 0.0 : (ms[2].q[j] - 2 * ms[1].q[j] + ms[0].q[j]) / (kT * kT);
      EXPECT_NEAR(out.qdd_est[j], qdd[j], 1e-9 * std::max(1.0, std::abs(qdd[j]))) << "k " << k << " j " << j;
    }
    const HandRef r = hand_reference(t);
    for (int i = 0; i < 2; ++i) {
      const HandSurface h = hand_surface(ms[k], r, i);
      const double f_hat = F_prev[i] - kM * qdd[i];
      const double qdd_lu = kL1 * qdd[2 + i] + kL2 * qdd[4 + i];
      const double F = f_hat + kM * (r.acc[i] + qdd_lu - kGamma[i] * h.ed - kLambda[i] * sgn(h.s) - kK[i] * h.s);
      // The second difference of positions ~1 divided by T^2 amplifies their rounding (~1e-16 / 4e-6).
      EXPECT_NEAR(out.force[i], F, 1e-9 * std::abs(F)) << "k " << k;
      F_prev[i] = out.force[i];
    }
  }
}

TEST(SmcSac, PlainReadingTwoUpdatesByHand) {
  // F = M_const u, u = qdd_r + qdd_lu_est - Gamma ed - Lambda_s sign(s) - K_s s; f_hat = 0; the
  // previous force is not used.
  SmcSac c(SmcSacReading::kPlain);
  EXPECT_STREQ(c.name(), "smc_sac_plain");
  ControlOutput out;
  const Measurement m0 = meas0(), m1 = meas1();
  ASSERT_EQ(c.update(m0, paper_ref(kT0), kT0, out), ControlStatus::kOk);
  const HandRef r0 = hand_reference(kT0), r1 = hand_reference(kT1);
  for (int i = 0; i < 2; ++i) {
    const HandSurface h = hand_surface(m0, r0, i);
    const double F0 = kM * (r0.acc[i] + 0.0 - kGamma[i] * h.ed - kLambdaS[i] * sgn(h.s) - kKS[i] * h.s);
    expect_rel(out.force[i], F0, 1e-12, "plain F0");
    EXPECT_EQ(out.f_hat[i], 0.0);
  }
  ASSERT_EQ(c.update(m1, paper_ref(kT1), kT1, out), ControlStatus::kOk);
  for (int i = 0; i < 2; ++i) {
    const HandSurface h = hand_surface(m1, r1, i);
    const double qdd_lu = kL1 * (m1.qd[2 + i] - m0.qd[2 + i]) / kT + kL2 * (m1.qd[4 + i] - m0.qd[4 + i]) / kT;
    const double F1 = kM * (r1.acc[i] + qdd_lu - kGamma[i] * h.ed - kLambdaS[i] * sgn(h.s) - kKS[i] * h.s);
    expect_rel(out.force[i], F1, 1e-12, "plain F1");
    expect_rel(out.s[i], h.s, 1e-12, "plain s1");
    EXPECT_EQ(out.f_hat[i], 0.0);
  }
}

TEST(SmcSac, ModelReadingEnforcesTheSurfaceDynamicsOfTheNominalModel) {
  // kModel: F is the force for which the nominal model's accelerations satisfy
  //   qdd_a - qdd_lu(qdd) = qdd_r - Gamma ed - Lambda_s sign(s) - K_s s   (= w)
  // at the sample (no disturbance in the model). Checked with the plant model itself.
  SmcSac c(SmcSacReading::kModel);
  EXPECT_STREQ(c.name(), "smc_sac_model");
  const CraneParams nominal;
  ControlOutput out;
  const Measurement ms[2] = {meas0(), meas1()};
  for (int k = 0; k < 2; ++k) {
    const double t = kT0 + k * kT;
    ASSERT_EQ(c.update(ms[k], paper_ref(t), t, out), ControlStatus::kOk);
    Vec6 qdd;
    ASSERT_EQ(forward_dynamics(nominal, ms[k].q, ms[k].qd, out.force, Vec6::Zero(), qdd), DynamicsStatus::kOk);
    const HandRef r = hand_reference(t);
    for (int i = 0; i < 2; ++i) {
      const HandSurface h = hand_surface(ms[k], r, i);
      const double w = r.acc[i] - kGamma[i] * h.ed - kLambdaS[i] * sgn(h.s) - kKS[i] * h.s;
      const double lhs = qdd[i] - (kL1 * qdd[2 + i] + kL2 * qdd[4 + i]);
      EXPECT_NEAR(lhs, w, 1e-10 * std::max(1.0, std::abs(w))) << "k " << k << " axis " << i;
      // f_hat: the lumped term of eq. 6 as the model sees it, F - M_const qdd_a.
      EXPECT_NEAR(out.f_hat[i], out.force[i] - kM * qdd[i], 1e-9 * std::max(1.0, std::abs(out.force[i])));
    }
  }
}

// The model reading solves (P X_F) F = w - P qdd_0 only where P X_F is clearly regular:
// |det| > 1e-12 max|a_ij|^2. P X_F is singular only near the edge of the angle chart; a search
// over the angles found this attitude (th4 about -85 deg), where det changes sign along th4 (its
// scale max|a_ij| is 0.15 there, so the scale matters). The test computes the relative
// determinant itself from force_response and puts the state on either side of the threshold.
TEST(SmcSac, ModelReadingRefusesANearlySingularForceMapAtItsThreshold) {
  const CraneParams p;
  auto state = [](double th4) {
    Measurement m;
    m.q << 0.4, 1.6, 0.527992, 0.945224, 1.362191, th4;
    m.qd = Vec6::Zero();
    return m;
  };
  auto relative_det = [&](double th4) {
    Eigen::Matrix<double, 6, 2> X_F;
    Vec6 qdd_0;
    EXPECT_EQ(force_response(p, state(th4).q, Vec6::Zero(), X_F, qdd_0), DynamicsStatus::kOk);
    Mat2 A;
    for (int j = 0; j < 2; ++j)
      A.col(j) = Vec2(X_F(kX, j) - p.l1 * X_F(kTh1, j) - p.l2 * X_F(kTh3, j),
                      X_F(kY, j) - p.l1 * X_F(kTh2, j) - p.l2 * X_F(kTh4, j));
    const double scale = A.cwiseAbs().maxCoeff();
    return (A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0)) / (scale * scale);
  };
  // The relative determinant rises through 0 on [-1.4907, -1.4807] (slope about 5 per rad):
  // bisect to the th4 where it equals `target`.
  ASSERT_LT(relative_det(-1.4907), -1e-3);
  ASSERT_GT(relative_det(-1.4807), 1e-3);
  auto where = [&](double target) {
    double lo = -1.4907, hi = -1.4807;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (relative_det(mid) < target ? lo : hi) = mid;
    }
    return hi;
  };
  struct Case {
    double relative_det;
    bool accepted;
  };
  for (const Case& k : {Case{1.3e-12, true}, Case{-1.3e-12, true}, Case{0.7e-12, false}, Case{-0.7e-12, false}}) {
    const double th4 = where(k.relative_det);
    EXPECT_NEAR(relative_det(th4), k.relative_det, 0.05e-12);
    SmcSac c(SmcSacReading::kModel);
    ControlOutput out;
    const ControlStatus status = c.update(state(th4), paper_ref(kT0), kT0, out);
    if (k.accepted) {
      EXPECT_EQ(out.fault, MeasurementFault::kNone) << "relative det " << k.relative_det;
      EXPECT_NE(status, ControlStatus::kHoldingForce);
      EXPECT_TRUE(out.force.allFinite());
    } else {
      EXPECT_EQ(out.fault, MeasurementFault::kModelSingular) << "relative det " << k.relative_det;
      EXPECT_EQ(status, ControlStatus::kHoldingForce);
    }
  }
}

// Where the nominal mass matrix itself is singular (th2 at the edge of the angle chart, which a
// FaultPolicy may admit up to just below pi/2), the model reading has no force to solve for:
// the sample is rejected as kModelSingular, never answered with an unset force.
TEST(SmcSac, ModelReadingRejectsASampleWhereTheNominalMassMatrixIsSingular) {
  SlidingModeConfig cfg = smc_sac_defaults();
  const double edge = std::nextafter(1.5707963267948966, 0.0);
  cfg.faults.max_abs_angle = edge;
  Measurement m = meas0();
  m.q[kTh2] = edge;
  Eigen::Matrix<double, 6, 2> X_F;
  Vec6 qdd_0;
  ASSERT_EQ(force_response(cfg.nominal, m.q, m.qd, X_F, qdd_0), DynamicsStatus::kSingularMassMatrix);
  SmcSac c(SmcSacReading::kModel, cfg);
  ControlOutput out;
  EXPECT_EQ(c.update(m, paper_ref(kT0), kT0, out), ControlStatus::kHoldingForce);
  EXPECT_EQ(out.fault, MeasurementFault::kModelSingular);
  EXPECT_EQ(out.force, Vec2::Zero());  // nothing valid to hold yet
  // The plain reading needs no model: the same sample is a valid one for it.
  SmcSac plain(SmcSacReading::kPlain, cfg);
  EXPECT_EQ(plain.update(m, paper_ref(kT0), kT0, out), ControlStatus::kOk);
  EXPECT_EQ(out.fault, MeasurementFault::kNone);
}

// ---------------------------------------------------------------- switching

TEST(Switching, SignAndSaturation) {
  const Vec2 phi(0.05, 0.08);
  EXPECT_EQ(switching_term(Vec2(0.3, -1e-300), Switching::kSign, phi), Vec2(1.0, -1.0));
  EXPECT_EQ(switching_term(Vec2(0.0, -0.0), Switching::kSign, phi), Vec2(0.0, 0.0));  // sign(0) = 0
  const Vec2 in = switching_term(Vec2(0.02, -0.06), Switching::kSaturation, phi);
  EXPECT_NEAR(in[0], 0.4, 1e-15);
  EXPECT_NEAR(in[1], -0.75, 1e-15);
  EXPECT_EQ(switching_term(Vec2(0.5, -3.0), Switching::kSaturation, phi), Vec2(1.0, -1.0));
  EXPECT_EQ(switching_term(Vec2(0.05, -0.08), Switching::kSaturation, phi), Vec2(1.0, -1.0));  // at the edge
  // Just outside the layer (|s| / phi = 1.2 and 1.25) it is already saturated.
  EXPECT_EQ(switching_term(Vec2(0.06, -0.1), Switching::kSaturation, phi), Vec2(1.0, -1.0));
  EXPECT_EQ(switching_term(Vec2(-0.06, 0.1), Switching::kSaturation, phi), Vec2(-1.0, 1.0));
}

TEST(AsmcTde, SaturationSwitchingInsideAndOutsideTheBoundaryLayer) {
  // First samples only (f_hat = 0, qdd_lu = 0): F = M (qdd_r - Gamma ed - Lambda sat(s/phi) - K s).
  SlidingModeConfig cfg = asmc_tde_defaults();
  cfg.switching = Switching::kSaturation;
  cfg.boundary_layer = Vec2(0.05, 0.08);
  AsmcTde c(cfg);
  const HandRef r = hand_reference(kT0);
  // Design the measurement from the wanted errors: (e, ed) = (0.001, 0.002) on x -> s_x = 0.014
  // (inside the layer, sat = 0.28); (0.2, 0.1) on y -> s_y = 3.1 (outside, sat = 1). Then the
  // mirror image (s_x = -0.014 inside, s_y = -3.1 outside).
  for (double sign : {1.0, -1.0}) {
    Measurement m;
    m.q << 0.0, 0.0, 0.01, -0.02, 0.03, 0.015;
    m.qd << 0.0, 0.0, 0.02, 0.01, -0.04, 0.05;
    const double e[2] = {0.001 * sign, 0.2 * sign}, ed[2] = {0.002 * sign, 0.1 * sign};
    for (int i = 0; i < 2; ++i) {
      m.q[i] = r.pos[i] + kL1 * m.q[2 + i] + kL2 * m.q[4 + i] + e[i];
      m.qd[i] = r.vel[i] + kL1 * m.qd[2 + i] + kL2 * m.qd[4 + i] + ed[i];
    }
    c.reset();
    ControlOutput out;
    ASSERT_EQ(c.update(m, paper_ref(kT0), kT0, out), ControlStatus::kOk);
    const double phi[2] = {0.05, 0.08};
    for (int i = 0; i < 2; ++i) {
      const HandSurface h = hand_surface(m, r, i);
      EXPECT_NEAR(h.s, sign * (i == 0 ? 0.014 : 3.1), 1e-12);
      const double sat = std::max(-1.0, std::min(1.0, h.s / phi[i]));
      EXPECT_NEAR(sat, i == 0 ? 0.28 * sign : sign, 1e-9);
      const double F = kM * (r.acc[i] - kGamma[i] * h.ed - kLambda[i] * sat - kK[i] * h.s);
      expect_rel(out.force[i], F, 1e-12, "saturation F");
    }
  }
}

// ---------------------------------------------------------------- fault policy

// A smooth valid measurement for sample k.
Measurement valid_sample(int k) {
  const double t = kT * k;
  Measurement m;
  m.q << 0.2 + 0.1 * t, 0.1 + 0.05 * t, 0.03 * std::sin(3 * t), 0.02 * std::cos(3 * t), 0.03 * std::sin(4 * t),
      0.01 * std::cos(2 * t);
  m.qd << 0.1, 0.05, 0.09 * std::cos(3 * t), -0.06 * std::sin(3 * t), 0.12 * std::cos(4 * t), -0.02 * std::sin(2 * t);
  return m;
}

void expect_finite(const ControlOutput& out) {
  EXPECT_TRUE(out.force.allFinite()) << out.force.transpose();
}

TEST(FaultPolicy, HoldThenLatchThenReset) {
  AsmcTde c;  // max_hold_samples = 5
  ASSERT_EQ(c.config().faults.max_hold_samples, 5);
  ControlOutput out;
  for (int k = 0; k < 5; ++k) ASSERT_EQ(c.update(valid_sample(k), paper_ref(k * kT), k * kT, out), ControlStatus::kOk);
  const Vec2 F_last = out.force;
  const double t_last = 4 * kT;
  ASSERT_NE(F_last, Vec2::Zero());

  struct Bad {
    Measurement m;
    double t;
    MeasurementFault why;
    const char* what;
  };
  Measurement nan_q = valid_sample(5), inf_qd = valid_sample(6), huge = valid_sample(7), ok8 = valid_sample(8);
  nan_q.q[kTh3] = kNaN;
  inf_qd.qd[kY] = -kInf;
  huge.q[kX] = 1e300;
  const Bad bad[5] = {
      {nan_q, 5 * kT, MeasurementFault::kNonFinite, "NaN angle"},
      {inf_qd, 6 * kT, MeasurementFault::kNonFinite, "Inf velocity"},
      {huge, 7 * kT, MeasurementFault::kOutOfRange, "1e300 position"},
      {ok8, t_last - 3 * kT, MeasurementFault::kTimeNotIncreasing, "time going backwards"},
      {ok8, t_last, MeasurementFault::kTimeNotIncreasing, "repeated time"},
  };
  for (const Bad& b : bad) {
    EXPECT_EQ(c.update(b.m, paper_ref(b.t), b.t, out), ControlStatus::kHoldingForce) << b.what;
    EXPECT_EQ(out.status, ControlStatus::kHoldingForce) << b.what;
    EXPECT_EQ(out.fault, b.why) << b.what;
    EXPECT_EQ(out.force, F_last) << b.what;  // the last valid force, bit for bit
    expect_finite(out);
  }
  // The sixth consecutive invalid sample (a NaN time) latches the fault: zero force.
  EXPECT_EQ(c.update(ok8, paper_ref(kNaN), kNaN, out), ControlStatus::kFault);
  EXPECT_EQ(out.force, Vec2::Zero());
  EXPECT_EQ(out.fault, MeasurementFault::kNonFinite);
  // Latched: even valid samples give kFault and zero force until reset().
  for (int k = 9; k < 20; ++k) {
    EXPECT_EQ(c.update(valid_sample(k), paper_ref(k * kT), k * kT, out), ControlStatus::kFault) << k;
    EXPECT_EQ(out.force, Vec2::Zero());
  }
  // reset(): the next valid sample is a first sample again (zero estimate, F_{-1} = 0): it gives
  // exactly what a fresh controller gives, even at an earlier time.
  c.reset();
  AsmcTde fresh;
  ControlOutput ref;
  EXPECT_EQ(c.update(valid_sample(3), paper_ref(3 * kT), 3 * kT, out), ControlStatus::kOk);
  fresh.update(valid_sample(3), paper_ref(3 * kT), 3 * kT, ref);
  EXPECT_EQ(out.force, ref.force);
  EXPECT_EQ(out.f_hat, Vec2::Zero());
  EXPECT_EQ(out.fault, MeasurementFault::kNone);
  EXPECT_EQ(c.update(valid_sample(4), paper_ref(4 * kT), 4 * kT, out), ControlStatus::kOk);
  fresh.update(valid_sample(4), paper_ref(4 * kT), 4 * kT, ref);
  EXPECT_EQ(out.force, ref.force);
}

TEST(FaultPolicy, ValidSampleBeforeTheLimitRecoversAndSpansTheGap) {
  AsmcTde c;
  ControlOutput out;
  for (int k = 0; k < 5; ++k) ASSERT_EQ(c.update(valid_sample(k), paper_ref(k * kT), k * kT, out), ControlStatus::kOk);
  const Vec2 F4 = out.force;
  const Measurement m4 = valid_sample(4);
  // Three invalid samples (k = 5, 6, 7), then a valid one at k = 8.
  for (int k = 5; k < 8; ++k) {
    Measurement m = valid_sample(k);
    m.qd[kTh2] = kNaN;
    ASSERT_EQ(c.update(m, paper_ref(k * kT), k * kT, out), ControlStatus::kHoldingForce);
    EXPECT_EQ(out.force, F4);
  }
  const Measurement m8 = valid_sample(8);
  ASSERT_EQ(c.update(m8, paper_ref(8 * kT), 8 * kT, out), ControlStatus::kOk);
  EXPECT_EQ(out.fault, MeasurementFault::kNone);
  // The estimate spans the gap of 4 periods during which F4 was held.
  for (int j = 0; j < 6; ++j)
    EXPECT_NEAR(out.qdd_est[j], (m8.qd[j] - m4.qd[j]) / (4 * kT), 1e-12 * std::max(1.0, std::abs(out.qdd_est[j])));
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(out.f_hat[i], F4[i] - kM * out.qdd_est[i], 1e-12 * std::max(1.0, std::abs(F4[i])));
  // The hold counter was reset: five more invalid samples are held again, the sixth latches.
  for (int k = 9; k < 14; ++k) {
    EXPECT_EQ(c.update(valid_sample(k), paper_ref(7 * kT), 7 * kT, out), ControlStatus::kHoldingForce) << k;  // stale time
    expect_finite(out);
  }
  EXPECT_EQ(c.update(valid_sample(14), paper_ref(7 * kT), 7 * kT, out), ControlStatus::kFault);
  EXPECT_EQ(out.force, Vec2::Zero());
}

TEST(FaultPolicy, EveryControllerStaysFiniteOnGarbage) {
  AsmcTde asmc;
  SmcSac model(SmcSacReading::kModel), plain(SmcSacReading::kPlain);
  Controller* all[] = {&asmc, &model, &plain};
  const double garbage[] = {kNaN, kInf, -kInf, 1e300, -1e300, 1e10, std::numeric_limits<double>::denorm_min()};
  for (Controller* c : all) {
    ControlOutput out;
    int k = 0;
    for (double g : garbage)
      for (int j = 0; j < 12; ++j) {
        Measurement m = valid_sample(k);
        if (j < 6) m.q[j] = g;
        else m.qd[j - 6] = g;
        c->update(m, paper_ref(k * kT), k * kT, out);
        expect_finite(out);
        ++k;
        // Interleave a valid sample so that the hold limit is not what decides.
        EXPECT_NE(c->update(valid_sample(k), paper_ref(k * kT), k * kT, out), ControlStatus::kHoldingForce) << c->name() << " " << k;
        expect_finite(out);
        ++k;
      }
    EXPECT_NE(out.status, ControlStatus::kFault) << c->name();
  }
}

// A finite reference far beyond what a measurement may be (a goal of 1e300 m planned by a host,
// a velocity or acceleration no trolley reaches) is an invalid sample like an implausible
// measurement: held, then latched, never a wild force with status OK.
TEST(FaultPolicy, AReferenceBeyondThePlausibilityBoundsIsRejectedNotObeyed) {
  AsmcTde asmc;
  SmcSac model(SmcSacReading::kModel), plain(SmcSacReading::kPlain);
  TdeLqr lqr;
  Controller* all[] = {&asmc, &model, &plain, &lqr};
  const FaultPolicy bounds;
  const double at_bound[3] = {bounds.max_abs_position, bounds.max_abs_velocity, bounds.max_abs_velocity / kT};
  for (Controller* c : all)
    for (int what = 0; what < 3; ++what)
      for (const double wild : {1e300, -1e300, std::nextafter(at_bound[what], kInf)}) {
        c->reset();
        ControlOutput out;
        ASSERT_EQ(c->update(valid_sample(0), paper_ref(0.0), 0.0, out), ControlStatus::kOk) << c->name();
        const Vec2 held = out.force;
        ReferenceSample r = paper_ref(kT);
        Vec2& entry = what == 0 ? r.pos : what == 1 ? r.vel : r.acc;
        entry[what == 2 ? 1 : 0] = wild;
        EXPECT_EQ(c->update(valid_sample(1), r, kT, out), ControlStatus::kHoldingForce) << c->name() << " " << what;
        EXPECT_EQ(out.fault, MeasurementFault::kOutOfRange) << c->name() << " " << what;
        EXPECT_EQ(out.force, held) << c->name();
      }
}

TEST(FaultPolicy, AReferenceExactlyAtThePlausibilityBoundsIsAccepted) {
  const FaultPolicy p;
  ReferenceSample r;
  r.pos = Vec2(p.max_abs_position, -p.max_abs_position);
  r.vel = Vec2(-p.max_abs_velocity, p.max_abs_velocity);
  r.acc = Vec2(p.max_abs_velocity / kT, -p.max_abs_velocity / kT);
  EXPECT_EQ(p.check(r, kT), MeasurementFault::kNone);
  r.acc[0] = std::nextafter(r.acc[0], kInf);
  EXPECT_EQ(p.check(r, kT), MeasurementFault::kOutOfRange);
}

// The swing reference (a shaped jog's, a stop's move back) enters TDE-LQR's error like the
// measured swing, and the sway-filter law takes the operator speed as its command: both are
// bounded as the measurement is, so that a host's wild sample is a fault, never a force.
TEST(FaultPolicy, AWildSwingReferenceOrOperatorSpeedIsRejectedNotObeyed) {
  AsmcTde asmc;
  TdeLqr lqr;
  Controller* all[] = {&asmc, &lqr};
  const FaultPolicy bounds;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (Controller* c : all)
    for (int what = 0; what < 3; ++what)
      for (const double wild : {1e300, -kInf, nan, std::nextafter(what == 0 ? bounds.max_abs_angle : what == 1
                                                                   ? bounds.max_abs_rate : bounds.max_abs_velocity, kInf)}) {
        if (what == 2 && std::isnan(wild)) continue;  // NaN: no operator speed (automatic mode)
        c->reset();
        ControlOutput out;
        ASSERT_EQ(c->update(valid_sample(0), paper_ref(0.0), 0.0, out), ControlStatus::kOk) << c->name();
        const Vec2 held = out.force;
        ReferenceSample r = paper_ref(kT);
        if (what == 0) r.swing_angle[3] = wild;
        if (what == 1) r.swing_rate[0] = wild;
        if (what == 2) r.operator_speed[1] = wild;
        EXPECT_EQ(c->update(valid_sample(1), r, kT, out), ControlStatus::kHoldingForce) << c->name() << " " << what;
        EXPECT_EQ(out.fault, std::isfinite(wild) || what == 2 ? MeasurementFault::kOutOfRange
                                                             : MeasurementFault::kNonFiniteReference)
            << c->name() << " " << what << " " << wild;
        EXPECT_EQ(out.force, held) << c->name();
      }
}

TEST(FaultPolicy, ASwingReferenceAtTheBoundsAndNoOperatorSpeedAreAccepted) {
  const FaultPolicy p;
  ReferenceSample r;
  r.swing_angle = Vec4(p.max_abs_angle, -p.max_abs_angle, 0.1, -0.1);
  r.swing_rate = Vec4(-p.max_abs_rate, p.max_abs_rate, 0.0, 1.0);
  EXPECT_EQ(p.check(r, kT), MeasurementFault::kNone);  // operator_speed NaN by default
  r.operator_speed = Vec2(p.max_abs_velocity, -p.max_abs_velocity);
  EXPECT_EQ(p.check(r, kT), MeasurementFault::kNone);
}

TEST(FaultPolicy, ZeroHoldSamplesLatchesImmediately) {
  SlidingModeConfig cfg = asmc_tde_defaults();
  cfg.faults.max_hold_samples = 0;
  AsmcTde c(cfg);
  ControlOutput out;
  ASSERT_EQ(c.update(valid_sample(0), paper_ref(0.0), 0.0, out), ControlStatus::kOk);
  EXPECT_EQ(c.update(valid_sample(1), paper_ref(0.0), 0.0, out), ControlStatus::kFault);
  EXPECT_EQ(out.force, Vec2::Zero());
}

TEST(FaultPolicy, NonFiniteLawOutputIsHeld) {
  // Plausibility bounds opened up to the largest doubles: a velocity of 1e308 passes the check
  // but overflows the law (K s M ~ 5e308 -> inf): the sample is held, fault kNonFiniteForce.
  SlidingModeConfig cfg = asmc_tde_defaults();
  cfg.faults.max_abs_velocity = 1.7e308;
  AsmcTde c(cfg);
  ControlOutput out;
  ASSERT_EQ(c.update(valid_sample(0), paper_ref(0.0), 0.0, out), ControlStatus::kOk);
  const Vec2 F0 = out.force;
  Measurement m = valid_sample(1);
  m.qd[kX] = 1e308;
  EXPECT_EQ(c.update(m, paper_ref(kT), kT, out), ControlStatus::kHoldingForce);
  EXPECT_EQ(out.fault, MeasurementFault::kNonFiniteForce);
  EXPECT_EQ(out.force, F0);
  expect_finite(out);
  // That sample did not enter the history: the next estimate spans two periods from sample 0.
  ASSERT_EQ(c.update(valid_sample(2), paper_ref(2 * kT), 2 * kT, out), ControlStatus::kOk);
  EXPECT_NEAR(out.qdd_est[kTh1], (valid_sample(2).qd[kTh1] - valid_sample(0).qd[kTh1]) / (2 * kT), 1e-9);
}

// ---------------------------------------------------------------- actuator limit

TEST(ActuatorLimit, ClipsReportsAndFeedsTheAppliedForceToTheTde) {
  SlidingModeConfig lim_cfg = asmc_tde_defaults();
  lim_cfg.limit.max_force = Vec2(2.0, 3.0);
  AsmcTde limited(lim_cfg), free_law;  // same law, no limit
  ControlOutput lo, fo;
  // Trolley far behind the reference on x (F_x > 0) and far ahead on y (F_y < 0).
  Measurement m0 = meas0(), m1 = meas1();
  m0.q[kX] -= 1.0;
  m1.q[kX] -= 1.0;
  m0.q[kY] += 1.0;
  m1.q[kY] += 1.0;
  EXPECT_EQ(limited.update(m0, paper_ref(kT0), kT0, lo), ControlStatus::kSaturated);
  EXPECT_EQ(free_law.update(m0, paper_ref(kT0), kT0, fo), ControlStatus::kOk);
  ASSERT_GT(fo.force[0], 2.0);
  ASSERT_LT(fo.force[1], -3.0);
  EXPECT_EQ(lo.unclipped, fo.force);      // the law's own value
  EXPECT_EQ(lo.force, Vec2(2.0, -3.0));   // clipped per axis, with its sign
  EXPECT_EQ(fo.unclipped, fo.force);
  const Vec2 F0_law = fo.force;
  // Second sample: the limited controller's TDE uses the force the plant felt (the clipped one).
  limited.update(m1, paper_ref(kT1), kT1, lo);
  free_law.update(m1, paper_ref(kT1), kT1, fo);
  for (int i = 0; i < 2; ++i) {
    const double qdd_a = (m1.qd[i] - m0.qd[i]) / kT;
    EXPECT_NEAR(lo.f_hat[i], (i == 0 ? 2.0 : -3.0) - kM * qdd_a, 1e-12 * std::abs(lo.f_hat[i]));
    EXPECT_NEAR(fo.f_hat[i], F0_law[i] - kM * qdd_a, 1e-12 * std::abs(fo.f_hat[i]));
    // Same measurement, same reference: the two laws differ only by their f_hat, i.e. by the
    // clipped-away part of F0.
    const double clip0 = i == 0 ? 2.0 : -3.0;
    EXPECT_NEAR(lo.unclipped[i], fo.force[i] + (clip0 - F0_law[i]), 1e-12 * std::abs(fo.force[i]) + 1e-12);
    EXPECT_LE(std::abs(lo.force[i]), i == 0 ? 2.0 : 3.0);
  }
  // A command within the limit is not touched: kOk, force == unclipped.
  SlidingModeConfig wide = asmc_tde_defaults();
  wide.limit.max_force = Vec2(1e3, 1e3);
  AsmcTde roomy(wide);
  EXPECT_EQ(roomy.update(meas0(), paper_ref(kT0), kT0, lo), ControlStatus::kOk);
  EXPECT_EQ(lo.force, lo.unclipped);
}

// ---------------------------------------------------------------- configuration

TEST(ControllerConfig, InvalidConfigurationIsRefusedAtConstruction) {
  struct Case {
    const char* field;
    void (*mutate)(SlidingModeConfig&);
  };
  const Case cases[] = {
      {"Gamma[1]", [](SlidingModeConfig& c) { c.Gamma[1] = -1.0; }},
      {"M_const[0]", [](SlidingModeConfig& c) { c.M_const[0] = 0.0; }},
      {"Lambda[0]", [](SlidingModeConfig& c) { c.Lambda[0] = kNaN; }},
      {"K[1]", [](SlidingModeConfig& c) { c.K[1] = kInf; }},
      {"boundary_layer[0]", [](SlidingModeConfig& c) { c.boundary_layer[0] = 0.0; }},
      {"T", [](SlidingModeConfig& c) { c.T = 0.0; }},
      {"max_force", [](SlidingModeConfig& c) { c.limit.max_force[1] = -5.0; }},
      {"max_abs_angle", [](SlidingModeConfig& c) { c.faults.max_abs_angle = 1.6; }},
      {"max_hold_samples", [](SlidingModeConfig& c) { c.faults.max_hold_samples = -1; }},
      {"l2", [](SlidingModeConfig& c) { c.nominal.l2 = -0.2; }},
  };
  for (const Case& k : cases) {
    SlidingModeConfig c = asmc_tde_defaults();
    k.mutate(c);
    const ConfigStatus st = c.validate();
    ASSERT_FALSE(st.ok()) << k.field;
    EXPECT_NE(st.message.find(k.field), std::string::npos) << st.message;
    EXPECT_THROW(AsmcTde{c}, std::invalid_argument) << k.field;
    EXPECT_THROW((SmcSac{SmcSacReading::kModel, c}), std::invalid_argument) << k.field;
    EXPECT_THROW((SmcSac{SmcSacReading::kPlain, c}), std::invalid_argument) << k.field;
  }
  EXPECT_TRUE(asmc_tde_defaults().validate().ok());
  EXPECT_TRUE(smc_sac_defaults().validate().ok());
  AsmcTde a;
  EXPECT_EQ(a.period(), 0.002);
  EXPECT_STREQ(a.name(), "asmc_tde");
}

// FaultPolicy::check: every coordinate alone beyond its bound is out of range (a check that
// needed both axes at once, `||` -> `&&`, survived: the tests moved x and y together).
TEST(FaultPolicy, EachCoordinateAloneIsCheckedAgainstItsBound) {
  const FaultPolicy p;
  EXPECT_EQ(p.check(Measurement{}), MeasurementFault::kNone);
  for (int i = 0; i < 6; ++i) {
    Measurement q, qd;
    q.q[i] = 1.01 * (i < 2 ? p.max_abs_position : p.max_abs_angle);
    qd.qd[i] = 1.01 * (i < 2 ? p.max_abs_velocity : p.max_abs_rate);
    EXPECT_EQ(p.check(q), MeasurementFault::kOutOfRange) << "q[" << i << "]";
    EXPECT_EQ(p.check(qd), MeasurementFault::kOutOfRange) << "qd[" << i << "]";
    q.q[i] *= 0.98;
    qd.qd[i] *= 0.98;
    EXPECT_EQ(p.check(q), MeasurementFault::kNone) << "q[" << i << "] inside";
    EXPECT_EQ(p.check(qd), MeasurementFault::kNone) << "qd[" << i << "] inside";
    // exactly at the bound is inside (a `>` -> `>=` survived)
    q.q[i] = -(i < 2 ? p.max_abs_position : p.max_abs_angle);
    qd.qd[i] = -(i < 2 ? p.max_abs_velocity : p.max_abs_rate);
    EXPECT_EQ(p.check(q), MeasurementFault::kNone) << "q[" << i << "] at the bound";
    EXPECT_EQ(p.check(qd), MeasurementFault::kNone) << "qd[" << i << "] at the bound";
  }
}

// SMC-SAC on a rate-limited drive: the reaching term K s is held to |s| <= R / (a K k) (the
// rate limiter's describing function, docs/controllers.md "SMC-SAC on a slow drive"). By hand,
// plain reading, first sample (qdd_lu = 0): F = M_const (qdd_r - Gamma ed - Lambda sw - K sat(s)).
TEST(SmcSac, OnARateLimitedDriveTheReachingTermIsHeldToTheDrivesSlew) {
  SlidingModeConfig c = smc_sac_defaults();
  c.M_const = Vec2(25.0, 45.0);  // a force per acceleration of the axes' masses: |s| at the bound stays small
  c.limit.rate_limit = Vec2(400.0, 900.0);
  const SwitchingLaw law = drive_switching(c);
  const Vec2 k = surface_rate(c);
  const Vec2 reach(400.0 / (c.M_const[0] * c.K[0] * k[0]), 900.0 / (c.M_const[1] * c.K[1] * k[1]));
  SmcSac plain(SmcSacReading::kPlain, c);
  Measurement m;
  m.q << 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  m.qd << 3.0 * reach[0], -0.5 * reach[1], 0.0, 0.0, 0.0, 0.0;  // s = ed: beyond on x, inside on y
  const ReferenceSample r{};
  ControlOutput out;
  plain.update(m, r, 0.0, out);
  const Vec2 s(3.0 * reach[0], -0.5 * reach[1]);
  const Vec2 sw = switching_term(s, law.kind, law.boundary_layer);
  const Vec2 held(reach[0], s[1]);
  for (int i = 0; i < 2; ++i) {
    const double u = -c.Gamma[i] * s[i] - c.Lambda[i] * sw[i] - c.K[i] * held[i];
    EXPECT_NEAR(out.unclipped[i], c.M_const[i] * u, 1e-12 * std::abs(c.M_const[i] * u)) << "xy"[i];
  }
  // On a drive without a rate limit the term is the paper's K s, however large s.
  SmcSac ideal(SmcSacReading::kPlain, smc_sac_defaults());
  ideal.update(m, r, 0.0, out);
  const SlidingModeConfig d = smc_sac_defaults();
  EXPECT_DOUBLE_EQ(out.unclipped[0], d.M_const[0] * (-d.Gamma[0] * s[0] - d.Lambda[0] - d.K[0] * s[0]));
}

// The model reading on Scenario 1 (exact state) on drives down to 500 N/s with and without a
// 20 ms lag, the gains designed for each drive. Before the rule it diverged at 500 N/s (the PD
// loop on the trolley against the rate limiter's amplitude-dependent lag).
TEST(SmcSac, ModelReadingCompletesScenario1OnSlowDrives) {
  for (const double rate : {500.0, 1000.0, 2000.0})
    for (const double lag : {0.0, 0.02}) {
      SimulationConfig cfg;
      cfg.reference.moves = {paper_move()};
      cfg.initial.q << 0, 0, 0.052, 0.052, 0.052, 0.052;
      cfg.disturbance = Disturbance::paper_harmonic();
      cfg.actuator.rate_limit = Vec2::Constant(rate);
      cfg.actuator.lag = Vec2::Constant(lag);
      SmcSac smc(SmcSacReading::kModel, design_controllers(CraneParams{}, kPeriod, cfg.actuator).smc_sac);
      SimulationLog log(cfg.num_samples(kPeriod));
      const SimulationSummary sum = simulate(cfg, smc, log.view());
      EXPECT_EQ(sum.status, SimulationStatus::kCompleted) << rate << " N/s, " << lag << " s: " << sum.reason;
      double late = 0.0;
      for (std::int64_t i = 0; i < sum.samples; ++i)
        if (log.t[i] > 45.0) late = std::max({late, std::abs(log.q[i * 6 + 2]), std::abs(log.q[i * 6 + 3])});
      std::printf("[ %5.0f N/s, %2.0f ms ] smc_sac_model swing after 45 s %.4f rad\n", rate, lag * 1e3, late);
      EXPECT_LT(late, 0.06) << rate << " N/s, " << lag << " s";
    }
}

}  // namespace
}  // namespace antisway
