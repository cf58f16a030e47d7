// Speed drives (speed_command.hpp, docs/controllers.md "Speed drives"): every law that computes
// a desired trolley acceleration gives a speed reference, the integral of that acceleration from
// the first accepted sample's trolley speed, held over a rejected sample and zero once latched.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/speed_command.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {

constexpr double kT = 0.002;

TEST(SpeedCommand, IntegratesFromTheFirstSpeedHoldsAndStopsWhenLatched) {
  SpeedCommand v;
  EXPECT_TRUE(v.output(ControlStatus::kOk).array().isNaN().all());  // nothing to hold yet
  Measurement m;
  m.qd[kX] = 0.4;
  m.qd[kY] = -0.1;
  v.advance(m, Vec2(1.0, 2.0), kT);
  m.qd[kX] = 9.0;  // later speeds do not reset the integrator
  v.advance(m, Vec2(-3.0, 0.5), kT);
  EXPECT_EQ(v.output(ControlStatus::kOk), Vec2(0.4 + kT * 1.0 + kT * -3.0, -0.1 + kT * 2.0 + kT * 0.5));
  EXPECT_EQ(v.output(ControlStatus::kHoldingForce), v.output(ControlStatus::kOk));
  EXPECT_EQ(v.output(ControlStatus::kFault), Vec2::Zero());
  v.reset();
  EXPECT_TRUE(v.output(ControlStatus::kOk).array().isNaN().all());
}

// Which controllers command a speed: every law with a desired trolley acceleration; the PID loop
// is a force law.
TEST(SpeedCommand, TheLawsWithADesiredAccelerationCommandASpeed) {
  EXPECT_TRUE(AsmcTde{}.commands_speed());
  EXPECT_TRUE(SmcSac(SmcSacReading::kModel).commands_speed());
  EXPECT_TRUE(SmcSac(SmcSacReading::kPlain).commands_speed());
  EXPECT_TRUE(TdeLqr{}.commands_speed());
  EXPECT_TRUE(ShapedAsmcTde{}.commands_speed());
  EXPECT_FALSE(ShapedPd{}.commands_speed());
}

// ASMC-TDE's speed is the integral of u = (F - f_hat) / M_const, the bracket of eq. 10; a
// rejected sample holds it, a latched fault zeroes it, reset() starts again.
TEST(SpeedCommand, AsmcTdeIntegratesTheBracketOfEquationTen) {
  AsmcTde asmc;
  const Vec2 M = asmc.config().M_const;
  ReferenceSample r;
  Measurement m;
  m.q[kTh1] = 0.05;
  m.qd[kX] = 0.2;
  Vec2 expected(0.2, 0.0);
  ControlOutput out;
  for (int k = 0; k < 5; ++k) {
    m.qd[kTh1] = 0.01 * k;
    asmc.update(m, r, k * kT, out);
    ASSERT_EQ(out.status, ControlStatus::kOk);
    expected += kT * (out.unclipped - out.f_hat).cwiseQuotient(M);
    EXPECT_NEAR((out.speed - expected).cwiseAbs().maxCoeff(), 0.0, 1e-12) << k;
  }
  Measurement bad = m;
  bad.q[kX] = std::numeric_limits<double>::quiet_NaN();
  asmc.update(bad, r, 5 * kT, out);
  ASSERT_EQ(out.status, ControlStatus::kHoldingForce);
  EXPECT_NEAR((out.speed - expected).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  for (int k = 6; k < 6 + asmc.config().faults.max_hold_samples; ++k) asmc.update(bad, r, k * kT, out);
  ASSERT_EQ(out.status, ControlStatus::kFault);
  EXPECT_EQ(out.speed, Vec2::Zero());
  asmc.reset();
  asmc.update(m, r, 0.0, out);
  EXPECT_NEAR(out.speed[0], 0.2 + kT * (out.unclipped[0] - out.f_hat[0]) / M[0], 1e-12);
}

// SMC-SAC's speed: the model's trolley acceleration for the force it solved for (model), u
// (plain, F = M_const u).
TEST(SpeedCommand, SmcSacIntegratesItsDesiredAcceleration) {
  SmcSac plain(SmcSacReading::kPlain);
  ReferenceSample r;
  Measurement m;
  m.q[kTh2] = -0.03;
  ControlOutput out;
  plain.update(m, r, 0.0, out);
  const Vec2 M = plain.config().M_const;
  EXPECT_NEAR((out.speed - kT * out.force.cwiseQuotient(M)).cwiseAbs().maxCoeff(), 0.0, 1e-15);
  SmcSac model(SmcSacReading::kModel);
  model.update(m, r, 0.0, out);
  ASSERT_EQ(out.status, ControlStatus::kOk);
  // f_hat = F - M_const qdd_a: the model's qdd_a is (F - f_hat) / M_const.
  EXPECT_NEAR((out.speed - kT * (out.force - out.f_hat).cwiseQuotient(M)).cwiseAbs().maxCoeff(), 0.0, 1e-12);
}

}  // namespace
}  // namespace antisway
