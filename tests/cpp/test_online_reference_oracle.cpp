// The online reference generator against computations made apart from it, over random command
// sequences: every move is the quintic of its six end conditions (solved here by a 6x6 LU in
// long double, in physical time), and every jog is the time-optimal jerk-limited change of
// speed (checked by the form Pontryagin's principle gives it: bang-bang jerk, a plateau only at
// the acceleration limit, at most three switches, and the target speed reached without a jump).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "antisway/control/online_reference.hpp"

namespace antisway {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Mat6 = Eigen::Matrix<long double, 6, 6>;
using Vec6 = Eigen::Matrix<long double, 6, 1>;

// p(s) = sum c_k (s / T)^k, s in seconds since the start, from (p0, v0, a0) to rest at goal at
// T: the six end conditions solved by a full-pivoting LU in long double. In u = s / T the matrix
// has entries 1, k and k (k - 1) whatever T is (in s its condition grows as T^5).
struct Quintic {
  Vec6 c;
  long double T;
  Quintic(double p0, double v0, double a0, double goal, double duration) : T(duration) {
    Mat6 M = Mat6::Zero();
    for (int k = 0; k < 6; ++k) {
      M(3, k) = 1.0L;
      if (k >= 1) M(4, k) = k;
      if (k >= 2) M(5, k) = k * (k - 1);
    }
    M(0, 0) = 1.0L;
    M(1, 1) = 1.0L;
    M(2, 2) = 2.0L;
    Vec6 rhs;
    rhs << p0, v0 * T, a0 * T * T, goal, 0.0L, 0.0L;
    c = M.fullPivLu().solve(rhs);
  }
  void eval(double s, double& p, double& v, double& a) const {
    const long double u = s / T;
    long double P = 0, V = 0, A = 0, x = 1;
    for (int k = 0; k < 6; ++k) {
      P += c[k] * x;
      if (k + 1 < 6) V += (k + 1) * c[k + 1] * x;
      if (k + 2 < 6) A += (k + 2) * (k + 1) * c[k + 2] * x;
      x *= u;
    }
    p = static_cast<double>(P);
    v = static_cast<double>(V / T);
    a = static_cast<double>(A / (T * T));
  }
};

ReferenceLimits random_limits(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> vmax(0.3, 2.0), amax(0.1, 1.5), jmax(0.3, 5.0);
  ReferenceLimits l;
  for (int i = 0; i < 2; ++i) {
    l.max_velocity[i] = vmax(rng);
    l.max_acceleration[i] = amax(rng);
    l.max_jerk[i] = jmax(rng);
  }
  return l;
}

// 60 random sequences of 30 commands each (a move of a given duration, a move of a derived
// duration, or a jog), at random times that fall mid-move, mid-jog or at rest. Between two
// commands each axis's samples are compared with the oracle of its current plan: a move's
// quintic (from the state the reference had when the command came) to 1e-11 of the scale of its
// terms, then the goal held exactly after move_end.
TEST(OnlineReferenceOracle, EveryMoveIsTheQuinticOfItsSixEndConditions) {
  std::mt19937_64 rng(1218);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int compared = 0, held = 0, derived = 0, from_motion = 0;
  double worst = 0.0;
  for (int run = 0; run < 60; ++run) {
    const ReferenceLimits lim = random_limits(rng);
    OnlineReference ref(lim);
    double t = 10.0 * U(rng);
    ref.reset(Vec2(4.0 * U(rng) - 2.0, 4.0 * U(rng) - 2.0), t);
    for (int c = 0; c < 30; ++c) {
      OnlineReference before = ref;
      const ReferenceSample s0 = before.sample(t);
      const double kind = U(rng);
      const Vec2 goal(8.0 * U(rng) - 4.0, 8.0 * U(rng) - 4.0);
      bool is_move = true;
      if (kind < 0.45) {
        ASSERT_EQ(ref.set_goal(goal, t, Vec2(0.3 + 8.0 * U(rng), 0.3 + 8.0 * U(rng))), ReferenceResult::kOk);
      } else if (kind < 0.75) {
        const ReferenceResult r = ref.set_goal(goal, t);
        ASSERT_TRUE(r == ReferenceResult::kOk || r == ReferenceResult::kLimited);
        ++derived;
      } else {
        ASSERT_LE(ref.set_velocity(Vec2(U(rng) - 0.5, U(rng) - 0.5), t), ReferenceResult::kLimited);
        is_move = false;
      }
      const double next = t + (U(rng) < 0.3 ? 12.0 : 3.0) * U(rng) + 1e-3;
      if (is_move) {
        Quintic q[2] = {Quintic(s0.pos[0], s0.vel[0], s0.acc[0], goal[0], ref.move_end(0) - t),
                        Quintic(s0.pos[1], s0.vel[1], s0.acc[1], goal[1], ref.move_end(1) - t)};
        from_motion += s0.vel.cwiseAbs().maxCoeff() > 1e-6 || s0.acc.cwiseAbs().maxCoeff() > 1e-6;
        std::vector<double> times(15);
        for (double& x : times) x = t + (next - t) * U(rng);
        std::sort(times.begin(), times.end());
        for (double x : times) {
          const ReferenceSample r = ref.sample(x);
          for (int i = 0; i < 2; ++i) {
            // A move that ends at once (a zero step from rest) holds its goal from the start.
            if (x >= ref.move_end(i) || ref.mode(i) == ReferenceMode::kHold) {
              ASSERT_EQ(r.pos[i], goal[i]) << run << " " << c << " " << i;
              ASSERT_EQ(r.vel[i], 0.0);
              ASSERT_EQ(r.acc[i], 0.0);
              ++held;
              continue;
            }
            double p, v, a;
            q[i].eval(x - t, p, v, a);
            const double T = ref.move_end(i) - t;
            // The scale of the rounding: the polynomial's terms in u = s / T (a chain of short
            // given durations can reach a state far out, which a derived re-plan then brings back).
            const double d = std::abs(goal[i] - s0.pos[i]) + std::abs(s0.vel[i]) * T + std::abs(s0.acc[i]) * T * T + 1.0;
            const double e = std::max({std::abs(r.pos[i] - p) / d, std::abs(r.vel[i] - v) * T / d,
                                       std::abs(r.acc[i] - a) * T * T / d});
            worst = std::max(worst, e);
            ASSERT_LT(e, 1e-11) << "run " << run << " command " << c << " axis " << i << " at " << x - t << " of " << T
                              << " from " << s0.pos[i] << " " << s0.vel[i] << " " << s0.acc[i] << " to " << goal[i]
                              << " lim " << lim.max_velocity[i] << " " << lim.max_acceleration[i];
            ++compared;
          }
        }
      }
      t = next;
    }
  }
  std::printf("[ oracle ] %d move samples (%d derived moves, %d re-plans from motion), worst scaled error %.2e; "
              "%d held samples\n",
              compared, derived, from_motion, worst, held);
  EXPECT_GT(compared, 10000);
  EXPECT_GT(from_motion, 500);
  EXPECT_GT(held, 1000);
}

// The peaks of a quintic, found apart from the library: the coefficients in u = s / T from the
// LU above; the velocity's candidates are the ends and the real parts (in [0, 1]) of the
// eigenvalues of the companion matrix of the cubic p''(u), each polished by Newton steps in long
// double; the acceleration's are the ends and the roots of the quadratic p'''(u) by the textbook
// formula in long double. A candidate that is no root only lowers a maximum it cannot raise, so
// the maximum over candidates that include every true root is the peak.
void oracle_peaks(double v0, double a0, double delta, double T, double& vpeak, double& apeak, double& vscale,
                  double& ascale) {
  const Quintic q(0.0, v0, a0, delta, T);
  const Vec6& c = q.c;
  auto d1 = [&](long double u) { return c[1] + u * (2 * c[2] + u * (3 * c[3] + u * (4 * c[4] + u * 5 * c[5]))); };
  auto d2 = [&](long double u) { return 2 * c[2] + u * (6 * c[3] + u * (12 * c[4] + u * 20 * c[5])); };
  auto d3 = [&](long double u) { return 6 * c[3] + u * (24 * c[4] + u * 60 * c[5]); };
  std::vector<long double> vc = {0.0L, 1.0L}, ac = {0.0L, 1.0L};
  if (c[5] != 0) {
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();  // companion of u^3 + b2 u^2 + b1 u + b0
    const long double lead = 20 * c[5];
    C(1, 0) = C(2, 1) = 1.0;
    C(0, 2) = static_cast<double>(-(2 * c[2]) / lead);
    C(1, 2) = static_cast<double>(-(6 * c[3]) / lead);
    C(2, 2) = static_cast<double>(-(12 * c[4]) / lead);
    const Eigen::Vector3cd ev = Eigen::EigenSolver<Eigen::Matrix3d>(C).eigenvalues();
    for (int k = 0; k < 3; ++k) {
      long double u = ev[k].real();
      for (int it = 0; it < 8; ++it) {
        const long double d = d3(u);
        if (d != 0) u -= d2(u) / d;
      }
      if (u > 0 && u < 1) vc.push_back(u);
    }
    const long double a = 60 * c[5], b = 24 * c[4], cc = 6 * c[3], disc = b * b - 4 * a * cc;
    if (disc >= 0) {
      for (long double sgn : {-1.0L, 1.0L}) {
        const long double u = (-b + sgn * std::sqrt(disc)) / (2 * a);
        if (u > 0 && u < 1) ac.push_back(u);
      }
    }
  }
  long double vp = 0, ap = 0;
  for (long double u : vc) vp = std::max(vp, std::abs(d1(u)));
  for (long double u : ac) ap = std::max(ap, std::abs(d2(u)));
  vpeak = static_cast<double>(vp / q.T);
  apeak = static_cast<double>(ap / (q.T * q.T));
  // The size of the terms each peak is a sum of: the scale of its rounding.
  vscale = static_cast<double>((std::abs(c[1]) + 2 * std::abs(c[2]) + 3 * std::abs(c[3]) + 4 * std::abs(c[4]) +
                                5 * std::abs(c[5])) / q.T);
  ascale = static_cast<double>((2 * std::abs(c[2]) + 6 * std::abs(c[3]) + 12 * std::abs(c[4]) + 20 * std::abs(c[5])) /
                               (q.T * q.T));
}

// The n-th of the random moves both peak tests use, drawn from rng: speed, acceleration, step
// and duration over four decades each (either sign), a quarter from zero speed or zero
// acceleration, one in 50 with no step.
struct RandomMove {
  double v0, a0, delta, T;
};
RandomMove random_move(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  auto wide = [&](double lo, double hi) {
    return (U(rng) < 0 ? -1.0 : 1.0) * std::pow(10.0, lo + (hi - lo) * (0.5 + 0.5 * U(rng)));
  };
  RandomMove m;
  m.v0 = wide(-3, 1);
  m.a0 = wide(-3, 1);
  if (n % 8 == 1) m.v0 = 0.0;
  if (n % 8 == 2) m.a0 = 0.0;
  m.delta = n % 50 == 3 ? 0.0 : wide(-3, 1);
  m.T = std::abs(wide(-2, 2));
  return m;
}

// quintic_peaks on 20000 random moves (speeds, accelerations, steps and durations over four
// decades each, a quarter of them from zero speed or zero acceleration) against oracle_peaks.
TEST(OnlineReferenceOracle, QuinticPeaksAreTheExtremesOfTheMove) {
  std::mt19937_64 rng(1219);
  double worst_v = 0.0, worst_a = 0.0;
  int interior = 0;
  for (int n = 0; n < 20000; ++n) {
    const auto [v0, a0, delta, T] = random_move(rng, n);
    double vp, ap, ov, oa, sv, sa;
    quintic_peaks(0.25, v0, a0, 0.25 + delta, T, vp, ap);
    oracle_peaks(v0, a0, delta, T, ov, oa, sv, sa);
    interior += ov > std::abs(v0) * (1 + 1e-9);
    const double ev = std::abs(vp - ov) / sv, ea = std::abs(ap - oa) / sa;
    worst_v = std::max(worst_v, ev);
    worst_a = std::max(worst_a, ea);
    ASSERT_LT(ev, 1e-13) << n << ": v0 " << v0 << " a0 " << a0 << " delta " << delta << " T " << T << " peak " << vp
                         << " oracle " << ov;
    ASSERT_LT(ea, 1e-13) << n << ": v0 " << v0 << " a0 " << a0 << " delta " << delta << " T " << T << " peak " << ap
                         << " oracle " << oa;
  }
  std::printf("[ oracle ] 20000 quintic peaks: worst scaled error %.1e (velocity), %.1e (acceleration); %d velocity "
              "peaks inside the move\n",
              worst_v, worst_a, interior);
  EXPECT_GT(interior, 5000);
}

// FNV-1a over the bit patterns of a sequence of doubles.
struct BitHash {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void add(double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    for (int k = 0; k < 8; ++k) h = (h ^ ((b >> (8 * k)) & 0xffU)) * 0x100000001b3ULL;
  }
};

// The peaks of the 20000 moves above and the derived durations of 2400 re-plans from motion, bit
// for bit, as a hash recorded from this build. The tolerances above cannot see what a change of
// the bracketed Newton search does to the last bits (a wrong step sign or derivative still
// converges, by bisection, to the root within 1e-15); the determinism a re-plan promises (the
// same command, the same plan) can. Cases added on purpose: a move whose quintic term is exactly
// zero (p''' linear: v0 = 1 m/s, a0 = 0, 1 m in 2 s), moves from rest and from zero acceleration
// (p''(0) = 0 exactly). Regenerate deliberately (the hash is printed) only when a change of
// results is intended.
TEST(OnlineReferenceOracle, PeaksAndDerivedDurationsAreBitIdenticalToTheirRecordedHash) {
  BitHash peaks, durations;
  double vp = 0.0, ap = 0.0;
  quintic_peaks(0.0, 1.0, 0.0, 1.0, 2.0, vp, ap);  // c5 = 0 exactly
  EXPECT_EQ(vp, 1.0);                               // the start's speed; p'' = 12 u (u - 1) has no interior root
  peaks.add(vp);
  peaks.add(ap);
  std::mt19937_64 rng(1219);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int n = 0; n < 20000; ++n) {
    const auto [v0, a0, delta, T] = random_move(rng, n);
    quintic_peaks(0.25, v0, a0, 0.25 + delta, T, vp, ap);
    peaks.add(vp);
    peaks.add(ap);
  }
  for (int n = 0; n < 2000; ++n) {
    const double vmax = n % 3 == 2 ? kInf : 0.1 + std::abs(U(rng)), amax = n % 3 == 1 ? kInf : 0.1 + std::abs(U(rng));
    const double v0 = (n % 5 == 0 ? 0.0 : U(rng)), a0 = (n % 7 == 0 ? 0.0 : U(rng)), delta = 5.0 * U(rng);
    bool met = false;
    durations.add(quintic_duration(1.0, v0, a0, 1.0 + delta, vmax, amax, met));
    durations.add(met ? 1.0 : 0.0);
  }
  // Steps of 0.1-10 um, whose grid starts at the 1 ms floor (where the plan may not yet meet the
  // limits), and starts beyond the limits (up to twice), where the plan breaks them least.
  for (int n = 0; n < 400; ++n) {
    const bool tiny = n % 2 == 0;
    const double vmax = 0.2 + std::abs(U(rng)), amax = 0.2 + std::abs(U(rng));
    const double v0 = (tiny ? 1e-3 : 2.0 * vmax) * U(rng), a0 = (tiny ? 1e-3 : 2.0 * amax) * U(rng);
    const double delta = tiny ? std::pow(10.0, -7.0 + 2.0 * std::abs(U(rng))) : 2.0 * U(rng);
    bool met = false;
    durations.add(quintic_duration(1.0, v0, a0, 1.0 + delta, vmax, amax, met));
    durations.add(met ? 1.0 : 0.0);
  }
  std::printf("[ bits ] peaks %016llx, durations %016llx\n", static_cast<unsigned long long>(peaks.h),
              static_cast<unsigned long long>(durations.h));
  EXPECT_EQ(peaks.h, 0xb2a3321fa4e46a01ULL);
  EXPECT_EQ(durations.h, 0x176100eba9d52113ULL);
}

// One jog, sampled every 0.1 ms from its command until 1 s after it reaches the target speed:
// the jerk of each step (the difference of the accelerations) is +J, 0 or -J away from the
// steps holding a switch; the classes come in the order of the time-optimal profile; zero jerk
// before the target only on the acceleration limit; the target reached without a jump, then
// held.
struct JogCheck {
  int switches = 0;
  double t_reach = 0.0;
  bool plateau = false;
};

JogCheck fail(JogCheck out, const char* what, double t) {
  ADD_FAILURE() << what << " " << t << " s";
  return out;
}

JogCheck check_jog(OnlineReference ref, int i, double t0, double target, double A, double J, double a0) {
  JogCheck out;
  const double h = 1e-4;
  ReferenceSample prev = ref.sample(t0);
  int last_class = 2, runs = 0;  // runs of one jerk class before the target; 2: none yet
  bool reached = false;
  double reached_at = 0.0;
  for (int k = 1; k < 1000000; ++k) {
    const double t = t0 + k * h;
    const ReferenceSample r = ref.sample(t);
    const double j = (r.acc[i] - prev.acc[i]) / h;
    int cls = 3;  // 3: a step holding a switch
    if (std::abs(j - J) < 1e-6 * J) cls = 1;
    else if (std::abs(j + J) < 1e-6 * J) cls = -1;
    else if (std::abs(j) < 1e-6 * J) cls = 0;
    // Each check returns at its first failure (a broken jog fails at every step after it).
    if (!(std::abs(j) <= J * (1 + 1e-9))) return fail(out, "jerk above the limit at", t - t0);
    if (std::abs(a0) <= A && !(std::abs(r.acc[i]) <= A * (1 + 1e-12)))
      return fail(out, "acceleration above the limit at", t - t0);
    if (!reached && r.acc[i] == 0.0 && r.vel[i] == target) {  // the hold (set exactly) has begun
      reached = true;
      reached_at = t - h;  // the last phase ended within the step before
      // No jump: a step before its end the last phase is J h^2 / 2 below the target.
      if (!(std::abs(prev.vel[i] - target) <= 1e-9 + J * h * h)) return fail(out, "speed jump into the hold at", t - t0);
    } else if (!reached && cls != 3 && cls != last_class) {
      ++runs;
      last_class = cls;
    }
    if (!reached && cls == 0 && r.acc[i] != 0.0) {
      out.plateau = true;
      if (!(std::abs(std::abs(r.acc[i]) - A) <= 1e-12 * A)) return fail(out, "zero jerk off the acceleration limit at", t - t0);
    }
    if (reached) {
      if (r.vel[i] != target) return fail(out, "the held speed left the target at", t - t0);
      if (t - reached_at > 1.0) break;
    }
    prev = r;
  }
  EXPECT_TRUE(reached) << "never reached " << target;
  out.switches = runs;
  out.t_reach = reached_at - t0;
  return out;
}

TEST(OnlineReferenceOracle, EveryJogIsTheTimeOptimalJerkLimitedProfile) {
  std::mt19937_64 rng(1812);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int plateaus = 0, from_accel = 0, above = 0, n = 0;
  double worst_time = 0.0;
  for (int run = 0; run < 80; ++run) {
    ReferenceLimits lim = random_limits(rng);
    lim.max_velocity = Vec2::Constant(5.0);
    OnlineReference ref(lim);
    const double origin = run % 5 == 4 ? -100.0 : 0.0;  // the clock may start anywhere, below 0 too
    ref.reset(Vec2::Zero(), origin);
    // A start from rest, from a jog under way, or from a move of a given short duration (whose
    // acceleration may exceed the jog's limit: the jog first ramps it down).
    const int start = run % 3;
    double t0 = origin;
    if (start == 1) {
      ref.set_velocity(Vec2(2.0 * U(rng) - 1.0, 2.0 * U(rng) - 1.0), origin);
      t0 = origin + 3.0 * U(rng);
    } else if (start == 2) {
      ref.set_goal(Vec2(4.0 * U(rng) - 2.0, 4.0 * U(rng) - 2.0), origin,
                   Vec2(1.0 + 4.0 * U(rng), 1.0 + 4.0 * U(rng)));
      t0 = origin + 0.9 * U(rng);
    }
    OnlineReference probe = ref;
    const ReferenceSample s0 = probe.sample(t0);
    Vec2 target(4.0 * U(rng) - 2.0, 4.0 * U(rng) - 2.0);
    if (run % 4 == 3) {
      // Near the speed reached by ramping the acceleration to zero at once (v0 + a0 |a0| / 2J):
      // the boundary between ramping up and ramping down first.
      for (int i = 0; i < 2; ++i) {
        const double J = lim.max_jerk[i], v_stop = s0.vel[i] + s0.acc[i] * std::abs(s0.acc[i]) / (2.0 * J);
        target[i] = v_stop + (2.0 * U(rng) - 1.0) * s0.acc[i] * s0.acc[i] / (2.0 * J);
      }
    }
    ASSERT_EQ(ref.set_velocity(target, t0), ReferenceResult::kOk);
    for (int i = 0; i < 2; ++i) {
      const double A = lim.max_acceleration[i], J = lim.max_jerk[i];
      SCOPED_TRACE(testing::Message() << "run " << run << " axis " << i << " v0 " << s0.vel[i] << " a0 " << s0.acc[i]
                                      << " target " << target[i] << " A " << A << " J " << J);
      const JogCheck c = check_jog(ref, i, t0, target[i], A, J, s0.acc[i]);
      if (HasFailure()) return;  // one broken jog is enough; the rest would repeat it
      EXPECT_LE(c.switches, 3);
      plateaus += c.plateau;
      above += std::abs(s0.acc[i]) > A;
      from_accel += s0.acc[i] != 0.0;
      ++n;
      if (s0.acc[i] == 0.0) {
        // From zero acceleration the time-optimal duration has a closed form: 2 sqrt(dv / J)
        // without a plateau, dv / A + A / J with one.
        const double dv = std::abs(target[i] - s0.vel[i]);
        const double T = dv >= A * A / J ? dv / A + A / J : 2.0 * std::sqrt(dv / J);
        worst_time = std::max(worst_time, std::abs(c.t_reach - T));
        EXPECT_NEAR(c.t_reach, T, 2e-4) << "not the time-optimal duration";
      }
    }
  }
  std::printf("[ oracle ] %d jogs (%d from a non-zero acceleration, %d of them above the limit, %d with a plateau); "
              "worst duration error from rest %.1e s (0.1 ms sampling)\n",
              n, from_accel, above, plateaus, worst_time);
  EXPECT_GT(plateaus, 20);
  EXPECT_GT(from_accel, 60);
  EXPECT_GT(above, 3);
}

}  // namespace
}  // namespace antisway
