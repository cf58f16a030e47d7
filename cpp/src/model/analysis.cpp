#include "antisway/model/analysis.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "antisway/model/dynamics.hpp"

namespace antisway {

Mat8 zero_dynamics_matrix(const CraneParams& plant, double l1n, double l2n) {
  const Mat6 M = mass_matrix(plant, Vec6::Zero());
  const Eigen::Matrix<double, 4, 2> M_ua = M.block<4, 2>(2, 0);
  const Mat4 M_uu = M.block<4, 4>(2, 2);
  Eigen::Matrix<double, 2, 4> K_u = Eigen::Matrix<double, 2, 4>::Zero();
  K_u(0, 0) = l1n;
  K_u(0, 2) = l2n;
  K_u(1, 1) = l1n;
  K_u(1, 3) = l2n;
  const double mA = plant.m1 + plant.m2;
  const Vec4 K_G(mA * plant.g * plant.l1, mA * plant.g * plant.l1, plant.m2 * plant.g * plant.l2,
                 plant.m2 * plant.g * plant.l2);
  const Vec4 d(plant.d_1, plant.d_2, plant.d_3, plant.d_4);
  const Eigen::PartialPivLU<Mat4> lu(M_ua * K_u + M_uu);
  Mat8 B = Mat8::Zero();
  B.block<4, 4>(0, 4) = Mat4::Identity();
  B.block<4, 4>(4, 0) = -lu.solve(Mat4(K_G.asDiagonal()));
  B.block<4, 4>(4, 4) = -lu.solve(Mat4(d.asDiagonal()));
  return B;
}

Eigen::Matrix<std::complex<double>, 8, 1> zero_dynamics_eigenvalues(const Mat8& B) {
  return Eigen::EigenSolver<Mat8>(B, false).eigenvalues();
}

}  // namespace antisway
