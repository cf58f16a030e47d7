// SampleGuard (control/sample_guard.cpp): the time rules of a sample (a time stamp far ahead is
// bridged like any other bad sample, the step's slack, held samples widening it, any time after
// reset()), and update() of every controller under a seeded stream of >= 1e6 adversarial
// measurements mixing realistic values with NaN, +-Inf, 1e300, denormals, sudden 1 m / 1 rad
// jumps, repeated samples and time going backwards: whatever arrives, the force is finite, a
// latched fault commands exactly zero, and every rejected sample is visible in the status.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {
using namespace antisway::test;

// One sample with a time far ahead is rejected as kTimeJump and bridged: the next correct
// sample is accepted (before, the far time was accepted and every correct one after it refused).
TEST(SampleGuard, OneTimeStampFarAheadIsBridged) {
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
TEST(SampleGuard, TimeStepLimitHasItsStatedSlack) {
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

TEST(SampleGuard, HeldSamplesWidenTheAllowedStep) {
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

TEST(SampleGuard, FirstSampleAfterResetMayHaveAnyTime) {
  SmcSac ctrl;
  ControlOutput out;
  ctrl.update(Measurement{}, paper_ref(0.0), 1e6, out);
  EXPECT_EQ(out.status, ControlStatus::kOk);
  EXPECT_FALSE(ctrl.pristine());
  ctrl.reset();
  EXPECT_TRUE(ctrl.pristine());
}

constexpr double kInf = std::numeric_limits<double>::infinity();

class AdversarialStream {
 public:
  explicit AdversarialStream(std::uint64_t seed) : rng_(seed) {}

  // Next (measurement, time); `kind` says which corruption was applied (0 = none).
  int next(Measurement& m, double& t) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    t_ += 0.002;
    for (int i = 0; i < 6; ++i) {
      base_q_[i] += 0.002 * base_qd_[i];
      base_qd_[i] = (i < 2 ? 0.3 : 0.2) * std::sin(0.3 * t_ + i);
    }
    base_q_[2] = 0.05 * std::sin(2.0 * t_);
    m.q = base_q_;
    m.qd = base_qd_;
    t = t_;
    const int kind = std::uniform_int_distribution<int>(0, 19)(rng_);
    const int idx = std::uniform_int_distribution<int>(0, 11)(rng_);
    double* slot = idx < 6 ? &m.q[idx] : &m.qd[idx - 6];
    switch (kind) {
      case 1: *slot = std::numeric_limits<double>::quiet_NaN(); break;
      case 2: *slot = kInf; break;
      case 3: *slot = -kInf; break;
      case 4: *slot = (u(rng_) > 0 ? 1e300 : -1e300); break;
      case 5: *slot = std::numeric_limits<double>::denorm_min() * (1 + idx); break;
      case 6: *slot += u(rng_) > 0 ? 1.0 : -1.0; break;  // a 1 m or 1 rad jump
      case 7: m = last_; t = last_t_; break;                                          // repeated sample
      case 8: t = t_ - 0.5; break;                                                    // time backwards
      case 9: t = std::numeric_limits<double>::quiet_NaN(); break;
      case 10: for (int i = 0; i < 6; ++i) m.q[i] = std::numeric_limits<double>::denorm_min(); break;
      case 11: m.q *= 1e150; m.qd *= 1e150; break;                                   // finite, overflow-prone
      default: break;
    }
    last_ = m;
    last_t_ = t;
    return kind >= 1 && kind <= 11 ? kind : 0;
  }

 private:
  std::mt19937_64 rng_;
  double t_ = 0.0, last_t_ = 0.0;
  Vec6 base_q_ = Vec6::Zero(), base_qd_ = Vec6::Zero();
  Measurement last_;
};

struct Tally {
  std::int64_t inputs = 0, non_finite = 0, held = 0, faults = 0, nonzero_in_fault = 0, resets = 0;
};

void hammer(Controller& c, std::uint64_t seed, std::int64_t n, Tally& tally) {
  AdversarialStream stream(seed);
  ControlOutput out;
  for (std::int64_t k = 0; k < n; ++k) {
    Measurement m;
    double t;
    stream.next(m, t);
    const ControlStatus st = c.update(m, paper_ref(t), t, out);
    ++tally.inputs;
    if (!out.force.allFinite()) ++tally.non_finite;
    if (st != out.status) ++tally.non_finite;  // return value and output must agree
    if (st == ControlStatus::kHoldingForce) ++tally.held;
    if (st == ControlStatus::kFault) {
      ++tally.faults;
      if (out.force != Vec2::Zero()) ++tally.nonzero_in_fault;
      c.reset();  // an operator acknowledges the fault; the stream goes on
      ++tally.resets;
    }
  }
}

TEST(SampleGuard, MillionSamplesNeverANonFiniteForce) {
  std::vector<std::unique_ptr<Controller>> controllers;
  controllers.emplace_back(new AsmcTde());
  controllers.emplace_back(new SmcSac(SmcSacReading::kModel));
  controllers.emplace_back(new SmcSac(SmcSacReading::kPlain));
  controllers.emplace_back(new TdeLqr());
  Tally total;
  std::uint64_t seed = 20261212;
  for (auto& c : controllers) {
    Tally tally;
    hammer(*c, seed++, 260000, tally);
    EXPECT_EQ(tally.non_finite, 0) << c->name();
    EXPECT_EQ(tally.nonzero_in_fault, 0) << c->name();
    EXPECT_GT(tally.held, 0) << c->name();    // the policy was exercised...
    EXPECT_GT(tally.faults, 0) << c->name();  // ...up to the latch
    total.inputs += tally.inputs;
    total.non_finite += tally.non_finite;
  }
  EXPECT_GE(total.inputs, 1000000);
  EXPECT_EQ(total.non_finite, 0);
  std::printf("adversarial inputs: %lld, non-finite outputs: %lld\n", static_cast<long long>(total.inputs),
              static_cast<long long>(total.non_finite));
}

TEST(SampleGuard, LatchedFaultIsZeroUntilReset) {
  AsmcTde c;
  ControlOutput out;
  Measurement good;
  good.q[2] = 0.01;
  ASSERT_EQ(c.update(good, paper_ref(0.002), 0.002, out), ControlStatus::kOk);
  Measurement bad = good;
  bad.q[0] = std::numeric_limits<double>::quiet_NaN();
  const int hold = c.config().faults.max_hold_samples;
  for (int k = 0; k < hold; ++k) EXPECT_EQ(c.update(bad, paper_ref(0.004 + 0.002 * k), 0.004 + 0.002 * k, out), ControlStatus::kHoldingForce);
  EXPECT_EQ(c.update(bad, paper_ref(1.0), 1.0, out), ControlStatus::kFault);
  // Even a perfect sample does not clear the latch.
  EXPECT_EQ(c.update(good, paper_ref(1.002), 1.002, out), ControlStatus::kFault);
  EXPECT_EQ(out.force, Vec2::Zero());
  c.reset();
  EXPECT_EQ(c.update(good, paper_ref(1.004), 1.004, out), ControlStatus::kOk);
}

}  // namespace
}  // namespace antisway
