// The quintic rest-to-rest reference of eq. 23-24 (trajectory.hpp): boundary conditions, hold
// before the start and after arrival, monotonicity, symmetry about the midpoint, the paper's
// literal polynomial, and velocity / acceleration against finite differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "antisway/control/reference.hpp"

namespace antisway {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::vector<QuinticReference> references() {
  std::vector<QuinticReference> refs(5);
  // refs[0]: the paper's (0, 0) -> (3, 3), T_x = 30 s, T_y = 20 s (the defaults).
  refs[1].start = Vec2(1.0, -2.0);  // non-zero start, one axis moving backwards
  refs[1].goal = Vec2(4.0, -5.0);
  refs[1].duration = Vec2(7.0, 0.5);
  refs[2].start = Vec2(-3.0, 10.0);
  refs[2].goal = Vec2(-3.0, 0.0);   // x does not move at all
  refs[2].duration = Vec2(1.0, 100.0);
  refs[3].start = Vec2(1e3, -1e3);  // large coordinates, short move
  refs[3].goal = Vec2(1e3 + 0.01, -1e3 - 0.02);
  // start + (goal - start) is not goal in floating point (-3.656 + 7.13 = 3.4740000000000002):
  // arrival must hold the goal itself, not the polynomial at tau = 1.
  refs[4].start = Vec2(-3.656, 3.358);
  refs[4].goal = Vec2(3.474, -0.672);
  refs[4].duration = Vec2(2.0, 3.0);
  refs[3].duration = Vec2(0.3, 0.05);
  return refs;
}

TEST(Trajectory, DefaultsAreThePapers) {
  const QuinticReference r;
  EXPECT_EQ(r.start, Vec2(0.0, 0.0));
  EXPECT_EQ(r.goal, Vec2(3.0, 3.0));
  EXPECT_EQ(r.duration, Vec2(30.0, 20.0));
  EXPECT_TRUE(r.validate().ok());
}

TEST(Trajectory, BoundaryConditionsAtStartAndArrival) {
  for (const QuinticReference& ref : references()) {
    const ReferenceSample a = ref.sample(0.0);
    EXPECT_EQ(a.pos, ref.start);
    EXPECT_EQ(a.vel, Vec2::Zero());
    EXPECT_EQ(a.acc, Vec2::Zero());
    for (int i = 0; i < 2; ++i) {
      const double T = ref.duration[i], span = ref.goal[i] - ref.start[i];
      const ReferenceSample b = ref.sample(T);
      EXPECT_EQ(b.pos[i], ref.goal[i]);
      EXPECT_EQ(b.vel[i], 0.0);
      EXPECT_EQ(b.acc[i], 0.0);
      // Continuity at both ends: a distance d = 1e-4 T inside, the polynomial's leading terms bound
      // the deviation: |x - x_end| <= 10 |span| (d/T)^3, |v| <= 30 |span|/T (d/T)^2,
      // |a| <= 60 |span|/T^2 (d/T) (plus rounding of the coordinates themselves).
      const double d = 1e-4 * T, r = d / T;
      const double pos_tol = 10.0 * std::abs(span) * r * r * r + 4 * kEps * std::max(std::abs(ref.start[i]), std::abs(ref.goal[i]));
      const ReferenceSample in0 = ref.sample(d), in1 = ref.sample(T - d);
      EXPECT_NEAR(in0.pos[i], ref.start[i], pos_tol);
      EXPECT_NEAR(in1.pos[i], ref.goal[i], pos_tol);
      EXPECT_LE(std::abs(in0.vel[i]), 30.0 * std::abs(span) / T * r * r * (1 + 1e-12));
      EXPECT_LE(std::abs(in1.vel[i]), 30.0 * std::abs(span) / T * r * r * (1 + 1e-9));
      EXPECT_LE(std::abs(in0.acc[i]), 60.0 * std::abs(span) / (T * T) * r * (1 + 1e-12));
      EXPECT_LE(std::abs(in1.acc[i]), 60.0 * std::abs(span) / (T * T) * r * (1 + 1e-9));
    }
  }
}

TEST(Trajectory, HeldBeforeStartAndConstantAfterArrival) {
  std::mt19937_64 rng(3);
  for (const QuinticReference& ref : references()) {
    const double Tmax = ref.duration.maxCoeff();
    std::uniform_real_distribution<double> after(Tmax, Tmax + 1e4), before(-1e4, 0.0);
    for (int n = 0; n < 200; ++n) {
      const ReferenceSample a = ref.sample(after(rng));
      EXPECT_EQ(a.pos, ref.goal);
      EXPECT_EQ(a.vel, Vec2::Zero());
      EXPECT_EQ(a.acc, Vec2::Zero());
      const ReferenceSample b = ref.sample(before(rng));
      EXPECT_EQ(b.pos, ref.start);
      EXPECT_EQ(b.vel, Vec2::Zero());
      EXPECT_EQ(b.acc, Vec2::Zero());
    }
    for (double t : {1e9, 1e300, std::numeric_limits<double>::infinity()}) {
      EXPECT_EQ(ref.sample(t).pos, ref.goal);
      EXPECT_EQ(ref.sample(t).vel, Vec2::Zero());
    }
    for (double t : {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
      const ReferenceSample s = ref.sample(t);
      EXPECT_EQ(s.pos, ref.start);
      EXPECT_EQ(s.vel, Vec2::Zero());
      EXPECT_EQ(s.acc, Vec2::Zero());
    }
    // Each axis arrives at its own time: between T_y and T_x only x still moves.
    const QuinticReference paper;
    const ReferenceSample mid = paper.sample(25.0);
    EXPECT_EQ(mid.pos[1], 3.0);
    EXPECT_EQ(mid.vel[1], 0.0);
    EXPECT_GT(mid.vel[0], 0.0);
    EXPECT_LT(mid.pos[0], 3.0);
  }
}

// At t = 0 the sample is the start itself, not the polynomial at 0 (start + span x 0): the two
// differ in the sign of a start of -0.0, and for a move of zero duration, which is at its goal
// only after t = 0.
TEST(Trajectory, AtTimeZeroTheStartItself) {
  QuinticReference ref;
  ref.start = Vec2(-0.0, -0.0);
  const ReferenceSample s = ref.sample(0.0);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(s.pos[i], 0.0) << i;
    EXPECT_TRUE(std::signbit(s.pos[i])) << i;
  }
  double pos = 0.0, vel = 1.0, acc = 1.0;
  quintic_rest_to_rest(1.0, 2.0, 0.0, 0.0, pos, vel, acc);
  EXPECT_EQ(pos, 1.0);
  EXPECT_EQ(vel, 0.0);
  EXPECT_EQ(acc, 0.0);
  quintic_rest_to_rest(1.0, 2.0, 0.0, 1e-300, pos, vel, acc);
  EXPECT_EQ(pos, 2.0);
}

TEST(Trajectory, MonotoneWithSignedVelocity) {
  for (const QuinticReference& ref : references()) {
    for (int i = 0; i < 2; ++i) {
      const double T = ref.duration[i], span = ref.goal[i] - ref.start[i], dir = span > 0 ? 1.0 : (span < 0 ? -1.0 : 0.0);
      double prev = ref.sample(-1.0).pos[i];
      for (int k = 0; k <= 4000; ++k) {
        const double t = T * k / 4000.0 * 1.01;
        const ReferenceSample s = ref.sample(t);
        EXPECT_GE(dir * (s.pos[i] - prev), 0.0) << "axis " << i << " t " << t;
        EXPECT_GE(dir * s.vel[i], 0.0) << "axis " << i << " t " << t;
        if (span == 0.0) {
          EXPECT_EQ(s.pos[i], ref.start[i]);
          EXPECT_EQ(s.vel[i], 0.0);
          EXPECT_EQ(s.acc[i], 0.0);
        }
        prev = s.pos[i];
      }
    }
  }
}

TEST(Trajectory, SymmetricAboutTheMidpoint) {
  // x_r - x_mid is odd about T/2, the velocity even, the acceleration odd. The peak velocity is
  // 15/8 span/T at T/2; the peak acceleration 10/sqrt(3) span/T^2 at tau = 1/2 - sqrt(3)/6.
  // Rounding tolerances: the nested polynomials cancel near the ends (e.g. the velocity factor
  // 30 - 60 tau + 30 tau^2 = 30 (1 - tau)^2), so their absolute error is about (sum of the
  // absolute coefficients) eps times the scale: 31 eps |span| for the position, 120 eps |span|/T
  // for the velocity and 360 eps |span|/T^2 for the acceleration; bounds below are twice that
  // (two evaluations compared) plus the rounding of the coordinates and of t = T/2 +- u.
  for (const QuinticReference& ref : references()) {
    for (int i = 0; i < 2; ++i) {
      const double T = ref.duration[i], span = ref.goal[i] - ref.start[i];
      const double mid = 0.5 * (ref.start[i] + ref.goal[i]);
      const double scale = std::max(std::abs(ref.start[i]), std::abs(ref.goal[i]));
      const double tol_x = 2 * (31 * kEps * std::abs(span) + 2 * kEps * scale);
      const double tol_v = 2 * 120 * kEps * std::abs(span) / T, tol_a = 2 * 360 * kEps * std::abs(span) / (T * T);
      const ReferenceSample c = ref.sample(0.5 * T);
      EXPECT_NEAR(c.pos[i], mid, tol_x);
      EXPECT_NEAR(c.vel[i], 15.0 / 8.0 * span / T, tol_v);
      EXPECT_NEAR(c.acc[i], 0.0, tol_a);
      for (int k = 1; k < 50; ++k) {
        const double u = 0.5 * T * k / 50.0;
        const ReferenceSample p = ref.sample(0.5 * T + u), m = ref.sample(0.5 * T - u);
        EXPECT_NEAR(p.pos[i] - mid, mid - m.pos[i], tol_x);
        EXPECT_NEAR(p.vel[i], m.vel[i], tol_v);
        EXPECT_NEAR(p.acc[i], -m.acc[i], tol_a);
        EXPECT_LE(std::abs(p.vel[i]), std::abs(c.vel[i]) + tol_v);
      }
      const double tau_a = 0.5 - std::sqrt(3.0) / 6.0;
      EXPECT_NEAR(ref.sample(tau_a * T).acc[i], 10.0 / std::sqrt(3.0) * span / (T * T), tol_a);
    }
  }
}

TEST(Trajectory, MatchesThePapersPolynomial) {
  // Eq. 23-24 written out literally for a start at 0: 6 x_d tau^5 - 15 x_d tau^4 + 10 x_d tau^3.
  const QuinticReference ref;  // (0, 0) -> (3, 3), T = (30, 20)
  for (int k = 0; k <= 600; ++k) {
    const double t = 0.05 * k;
    const ReferenceSample s = ref.sample(t);
    for (int i = 0; i < 2; ++i) {
      const double xd = ref.goal[i], T = ref.duration[i];
      if (t > T) continue;
      const double tau = t / T;
      const double x = 6 * xd * std::pow(tau, 5) - 15 * xd * std::pow(tau, 4) + 10 * xd * std::pow(tau, 3);
      const double v = (30 * xd * std::pow(tau, 4) - 60 * xd * std::pow(tau, 3) + 30 * xd * tau * tau) / T;
      const double a = (120 * xd * std::pow(tau, 3) - 180 * xd * tau * tau + 60 * xd * tau) / (T * T);
      // Same rounding budget as above (both forms cancel near the ends).
      EXPECT_NEAR(s.pos[i], x, 2 * 31 * kEps * xd) << "t " << t;
      EXPECT_NEAR(s.vel[i], v, 2 * 120 * kEps * xd / T) << "t " << t;
      EXPECT_NEAR(s.acc[i], a, 2 * 360 * kEps * xd / (T * T)) << "t " << t;
    }
  }
}

TEST(Trajectory, VelocityAndAccelerationAreDerivatives) {
  // Central differences with step h = 1e-3 T. Truncation error h^2/6 max|x'''| with
  // max|x'''| = 60 |span| / T^3 (at the ends) for the velocity, and h^2/6 max|x''''| with
  // max|x''''| = 360 |span| / T^4 for the acceleration; rounding error 2 eps max|x| / h and
  // 2 eps max|v| / h. Tolerance: the sum of both, times 2.
  for (const QuinticReference& ref : references()) {
    for (int i = 0; i < 2; ++i) {
      const double T = ref.duration[i], span = std::abs(ref.goal[i] - ref.start[i]);
      const double h = 1e-3 * T;
      const double xmax = std::max(std::abs(ref.start[i]), std::abs(ref.goal[i])), vmax = 15.0 / 8.0 * span / T;
      const double amax = 10.0 / std::sqrt(3.0) * span / (T * T);
      const double tol_v = 2 * (h * h / 6 * 60 * span / (T * T * T) + 2 * kEps * xmax / h);
      const double tol_a = 2 * (h * h / 6 * 360 * span / (T * T * T * T) + 2 * kEps * vmax / h);
      const double tol_a2 = 2 * (h * h / 12 * 360 * span / (T * T * T * T) + 4 * kEps * xmax / (h * h));
      for (int k = 2; k <= 998; ++k) {
        const double t = T * k / 1000.0;
        const ReferenceSample s = ref.sample(t), p = ref.sample(t + h), m = ref.sample(t - h);
        EXPECT_NEAR((p.pos[i] - m.pos[i]) / (2 * h), s.vel[i], tol_v) << "axis " << i << " t " << t;
        EXPECT_NEAR((p.vel[i] - m.vel[i]) / (2 * h), s.acc[i], tol_a) << "axis " << i << " t " << t;
        EXPECT_NEAR((p.pos[i] - 2 * s.pos[i] + m.pos[i]) / (h * h), s.acc[i], tol_a2) << "axis " << i << " t " << t;
        EXPECT_LE(std::abs(s.acc[i]), amax * (1 + 1e-12));
      }
    }
  }
}

TEST(Trajectory, ValidateRejectsBadDurationsAndEnds) {
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    for (int i = 0; i < 2; ++i) {
      QuinticReference r;
      r.duration[i] = bad;
      const ConfigStatus st = r.validate();
      EXPECT_FALSE(st.ok()) << bad;
      EXPECT_NE(st.message.find(i == 0 ? "duration[0]" : "duration[1]"), std::string::npos) << st.message;
    }
  }
  QuinticReference r;
  r.start[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(r.validate().message.find("start"), std::string::npos);
  r = QuinticReference{};
  r.goal[0] = std::numeric_limits<double>::infinity();
  EXPECT_NE(r.validate().message.find("goal"), std::string::npos);
}

}  // namespace
}  // namespace antisway
