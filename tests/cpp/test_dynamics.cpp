// Plant model: structure of M, energy conservation, dissipation, linearisation, validation.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <array>
#include <random>

#include "antisway/detail/fast_math.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/model/integrator.hpp"
#include "antisway/model/params.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {

CraneParams lossless() {
  CraneParams p;
  p.f_rx = p.f_ry = p.k_rx = p.k_ry = 0.0;
  p.d_x = p.d_y = p.d_1 = p.d_2 = p.d_3 = p.d_4 = 0.0;
  return p;
}

Vec6 random_q(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-5.0, 5.0), ang(-1.2, 1.2);
  Vec6 q;
  q << pos(rng), pos(rng), ang(rng), ang(rng), ang(rng), ang(rng);
  return q;
}

TEST(Dynamics, MassMatrixSymmetricPositiveDefinite) {
  std::mt19937_64 rng(7);
  const CraneParams p;
  for (int i = 0; i < 500; ++i) {
    const Mat6 M = mass_matrix(p, random_q(rng));
    EXPECT_LE((M - M.transpose()).cwiseAbs().maxCoeff(), 0.0);
    Eigen::SelfAdjointEigenSolver<Mat6> es(M);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  }
}

// The paper's printed M (section 2), with libm's sin and cos; every entry was checked against the
// Lagrangian.
Mat6 paper_mass_matrix(const CraneParams& p, const Vec6& q) {
  const double mA = p.m1 + p.m2, m2 = p.m2, l1 = p.l1, l2 = p.l2;
  const double S1 = std::sin(q[2]), C1 = std::cos(q[2]), S2 = std::sin(q[3]), C2 = std::cos(q[3]);
  const double S3 = std::sin(q[4]), C3 = std::cos(q[4]), S4 = std::sin(q[5]), C4 = std::cos(q[5]);
  Mat6 P = Mat6::Zero();
  P(0, 0) = p.M1 + mA;
  P(0, 2) = mA * l1 * C1 * C2;
  P(0, 3) = -mA * l1 * S1 * S2;
  P(0, 4) = m2 * l2 * C3 * C4;
  P(0, 5) = -m2 * l2 * S3 * S4;
  P(1, 1) = p.M2 + mA;
  P(1, 3) = mA * l1 * C2;
  P(1, 5) = m2 * l2 * C4;
  P(2, 2) = mA * l1 * l1 * C2 * C2;
  P(2, 4) = m2 * l1 * l2 * (C1 * C2 * C3 * C4 + S1 * C2 * S3 * C4);
  P(2, 5) = m2 * l1 * l2 * (S1 * C2 * C3 * S4 - C1 * C2 * S3 * S4);
  P(3, 3) = mA * l1 * l1;
  P(3, 4) = m2 * l1 * l2 * (C1 * S2 * S3 * C4 - S1 * S2 * C3 * C4);
  P(3, 5) = m2 * l1 * l2 * (C2 * C4 + C1 * S2 * C3 * S4 + S1 * S2 * S3 * S4);
  P(4, 4) = m2 * l2 * l2 * C4 * C4;
  P(5, 5) = m2 * l2 * l2;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < i; ++j) P(i, j) = P(j, i);
  return P;
}

TEST(Dynamics, MassMatrixMatchesPaperEntries) {
  std::mt19937_64 rng(11);
  for (const CraneParams& p : {CraneParams{}, test::generic_crane()})
    for (int n = 0; n < 200; ++n) {
      const Vec6 q = random_q(rng);
      const Mat6 P = paper_mass_matrix(p, q);
      EXPECT_LE((mass_matrix(p, q) - P).cwiseAbs().maxCoeff(), 1e-12 * P.cwiseAbs().maxCoeff()) << "l1 " << p.l1;
    }
}

// The sin/cos kernel is chosen by the largest of the four angles (tiny up to 1/16 rad, small up
// to 1/4, the reduced one up to 8, libm beyond). Random states rarely have one angle far above
// the others; here each angle in turn is the only large one, at and around every boundary, so a
// range decided without that angle computes it with a kernel outside its range.
TEST(Dynamics, MassMatrixIsRightWhenOneAngleAloneIsLarge) {
  const CraneParams p;
  for (int j = 2; j < 6; ++j)
    for (double a : {0.05, 0.0625, 0.07, 0.2, 0.25, 0.3, 1.0, 1.5, 7.9, 8.0, 8.1, 20.0, -1.0, -8.0}) {
      Vec6 q = Vec6::Zero();
      q[0] = 0.3;
      q[j] = a;
      for (int k = 2; k < 6; ++k)
        if (k != j) q[k] = 1e-3 * (k - 1);  // small, not zero: every term is exercised
      const Mat6 P = paper_mass_matrix(p, q);
      EXPECT_LE((mass_matrix(p, q) - P).cwiseAbs().maxCoeff(), 1e-13 * P.cwiseAbs().maxCoeff())
          << "angle " << j << " = " << a;
    }
}

// The kernel ranges are closed on the right: a state whose largest angle is exactly 1/4 computes
// every lane with the small kernel, as one whose largest angle is 0.2 does. At th3 below, the
// small and the reduced kernel differ in the last bit (a search of 2e8 arguments in [0, 1/4]
// found 341 such), so entries of th3 and th4 alone are bit-identical between the two states
// only if the same kernel computed them.
TEST(Dynamics, LargestAngleOfExactlyAQuarterUsesTheSmallKernel) {
  const CraneParams p;
  Vec6 q = Vec6::Zero();
  q[4] = 0x1.c02616bf4d1e5p-3;  // th3 ~ 0.219
  q[5] = 0.1;                   // th4
  Vec6 inside = q, edge = q;
  inside[2] = 0.2;
  edge[2] = 0.25;
  const Mat6 A = mass_matrix(p, inside), B = mass_matrix(p, edge);
  EXPECT_EQ(A(0, 4), B(0, 4));  // m2 l2 C3 C4
  EXPECT_EQ(A(0, 5), B(0, 5));  // -m2 l2 S3 S4
  EXPECT_EQ(A(4, 4), B(4, 4));
}

// Up to 8 rad the angles go through the library's own reduced kernel, not libm, so that M has the
// same bits on every platform. At th2 below, that kernel's cos and glibc's differ in the last bit;
// with m1 + m2 = 1 kg and l1 = 1 m, M(1, 3) = (m1 + m2) l1 cos th2 is that cos itself.
TEST(Dynamics, AnglesUpToEightRadiansUseTheLibrarysOwnKernel) {
  CraneParams p;
  p.m1 = p.m2 = 0.5;
  const double th2 = 0x1.77ced916872f4p-2;  // ~0.367 rad
  detail::D2 s, c;
  detail::sincos2(detail::d2(th2, 0.0), s, c);
  for (double th4 : {0.0, 0.5, -7.5, 8.0}) {
    Vec6 q = Vec6::Zero();
    q[3] = th2;
    q[5] = th4;
    EXPECT_EQ(mass_matrix(p, q)(1, 3), c[0]) << "th4 = " << th4;
  }
}

// The pivot floor (kSingularPivotRatio, dynamics.cpp): forward_dynamics refuses a state when a
// pivot of M's LDL^T in its elimination order (x, y, th1, th3, th2, th4) falls below 1e-14 of M's
// largest diagonal entry, and solves it otherwise. Computed here by an unpivoted LDL^T in long
// double of mass_matrix, on states approaching th2 = pi/2, where the th1 pivot goes as cos^2 th2.
TEST(Dynamics, SingularityFloorIsAFixedFractionOfTheLargestDiagonalEntry) {
  const CraneParams p;
  const int order[6] = {0, 1, 2, 4, 3, 5};
  int ok = 0, singular = 0, between = 0;
  for (int n = 0; n <= 400; ++n) {
    const double delta = 1e-7 * std::pow(10.0, n / 400.0);  // pi/2 - th2 in [1e-7, 1e-6]
    Vec6 q = Vec6::Zero();
    q[2] = 0.1, q[3] = M_PI / 2 - delta, q[4] = -0.05, q[5] = 0.02;
    const Mat6 M = mass_matrix(p, q);
    long double A[6][6], smallest = 1e300L;
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 6; ++k) A[i][k] = M(order[i], order[k]);
    for (int i = 0; i < 6; ++i) {  // A = L D L^T, D[i] = A[i][i] after the elimination of 0..i-1
      smallest = std::min(smallest, A[i][i]);
      for (int r = i + 1; r < 6; ++r) {
        const long double l = A[r][i] / A[i][i];
        for (int c = i + 1; c < 6; ++c) A[r][c] -= l * A[i][c];
      }
    }
    const double ratio = static_cast<double>(smallest / M.diagonal().maxCoeff());
    if (std::abs(ratio / 1e-14 - 1.0) < 0.02) continue;  // the library's own rounding decides there
    Vec6 qdd;
    const DynamicsStatus st = forward_dynamics(p, q, Vec6::Zero(), Vec2::Zero(), Vec6::Zero(), qdd);
    EXPECT_EQ(st, ratio >= 1e-14 ? DynamicsStatus::kOk : DynamicsStatus::kSingularMassMatrix)
        << "pi/2 - th2 = " << delta << ", smallest pivot / max diagonal = " << ratio;
    (st == DynamicsStatus::kOk ? ok : singular) += 1;
    between += ratio >= 1.05e-14 && ratio < 1.5e-14;
  }
  EXPECT_GT(ok, 10);
  EXPECT_GT(singular, 10);
  EXPECT_GT(between, 10);  // a floor 1.5 times higher would refuse these
}

TEST(Dynamics, CoriolisIsQuadraticInVelocityAndDoesNoWork) {
  // c = C qd with Mdot - 2C skew: qd^T (c - Mdot qd / 2) = 0 for every (q, qd).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> vel(-2.0, 2.0);
  for (int n = 0; n < 400; ++n) {
    const CraneParams p = n % 2 ? test::generic_crane() : CraneParams{};
    const Vec6 q = random_q(rng);
    Vec6 qd;
    for (int i = 0; i < 6; ++i) qd[i] = vel(rng);
    const double h = 1e-6;
    const Mat6 Mdot = (mass_matrix(p, q + h * qd) - mass_matrix(p, q - h * qd)) / (2.0 * h);
    const Vec6 c = coriolis(p, q, qd);
    EXPECT_NEAR(qd.dot(c - 0.5 * Mdot * qd), 0.0, 1e-6 * (1.0 + c.norm() * qd.norm()));
    EXPECT_LE((coriolis(p, q, 2.0 * qd) - 4.0 * c).norm(), 1e-12 * (1.0 + c.norm()));
  }
}

double relative_energy_drift(const CraneParams& p, State s, double dt, double duration) {
  const double e0 = total_energy(p, s.q, s.qd);
  const double scale = e0 - minimum_potential_energy(p);
  double worst = 0.0;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < steps; ++k) {
    EXPECT_EQ(rk4_step(p, s, dt, Vec2::Zero(), Vec6::Zero()), DynamicsStatus::kOk);
    worst = std::max(worst, std::abs(total_energy(p, s.q, s.qd) - e0));
  }
  return worst / scale;
}

TEST(Integrator, ConservesEnergyOfALargeFreeSwing) {
  State s;
  s.q << 0.0, 0.0, 0.6, -0.5, 0.9, 0.7;
  s.qd << 0.3, -0.2, 0.0, 0.5, -1.0, 0.4;
  EXPECT_LT(relative_energy_drift(lossless(), s, 1e-4, 20.0), 1e-9);
}

TEST(Integrator, DampingNeverIncreasesEnergy) {
  const CraneParams p;  // defaults: friction and air damping on
  State s;
  s.q << 0.0, 0.0, 0.5, 0.4, -0.6, 0.3;
  s.qd << 0.5, 0.2, 0.0, 0.0, 0.0, 0.0;
  double e_prev = total_energy(p, s.q, s.qd);
  const double e0 = e_prev;
  for (int k = 0; k < 100000; ++k) {
    ASSERT_EQ(rk4_step(p, s, 1e-4, Vec2::Zero(), Vec6::Zero()), DynamicsStatus::kOk);
    const double e = total_energy(p, s.q, s.qd);
    // RK4's own error is ~1e-12 relative here; an increase beyond it would be a sign error.
    ASSERT_LE(e, e_prev + 1e-10 * std::abs(e0)) << "step " << k;
    e_prev = e;
  }
  EXPECT_LT(e_prev, e0);
}

TEST(Dynamics, LinearisedFrequenciesMatchSmallSwing) {
  // Numerical Jacobian of forward dynamics at rest equals -M0^-1 K; its eigenvalues give the
  // squared pendulum frequencies.
  const CraneParams p = lossless();
  Mat6 A;
  const double h = 1e-7;
  for (int j = 0; j < 6; ++j) {
    Vec6 dq = Vec6::Zero();
    dq[j] = h;
    Vec6 ap, am;
    ASSERT_EQ(forward_dynamics(p, dq, Vec6::Zero(), Vec2::Zero(), Vec6::Zero(), ap), DynamicsStatus::kOk);
    ASSERT_EQ(forward_dynamics(p, -dq, Vec6::Zero(), Vec2::Zero(), Vec6::Zero(), am), DynamicsStatus::kOk);
    A.col(j) = (ap - am) / (2.0 * h);
  }
  const Mat6 M0 = mass_matrix(p, Vec6::Zero());
  Mat6 K = Mat6::Zero();
  K(2, 2) = K(3, 3) = (p.m1 + p.m2) * p.g * p.l1;
  K(4, 4) = K(5, 5) = p.m2 * p.g * p.l2;
  const Mat6 expected = -M0.llt().solve(K);
  EXPECT_LE((A - expected).cwiseAbs().maxCoeff(), 1e-6 * expected.cwiseAbs().maxCoeff());

  // Simulate a small swing along the slowest x-mode and measure its period by zero crossings.
  Eigen::EigenSolver<Mat6> es(M0.llt().solve(K));
  int slow = -1;
  double w2 = 1e300;
  for (int i = 0; i < 6; ++i) {
    const double ev = es.eigenvalues()[i].real();
    const Vec6 vec = es.eigenvectors().col(i).real();
    if (ev > 1e-9 && ev < w2 && std::abs(vec[2]) > 1e-6) { w2 = ev; slow = i; }
  }
  ASSERT_GE(slow, 0);
  State s;
  s.q = 1e-4 * es.eigenvectors().col(slow).real() / es.eigenvectors().col(slow).real().cwiseAbs().maxCoeff();
  const int probe = std::abs(s.q[2]) > 1e-9 ? 2 : 4;
  double t = 0.0, last_cross = -1.0, first_cross = -1.0;
  int crossings = 0;
  double prev = s.q[probe];
  const double dt = 1e-4;
  while (t < 20.0) {
    ASSERT_EQ(rk4_step(p, s, dt, Vec2::Zero(), Vec6::Zero()), DynamicsStatus::kOk);
    t += dt;
    if ((prev < 0.0) != (s.q[probe] < 0.0)) {
      const double tc = t - dt * s.q[probe] / (s.q[probe] - prev);
      if (first_cross < 0.0) first_cross = tc;
      last_cross = tc;
      ++crossings;
    }
    prev = s.q[probe];
  }
  ASSERT_GE(crossings, 4);
  const double period = 2.0 * (last_cross - first_cross) / (crossings - 1);
  EXPECT_NEAR(period, 2.0 * M_PI / std::sqrt(w2), 1e-4 * period);
}

TEST(Params, DefaultsAreValidAndEveryFieldIsChecked) {
  EXPECT_TRUE(CraneParams{}.validate().ok());
  ASSERT_EQ(fields<CraneParams>().fields.size(), 19u);
  for (const Field<CraneParams>& f : fields<CraneParams>().fields) {
    for (double bad : std::array<double, 3>{-1.0, std::nan(""), INFINITY}) {
      CraneParams p;
      f.set(p, 0, bad);
      const ConfigStatus st = p.validate();
      ASSERT_FALSE(st.ok()) << f.name << " = " << bad;
      EXPECT_EQ(st.owner, "CraneParams");
      EXPECT_EQ(st.field, f.name) << st.message;
      EXPECT_EQ(st.rule, f.range.describe());
      EXPECT_THROW(p.throw_if_invalid(), ConfigError);
    }
    CraneParams zero;
    f.set(zero, 0, 0.0);
    EXPECT_EQ(zero.validate().ok(), f.range.lo_closed) << f.name;
  }
}

TEST(Plant, RejectsInvalidStepAndKeepsState) {
  State s;
  s.q[2] = 0.1;
  Plant plant(CraneParams{}, s);
  EXPECT_EQ(plant.step(Vec2::Zero(), Vec6::Zero(), 0.0), DynamicsStatus::kInvalidStep);
  EXPECT_EQ(plant.step(Vec2::Zero(), Vec6::Zero(), std::nan("")), DynamicsStatus::kInvalidStep);
  Vec2 bad_force(std::nan(""), 0.0);
  EXPECT_EQ(plant.step(bad_force, Vec6::Zero(), 1e-3), DynamicsStatus::kNonFinite);
  EXPECT_EQ(plant.state().q, s.q);
  EXPECT_EQ(plant.time(), 0.0);
  EXPECT_EQ(plant.step(Vec2::Zero(), Vec6::Zero(), 1e-3), DynamicsStatus::kOk);
  EXPECT_DOUBLE_EQ(plant.time(), 1e-3);
}

// A step whose stages are all finite can still overflow in RK4's final sums: at 1e308 m/s with
// no friction or damping on x, the position's weighted sum of the four stage speeds is inf while
// the speed stays finite. The step is refused, not taken, though only q is non-finite.
TEST(Plant, AStepThatOverflowsThePositionAloneIsRefused) {
  CraneParams p;
  p.f_rx = p.k_rx = p.d_x = 0.0;
  State s;
  s.qd[kX] = 1e308;
  Plant plant(p, s);
  EXPECT_EQ(plant.step(Vec2::Zero(), Vec6::Zero(), 1e-3), DynamicsStatus::kNonFinite);
  EXPECT_EQ(plant.state().q, s.q);
  EXPECT_EQ(plant.state().qd, s.qd);
  EXPECT_EQ(plant.time(), 0.0);
}

// force_response refuses a state whose free accelerations qdd_0 overflow although the force map
// X_F (the mass matrix alone) is finite: a hook swinging at 1e200 rad/s makes the Coriolis terms
// inf. Nothing is written on failure, as dynamics.hpp states; a NaN rate is refused the same way.
TEST(Dynamics, ForceResponseRefusesAFreeAccelerationThatOverflows) {
  for (const double rate : {1e200, std::numeric_limits<double>::quiet_NaN()}) {
    Vec6 q = Vec6::Zero(), qd = Vec6::Zero();
    q[kTh1] = 0.1;
    qd[kTh1] = rate;
    Eigen::Matrix<double, 6, 2> X_F = Eigen::Matrix<double, 6, 2>::Constant(42.0);
    Vec6 qdd_0 = Vec6::Constant(42.0);
    EXPECT_EQ(force_response(CraneParams{}, q, qd, X_F, qdd_0), DynamicsStatus::kNonFinite) << rate;
    EXPECT_EQ(X_F, (Eigen::Matrix<double, 6, 2>::Constant(42.0))) << rate;
    EXPECT_EQ(qdd_0, Vec6::Constant(42.0)) << rate;
  }
}

TEST(Dynamics, SingularAtVerticalHookChart) {
  Vec6 q = Vec6::Zero();
  q[3] = M_PI / 2;
  Vec6 qdd = Vec6::Constant(42.0);
  const DynamicsStatus st = forward_dynamics(CraneParams{}, q, Vec6::Zero(), Vec2::Zero(), Vec6::Zero(), qdd);
  EXPECT_NE(st, DynamicsStatus::kOk);
  EXPECT_EQ(qdd, Vec6::Constant(42.0));
}


// resistance() (U_f): the friction of eq. 1 on the trolley axes, F_r = f_r tanh(v / eps) + k_r |v| v
// (+ d v), and linear air damping d_i on the angles, against the formula in long double with the
// library's tanh (libm). Every coefficient differs so a swapped axis or coefficient shows. The
// library's tanh is within 3 ulp and 1/eps is multiplied instead of divided: each term carries a
// few roundings, so the stated tolerance is 1e-14 relative to the sum of the terms' magnitudes.
TEST(Dynamics, ResistanceMatchesFrictionLawAndAirDamping) {
  CraneParams p;
  p.f_rx = 4.4, p.eps_x = 0.01, p.k_rx = 0.5, p.d_x = 0.3;
  p.f_ry = 6.1, p.eps_y = 0.025, p.k_ry = 0.9, p.d_y = 0.7;
  p.d_1 = 0.05, p.d_2 = 0.11, p.d_3 = 0.17, p.d_4 = 0.23;
  const long double f[2] = {p.f_rx, p.f_ry}, eps[2] = {p.eps_x, p.eps_y}, k[2] = {p.k_rx, p.k_ry},
                    d[2] = {p.d_x, p.d_y}, da[4] = {p.d_1, p.d_2, p.d_3, p.d_4};
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> logv(-6.0, 1.0), sign(-1.0, 1.0), w(-3.0, 3.0);
  for (int n = 0; n < 20000; ++n) {
    Vec6 qd;
    for (int j = 0; j < 2; ++j) qd[j] = std::copysign(std::pow(10.0, logv(rng)), sign(rng));  // 1 um/s .. 10 m/s
    for (int j = 2; j < 6; ++j) qd[j] = w(rng);
    if (n == 0) qd.head<2>().setZero();
    const Vec6 u = resistance(p, qd);
    for (int j = 0; j < 2; ++j) {
      const long double v = qd[j], a = f[j] * std::tanh(v / eps[j]), b = k[j] * std::fabs(v) * v, c = d[j] * v;
      const long double scale = std::fabs(a) + std::fabs(b) + std::fabs(c);
      EXPECT_NEAR(u[j], static_cast<double>(a + b + c), static_cast<double>(1e-14L * scale) + 1e-300)
          << "axis " << j << " v = " << qd[j];
    }
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(u[2 + j], static_cast<double>(da[j] * qd[2 + j]), 1e-15 * std::fabs(u[2 + j]))
        << "angle " << j;
  }
  // Exact facts: no velocity, no resistance; odd in the velocity; saturated Coulomb term.
  EXPECT_EQ(resistance(p, Vec6::Zero()), Vec6::Zero());
  Vec6 qd;
  qd << 0.004, -0.03, 0.2, -0.1, 0.3, 0.05;
  EXPECT_EQ(resistance(p, -qd), -resistance(p, qd));
  qd << 2.0, -3.0, 0.0, 0.0, 0.0, 0.0;  // v / eps = 200, 120: tanh is 1 to double precision
  const Vec6 u = resistance(p, qd);
  EXPECT_DOUBLE_EQ(u[0], p.f_rx + p.k_rx * 4.0 + p.d_x * 2.0);
  EXPECT_DOUBLE_EQ(u[1], -(p.f_ry + p.k_ry * 9.0 + p.d_y * 3.0));
}

// Beyond 8 rad the dynamics take libm's sin/cos: the same accelerations as 4 pi lower (fast
// path), with four different angles (`sin(x[1])` -> `sin(x[2])` survived: equal angles only).
TEST(Dynamics, LibmPathBeyondEightRadiansGivesTheSameDynamics) {
  const CraneParams p;
  Vec6 q, qd, up;
  q << 0.3, -0.2, 0.1, -0.25, 0.35, -0.4;
  qd << 0.2, -0.1, 0.3, 0.5, -0.7, 0.4;
  up = q;
  for (int i = 2; i < 6; ++i) up[i] += 4 * M_PI;  // 12.1 .. 12.9 rad
  const Vec2 F(3.0, -2.0);
  const Vec6 d = Vec6::Constant(0.1);
  Vec6 a_low, a_high;
  ASSERT_EQ(forward_dynamics(p, q, qd, F, d, a_low), DynamicsStatus::kOk);
  ASSERT_EQ(forward_dynamics(p, up, qd, F, d, a_high), DynamicsStatus::kOk);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(a_high[i], a_low[i], 1e-12 * a_low.cwiseAbs().maxCoeff()) << i;
}

// Beyond 8 rad the angles go to libm (the fast reduction is exact only for |k| < 2^20 quarter
// turns): at 1e9 rad the mass matrix' M33 = (m1 + m2) (l1 cos th2)^2 and M55 = m2 (l2 cos th4)^2
// agree with std::cos to 1e-12 (the fast path there, the branch test inverted, fails this).
TEST(Dynamics, HugeAnglesUseLibm) {
  const CraneParams p;
  Vec6 q;
  q << 0.0, 0.0, 0.2, 1e9 + 0.3, -0.1, 2e9 - 0.4;
  const Mat6 M = mass_matrix(p, q);
  const double c2 = std::cos(q[kTh2]), c4 = std::cos(q[kTh4]);
  const double m33 = (p.m1 + p.m2) * p.l1 * p.l1 * c2 * c2, m55 = p.m2 * p.l2 * p.l2 * c4 * c4;
  EXPECT_NEAR(M(kTh1, kTh1), m33, 1e-12 * m33);
  EXPECT_NEAR(M(kTh3, kTh3), m55, 1e-12 * m55);
}

TEST(Plant, PlantRefusesTheSingularChartAndLongSteps) {
  State s;
  s.q[kTh1] = 1.5707963267948966;
  EXPECT_THROW(Plant(CraneParams{}, s), ConfigError);
  Plant p(CraneParams{}, State{});
  EXPECT_EQ(p.step(Vec2::Zero(), Vec6::Zero(), 10.0), DynamicsStatus::kInvalidStep);
  EXPECT_EQ(p.time(), 0.0);
  EXPECT_EQ(p.step(Vec2::Zero(), Vec6::Zero(), kMaxPlantStep), DynamicsStatus::kOk);
}

}  // namespace
}  // namespace antisway
