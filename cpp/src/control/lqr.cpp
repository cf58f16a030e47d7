#include "antisway/control/lqr.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <stdexcept>
#include <vector>

namespace antisway {

Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != B.cols() || R.cols() != B.cols())
    throw std::invalid_argument("solve_care: inconsistent matrix shapes");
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

}  // namespace antisway
