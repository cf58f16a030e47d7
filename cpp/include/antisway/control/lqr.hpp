// Continuous- and discrete-time LQR: Riccati solvers, gains, residuals and the zero-order-hold
// discretisation. Configuration-time only: these allocate (dynamic-size Eigen) and may throw;
// never call them from a real-time path.
#pragma once

#include "antisway/export.h"

#include <Eigen/Core>

namespace antisway {

/// Stabilising solution X of A'X + XA - X B R^-1 B'X + Q = 0 (Hamiltonian eigenvectors).
///
/// Needs Q >= 0, R > 0, (A, B) stabilisable and (A, Q) detectable. C++ throws
/// std::invalid_argument where Python raises ValueError (also for a non-finite entry).
///
/// Parameters
/// ----------
/// A : numpy.ndarray
///     State matrix, shape (n, n).
/// B : numpy.ndarray
///     Input matrix, shape (n, m).
/// Q : numpy.ndarray
///     State weight, shape (n, n), symmetric positive semi-definite.
/// R : numpy.ndarray
///     Input weight, shape (m, m), symmetric positive definite.
///
/// Returns
/// -------
/// numpy.ndarray
///     X, shape (n, n).
///
/// Raises
/// ------
/// ValueError
///     If the shapes disagree or no stabilising solution exists.
ANTISWAY_API Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

// K = R^-1 B' X: u = -K x minimises the integral of x'Qx + u'Ru.
ANTISWAY_API Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                         const Eigen::MatrixXd& R);

/// Stabilising solution X of X = A'XA - A'XB (R + B'XB)^-1 B'XA + Q (doubling algorithm).
///
/// The structure-preserving doubling algorithm converges quadratically and needs no inverse of A,
/// so a singular A (an augmented delay state) is fine; it fails when it does not converge to a
/// finite solution within 100 doublings. C++ throws std::invalid_argument where Python raises
/// ValueError (also for a non-finite entry).
///
/// Parameters
/// ----------
/// A : numpy.ndarray
///     State matrix, shape (n, n).
/// B : numpy.ndarray
///     Input matrix, shape (n, m).
/// Q : numpy.ndarray
///     State weight, shape (n, n), symmetric positive semi-definite.
/// R : numpy.ndarray
///     Input weight, shape (m, m), symmetric positive definite.
///
/// Returns
/// -------
/// numpy.ndarray
///     X, shape (n, n).
///
/// Raises
/// ------
/// ValueError
///     If the shapes disagree or the doubling does not converge.
ANTISWAY_API Eigen::MatrixXd solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

// K = (R + B'XB)^-1 B'XA: u_k = -K x_k minimises the sum of x'Qx + u'Ru.
ANTISWAY_API Eigen::MatrixXd dlqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                          const Eigen::MatrixXd& R);

/// Relative residual of a CARE solution: ||res||_F over the sum of its terms' norms.
///
/// The norms are Frobenius norms, so 1e-15 means "exact to rounding" whatever the scaling of the
/// weights.
///
/// Parameters
/// ----------
/// A : numpy.ndarray
///     State matrix, shape (n, n).
/// B : numpy.ndarray
///     Input matrix, shape (n, m).
/// Q : numpy.ndarray
///     State weight, shape (n, n), symmetric positive semi-definite.
/// R : numpy.ndarray
///     Input weight, shape (m, m), symmetric positive definite.
/// X : numpy.ndarray
///     The solution, shape (n, n).
///
/// Returns
/// -------
/// float
///     The relative residual.
ANTISWAY_API double care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& X);
/// Relative residual of a DARE solution: ||res||_F over the sum of its terms' norms.
///
/// Parameters
/// ----------
/// A : numpy.ndarray
///     State matrix, shape (n, n).
/// B : numpy.ndarray
///     Input matrix, shape (n, m).
/// Q : numpy.ndarray
///     State weight, shape (n, n), symmetric positive semi-definite.
/// R : numpy.ndarray
///     Input weight, shape (m, m), symmetric positive definite.
/// X : numpy.ndarray
///     The solution, shape (n, n).
///
/// Returns
/// -------
/// float
///     The relative residual.
ANTISWAY_API double dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& X);

/// Zero-order-hold discretisation of xdot = A x + B u.
///
/// u is held over T; from the exponential of [[A, B], [0, 0]] T (Pade with scaling and squaring).
///
/// Parameters
/// ----------
/// A : numpy.ndarray
///     State matrix, shape (n, n).
/// B : numpy.ndarray
///     Input matrix, shape (n, m).
/// T : float
///     Sample period [s], > 0.
///
/// Returns
/// -------
/// tuple of numpy.ndarray
///     (Ad, Bd) with x_{k+1} = Ad x_k + Bd u_k.
///
/// Raises
/// ------
/// ValueError
///     If the shapes disagree or T is not positive.
ANTISWAY_API void zero_order_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T, Eigen::MatrixXd& Ad,
                     Eigen::MatrixXd& Bd);

// The largest eigenvalue magnitude of a square A, and whether x_{k+1} = A x_k is asymptotically
// stable (every eigenvalue strictly inside the unit circle; a finite A). Throws
// std::invalid_argument for a non-square A.
ANTISWAY_API double spectral_radius(const Eigen::MatrixXd& A);
ANTISWAY_API bool schur_stable(const Eigen::MatrixXd& A);

}  // namespace antisway
