// The zero-dynamics matrix of eq. 19 against a second derivation: the swing rows of the full
// nonlinear model (gravity(), resistance(), coriolis()) linearised by central differences on the
// sliding surface x = l1n th1 + l2n th3, y = l1n th2 + l2n th4, instead of the closed-form K_G and
// d that analysis.cpp writes down.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "antisway/model/analysis.hpp"
#include "antisway/model/dynamics.hpp"

namespace antisway {
namespace {

// q and qd of the crane on the surface, from the swing coordinates z = (th1, th2, th3, th4).
Vec6 on_surface(const Vec4& z, double l1n, double l2n) {
  Vec6 q;
  q << l1n * z[0] + l2n * z[2], l1n * z[1] + l2n * z[3], z[0], z[1], z[2], z[3];
  return q;
}

// The swing rows (th1..th4) of C(q, qd) qd + G(q) + D(qd).
Vec4 swing_forces(const CraneParams& p, const Vec4& z, const Vec4& zd, double l1n, double l2n) {
  const Vec6 q = on_surface(z, l1n, l2n), qd = on_surface(zd, l1n, l2n);
  return (coriolis(p, q, qd) + gravity(p, q) + resistance(p, qd)).tail<4>();
}

Mat8 zero_dynamics_by_differences(const CraneParams& p, double l1n, double l2n) {
  // At rest qdd_a = K_u qdd_u makes the swing rows (M_ua K_u + M_uu) qdd_u + h(z, zd) = 0.
  const Mat6 M = mass_matrix(p, Vec6::Zero());
  Eigen::Matrix<double, 6, 4> K = Eigen::Matrix<double, 6, 4>::Zero();
  for (int j = 0; j < 4; ++j) K.col(j) = on_surface(Vec4::Unit(j), l1n, l2n);
  const Mat4 A = (M * K).bottomRows<4>();
  const double h = 1e-6;
  Mat4 dz, dzd;
  for (int j = 0; j < 4; ++j) {
    const Vec4 e = h * Vec4::Unit(j);
    dz.col(j) = (swing_forces(p, e, Vec4::Zero(), l1n, l2n) - swing_forces(p, -e, Vec4::Zero(), l1n, l2n)) / (2 * h);
    dzd.col(j) = (swing_forces(p, Vec4::Zero(), e, l1n, l2n) - swing_forces(p, Vec4::Zero(), -e, l1n, l2n)) / (2 * h);
  }
  const Eigen::PartialPivLU<Mat4> lu(A);
  Mat8 B = Mat8::Zero();
  B.topRightCorner<4, 4>() = Mat4::Identity();
  B.bottomLeftCorner<4, 4>() = -lu.solve(dz);
  B.bottomRightCorner<4, 4>() = -lu.solve(dzd);
  return B;
}

TEST(ZeroDynamics, MatrixIsTheLinearisedSwingOnTheSlidingSurface) {
  CraneParams p;
  p.d_1 = 0.05, p.d_2 = 0.07, p.d_3 = 0.11, p.d_4 = 0.13;  // distinct, so a swapped entry shows
  // The paper's plant, then one whose lengths are not 1 m (where l and 1 / l would agree).
  for (const auto& [l1, l2] : {std::pair{p.l1, p.l2}, std::pair{0.7, 0.45}}) {
    p.l1 = l1, p.l2 = l2;
    // Nominal lengths of the plant's, then ones that differ from the plant's and each other.
    for (const auto& [l1n, l2n] : {std::pair{p.l1, p.l2}, std::pair{0.8, 0.35}}) {
      const Mat8 B = zero_dynamics_matrix(p, l1n, l2n);
      const Mat8 ref = zero_dynamics_by_differences(p, l1n, l2n);
      // Central differences of the smooth swing rows: truncation ~h^2, rounding ~1e-16 / h.
      EXPECT_LE((B - ref).cwiseAbs().maxCoeff(), 1e-7 * ref.cwiseAbs().maxCoeff())
          << "l1 " << l1 << " l1n " << l1n << "\n" << B << "\n\n" << ref;
    }
  }
}

TEST(ZeroDynamics, EigenvaluesAreThoseOfTheMatrix) {
  const Mat8 B = zero_dynamics_matrix(CraneParams{});
  const auto ev = zero_dynamics_eigenvalues(B);
  for (int i = 0; i < 8; ++i) {  // each is a root of det(B - lambda I)
    const Eigen::Matrix<std::complex<double>, 8, 8> S =
        B.cast<std::complex<double>>() - ev[i] * Eigen::Matrix<std::complex<double>, 8, 8>::Identity();
    EXPECT_LE(S.fullPivLu().rank(), 7) << ev[i];
    EXPECT_LT(ev[i].real(), 0.0) << ev[i];  // damped swing: every mode decays (eq. 20)
  }
}

}  // namespace
}  // namespace antisway
