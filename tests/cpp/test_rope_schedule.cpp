// Every trolley law and the estimator on a changing rope length: the grid of designs, the
// interpolation (continuous, close to a direct design), the variable-delay shaper, the sliding
// laws on the measured length, and the fixed-crane behaviour (a NaN length) bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "alloc_counter.hpp"
#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/estimator.hpp"
#include "antisway/control/input_shaper.hpp"
#include "antisway/control/rope_schedule.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A crane none of the presets is: l1 from 0.9 m to 3.7 m over a 0.35 m payload rope.
CraneParams crane() { return test::generic_crane(); }
constexpr double kMin = 0.9, kMax = 3.7;

// A lowering with some swing: the state a law sees at sample k of a 0.9 -> 3.7 m lowering.
Measurement lowering(int k, double rope_rate = 0.3) {
  const double t = k * test::kPeriod;
  Measurement m;
  m.q << 0.2 * t, 0.1 * t, 0.02 * std::sin(2.0 * t), 0.015 * std::cos(1.7 * t), 0.01 * std::sin(3.0 * t), 0.01 * t;
  m.qd << 0.2, 0.1, 0.04 * std::cos(2.0 * t), -0.0255 * std::sin(1.7 * t), 0.03 * std::cos(3.0 * t), 0.01;
  m.rope_length = kMin + rope_rate * t;
  m.rope_rate = rope_rate;
  return m;
}

TdeLqrConfig lqr_config(bool ranged) {
  TdeLqrConfig c;
  c.nominal = crane();
  if (ranged) {
    c.rope_range = Vec2(kMin, kMax);
  }
  return c;
}

TEST(RopeGrid, GeometricNodesBoundTheFrequencyStep) {
  const std::vector<double> nodes = rope_grid(kMin, kMax);
  ASSERT_GE(nodes.size(), 2u);
  EXPECT_EQ(nodes.front(), kMin);
  EXPECT_EQ(nodes.back(), kMax);
  for (std::size_t k = 1; k < nodes.size(); ++k) {
    // sqrt(g / l) between neighbours changes by at most the step, and not needlessly less.
    const double change = std::sqrt(nodes[k] / nodes[k - 1]) - 1.0;
    EXPECT_LE(change, kRopeFrequencyStep * (1.0 + 1e-12));
    EXPECT_GT(change, 0.5 * kRopeFrequencyStep);
  }
}

TEST(RopeGrid, LocateClampsAndInterpolates) {
  const std::vector<double> nodes = {1.0, 2.0, 4.0};
  EXPECT_EQ(locate_rope_length(nodes, 0.5).index, 0);
  EXPECT_EQ(locate_rope_length(nodes, 0.5).weight, 0.0);
  EXPECT_EQ(locate_rope_length(nodes, 9.0).index, 1);
  EXPECT_EQ(locate_rope_length(nodes, 9.0).weight, 1.0);
  EXPECT_EQ(locate_rope_length(nodes, 3.0).index, 1);
  EXPECT_DOUBLE_EQ(locate_rope_length(nodes, 3.0).weight, 0.5);
  EXPECT_EQ(locate_rope_length(nodes, 2.0).index, 1);
  EXPECT_EQ(locate_rope_length(nodes, 2.0).weight, 0.0);
}

TEST(RopeGrid, BadRangeNamesTheField) {
  EXPECT_TRUE(check_rope_range("X", Vec2::Zero()).ok());
  EXPECT_TRUE(check_rope_range("X", Vec2(0.5, 2.0)).ok());
  const ConfigStatus half = check_rope_range("TdeLqrConfig", Vec2(0.0, 2.0));
  EXPECT_FALSE(half.ok());
  EXPECT_NE(half.message.find("TdeLqrConfig.rope_range[0]"), std::string::npos) << half.message;
  const ConfigStatus reversed = check_rope_range("TdeLqrConfig", Vec2(2.0, 1.0));
  EXPECT_FALSE(reversed.ok());
  EXPECT_NE(reversed.message.find("TdeLqrConfig.rope_range[1]"), std::string::npos) << reversed.message;
  EXPECT_FALSE(check_rope_range("X", Vec2(kNaN, kNaN)).ok());
  EXPECT_FALSE(check_rope_range("X", Vec2(1.0, 1.0e9)).ok());  // more grid nodes than kMaxRopeNodes
  TdeLqrConfig c = lqr_config(true);
  c.rope_range[1] = 0.5 * c.rope_range[0];
  EXPECT_THROW(TdeLqr{c}, ConfigError);
  ShaperConfig s;
  s.rope_range = Vec2(1.0, 0.0);
  EXPECT_FALSE(s.validate().ok());
  EstimatorConfig e;
  e.rope_range = Vec2(-1.0, 2.0);
  EXPECT_FALSE(e.validate().ok());
}

TEST(TdeLqrRope, NodesAreDirectDesignsAndMidpointsClose) {
  const TdeLqr ranged(lqr_config(true));
  const std::vector<double>& nodes = ranged.rope_nodes();
  double worst = 0.0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    for (double at : {0.0, 0.5}) {
      if (at > 0.0 && k + 1 == nodes.size()) continue;
      const double l1 = at == 0.0 ? nodes[k] : std::sqrt(nodes[k] * nodes[k + 1]);
      TdeLqrConfig direct = lqr_config(false);
      direct.nominal.l1 = l1;
      const Eigen::Matrix<double, 2, 7> K = TdeLqr(direct).gain(), Ki = ranged.gain_at(l1);
      const double error = (Ki - K).cwiseAbs().maxCoeff() / K.cwiseAbs().maxCoeff();
      if (at == 0.0) {
        EXPECT_LE(error, 1e-12) << "node " << l1;
      }
      worst = std::max(worst, error);
    }
  }
  // Linear interpolation between nodes 2 % apart in frequency: the error is second order in
  // the step (measured 1.2e-4 on this crane).
  EXPECT_LE(worst, 1e-3);
  std::printf("[ rope ] TDE-LQR %zu nodes on %.2f..%.2f m, worst relative gain error between nodes %.3g\n",
              nodes.size(), kMin, kMax, worst);
}

TEST(TdeLqrRope, GainContinuousAcrossNodes) {
  const TdeLqr ranged(lqr_config(true));
  const std::vector<double>& nodes = ranged.rope_nodes();
  // Around every inner node the gain moves by a step proportional to the length step (no jump).
  for (std::size_t k = 1; k + 1 < nodes.size(); ++k) {
    const double h = 1e-9 * nodes[k];
    const double jump = (ranged.gain_at(nodes[k] + h) - ranged.gain_at(nodes[k] - h)).cwiseAbs().maxCoeff();
    const double slope = (ranged.gain_at(nodes[k + 1]) - ranged.gain_at(nodes[k - 1])).cwiseAbs().maxCoeff() /
                         (nodes[k + 1] - nodes[k - 1]);
    EXPECT_LE(jump, 4.0 * slope * 2.0 * h + 1e-12 * ranged.gain_at(nodes[k]).cwiseAbs().maxCoeff()) << "node " << k;
  }
  // Outside the range: the end designs, no extrapolation.
  EXPECT_EQ(ranged.gain_at(0.1), ranged.gain_at(kMin));
  EXPECT_EQ(ranged.gain_at(50.0), ranged.gain_at(kMax));
}

// Every force of a run of `c` fed `m(k)` for n samples.
template <class C, class F>
std::vector<Vec2> run(C& c, F&& m, int n) {
  std::vector<Vec2> forces;
  ControlOutput out;
  for (int k = 0; k < n; ++k) {
    const double t = k * test::kPeriod;
    c.update(m(k), test::paper_ref(t), t, out);
    forces.push_back(out.force);
  }
  return forces;
}

bool same_bits(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec2)) == 0;
}

Measurement without_hoist(int k) {
  Measurement m = lowering(k);
  m.rope_length = m.rope_rate = kNaN;
  return m;
}

TEST(RopeSchedule, NaNLengthIsTheFixedCraneBitForBit) {
  constexpr int n = 400;
  TdeLqr fixed(lqr_config(false)), ranged(lqr_config(true));
  EXPECT_TRUE(same_bits(run(fixed, without_hoist, n), run(ranged, without_hoist, n)));
  ShapedPdConfig pd;
  pd.nominal = crane();
  ShapedPd pd_fixed(pd);
  pd.shaper.rope_range = Vec2(kMin, kMax);
  ShapedPd pd_ranged(pd);
  EXPECT_TRUE(same_bits(run(pd_fixed, without_hoist, n), run(pd_ranged, without_hoist, n)));
  // The sliding laws: a NaN length is the nominal, a measured nominal length at rest too.
  SlidingModeConfig sm = asmc_tde_defaults();
  sm.nominal = crane();
  AsmcTde a(sm), b(sm);
  auto nominal_rope = [&](int k) {
    Measurement m = without_hoist(k);
    m.rope_length = sm.nominal.l1;
    m.rope_rate = 0.0;
    return m;
  };
  EXPECT_TRUE(same_bits(run(a, without_hoist, n), run(b, nominal_rope, n)));
  SmcSac s1(SmcSacReading::kModel, sm), s2(SmcSacReading::kModel, sm);
  EXPECT_TRUE(same_bits(run(s1, without_hoist, n), run(s2, nominal_rope, n)));
}

TEST(RopeSchedule, MeasuredLengthChangesEveryLaw) {
  constexpr int n = 200;
  auto differs = [](auto& x, auto& y) {
    const std::vector<Vec2> a = run(x, without_hoist, n), b = run(y, [](int k) { return lowering(k); }, n);
    return !same_bits(a, b);
  };
  TdeLqr l1(lqr_config(true)), l2(lqr_config(true));
  EXPECT_TRUE(differs(l1, l2));
  SlidingModeConfig sm = asmc_tde_defaults();
  sm.nominal = crane();
  AsmcTde a1(sm), a2(sm);
  EXPECT_TRUE(differs(a1, a2));
  SmcSac s1(SmcSacReading::kPlain, sm), s2(SmcSacReading::kPlain, sm);
  EXPECT_TRUE(differs(s1, s2));
}

// The sliding surface on a hoisting rope carries the rate term of q_lu = l1 th_hook + l2 th_payload.
TEST(RopeSchedule, SurfaceHasTheRopeRateTerm) {
  Measurement m = lowering(100, 0.5);
  const ReferenceSample r = test::paper_ref(0.2);
  const Vec2 Gamma(12.0, 15.0);
  const SurfaceTerms moving = hoisting_surface(m, r, Gamma, m.rope_length, 0.35, 0.5);
  const SurfaceTerms still = sliding_surface(m, r, Gamma, m.rope_length, 0.35);
  EXPECT_DOUBLE_EQ(moving.ed[0], still.ed[0] - 0.5 * m.q[kTh1]);
  EXPECT_DOUBLE_EQ(moving.ed[1], still.ed[1] - 0.5 * m.q[kTh2]);
  EXPECT_DOUBLE_EQ(moving.s[0], moving.ed[0] + Gamma[0] * moving.e[0]);
  // Its rate, by a central difference of e along a hoisting motion: ed is de/dt.
  const double h = 1e-6;
  auto e_at = [&](double dt) {
    Measurement p = m;
    p.q += dt * m.qd;
    p.rope_length += dt * 0.5;
    ReferenceSample rr = r;
    rr.pos += dt * r.vel;
    return sliding_surface(p, rr, Gamma, p.rope_length, 0.35).e;
  };
  const Vec2 numeric = (e_at(h) - e_at(-h)) / (2.0 * h);
  EXPECT_NEAR(numeric[0], moving.ed[0], 1e-8);
  EXPECT_NEAR(numeric[1], moving.ed[1], 1e-8);
}

ShaperConfig ranged_shaper(ShaperKind kind) {
  ShaperConfig s;
  s.kind = kind;
  s.rope_range = Vec2(kMin, kMax);
  return s;
}

TEST(ShaperRope, ImpulsesContinuousAndSumToOne) {
  for (ShaperKind kind : {ShaperKind::kZv, ShaperKind::kZvd, ShaperKind::kEi}) {
    const InputShaper shaper(ranged_shaper(kind), crane(), test::kPeriod);
    ImpulseSequence prev = shaper.impulses_at(0, kMin);
    for (double l1 = kMin; l1 <= kMax; l1 += 1e-3) {
      const ImpulseSequence s = shaper.impulses_at(0, l1);
      double sum = 0.0;
      for (int i = 0; i < s.count; ++i) {
        sum += s.amplitude[i];
        EXPECT_GT(s.amplitude[i], 0.0);
        // 1 mm of rope moves no impulse by more than a few ms (no reordering jump).
        EXPECT_LE(std::abs(s.time[i] - prev.time[i]), 5e-3) << to_string(kind) << " l1 " << l1;
      }
      EXPECT_NEAR(sum, 1.0, 1e-14);
      prev = s;
    }
    // Its slow mode's residual at each node's own length is the kind's design value.
    const InputShaper at_max(ShaperConfig{kind}, [] { CraneParams p = crane(); p.l1 = kMax; return p; }(), test::kPeriod);
    EXPECT_LE(residual_vibration(shaper.impulses_at(0, kMax), at_max.modes(0)[0]),
              kind == ShaperKind::kEi ? 0.05 + 1e-9 : 1e-9);
  }
}

TEST(ShaperRope, OutputContinuousWhileLowering) {
  InputShaper shaper(ranged_shaper(ShaperKind::kZvd), crane(), test::kPeriod);
  EXPECT_GE(shaper.capacity(), static_cast<std::size_t>(0));
  ReferenceSample prev;
  double worst_pos = 0.0, worst_vel = 0.0;
  for (int k = 0; k < 15000; ++k) {
    const double t = k * test::kPeriod;
    const Measurement m = lowering(k, 0.1);
    const ReferenceSample r = shaper.shape(test::paper_ref(t), t, m.rope_length, m.rope_rate);
    if (k > 0) {
      worst_pos = std::max(worst_pos, (r.pos - prev.pos).cwiseAbs().maxCoeff());
      worst_vel = std::max(worst_vel, (r.vel - prev.vel).cwiseAbs().maxCoeff());
    }
    prev = r;
  }
  // A convex combination of the raw reference moves per period by at most its peak speed
  // (1.875 x 3 m / 20 s) times T, the impulses' own motion (|t_i'| < 0.2 here) and the amplitudes'
  // adding at most a fifth; the velocity likewise by the peak acceleration (5.77 x 3 m / 20^2 s^2)
  // times T: no step anywhere, at a node neither.
  EXPECT_LE(worst_pos, 1.2 * 0.28125 * test::kPeriod);
  EXPECT_LE(worst_vel, 1.2 * 0.0433 * test::kPeriod);
  std::printf("[ rope ] shaped step per period while lowering: position %.3g m, velocity %.3g m/s\n", worst_pos,
              worst_vel);
}

TEST(ShaperRope, RestStaysAtRestWhileTheRopeMoves) {
  InputShaper shaper(ranged_shaper(ShaperKind::kZvd), crane(), test::kPeriod);
  ReferenceSample rest;
  rest.pos = Vec2(2.0, -1.5);
  for (int k = 0; k < 5000; ++k) {
    const Measurement m = lowering(k, 0.5);
    const ReferenceSample r = shaper.shape(rest, k * test::kPeriod, m.rope_length, m.rope_rate);
    EXPECT_NEAR(r.pos[0], 2.0, 1e-13);
    EXPECT_NEAR(r.pos[1], -1.5, 1e-13);
    EXPECT_NEAR(r.vel.norm(), 0.0, 1e-13);
  }
}

EstimatorConfig kalman(bool ranged, double l1) {
  EstimatorConfig c;
  c.kind = EstimatorKind::kKalman;
  c.nominal = crane();
  c.nominal.l1 = l1;
  if (ranged) {
    c.rope_range = Vec2(kMin, kMax);
  }
  return c;
}

SensorReading reading(int k) {
  const Measurement m = lowering(k);
  SensorReading r;
  r.value = m.q;
  r.fresh = 0x3f;
  return r;
}

TEST(EstimatorRope, NodeLengthIsTheDirectDesignAndNaNTheNominal) {
  const SensorConfig sensors;
  StateEstimator ranged(kalman(true, crane().l1), sensors, test::kPeriod);
  const double node = ranged.rope_nodes()[3];
  StateEstimator direct(kalman(false, node), sensors, test::kPeriod);
  StateEstimator fixed(kalman(false, crane().l1), sensors, test::kPeriod), ranged_nan(kalman(true, crane().l1), sensors, test::kPeriod);
  Estimate a, b, c, d;
  for (int k = 0; k < 500; ++k) {
    ranged.update(reading(k), Vec2(3.0, -2.0), node, a);
    direct.update(reading(k), Vec2(3.0, -2.0), b);
    fixed.update(reading(k), Vec2(3.0, -2.0), c);
    ranged_nan.update(reading(k), Vec2(3.0, -2.0), kNaN, d);
    ASSERT_LE((a.qd - b.qd).cwiseAbs().maxCoeff(), 1e-12) << k;
    ASSERT_EQ(std::memcmp(c.qd.data(), d.qd.data(), sizeof(Vec6)), 0) << k;
  }
}

TEST(RopeSchedule, NoAllocationWhileTheLengthChanges) {
  TdeLqr lqr(lqr_config(true));
  ShapedPdConfig pd;
  pd.nominal = crane();
  pd.shaper = ranged_shaper(ShaperKind::kZvd);
  ShapedPd shaped(pd);
  SlidingModeConfig sm = asmc_tde_defaults();
  sm.nominal = crane();
  ShapedAsmcTde shaped_asmc(sm, ranged_shaper(ShaperKind::kEi));
  AsmcTde asmc(sm);
  SmcSac smc(SmcSacReading::kModel, sm);
  StateEstimator est(kalman(true, crane().l1), SensorConfig{}, test::kPeriod);
  Controller* laws[] = {&lqr, &shaped, &shaped_asmc, &asmc, &smc};
  ControlOutput out;
  Estimate e;
  test_support::AllocationCounter count;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * test::kPeriod;
    const Measurement m = lowering(k);
    for (Controller* c : laws) c->update(m, test::paper_ref(t), t, out);
    est.update(reading(k), out.force, m.rope_length, e);
  }
  EXPECT_EQ(count.count(), 0u);
}

}  // namespace
}  // namespace antisway
