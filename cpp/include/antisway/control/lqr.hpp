// Continuous-time LQR by the Hamiltonian eigenvector method. Configuration-time only: it
// allocates (dynamic-size Eigen) and may throw; never call it from a real-time path.
#pragma once

#include "antisway/export.h"

#include <Eigen/Core>

namespace antisway {

// Stabilising solution X of A'X + XA - X B R^-1 B' X + Q = 0 (Q >= 0, R > 0, (A, B)
// stabilisable, (A, Q) detectable). Throws std::invalid_argument when no such solution exists.
ANTISWAY_API Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

// K = R^-1 B' X: u = -K x minimises the integral of x'Qx + u'Ru.
ANTISWAY_API Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                         const Eigen::MatrixXd& R);

}  // namespace antisway
