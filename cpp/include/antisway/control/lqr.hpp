// Continuous- and discrete-time LQR: Riccati solvers, gains, residuals and the zero-order-hold
// discretisation. Configuration-time only: these allocate (dynamic-size Eigen) and may throw;
// never call them from a real-time path.
#pragma once

#include "antisway/export.h"

#include <Eigen/Core>

namespace antisway {

// Stabilising solution X of A'X + XA - X B R^-1 B' X + Q = 0 (Q >= 0, R > 0, (A, B)
// stabilisable, (A, Q) detectable), by the Hamiltonian eigenvector method. Throws
// std::invalid_argument when no such solution exists, and (as solve_dare) for inconsistent
// shapes or a non-finite entry.
ANTISWAY_API Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

// K = R^-1 B' X: u = -K x minimises the integral of x'Qx + u'Ru.
ANTISWAY_API Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                         const Eigen::MatrixXd& R);

// Stabilising solution X of X = A'XA - A'XB (R + B'XB)^-1 B'XA + Q by the structure-preserving
// doubling algorithm (quadratic convergence; no inverse of A needed, so a singular A, as from
// an augmented delay state, is fine). Throws std::invalid_argument for inconsistent shapes or a
// non-finite entry, and when it does not converge to a finite solution within 100 doublings.
ANTISWAY_API Eigen::MatrixXd solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

// K = (R + B'XB)^-1 B'XA: u_k = -K x_k minimises the sum of x'Qx + u'Ru.
ANTISWAY_API Eigen::MatrixXd dlqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                          const Eigen::MatrixXd& R);

// Relative residuals of a solution X: ||res||_F over the sum of the Frobenius norms of the
// equation's terms, so 1e-15 means "exact to rounding" whatever the scaling of the weights.
ANTISWAY_API double care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& X);
ANTISWAY_API double dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& X);

// Zero-order hold: x_{k+1} = Ad x_k + Bd u_k for xdot = A x + B u with u held over T, from
// the exponential of [[A, B], [0, 0]] T (Pade with scaling and squaring).
ANTISWAY_API void zero_order_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T, Eigen::MatrixXd& Ad,
                     Eigen::MatrixXd& Bd);

// The largest eigenvalue magnitude of a square A, and whether x_{k+1} = A x_k is asymptotically
// stable (every eigenvalue strictly inside the unit circle; a finite A). Throws
// std::invalid_argument for a non-square A.
ANTISWAY_API double spectral_radius(const Eigen::MatrixXd& A);
ANTISWAY_API bool schur_stable(const Eigen::MatrixXd& A);

}  // namespace antisway
