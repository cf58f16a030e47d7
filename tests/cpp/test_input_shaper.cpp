// The input shapers and the shaped controllers: the design against its defining properties
// (zero residual vibration of ZV/ZVD at the design frequency, ZVD's zero derivative, EI's
// tolerance at the design frequency and its wider band), the modes against the closed form of
// the undamped double pendulum, the ring buffer against a direct convolution, and the
// controllers' real-time contract (fault policy, reset, saturation).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "antisway/control/input_shaper.hpp"
#include "antisway/control/reference.hpp"
#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/sim/simulation.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {

constexpr double kPi = 3.14159265358979323846;

SwingMode scaled(const SwingMode& m, double f) { return SwingMode{m.omega * f, m.zeta}; }

// On the default crane, on one whose parameters all differ (test::generic_crane()) and on one
// with long ropes, whose slow mode is below 1 rad/s (0.5 rad/s here).
TEST(SwingModes, MatchTheUndampedDoublePendulumClosedForm) {
  CraneParams long_ropes;
  long_ropes.l1 = 30.0, long_ropes.l2 = 8.0;
  for (CraneParams p : {CraneParams{}, test::generic_crane(), long_ropes}) {
    p.d_1 = p.d_2 = p.d_3 = p.d_4 = 0.0;
    // Undamped double pendulum driven at the pivot: w^2 are the roots of
    // m1 l1 l2 w^4 - (m1 + m2) g (l1 + l2) w^2 + (m1 + m2) g^2 = 0 (the classical result).
    const double a = p.m1 * p.l1 * p.l2, b = -(p.m1 + p.m2) * p.g * (p.l1 + p.l2), c = (p.m1 + p.m2) * p.g * p.g;
    const double disc = std::sqrt(b * b - 4 * a * c);
    const double w_slow = std::sqrt((-b - disc) / (2 * a)), w_fast = std::sqrt((-b + disc) / (2 * a));
    for (int axis = 0; axis < 2; ++axis) {
      const auto m = swing_modes(p, axis);
      EXPECT_NEAR(m[0].omega, w_slow, 1e-10 * w_fast) << "l1 = " << p.l1;
      EXPECT_NEAR(m[1].omega, w_fast, 1e-10 * w_fast) << "l1 = " << p.l1;
      EXPECT_NEAR(m[0].zeta, 0.0, 1e-12);
      EXPECT_NEAR(m[1].zeta, 0.0, 1e-12);
    }
    if (p.l1 == long_ropes.l1) EXPECT_LT(swing_modes(p, 0)[0].omega, 0.6);
  }
  const auto damped = swing_modes(CraneParams{}, 0);
  EXPECT_GT(damped[0].zeta, 0.0);
  EXPECT_LT(damped[0].zeta, 0.01);  // the air damping of docs/model.md is light
}

TEST(InputShaperDesign, ZvAndZvdCancelTheirModeExactly) {
  const auto modes = swing_modes(CraneParams{}, 0);
  for (const SwingMode& m : modes) {
    for (ShaperKind k : {ShaperKind::kZv, ShaperKind::kZvd}) {
      const ImpulseSequence s = mode_shaper(k, m, 0.05);
      double sum = 0.0;
      for (int i = 0; i < s.count; ++i) sum += s.amplitude[i];
      EXPECT_NEAR(sum, 1.0, 1e-15);
      EXPECT_NEAR(residual_vibration(s, m), 0.0, 1e-14) << to_string(k);
      // Duration: half a damped period (ZV), one period (ZVD).
      const double Td = 2 * kPi / (m.omega * std::sqrt(1 - m.zeta * m.zeta));
      EXPECT_NEAR(s.duration(), k == ShaperKind::kZv ? Td / 2 : Td, 1e-12);
    }
    // ZVD also has zero slope: at +-1 % the residual is second order (below 1e-3).
    const ImpulseSequence zvd = mode_shaper(ShaperKind::kZvd, m, 0.05);
    const ImpulseSequence zv = mode_shaper(ShaperKind::kZv, m, 0.05);
    EXPECT_LT(residual_vibration(zvd, scaled(m, 1.01)), 1e-3);
    EXPECT_GT(residual_vibration(zv, scaled(m, 1.01)), 1e-2);
  }
}

TEST(InputShaperDesign, EiKeepsItsToleranceOverTheWidestBand) {
  const auto modes = swing_modes(CraneParams{}, 0);
  const double V = 0.05;
  for (const SwingMode& m : modes) {
    const ImpulseSequence ei = mode_shaper(ShaperKind::kEi, m, V);
    EXPECT_NEAR(residual_vibration(ei, m), V, 1e-12);
    // The band where the residual stays <= V (+ 1e-3: EI's hump tops out at V at the design
    // frequency, with the light damping only to within ~1e-5): scan the frequency ratio.
    const double Vs = V + 1e-3;
    auto band = [&](const ImpulseSequence& s) {
      double lo = 1.0, hi = 1.0;
      for (double f = 1.0; f > 0.3 && residual_vibration(s, scaled(m, f)) <= Vs; f -= 1e-4) lo = f;
      for (double f = 1.0; f < 1.7 && residual_vibration(s, scaled(m, f)) <= Vs; f += 1e-4) hi = f;
      return hi - lo;
    };
    double hump = 0.0;  // the largest residual within +-2 % of the design frequency
    for (double f = 0.98; f <= 1.02; f += 1e-4) hump = std::max(hump, residual_vibration(ei, scaled(m, f)));
    EXPECT_LT(hump, V + 1e-4);
    const double w_ei = band(ei), w_zvd = band(mode_shaper(ShaperKind::kZvd, m, V)),
                 w_zv = band(mode_shaper(ShaperKind::kZv, m, V));
    // The known insensitivities at 5 %: ZV ~0.06, ZVD ~0.29, EI ~0.40 (two zeros near +-0.17).
    EXPECT_NEAR(w_zv, 0.064, 0.01);
    EXPECT_NEAR(w_zvd, 0.29, 0.02);
    EXPECT_NEAR(w_ei, 0.40, 0.03);
    EXPECT_GT(w_ei, w_zvd);
  }
}

TEST(InputShaperDesign, ConvolutionCancelsBothModes) {
  for (int axis = 0; axis < 2; ++axis) {
    const auto modes = swing_modes(CraneParams{}, axis);
    for (ShaperKind k : {ShaperKind::kZv, ShaperKind::kZvd, ShaperKind::kEi}) {
      const ImpulseSequence s = convolve(mode_shaper(k, modes[0], 0.05), mode_shaper(k, modes[1], 0.05));
      EXPECT_EQ(s.count, k == ShaperKind::kZv ? 4 : 9);
      for (int i = 1; i < s.count; ++i) EXPECT_GE(s.time[i], s.time[i - 1]);
      // A convolution's residual is the product of its factors' residuals.
      for (const SwingMode& m : modes) {
        if (k == ShaperKind::kEi) EXPECT_LT(residual_vibration(s, m), 0.05);
        else EXPECT_NEAR(residual_vibration(s, m), 0.0, 1e-13);
      }
    }
  }
}

TEST(InputShaperDesign, NoneIsTheIdentity) {
  InputShaper s(ShaperConfig{ShaperKind::kNone, 0.05}, CraneParams{}, 0.002);
  EXPECT_EQ(s.delay(), 0.0);
  EXPECT_EQ(s.impulses(0).count, 1);
  ReferenceSample r;
  r.pos = Vec2(0.3, -0.7);
  r.vel = Vec2(0.1, 0.2);
  r.acc = Vec2(-1.0, 2.0);
  const ReferenceSample out = s.shape(r, 0.0);
  EXPECT_EQ(out.pos, r.pos);
  EXPECT_EQ(out.vel, r.vel);
  EXPECT_EQ(out.acc, r.acc);
}

// The y axis' swing modes use the y-plane's own air damping (d_2, d_4), the x axis' d_1, d_3:
// with the planes damped differently, axis 1 has the modes axis 0 would have with y's damping.
TEST(InputShaper, EachAxisUsesItsOwnPlanesDamping) {
  CraneParams p;
  p.d_1 = 0.02;
  p.d_3 = 0.01;
  p.d_2 = 0.3;
  p.d_4 = 0.2;
  CraneParams as_x = p;
  as_x.d_1 = p.d_2;
  as_x.d_3 = p.d_4;
  const auto y = swing_modes(p, 1), x = swing_modes(p, 0), want = swing_modes(as_x, 0);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(y[k].omega, want[k].omega) << k;
    EXPECT_EQ(y[k].zeta, want[k].zeta) << k;
    EXPECT_LT(x[k].zeta, y[k].zeta) << k;  // the x plane is damped less
  }
}

// A crane with an over-damped swing mode (a payload in a viscous bath) has one under-damped
// mode only: nothing to shape, refused with the fields that decide it.
TEST(InputShaper, AnOverDampedModeIsRefused) {
  CraneParams p;
  p.d_3 = p.d_4 = 1e3;
  try {
    swing_modes(p, 0);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("under-damped"), std::string::npos) << e.what();
  }
}

// The control period must be > 0 and finite: 0, a negative, an infinite and a NaN one are refused
// at once, by that rule (a period of 0 would otherwise divide the impulse times by zero).
// At the edge of critical damping: d_1 (hook) and d_3 (payload) bisected to two adjacent doubles,
// one with two under-damped modes and one without. Above the edge the crane is refused; below
// it the heavily damped mode gets zeta < 1 (the printed 1 - zeta is the margin that keeps the
// zeta < 1 test from ever deciding alone: 5.6e-16 and 3.3e-16 on the default crane,
// docs/mutation.md), and every kind refuses to shape it: its later impulses underflow to 0
// (K = exp(-zeta pi / sqrt(1 - zeta^2)) = 0), which made EI's weights 0 / 0 = NaN before.
TEST(InputShaper, AtTheEdgeOfCriticalDampingNoShaperIsDesigned) {
  for (double CraneParams::*d : {&CraneParams::d_1, &CraneParams::d_3}) {
    CraneParams p;
    auto modes_exist = [&](double v) {
      p.*d = v;
      try {
        swing_modes(p, 0);
        return true;
      } catch (const ConfigError&) {
        return false;
      }
    };
    double lo = 0.0, hi = 1.0;
    while (modes_exist(hi)) hi *= 2.0;
    for (;;) {
      const double mid = 0.5 * (lo + hi);
      if (mid == lo || mid == hi) break;
      (modes_exist(mid) ? lo : hi) = mid;
    }
    ASSERT_TRUE(modes_exist(lo));
    ASSERT_FALSE(modes_exist(hi));
    p.*d = lo;
    const auto modes = swing_modes(p, 0);
    const SwingMode& heavy = modes[0].zeta > modes[1].zeta ? modes[0] : modes[1];
    std::printf("[ critical ] d = %.17g: largest zeta 1 - %.3g\n", lo, 1.0 - heavy.zeta);
    EXPECT_LT(heavy.zeta, 1.0);
    for (ShaperKind kind : {ShaperKind::kZv, ShaperKind::kZvd, ShaperKind::kEi}) {
      try {
        mode_shaper(kind, heavy, 0.05);
        ADD_FAILURE() << to_string(kind) << " shaped zeta = 1 - " << 1.0 - heavy.zeta;
      } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("has no shaper of positive impulses for a swing mode this damped"),
                  std::string::npos) << e.what();
      }
    }
    EXPECT_THROW(InputShaper(ShaperConfig{ShaperKind::kZv, 0.05}, p, 0.002), ConfigError);
  }
}

// The EI shaper has positive weights [a, (1 - 2a) K, a K^2] / sum only while a < 1/2, i.e.
// K^2 (2 - V) > V: zeta below zeta* = L / sqrt(pi^2 + L^2), L = -ln sqrt(V / (2 - V)) (0.504 at
// V = 0.05). Just below zeta* it is designed with every weight positive, just above it is
// refused; ZV and ZVD stay positive there.
TEST(InputShaperDesign, EiIsRefusedWhereItsWeightsTurnNegative) {
  for (const double V : {0.02, 0.05, 0.2}) {
    const double L = -std::log(std::sqrt(V / (2.0 - V)));
    const double zeta_star = L / std::sqrt(kPi * kPi + L * L);
    const ImpulseSequence below = mode_shaper(ShaperKind::kEi, SwingMode{2.0, zeta_star * (1.0 - 1e-6)}, V);
    for (int i = 0; i < below.count; ++i) EXPECT_GT(below.amplitude[i], 0.0) << "V " << V << " impulse " << i;
    EXPECT_THROW(mode_shaper(ShaperKind::kEi, SwingMode{2.0, zeta_star * (1.0 + 1e-6)}, V), ConfigError) << V;
    for (ShaperKind kind : {ShaperKind::kZv, ShaperKind::kZvd})
      EXPECT_NO_THROW(mode_shaper(kind, SwingMode{2.0, zeta_star * (1.0 + 1e-6)}, V)) << V;
  }
  EXPECT_NEAR(-std::log(std::sqrt(0.05 / 1.95)) / std::sqrt(kPi * kPi + std::pow(std::log(std::sqrt(0.05 / 1.95)), 2)),
              0.504, 5e-4);
}

TEST(InputShaper, PeriodMustBePositiveAndFinite) {
  const ShaperConfig cfg{ShaperKind::kZv, 0.05};
  for (double T : {0.0, -0.002, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    try {
      InputShaper(cfg, CraneParams{}, T);
      ADD_FAILURE() << "accepted " << T;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("InputShaper.period must be > 0 and finite"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(InputShaper(cfg, CraneParams{}, 0.002));
}

// The ring's cap: a period that makes the shaper one sample longer than 1e6 periods (its
// longest delay over T, rounded up, plus two) is refused, one that makes it exactly 1e6 is not.
TEST(InputShaper, AShaperOfAtMostAMillionPeriodsIsAccepted) {
  const ShaperConfig cfg{ShaperKind::kZvd, 0.05};
  const double longest = InputShaper(cfg, CraneParams{}, 0.002).delay();
  auto samples = [&](double T) { return std::ceil(longest / T) + 2.0; };
  double at_cap = longest / 999997.5, over = longest / 999998.5;
  ASSERT_EQ(samples(at_cap), 1e6);
  ASSERT_EQ(samples(over), 1e6 + 1.0);
  EXPECT_NO_THROW(InputShaper(cfg, CraneParams{}, at_cap));
  try {
    InputShaper(cfg, CraneParams{}, over);
    ADD_FAILURE() << "accepted a shaper of 1e6 + 1 periods";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("gives a shaper of 1000001 periods (at most 1e+06)"), std::string::npos)
        << e.what();
  }
}

// The shaper's clock starts at its first sample, whatever that time is: here the controller's
// time starts at 5 s, and the reference's own time at 0.
TEST(InputShaper, MatchesADirectConvolutionOfTheReference) {
  const double T = 0.002, t0 = 5.0;
  ShaperConfig cfg;
  cfg.kind = ShaperKind::kZvd;
  InputShaper shaper(cfg, CraneParams{}, T);
  EXPECT_GE(static_cast<double>(shaper.capacity()), shaper.delay() / T);
  const QuinticReference ref;  // 3 m in 30 s (x), 20 s (y)
  for (int k = 0; k <= 20000; ++k) {
    const double t = k * T;
    const ReferenceSample s = shaper.shape(ref.sample(t), t0 + t);
    if (k % 997 != 0) continue;
    for (int axis = 0; axis < 2; ++axis) {
      double pos = 0.0, vel = 0.0, acc = 0.0;
      const ImpulseSequence& q = shaper.impulses(axis);
      for (int i = 0; i < q.count; ++i) {
        const ReferenceSample r = ref.sample(std::max(0.0, t - q.time[i]));
        pos += q.amplitude[i] * r.pos[axis];
        vel += q.amplitude[i] * r.vel[axis];
        acc += q.amplitude[i] * r.acc[axis];
      }
      // Linear interpolation between samples 2 ms apart: error ~ T^2 / 8 * max |xdd|.
      EXPECT_NEAR(s.pos[axis], pos, 1e-6) << t;
      EXPECT_NEAR(s.vel[axis], vel, 1e-6) << t;
      EXPECT_NEAR(s.acc[axis], acc, 1e-6) << t;
    }
  }
}

// The ring holds exactly the samples the longest impulse reaches back to, plus the two that
// bracket it: ceil(delay / T) + 2, for the paper's crane (delay ~1.6 s) and a short one (~0.5 s).
TEST(InputShaper, RingHoldsTheLongestDelayAndTwoSamples) {
  CraneParams short_crane;
  short_crane.l1 = 0.15;
  short_crane.l2 = 0.05;
  for (const CraneParams& p : {CraneParams{}, short_crane})
    for (ShaperKind kind : {ShaperKind::kZv, ShaperKind::kZvd, ShaperKind::kEi}) {
      ShaperConfig cfg;
      cfg.kind = kind;
      const InputShaper shaper(cfg, p, 0.002);
      EXPECT_EQ(static_cast<double>(shaper.capacity()), std::ceil(shaper.delay() / 0.002) + 2.0)
          << "l1 " << p.l1 << " delay " << shaper.delay();
    }
}

// An impulse sequence's entries past `count` stay zero (value-initialised), for every kind and
// for the convolution of two: a copy compares, hashes and prints the same as the design.
TEST(InputShaperDesign, EntriesPastTheCountAreZero) {
  const std::array<SwingMode, 2> modes = swing_modes(CraneParams{}, 0);
  for (ShaperKind kind : {ShaperKind::kNone, ShaperKind::kZv, ShaperKind::kZvd, ShaperKind::kEi}) {
    const ImpulseSequence a = mode_shaper(kind, modes[0], 0.05), b = mode_shaper(kind, modes[1], 0.05);
    const ImpulseSequence c = convolve(a, b);
    for (const ImpulseSequence* s : {&a, &b, &c})
      for (int i = s->count; i < kMaxImpulses; ++i) {
        EXPECT_EQ(s->time[i], 0.0) << static_cast<int>(kind) << " " << i;
        EXPECT_EQ(s->amplitude[i], 0.0) << static_cast<int>(kind) << " " << i;
      }
  }
}

// convolve() holds at most kMaxImpulses: two ZVD shapers (3 x 3 = 9) fit exactly; the 9 of that
// convolved again with a ZV (18), or a ZV with it (the other order), are refused, never written
// past the arrays.
TEST(InputShaperDesign, ConvolutionOfMoreThanNineImpulsesIsRefused) {
  const std::array<SwingMode, 2> modes = swing_modes(CraneParams{}, 0);
  const ImpulseSequence zvd = mode_shaper(ShaperKind::kZvd, modes[0], 0.05);
  const ImpulseSequence zv = mode_shaper(ShaperKind::kZv, modes[1], 0.05);
  const ImpulseSequence nine = convolve(zvd, mode_shaper(ShaperKind::kZvd, modes[1], 0.05));
  EXPECT_EQ(nine.count, kMaxImpulses);
  for (const auto& [a, b] : {std::pair{nine, zv}, std::pair{zv, nine}}) {
    try {
      convolve(a, b);
      ADD_FAILURE() << "accepted " << a.count << " x " << b.count << " impulses";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("convolves at most 9 impulses"), std::string::npos) << e.what();
    }
  }
}

TEST(InputShaper, ANonFiniteSampleLeavesTheOutputWithTheShapersSupport) {
  // A NaN sample reaches the output only while an impulse with a non-zero weight reads it: one
  // cycle for the identity shaper (its one impulse at 0 s: the sample before has weight 0 and
  // was read as 0 x NaN = NaN, a cycle too long), at most ceil(delay / T) + 1 cycles for ZVD.
  // Afterwards the output is bit for bit that of a shaper that never saw it.
  const double T = 0.002;
  for (ShaperKind kind : {ShaperKind::kNone, ShaperKind::kZvd}) {
    InputShaper faulted(ShaperConfig{kind, 0.05}, CraneParams{}, T), clean(ShaperConfig{kind, 0.05}, CraneParams{}, T);
    const long long support = static_cast<long long>(std::ceil(faulted.delay() / T)) + 1;
    const QuinticReference ref;
    const long long k_nan = 3000;
    long long last_nan = -1;
    for (long long k = 0; k < k_nan + support + 50; ++k) {
      const double t = static_cast<double>(k) * T;
      ReferenceSample r = ref.sample(t);
      const ReferenceSample c = clean.shape(r, t);
      if (k == k_nan) r.pos[0] = r.vel[0] = r.acc[0] = std::numeric_limits<double>::quiet_NaN();
      const ReferenceSample f = faulted.shape(r, t);
      if (!std::isfinite(f.pos[0]) || !std::isfinite(f.vel[0]) || !std::isfinite(f.acc[0])) {
        last_nan = k;
      } else if (k > k_nan) {
        EXPECT_EQ(f.pos, c.pos) << "k = " << k;
        EXPECT_EQ(f.vel, c.vel) << "k = " << k;
        EXPECT_EQ(f.acc, c.acc) << "k = " << k;
      }
      EXPECT_EQ(f.pos[1], c.pos[1]) << "k = " << k;  // the other axis never sees it
    }
    if (kind == ShaperKind::kNone) EXPECT_EQ(last_nan, k_nan);
    else EXPECT_GE(last_nan, k_nan + support - 2);
    EXPECT_LT(last_nan, k_nan + support) << static_cast<int>(kind);
  }
}

TEST(InputShaper, HoldsSkippedCyclesAndIgnoresTimeGoingBack) {
  InputShaper a(ShaperConfig{}, CraneParams{}, 0.01), b(ShaperConfig{}, CraneParams{}, 0.01);
  ReferenceSample r;
  r.pos = Vec2(1.0, 2.0);
  a.shape(ReferenceSample{}, 0.0);
  b.shape(ReferenceSample{}, 0.0);
  // a gets every cycle, b misses cycles 1..9: b's history repeats the cycle-0 sample there.
  for (int k = 1; k < 10; ++k) a.shape(ReferenceSample{}, 0.01 * k);
  const ReferenceSample sa = a.shape(r, 0.1), sb = b.shape(r, 0.1);
  EXPECT_EQ(sa.pos, sb.pos);
  const ReferenceSample again = b.shape(ReferenceSample{}, 0.05);  // time going back: not stored
  EXPECT_EQ(again.pos, sb.pos);
  const ReferenceSample same = b.shape(ReferenceSample{}, 0.1);  // the same time again: not stored
  EXPECT_EQ(same.pos, sb.pos);
  // After the gap both histories are the same sample for sample: a ramp fed to both for longer
  // than the shaper's delay gives the same output at every cycle.
  const int n = static_cast<int>(a.delay() / 0.01) + 10;
  for (int k = 11; k < 11 + n; ++k) {
    ReferenceSample ramp;
    ramp.pos = Vec2(0.01 * k, -0.02 * k);
    const double t = 0.01 * k;
    const ReferenceSample oa = a.shape(ramp, t), ob = b.shape(ramp, t);
    ASSERT_EQ(oa.pos, ob.pos) << "cycle " << k;
  }
  b.reset();
  const ReferenceSample fresh = b.shape(r, 7.0);  // after reset the first sample is the rest before it
  EXPECT_NEAR(fresh.pos[0], 1.0, 1e-15);
  EXPECT_NEAR(fresh.pos[1], 2.0, 1e-15);
}

TEST(InputShaper, RefusesBadConfigurationAtConstruction) {
  ShaperConfig bad;
  bad.ei_tolerance = 0.0;
  EXPECT_THROW(InputShaper(bad, CraneParams{}, 0.002), ConfigError);
  try {
    InputShaper(bad, CraneParams{}, 0.002);
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.status().owner, "ShaperConfig");
    EXPECT_EQ(e.status().field, "ei_tolerance");
  }
  // The tolerance's range is (0, 0.5]: both ends exactly (a bound of 0.75 survived the tests).
  bad.ei_tolerance = std::nextafter(0.5, 1.0);
  EXPECT_EQ(bad.validate().message, "ShaperConfig.ei_tolerance must be in (0, 0.5] and finite (got 0.5000000000000001)");
  bad.ei_tolerance = 0.5;
  EXPECT_TRUE(bad.validate().ok());
  bad.ei_tolerance = std::nextafter(0.0, 1.0);
  EXPECT_TRUE(bad.validate().ok());
  EXPECT_THROW(InputShaper(ShaperConfig{}, CraneParams{}, 1e-9), ConfigError);  // a 1e9-sample buffer
  ShapedPdConfig pd;
  pd.Kp[1] = -1.0;
  EXPECT_THROW(ShapedPd{pd}, ConfigError);
}

// ShapedPdConfig::validate() checks its own fields, then each of the four configurations it
// holds: a bad value in any one of them is refused with that configuration's message.
TEST(ShapedControllers, PdConfigRefusesABadValueInEachConfigurationItHolds) {
  EXPECT_TRUE(ShapedPdConfig{}.validate().ok());
  ShapedPdConfig c;
  c.shaper.ei_tolerance = 0.75;
  EXPECT_NE(c.validate().message.find("ShaperConfig.ei_tolerance"), std::string::npos) << c.validate().message;
  c = ShapedPdConfig{};
  c.limit.max_force[1] = -5.0;
  EXPECT_NE(c.validate().message.find("ActuatorLimit.max_force[1]"), std::string::npos) << c.validate().message;
  c = ShapedPdConfig{};
  c.faults.max_abs_angle = 2.0;
  EXPECT_NE(c.validate().message.find("FaultPolicy.max_abs_angle"), std::string::npos) << c.validate().message;
  c = ShapedPdConfig{};
  c.nominal.l2 = -1.0;
  EXPECT_NE(c.validate().message.find("CraneParams.l2"), std::string::npos) << c.validate().message;
  EXPECT_THROW(ShapedPd{c}, ConfigError);
}

// Conditional integration: the integral of the error advances on every unclipped cycle (the
// first has none: no time has passed), and stands still on a clipped one (no wind-up).
TEST(ShapedControllers, PdIntegratesTheErrorOnUnclippedCyclesOnly) {
  ShapedPdConfig c;
  c.shaper.kind = ShaperKind::kNone;
  c.friction_feedforward = c.inertia_feedforward = false;
  c.Kd = Vec2::Zero();
  c.limit.max_force = Vec2(100.0, 100.0);
  ShapedPd pd(c);
  Measurement m;  // at rest at 0
  ReferenceSample r;
  r.pos = Vec2(0.01, -0.02);  // Kp e = (6.25, -22.5) N: inside the limit
  ControlOutput out;
  constexpr double dt = 0.002;
  for (int k = 0; k < 4; ++k) {
    ASSERT_EQ(pd.update(m, r, k * dt, out), ControlStatus::kOk) << k;
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(out.force[i], c.Kp[i] * r.pos[i] + c.Ki[i] * (k * dt) * r.pos[i], 1e-12) << k << " " << i;
  }
  // A clipped cycle: its error does not enter the integral ...
  ReferenceSample far = r;
  far.pos = Vec2(1.0, -1.0);
  ASSERT_EQ(pd.update(m, far, 4 * dt, out), ControlStatus::kSaturated);
  // ... so the next cycle's integral is that of the three unclipped steps before it and its own.
  ASSERT_EQ(pd.update(m, r, 5 * dt, out), ControlStatus::kOk);
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(out.force[i], c.Kp[i] * r.pos[i] + c.Ki[i] * (4 * dt) * r.pos[i], 1e-12) << i;
}

// The PD's inertia feed-forward is the moving mass times the reference acceleration: with the
// trolleys on the reference (no error) and no friction feed-forward, that is the whole force.
TEST(ShapedControllers, PdInertiaFeedForwardIsMassTimesAcceleration) {
  ShapedPdConfig c;
  c.shaper.kind = ShaperKind::kNone;
  c.friction_feedforward = false;
  ShapedPd pd(c);
  Measurement m;
  m.q[kX] = 1.0, m.q[kY] = -0.5, m.qd[kX] = 0.2, m.qd[kY] = 0.1;
  ReferenceSample r;
  r.pos = Vec2(1.0, -0.5), r.vel = Vec2(0.2, 0.1), r.acc = Vec2(0.4, -0.2);
  ControlOutput out;
  ASSERT_EQ(pd.update(m, r, 0.0, out), ControlStatus::kOk);
  EXPECT_DOUBLE_EQ(out.force[0], (15.0 + 5.0 + 5.0) * 0.4);
  EXPECT_DOUBLE_EQ(out.force[1], (35.0 + 5.0 + 5.0) * -0.2);
}

// The PD's friction feed-forward is the plant's friction law at the reference speed,
// f_r tanh(v / eps) + k_r |v| v per axis (dynamics.cpp's resistance(), with the nominal
// coefficients, some made distinct here): on the reference with zero acceleration, the whole force.
TEST(ShapedControllers, PdFrictionFeedForwardIsTheFrictionLawAtTheReferenceSpeed) {
  ShapedPdConfig c;
  c.shaper.kind = ShaperKind::kNone;
  c.inertia_feedforward = false;
  c.nominal.f_rx = 4.0, c.nominal.f_ry = 6.0, c.nominal.k_rx = 3.0, c.nominal.k_ry = 5.0;
  c.nominal.eps_x = 0.01, c.nominal.eps_y = 0.02;
  ShapedPd pd(c);
  for (const double v : {0.3, -0.7, 0.004}) {
    Measurement m;
    m.q[kX] = 1.0, m.q[kY] = -0.5, m.qd[kX] = v, m.qd[kY] = -v;
    ReferenceSample r;
    r.pos = Vec2(1.0, -0.5), r.vel = Vec2(v, -v), r.acc = Vec2::Zero();
    ControlOutput out;
    pd.reset();
    ASSERT_EQ(pd.update(m, r, 0.0, out), ControlStatus::kOk);
    EXPECT_NEAR(out.force[0], 4.0 * std::tanh(v / 0.01) + 3.0 * std::abs(v) * v, 1e-12) << v;
    EXPECT_NEAR(out.force[1], 6.0 * std::tanh(-v / 0.02) - 5.0 * std::abs(v) * v, 1e-12) << v;
  }
}

// The PD's first cycle has no integral yet (no time has passed): its force is Kp e + Kd e'.
TEST(ShapedControllers, PdFirstCycleHasNoIntegral) {
  ShapedPdConfig c;
  c.shaper.kind = ShaperKind::kNone;
  c.friction_feedforward = false;
  ShapedPd pd(c);
  Measurement m;  // at rest at 0
  ReferenceSample r;
  r.pos = Vec2(0.01, -0.02), r.vel = Vec2(0.001, 0.002);
  ControlOutput out;
  ASSERT_EQ(pd.update(m, r, 5.0, out), ControlStatus::kOk);
  for (int i = 0; i < 2; ++i) EXPECT_DOUBLE_EQ(out.force[i], c.Kp[i] * r.pos[i] + c.Kd[i] * r.vel[i]) << i;
}

// A non-finite reference is not fed to the shaper: held over as a fault sample by the inner law,
// it leaves no NaN in the shaper's memory, so the cycles after it are ordinary again.
TEST(ShapedControllers, ANonFiniteReferenceDoesNotEnterTheShaper) {
  ShaperConfig zv;
  zv.kind = ShaperKind::kZv;
  ShapedAsmcTde tde(asmc_tde_defaults(), zv);
  ShapedPdConfig pd_config;
  pd_config.shaper = zv;
  ShapedPd pd(pd_config);
  for (Controller* ctl : {static_cast<Controller*>(&tde), static_cast<Controller*>(&pd)}) {
    Measurement m;
    ControlOutput out;
    const QuinticReference ref;
    for (int k = 0; k < 400; ++k) {
      const double t = k * 0.002;
      ReferenceSample r = ref.sample(t);
      if (k == 50) r.pos[0] = std::numeric_limits<double>::quiet_NaN();
      const ControlStatus st = ctl->update(m, r, t, out);
      if (k == 50) EXPECT_EQ(st, ControlStatus::kHoldingForce) << ctl->name();
      else EXPECT_EQ(st, ControlStatus::kOk) << ctl->name() << " " << k;
      EXPECT_TRUE(out.force.allFinite()) << ctl->name() << " " << k;
    }
  }
}

// After reset() the PD is a fresh controller: its first cycle has no integral whatever time
// passed since the last cycle before the reset, and its output is a new PD's bit for bit.
TEST(ShapedControllers, PdAfterResetIsANewPd) {
  ShapedPd used, fresh;
  Measurement m;
  ReferenceSample r;
  r.pos = Vec2(0.3, -0.2);
  ControlOutput out, expected;
  for (int k = 0; k < 100; ++k) used.update(m, r, k * 0.002, out);
  used.reset();
  m.q[kX] = 0.05;
  for (int k = 0; k < 3; ++k) {
    const double t = 5.0 + k * 0.002;
    ASSERT_EQ(used.update(m, r, t, out), ControlStatus::kOk);
    ASSERT_EQ(fresh.update(m, r, t, expected), ControlStatus::kOk);
    EXPECT_EQ(out.force, expected.force) << k;
  }
}

TEST(ShapedControllers, FaultPolicyAndResetLikeTheOthers) {
  ShapedPd pd;
  ShapedAsmcTde tde;
  for (Controller* c : {static_cast<Controller*>(&pd), static_cast<Controller*>(&tde)}) {
    ControlOutput out;
    Measurement m;
    ReferenceSample r;
    EXPECT_EQ(c->update(m, r, 0.0, out), ControlStatus::kOk);
    m.q[kTh1] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(c->update(m, r, 0.002, out), ControlStatus::kHoldingForce);
    EXPECT_EQ(out.fault, MeasurementFault::kNonFinite);
    m.q[kTh1] = 0.0;
    r.pos[0] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(c->update(m, r, 0.004, out), ControlStatus::kHoldingForce);
    EXPECT_EQ(out.fault, MeasurementFault::kNonFiniteReference);
    r.pos[0] = 0.0;
    for (int k = 0; k < 10; ++k) m.q[kX] = 1e300, c->update(m, r, 0.006 + 0.002 * k, out);
    EXPECT_EQ(out.status, ControlStatus::kFault);
    c->reset();
    m.q[kX] = 0.0;
    EXPECT_EQ(c->update(m, r, 0.0, out), ControlStatus::kOk);
    EXPECT_TRUE(out.force.allFinite());
  }
  EXPECT_STREQ(pd.name(), "zvd_pd");
  EXPECT_STREQ(tde.name(), "zvd_asmc_tde");
}

TEST(ShapedControllers, PidTracksTheShapedMoveAndLeavesLittleSwing) {
  // The whole loop on the nominal plant from rest: the shaped move arrives and the swing the
  // move itself excites stays small (no initial swing here, unlike Table 1).
  SimulationConfig sim;
  sim.initial = State{};
  sim.duration = 45.0;
  sim.reference.moves = {Move{0.0, Vec2(3.0, 3.0), Vec2(10.0, 8.0)}};
  for (ShaperKind k : {ShaperKind::kZv, ShaperKind::kZvd, ShaperKind::kEi}) {
    ShapedPdConfig cfg;
    cfg.shaper.kind = k;
    ShapedPd pd(cfg);
    SimulationLog log(sim.num_samples(cfg.T));
    const SimulationSummary sum = simulate(sim, pd, log.view());
    ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
    const std::size_t n = static_cast<std::size_t>(sum.samples);
    double late = 0.0;
    for (std::size_t i = n - 2500; i < n; ++i)  // the last 5 s
      for (int j = 2; j < 6; ++j) late = std::max(late, std::abs(log.q[6 * i + j]));
    EXPECT_NEAR(log.q[6 * (n - 1) + 0], 3.0, 2e-3) << to_string(k);
    EXPECT_NEAR(log.q[6 * (n - 1) + 1], 3.0, 2e-3) << to_string(k);
    EXPECT_LT(late, 5e-3) << to_string(k);
  }
}

}  // namespace
}  // namespace antisway
