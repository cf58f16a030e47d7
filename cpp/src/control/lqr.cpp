#include "antisway/control/lqr.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>
#include <cmath>
#include <string>
#include <stdexcept>
#include <vector>

namespace antisway {

namespace {

// Both Riccati solvers refuse the same inputs with the same words.
void check_shapes(const char* who, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                  const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != B.cols() || R.cols() != B.cols())
    throw std::invalid_argument(std::string(who) + ": inconsistent matrix shapes");
  if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite())
    throw std::invalid_argument(std::string(who) + ": non-finite entries");
}

}  // namespace

Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R) {
  check_shapes("solve_care", A, B, Q, R);
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd S = B * R.ldlt().solve(B.transpose());
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << A, -S, -Q, -A.transpose();
  const Eigen::ComplexEigenSolver<Eigen::MatrixXd> es(H);
  if (es.info() != Eigen::Success) throw std::invalid_argument("solve_care: eigen decomposition failed");
  std::vector<Eigen::Index> stable;
  for (Eigen::Index i = 0; i < 2 * n; ++i)
    if (es.eigenvalues()[i].real() < 0.0) stable.push_back(i);
  if (static_cast<Eigen::Index>(stable.size()) != n)
    throw std::invalid_argument("solve_care: the Hamiltonian has eigenvalues on the imaginary axis "
                                "(system not stabilisable/detectable with these weights)");
  Eigen::MatrixXcd U(2 * n, n);
  for (Eigen::Index j = 0; j < n; ++j) U.col(j) = es.eigenvectors().col(stable[static_cast<std::size_t>(j)]);
  const Eigen::MatrixXcd U1 = U.topRows(n), U2 = U.bottomRows(n);
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(U1.transpose());
  const Eigen::MatrixXcd Xc = lu.solve(U2.transpose()).transpose();  // X = U2 U1^-1
  Eigen::MatrixXd X = Xc.real();
  X = 0.5 * (X + X.transpose());
  if (!X.allFinite()) throw std::invalid_argument("solve_care: no finite stabilising solution");
  return X;
}

Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                         const Eigen::MatrixXd& R) {
  const Eigen::MatrixXd X = solve_care(A, B, Q, R);
  return R.ldlt().solve(B.transpose() * X);
}

Eigen::MatrixXd solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R) {
  check_shapes("solve_dare", A, B, Q, R);
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  // SDA (Chu, Fan, Lin 2005): A_k -> 0, G_k -> the dual solution, H_k -> X.
  Eigen::MatrixXd Ak = A, Gk = B * R.ldlt().solve(B.transpose()), Hk = Q;
  Gk = 0.5 * (Gk + Gk.transpose());
  for (int it = 0; it < 100; ++it) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + Gk * Hk);
    const Eigen::MatrixXd WA = W.solve(Ak);                  // (I + G H)^-1 A
    const Eigen::MatrixXd WG = W.solve(Gk);                  // (I + G H)^-1 G
    Eigen::MatrixXd H1 = Hk + Ak.transpose() * Hk * WA;
    Eigen::MatrixXd G1 = Gk + Ak * WG * Ak.transpose();
    Ak = Ak * WA;
    H1 = 0.5 * (H1 + H1.transpose());
    G1 = 0.5 * (G1 + G1.transpose());
    if (!H1.allFinite() || !G1.allFinite() || !Ak.allFinite())
      throw std::invalid_argument("solve_dare: the doubling diverged (system not stabilisable/detectable with these weights)");
    const double change = (H1 - Hk).norm(), size = H1.norm();
    Hk.swap(H1);
    Gk.swap(G1);
    if (change <= 1e-15 * size) return Hk;
  }
  throw std::invalid_argument("solve_dare: no convergence in 100 doublings (closed loop not stabilisable "
                              "with these weights)");
}

Eigen::MatrixXd dlqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                          const Eigen::MatrixXd& R) {
  const Eigen::MatrixXd X = solve_dare(A, B, Q, R);
  const Eigen::MatrixXd BX = B.transpose() * X;
  return (R + BX * B).ldlt().solve(BX * A);
}

double care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& X) {
  const Eigen::MatrixXd AX = A.transpose() * X;
  const Eigen::MatrixXd XSX = X * B * R.ldlt().solve(B.transpose() * X);
  const Eigen::MatrixXd res = AX + AX.transpose() - XSX + Q;
  return res.norm() / (2.0 * AX.norm() + XSX.norm() + Q.norm());
}

double dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& X) {
  const Eigen::MatrixXd AXA = A.transpose() * X * A;
  const Eigen::MatrixXd BXA = B.transpose() * X * A;
  const Eigen::MatrixXd corr = BXA.transpose() * (R + B.transpose() * X * B).ldlt().solve(BXA);
  const Eigen::MatrixXd res = AXA - X - corr + Q;
  return res.norm() / (AXA.norm() + X.norm() + corr.norm() + Q.norm());
}

void zero_order_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T, Eigen::MatrixXd& Ad,
                     Eigen::MatrixXd& Bd) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n) throw std::invalid_argument("zero_order_hold: inconsistent matrix shapes");
  if (!(T > 0.0) || !std::isfinite(T)) throw std::invalid_argument("zero_order_hold: T must be > 0 and finite");
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * T;
  M.topRightCorner(n, m) = B * T;
  const Eigen::MatrixXd E = M.exp();
  Ad = E.topLeftCorner(n, n);
  Bd = E.topRightCorner(n, m);
}

double spectral_radius(const Eigen::MatrixXd& A) {
  if (A.rows() != A.cols()) throw std::invalid_argument("spectral_radius: A must be square");
  return A.size() == 0 ? 0.0 : A.eigenvalues().cwiseAbs().maxCoeff();
}

bool schur_stable(const Eigen::MatrixXd& A) { return A.allFinite() && spectral_radius(A) < 1.0; }

}  // namespace antisway
