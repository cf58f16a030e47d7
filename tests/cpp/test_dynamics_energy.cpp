// The crane's kinematics and energy (model/dynamics_energy.cpp): the body positions against the
// mass matrix and gravity of the equations of motion, and the potential energy's minimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "antisway/model/dynamics.hpp"
#include "antisway/model/params.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {

// Positions within +-5 m and angles within +-1.2 rad.
Vec6 random_q(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-5.0, 5.0), ang(-1.2, 1.2);
  Vec6 q;
  q << pos(rng), pos(rng), ang(rng), ang(rng), ang(rng), ang(rng);
  return q;
}

// body_positions is the kinematics the Lagrangian is built on: with J_h and J_p the Jacobians
// of the hook and payload positions (central differences, h = 1e-6), the mass matrix off the
// trolley's own diagonal entries is m1 J_h^T J_h + m2 J_p^T J_p (the trolley's mass adds only to
// M_xx and M_yy) and G = grad g (m1 z_h + m2 z_p), on the default and on the generic crane. The lengths and heights alone do not see a
// sign of a horizontal term (y of the hook with -l1 S2 keeps |hook - trolley| = l1); this does.
// Measured: 1.7e-10 of the largest entry at most (the differences' error); tolerance 1e-7.
TEST(Dynamics, BodyPositionsAreTheKinematicsOfTheMassMatrixAndGravity) {
  std::mt19937_64 rng(29);
  double worst = 0.0;
  for (int n = 0; n < 400; ++n) {
    const CraneParams p = n % 2 ? test::generic_crane() : CraneParams{};
    const Vec6 q = random_q(rng);
    Eigen::Matrix<double, 3, 6> Jh, Jp;
    Vec6 grad;
    for (int j = 0; j < 6; ++j) {
      const double h = 1e-6;
      Vec6 up = q, down = q;
      up[j] += h;
      down[j] -= h;
      const BodyPositions bu = body_positions(p, up), bd = body_positions(p, down);
      Jh.col(j) = (bu.hook - bd.hook) / (2 * h);
      Jp.col(j) = (bu.payload - bd.payload) / (2 * h);
      grad[j] = p.g * (p.m1 * (bu.hook.z() - bd.hook.z()) + p.m2 * (bu.payload.z() - bd.payload.z())) / (2 * h);
    }
    Mat6 kin = p.m1 * Jh.transpose() * Jh + p.m2 * Jp.transpose() * Jp;
    Mat6 M = mass_matrix(p, q);
    kin(kX, kX) = M(kX, kX);  // the trolley's mass (and the bridge's on x) is not in body_positions
    kin(kY, kY) = M(kY, kY);
    const double scale = M.cwiseAbs().maxCoeff();
    const double err = (kin - M).cwiseAbs().maxCoeff() / scale;
    worst = std::max(worst, err);
    ASSERT_LE(err, 1e-7) << "q = " << q.transpose() << "\nM =\n" << M << "\nfrom the positions:\n" << kin;
    ASSERT_LE((grad - gravity(p, q)).cwiseAbs().maxCoeff(), 1e-7 * gravity(p, q).cwiseAbs().maxCoeff())
        << "q = " << q.transpose();
  }
  std::printf("body positions vs M: worst %.2g of the largest entry\n", worst);
}

// The lowest potential energy is that of the crane hanging at rest (a product turned into a
// quotient survived: nothing compared the two).
TEST(Dynamics, MinimumPotentialEnergyIsThatOfTheRestState) {
  CraneParams p;
  p.m1 = 3.0;
  p.m2 = 7.0;
  p.l1 = 1.7;
  p.l2 = 0.45;
  p.g = 9.81;
  EXPECT_NEAR(minimum_potential_energy(p), potential_energy(p, Vec6::Zero()), 1e-12);
  EXPECT_NEAR(minimum_potential_energy(p), -(10.0 * 9.81 * 1.7 + 7.0 * 9.81 * 0.45), 1e-12);
  Vec6 q = Vec6::Zero();
  q[kTh3] = 0.3;
  EXPECT_GT(potential_energy(p, q), minimum_potential_energy(p));
}

}  // namespace
}  // namespace antisway
