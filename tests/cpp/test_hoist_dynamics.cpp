// The plant with a hoist (q = [x, y, th1, th2, th3, th4, l1]): its reduction to the fixed-length
// plant, the structure of M, the energy balance with the hoist's work, singular states and the
// parameters' checks. The sympy derivation and the multibody-engine cross-check are in
// tests/python/test_hoist.py.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <random>

#include "alloc_counter.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/model/hoist_drive.hpp"
#include "antisway/model/hoist_dynamics.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {

using hoist::Mat7;
using hoist::Vec3;
using hoist::Vec7;

Vec7 random_q(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-5.0, 5.0), ang(-1.2, 1.2), len(0.3, 3.0);
  Vec7 q;
  q << pos(rng), pos(rng), ang(rng), ang(rng), ang(rng), ang(rng), len(rng);
  return q;
}

Vec7 random_qd(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> rate(-2.0, 2.0);
  Vec7 qd;
  for (int i = 0; i < 7; ++i) qd[i] = rate(rng);
  return qd;
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// At l1d = 0 the first six rows are the fixed-length plant's, with its l1 = q[6].
TEST(HoistDynamics, ReducesToTheFixedLengthPlantAtZeroRopeSpeed) {
  std::mt19937_64 rng(11);
  CraneParams p = test::generic_crane();
  const HoistParams h;
  for (int i = 0; i < 200; ++i) {
    const Vec7 q = random_q(rng);
    Vec7 qd = random_qd(rng);
    qd[hoist::kL1] = 0.0;
    p.l1 = q[hoist::kL1];
    const Vec6 q6 = q.head<6>(), qd6 = qd.head<6>();
    hoist::Terms t;
    hoist::compute_terms(p, h, q, qd, t);
    const double scale = 1.0 + max_abs(mass_matrix(p, q6));
    EXPECT_LE(max_abs(t.M.topLeftCorner<6, 6>() - mass_matrix(p, q6)), 1e-13 * scale);
    EXPECT_LE(max_abs(t.c.head<6>() - coriolis(p, q6, qd6)), 1e-12 * (1.0 + max_abs(coriolis(p, q6, qd6))));
    EXPECT_LE(max_abs(t.G.head<6>() - gravity(p, q6)), 1e-12 * (1.0 + max_abs(gravity(p, q6))));
    EXPECT_EQ(t.Uf.head<6>(), resistance(p, qd6));
    EXPECT_NEAR(hoist::potential_energy(p, q), potential_energy(p, q6), 1e-12 * scale);
  }
}

// With the hoist force that keeps l1dd = 0 (the rope's tension), the other six accelerations
// are the fixed-length plant's.
TEST(HoistDynamics, HeldRopeGivesTheFixedLengthAccelerations) {
  std::mt19937_64 rng(12);
  CraneParams p = test::generic_crane();
  const HoistParams h;
  std::uniform_real_distribution<double> f(-50.0, 50.0);
  for (int i = 0; i < 200; ++i) {
    const Vec7 q = random_q(rng);
    Vec7 qd = random_qd(rng);
    qd[hoist::kL1] = 0.0;
    p.l1 = q[hoist::kL1];
    const Vec2 F2(f(rng), f(rng));
    Vec6 qdd6;
    ASSERT_EQ(forward_dynamics(p, q.head<6>(), qd.head<6>(), F2, Vec6::Zero(), qdd6), DynamicsStatus::kOk);
    hoist::Terms t;
    hoist::compute_terms(p, h, q, qd, t);
    const double Fh = t.M.row(hoist::kL1).head<6>().dot(qdd6) + t.c[hoist::kL1] + t.G[hoist::kL1] + t.Uf[hoist::kL1];
    Vec7 qdd;
    ASSERT_EQ(hoist::forward_dynamics(p, h, q, qd, Vec3(F2[0], F2[1], Fh), Vec7::Zero(), qdd), DynamicsStatus::kOk);
    EXPECT_LE(max_abs(qdd.head<6>() - qdd6), 1e-9 * (1.0 + max_abs(qdd6)));
    EXPECT_LE(std::abs(qdd[hoist::kL1]), 1e-9 * (1.0 + max_abs(qdd6)));
  }
}

TEST(HoistDynamics, MassMatrixSymmetricPositiveDefinite) {
  std::mt19937_64 rng(13);
  const CraneParams p = test::generic_crane();
  HoistParams h;
  h.drum_inertia = 0.0;  // positive definite without the drum too
  for (int i = 0; i < 300; ++i) {
    const Mat7 M = hoist::mass_matrix(p, h, random_q(rng));
    EXPECT_LE(max_abs(M - M.transpose()), 0.0);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat7>(M).eigenvalues().minCoeff(), 0.0);
  }
}

// c is workless: qd . c = 1/2 qd^T Mdot qd (Mdot by central differences along qd).
TEST(HoistDynamics, CoriolisIsWorkless) {
  std::mt19937_64 rng(14);
  const CraneParams p = test::generic_crane();
  const HoistParams h;
  const double e = 1e-6;
  for (int i = 0; i < 100; ++i) {
    const Vec7 q = random_q(rng), qd = random_qd(rng);
    const Mat7 Mdot = (hoist::mass_matrix(p, h, q + e * qd) - hoist::mass_matrix(p, h, q - e * qd)) / (2.0 * e);
    const double lhs = qd.dot(hoist::coriolis(p, q, qd)), rhs = 0.5 * qd.dot(Mdot * qd);
    EXPECT_NEAR(lhs, rhs, 1e-6 * (1.0 + std::abs(rhs)));
  }
}

// The state and the two energy integrals: y = [q, qd, W_F, W_loss], W_F the work of the forces
// F (trolley and hoist) and W_loss the energy the resistance U_f takes out.
using Aug = Eigen::Matrix<double, 16, 1>;

// Trolley forces in open loop; the hoist's is the drum's pull that holds the load plus a stiff
// position loop on a rope length that runs 1.5 +- 0.6 m.
Vec3 test_force(const CraneParams& p, double t, double l1) {
  const double hold = -(p.m1 + p.m2) * p.g, l_ref = 1.5 + 0.6 * std::sin(0.8 * t);
  return Vec3(30.0 * std::sin(1.3 * t), -20.0 * std::cos(0.7 * t), hold - 400.0 * (l1 - l_ref));
}

Aug derivative(const CraneParams& p, const HoistParams& h, double t, const Aug& y) {
  const Vec7 q = y.head<7>(), qd = y.segment<7>(7);
  const Vec3 F = test_force(p, t, q[hoist::kL1]);
  Vec7 qdd;
  EXPECT_EQ(hoist::forward_dynamics(p, h, q, qd, F, Vec7::Zero(), qdd), DynamicsStatus::kOk);
  Aug d;
  d.head<7>() = qd;
  d.segment<7>(7) = qdd;
  d[14] = F[0] * qd[kX] + F[1] * qd[kY] + F[2] * qd[hoist::kL1];
  d[15] = qd.dot(hoist::resistance(p, h, qd));
  return d;
}

// RK4 at dt = 1e-4 s over 10 s with trolley and hoist forces and the default friction: the
// energy change equals the work of F minus the dissipated energy, while the rope is paid out
// and hauled in by about +-0.6 m at up to about 0.5 m/s.
TEST(HoistDynamics, EnergyBalanceWithTheHoistsWork) {
  const CraneParams p = test::generic_crane();
  const HoistParams h;
  Aug y = Aug::Zero();
  y.head<7>() << 0.0, 0.0, 0.3, -0.2, 0.4, 0.1, 1.5;
  const double E0 = hoist::total_energy(p, h, y.head<7>(), y.segment<7>(7));
  const double dt = 1e-4;
  double worst = 0.0, l_min = 1e9, l_max = 0.0, t = 0.0;
  for (int n = 0; n < 100000; ++n, t = n * dt) {
    const Aug k1 = derivative(p, h, t, y), k2 = derivative(p, h, t + dt / 2, y + dt / 2 * k1);
    const Aug k3 = derivative(p, h, t + dt / 2, y + dt / 2 * k2), k4 = derivative(p, h, t + dt, y + dt * k3);
    y += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    const double E = hoist::total_energy(p, h, y.head<7>(), y.segment<7>(7));
    worst = std::max(worst, std::abs(E - E0 - (y[14] - y[15])));
    l_min = std::min(l_min, y[6]);
    l_max = std::max(l_max, y[6]);
  }
  // The scale: the largest of the work, the dissipated energy and the potential energy's range.
  const double scale = std::max({std::abs(y[14]), y[15], (p.m1 + p.m2) * p.g * l_max});
  std::printf("energy balance: max |dE - (W_F - W_loss)| = %.3e J, scale %.3e J, W_F %.3f J, W_loss %.3f J, "
              "l1 in [%.3f, %.3f] m\n", worst, scale, y[14], y[15], l_min, l_max);
  EXPECT_GT(l_max - l_min, 0.8);  // the rope length did change
  EXPECT_GT(y[15], 1.0);          // friction did take energy out
  EXPECT_LT(worst, 1e-9 * scale);
}

// Without forces and losses the energy is conserved while the rope runs freely (it falls).
TEST(HoistDynamics, LosslessFreeMotionConservesEnergy) {
  CraneParams p = test::generic_crane();
  p.f_rx = p.f_ry = p.k_rx = p.k_ry = p.d_x = p.d_y = p.d_1 = p.d_2 = p.d_3 = p.d_4 = 0.0;
  HoistParams h;
  h.f_rh = h.d_h = 0.0;
  Vec7 q, qd = Vec7::Zero();
  q << 0.0, 0.0, 0.8, 0.5, -0.6, 0.3, 1.0;
  qd[hoist::kL1] = -0.5;  // hauled in at first, then the rope runs out under the load
  const Vec3 F(0.0, 0.0, -0.8 * (p.m1 + p.m2) * p.g);  // a drum pull a little short of the weight
  const double E0 = hoist::total_energy(p, h, q, qd);
  double W = 0.0;
  const double dt = 1e-4;
  auto f = [&](const Vec7& a, const Vec7& b, Vec7& acc) {
    EXPECT_EQ(hoist::forward_dynamics(p, h, a, b, F, Vec7::Zero(), acc), DynamicsStatus::kOk);
  };
  double worst = 0.0;
  for (int n = 0; n < 30000; ++n) {
    Vec7 a1, a2, a3, a4;
    f(q, qd, a1);
    f(q + dt / 2 * qd, qd + dt / 2 * a1, a2);
    f(q + dt / 2 * (qd + dt / 2 * a1), qd + dt / 2 * a2, a3);
    f(q + dt * (qd + dt / 2 * a2), qd + dt * a3, a4);
    const Vec7 v2 = qd + dt / 2 * a1, v3 = qd + dt / 2 * a2, v4 = qd + dt * a3;
    W += dt / 6.0 * F[2] * (qd[6] + 2.0 * v2[6] + 2.0 * v3[6] + v4[6]);  // F constant: W = F (l1 - l1_0)
    q += dt / 6.0 * (qd + 2.0 * v2 + 2.0 * v3 + v4);
    qd += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    worst = std::max(worst, std::abs(hoist::total_energy(p, h, q, qd) - E0 - W));
  }
  EXPECT_GT(q[hoist::kL1], 1.0);  // the rope ran out
  EXPECT_LT(worst, 1e-9 * (std::abs(E0) + std::abs(W)));
}

// forward_dynamics solves by the structure of M (the fixed-length block factorisation and the
// rope row's Schur complement); forward_dynamics_dense forms M and factors it in general. Same
// equations: they agree to rounding at random states, forces, disturbances and parameters.
TEST(HoistDynamics, StructuredSolveMatchesTheGeneralSolve) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> f(-200.0, 200.0), u(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 500; ++i) {
    CraneParams p = test::generic_crane();
    HoistParams h;
    if (i % 2) {
      p.m1 = 0.5 + 20.0 * u(rng), p.m2 = 0.5 + 20.0 * u(rng), p.l2 = 0.1 + 1.4 * u(rng);
      h.drum_inertia = 50.0 * u(rng), h.f_rh = 10.0 * u(rng), h.d_h = 20.0 * u(rng);
    }
    const Vec7 q = random_q(rng), qd = random_qd(rng);
    const Vec3 F(f(rng), f(rng), -(p.m1 + p.m2) * p.g + f(rng));
    Vec7 D;
    for (int j = 0; j < 7; ++j) D[j] = 0.1 * f(rng);
    Vec7 a, b;
    ASSERT_EQ(hoist::forward_dynamics(p, h, q, qd, F, D, a), DynamicsStatus::kOk);
    ASSERT_EQ(hoist::forward_dynamics_dense(p, h, q, qd, F, D, b), DynamicsStatus::kOk);
    worst = std::max(worst, max_abs(a - b) / (1.0 + max_abs(b)));
  }
  std::printf("[ hoist ] structured against general solve: worst %.2e\n", worst);
  EXPECT_LE(worst, 1e-11);
}

TEST(HoistDynamics, SingularStatesAreReportedAndLeaveTheOutputUntouched) {
  const CraneParams p;
  const HoistParams h;
  Vec7 q = Vec7::Zero(), qd = Vec7::Zero();
  Vec7 qdd = Vec7::Constant(42.0);
  q[hoist::kL1] = 0.0;
  EXPECT_EQ(hoist::forward_dynamics(p, h, q, qd, Vec3::Zero(), Vec7::Zero(), qdd), DynamicsStatus::kSingularMassMatrix);
  q[hoist::kL1] = -1.0;
  EXPECT_EQ(hoist::forward_dynamics(p, h, q, qd, Vec3::Zero(), Vec7::Zero(), qdd), DynamicsStatus::kSingularMassMatrix);
  q[hoist::kL1] = 1.0;
  q[kTh2] = M_PI / 2;
  EXPECT_EQ(hoist::forward_dynamics(p, h, q, qd, Vec3::Zero(), Vec7::Zero(), qdd), DynamicsStatus::kSingularMassMatrix);
  q[kTh2] = 0.0;
  qd[kTh1] = std::nan("");
  EXPECT_EQ(hoist::forward_dynamics(p, h, q, qd, Vec3::Zero(), Vec7::Zero(), qdd), DynamicsStatus::kNonFinite);
  qd[kTh1] = 0.0;
  EXPECT_EQ(hoist::forward_dynamics(p, h, q, qd, Vec3(0.0, 0.0, INFINITY), Vec7::Zero(), qdd),
            DynamicsStatus::kNonFinite);
  EXPECT_EQ(qdd, Vec7::Constant(42.0));
  // At rest the drum's pull -(m1 + m2) g holds the load: no acceleration.
  EXPECT_EQ(hoist::forward_dynamics(p, h, q, qd, Vec3(0.0, 0.0, -(p.m1 + p.m2) * p.g), Vec7::Zero(), qdd),
            DynamicsStatus::kOk);
  EXPECT_LE(max_abs(qdd), 1e-12);
}

TEST(HoistDynamics, ParamsAreChecked) {
  EXPECT_TRUE(HoistParams{}.validate().ok());
  HoistParams h;
  h.min_rope_length = 3.0;
  const ConfigStatus s = h.validate();
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.field, "min_rope_length");
  EXPECT_NE(s.message.find("< max_rope_length (2 m)"), std::string::npos) << s.message;
  h = HoistParams{};
  h.drum_inertia = -1.0;
  EXPECT_EQ(h.validate().field, "drum_inertia");
  h = HoistParams{};
  h.eps_h = 0.0;
  EXPECT_EQ(h.validate().field, "eps_h");
  EXPECT_THROW(h.throw_if_invalid(), ConfigError);
}

// The real-time path allocates nothing: every dynamics function, and the drive's command() and
// step() (its dead-time line is allocated at construction).
TEST(HoistDynamics, NothingAllocates) {
  const CraneParams p;
  const HoistParams h;
  HoistDrive drive(hoist_drive_preset("industrial_speed"), 0.002, 4);
  Vec7 q, qd, qdd = Vec7::Zero();
  q << 0.1, -0.2, 0.3, -0.1, 0.2, 0.05, 1.2;
  qd << 0.3, 0.1, -0.2, 0.1, 0.4, -0.3, 0.2;
  hoist::Terms t;
  double sink = 0.0;
  test_support::AllocationCounter count;
  for (int i = 0; i < 10; ++i) {
    hoist::compute_terms(p, h, q, qd, t);
    sink += hoist::mass_matrix(p, h, q)(0, 0) + hoist::coriolis(p, q, qd)[2] + hoist::gravity(p, q)[6];
    sink += hoist::resistance(p, h, qd)[6] + hoist::total_energy(p, h, q, qd);
    EXPECT_EQ(hoist::forward_dynamics(p, h, q, qd, Vec3(1.0, 2.0, -98.0), Vec7::Zero(), qdd), DynamicsStatus::kOk);
    drive.command(0.0, 0.1 * i);
    sink += drive.step(q[hoist::kL1], qd[hoist::kL1]);
  }
  EXPECT_EQ(count.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink + qdd.sum()));
}

}  // namespace
}  // namespace antisway
