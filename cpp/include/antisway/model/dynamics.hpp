// Equations of motion of the 6-DOF double-pendulum crane (paper eq. 2), derived from the
// Lagrangian of three bodies: trolley (x, y), hook point mass m1, payload point mass m2.
//
//   M(q) qdd + c(q, qd) + G(q) + D = F - U_f(qd),   c = C(q, qd) qd,   F = [Fx, Fy, 0, 0, 0, 0]
//
// All functions are noexcept, allocate nothing and compute each sine and cosine once.
// Derivation and the paper's errata: docs/model.md.
#pragma once

#include "antisway/export.h"

#include "antisway/model/params.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

// Every term of eq. 2 at one (q, qd), from a single trigonometric evaluation.
struct ANTISWAY_API DynamicsTerms {
  Mat6 M;   // inertia matrix, symmetric positive definite for |th2|, |th4| < pi/2
  Vec6 c;   // Coriolis / centrifugal vector C(q, qd) qd
  Vec6 G;   // gravity vector
  Vec6 Uf;  // friction and air resistance
};

enum class DynamicsStatus : int {
  kOk = 0,
  kSingularMassMatrix = 1,  // |th2| or |th4| at pi/2: the angle chart is singular there
  kNonFinite = 2,           // a non-finite input or result
  kInvalidStep = 3,         // integration step not > 0 and finite
};
ANTISWAY_API const char* to_string(DynamicsStatus s) noexcept;

ANTISWAY_API void compute_terms(const CraneParams& p, const Vec6& q, const Vec6& qd, DynamicsTerms& out) noexcept;

/// Inertia matrix M(q) of eq. 2.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane.
/// q : array_like, shape (6,)
///     Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.
///
/// Returns
/// -------
/// numpy.ndarray, shape (6, 6)
///     M(q) [kg, kg m, kg m^2 by entry], symmetric positive definite for |th2|, |th4| < pi/2.
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, or an array has the wrong shape or a non-finite entry; the
///     message names the argument.
ANTISWAY_API Mat6 mass_matrix(const CraneParams& p, const Vec6& q) noexcept;
/// Coriolis and centrifugal vector c = C(q, qd) qd of eq. 2.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane.
/// q : array_like, shape (6,)
///     Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.
/// qd : array_like, shape (6,)
///     Rates [xd, yd, th1d, th2d, th3d, th4d] [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite.
///
/// Returns
/// -------
/// numpy.ndarray, shape (6,)
///     c [N, N, N m, N m, N m, N m], quadratic in qd (the matrix C is never formed).
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, or an array has the wrong shape or a non-finite entry; the
///     message names the argument.
ANTISWAY_API Vec6 coriolis(const CraneParams& p, const Vec6& q, const Vec6& qd) noexcept;
/// Gravity vector G(q) = dV/dq of eq. 2.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane.
/// q : array_like, shape (6,)
///     Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.
///
/// Returns
/// -------
/// numpy.ndarray, shape (6,)
///     G [N, N, N m, N m, N m, N m]; the first two entries are 0.
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, or an array has the wrong shape or a non-finite entry; the
///     message names the argument.
ANTISWAY_API Vec6 gravity(const CraneParams& p, const Vec6& q) noexcept;
/// Friction and air resistance U_f(qd) of eq. 1-2.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane.
/// qd : array_like, shape (6,)
///     Rates [xd, yd, th1d, th2d, th3d, th4d] [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite.
///
/// Returns
/// -------
/// numpy.ndarray, shape (6,)
///     U_f = [F_rx + d_x xd, F_ry + d_y yd, d_1 th1d, d_2 th2d, d_3 th3d, d_4 th4d]
///     [N, N, N m, N m, N m, N m], with F_r = f_r tanh(v / eps) + k_r |v| v.
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, or an array has the wrong shape or a non-finite entry; the
///     message names the argument.
ANTISWAY_API Vec6 resistance(const CraneParams& p, const Vec6& qd) noexcept;

/// Accelerations qdd = M^-1 (F - c - G - D - U_f) of eq. 2.
///
/// Solved with a fixed-size Cholesky factorisation; on failure (a DynamicsStatus other than kOk)
/// qdd is left untouched.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane.
/// q : array_like, shape (6,)
///     Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.
/// qd : array_like, shape (6,)
///     Rates [xd, yd, th1d, th2d, th3d, th4d] [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite.
/// force : array_like, shape (2,)
///     Trolley forces [Fx, Fy] [N], finite.
/// disturbance : array_like, shape (6,), optional
///     D [N, N, N m, N m, N m, N m], finite; None (the default) means zero.
///
/// Returns
/// -------
/// numpy.ndarray, shape (6,)
///     qdd [m/s^2, m/s^2, rad/s^2, rad/s^2, rad/s^2, rad/s^2].
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, an array has the wrong shape or a non-finite entry (the
///     message names the argument), or M(q) is singular or the result not finite.
ANTISWAY_API DynamicsStatus forward_dynamics(const CraneParams& p, const Vec6& q, const Vec6& qd,
                                const Vec2& force, const Vec6& disturbance, Vec6& qdd) noexcept;

// The accelerations as an affine function of the trolley force with D = 0:
// qdd(F) = X_F F + qdd_0, X_F = M^-1 [e_x, e_y], qdd_0 = -M^-1 (c + G + U_f), by the same
// structured factorisation of M as forward_dynamics (one factorisation, three solves). For a
// controller's model of the plant (SMC-SAC's model reading). On failure the outputs are untouched.
ANTISWAY_API DynamicsStatus force_response(const CraneParams& p, const Vec6& q, const Vec6& qd,
                                           Eigen::Matrix<double, 6, 2>& X_F, Vec6& qdd_0) noexcept;

// Mechanical energy; potential measured from the trolley plane (z up).
// Positions of the hook and the payload in the crane frame (z up, 0 at the trolley) [m]:
// hook = (x, y, 0) + l1 (S1 C2, S2, -C1 C2), payload = hook + l2 (S3 C4, S4, -C3 C4).
struct ANTISWAY_API BodyPositions {
  Eigen::Vector3d hook;
  Eigen::Vector3d payload;
};
ANTISWAY_API BodyPositions body_positions(const CraneParams& p, const Vec6& q) noexcept;

ANTISWAY_API double kinetic_energy(const CraneParams& p, const Vec6& q, const Vec6& qd) noexcept;
/// Potential energy V, zero at the trolley plane.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane.
/// q : array_like, shape (6,)
///     Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.
///
/// Returns
/// -------
/// float
///     V = -(m1 + m2) g l1 C1 C2 - m2 g l2 C3 C4 [J], Ci = cos(th_i).
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, or an array has the wrong shape or a non-finite entry; the
///     message names the argument.
ANTISWAY_API double potential_energy(const CraneParams& p, const Vec6& q) noexcept;
/// Kinetic plus potential energy E = T + V.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane.
/// q : array_like, shape (6,)
///     Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.
/// qd : array_like, shape (6,)
///     Rates [xd, yd, th1d, th2d, th3d, th4d] [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite.
///
/// Returns
/// -------
/// float
///     E [J], potential energy measured from the trolley plane.
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, or an array has the wrong shape or a non-finite entry; the
///     message names the argument.
ANTISWAY_API double total_energy(const CraneParams& p, const Vec6& q, const Vec6& qd) noexcept;
/// Potential energy with both pendulums hanging straight down.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane.
///
/// Returns
/// -------
/// float
///     E_min = -(m1 + m2) g l1 - m2 g l2 [J] (-107.8 J for the defaults).
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams.
ANTISWAY_API double minimum_potential_energy(const CraneParams& p) noexcept;

}  // namespace antisway
