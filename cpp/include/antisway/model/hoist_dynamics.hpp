// Equations of motion of the crane with a hoist: the hook rope length l1 is a generalised
// coordinate, appended to the six of the fixed-length plant (dynamics.hpp):
//
//   q = [x, y, th1, th2, th3, th4, l1],
//   M(q) qdd + c(q, qd) + G(q) + D = F - U_f(qd),   F = [Fx, Fy, 0, 0, 0, 0, Fh]
//
// Fh is the hoist's generalised force along l1: positive lengthens the rope, so the drum's pull
// that holds the load is negative (Fh = -(m1 + m2) g at rest). The drum, gear and motor inertia,
// reflected onto the rope, adds drum_inertia to M(l1, l1). With l1d = 0 and l1 = params.l1 the
// first six rows are the fixed-length plant's M, c, G and U_f. CraneParams::l1 is not read here:
// the rope length is q[6]. Derivation, conventions and defaults: docs/hoisting.md.
//
// All functions are noexcept, allocate nothing and use fixed-size Eigen types.
#pragma once

#include "antisway/export.h"

#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/core/types.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/model/params.hpp"

namespace antisway {

// The hoist's own parameters (the crane's are CraneParams). Ranges: fields<HoistParams>().
/// With CraneParams, the parameters of the crane with a hoist (docs/hoisting.md).
/// The defaults are assumptions for the lab crane of Table 1.
struct ANTISWAY_API HoistParams {
  double drum_inertia = 5.0;       // drum, gear and motor inertia reflected onto the rope [kg]
  double f_rh = 2.0;               // Coulomb friction of the hoist, f_rh tanh(l1d / eps_h) [N]
  double eps_h = 0.01;             // velocity scale of that smooth Coulomb friction [m/s]
  double d_h = 5.0;                // viscous friction of the hoist [N s/m]
  double min_rope_length = 0.2;    // the shortest hook rope the hoist reaches (upper limit switch) [m]
  double max_rope_length = 2.0;    // the longest (lower limit switch) [m]

  // Every field within its range and min_rope_length < max_rope_length.
  ConfigStatus validate() const;
  void throw_if_invalid() const;
};
template <>
ANTISWAY_API const FieldTable<HoistParams>& fields<HoistParams>();

namespace hoist {

using Vec3 = Eigen::Matrix<double, 3, 1>;
using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat7 = Eigen::Matrix<double, 7, 7>;

inline constexpr int kL1 = 6;  // index of the rope length in q

// Every term of the equations of motion at one (q, qd).
struct ANTISWAY_API Terms {
  Mat7 M;   // inertia matrix, symmetric positive definite for l1 > 0, |th2|, |th4| < pi/2
  Vec7 c;   // Coriolis / centrifugal vector C(q, qd) qd, with the rope-speed terms
  Vec7 G;   // gravity vector
  Vec7 Uf;  // friction and air resistance (rows 1-6 as the fixed-length plant's)
};

ANTISWAY_API void compute_terms(const CraneParams& p, const HoistParams& h, const Vec7& q, const Vec7& qd,
                                Terms& out) noexcept;
/// Inertia matrix M(q) of the crane with a hoist.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane (its l1 is not read: the rope length is q[6]).
/// q : array_like, shape (7,)
///     Coordinates [x, y, th1, th2, th3, th4, l1] [m, m, rad, rad, rad, rad, m], finite.
/// hoist : HoistParams, optional
///     The hoist; None (the default) means HoistParams().
///
/// Returns
/// -------
/// numpy.ndarray, shape (7, 7)
///     Symmetric positive definite for l1 > 0, |th2|, |th4| < pi/2.
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, hoist not a HoistParams, or an array has the wrong shape or
///     a non-finite entry; the message names the argument.
ANTISWAY_API Mat7 mass_matrix(const CraneParams& p, const HoistParams& h, const Vec7& q) noexcept;
/// Coriolis and centrifugal vector c = C(q, qd) qd, with the rope-speed terms.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane (its l1 is not read: the rope length is q[6]).
/// q : array_like, shape (7,)
///     Coordinates [x, y, th1, th2, th3, th4, l1] [m, m, rad, rad, rad, rad, m], finite.
/// qd : array_like, shape (7,)
///     Rates [xd, yd, th1d, th2d, th3d, th4d, l1d] (l1d > 0 lowers), finite.
///
/// Returns
/// -------
/// numpy.ndarray, shape (7,)
///     c [N, N, N m, N m, N m, N m, N].
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, hoist not a HoistParams, or an array has the wrong shape or
///     a non-finite entry; the message names the argument.
ANTISWAY_API Vec7 coriolis(const CraneParams& p, const Vec7& q, const Vec7& qd) noexcept;
/// Gravity vector G(q) = dV/dq.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane (its l1 is not read: the rope length is q[6]).
/// q : array_like, shape (7,)
///     Coordinates [x, y, th1, th2, th3, th4, l1] [m, m, rad, rad, rad, rad, m], finite.
///
/// Returns
/// -------
/// numpy.ndarray, shape (7,)
///     G; G[6] = -(m1 + m2) g C1 C2.
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, hoist not a HoistParams, or an array has the wrong shape or
///     a non-finite entry; the message names the argument.
ANTISWAY_API Vec7 gravity(const CraneParams& p, const Vec7& q) noexcept;
/// Friction and air resistance U_f(qd): the fixed-length plant's, and the hoist's on row 7.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane.
/// qd : array_like, shape (7,)
///     Rates [xd, yd, th1d, th2d, th3d, th4d, l1d] (l1d > 0 lowers), finite.
/// hoist : HoistParams, optional
///     The hoist; None (the default) means HoistParams().
///
/// Returns
/// -------
/// numpy.ndarray, shape (7,)
///     U_f; U_f[6] = f_rh tanh(l1d / eps_h) + d_h l1d [N].
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, hoist not a HoistParams, or an array has the wrong shape or
///     a non-finite entry; the message names the argument.
ANTISWAY_API Vec7 resistance(const CraneParams& p, const HoistParams& h, const Vec7& qd) noexcept;

/// Accelerations qdd = M^-1 (F - c - G - D - U_f) of the crane with a hoist.
///
/// F = [Fx, Fy, Fh] is placed on rows x, y, l1. A rope length l1 <= 0 or |th2|, |th4| at pi/2
/// returns kSingularMassMatrix, a non-finite input or result kNonFinite; qdd is then left
/// untouched (Python raises ValueError).
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane (its l1 is not read: the rope length is q[6]).
/// q : array_like, shape (7,)
///     Coordinates [x, y, th1, th2, th3, th4, l1] [m, m, rad, rad, rad, rad, m], finite.
/// qd : array_like, shape (7,)
///     Rates [xd, yd, th1d, th2d, th3d, th4d, l1d] (l1d > 0 lowers), finite.
/// force : array_like, shape (3,)
///     [Fx, Fy, Fh] [N]: the trolley forces and the hoist's force along l1 (positive lengthens
///     the rope; the drum's pull that holds the load is negative), finite.
/// disturbance : array_like, shape (7,), optional
///     D [N, N, N m, N m, N m, N m, N], finite; None (the default) means zero.
/// hoist : HoistParams, optional
///     The hoist; None (the default) means HoistParams().
///
/// Returns
/// -------
/// numpy.ndarray, shape (7,)
///     qdd.
///
/// Raises
/// ------
/// ValueError
///     As the other functions, or if M(q) is singular (l1 <= 0, |th2| or |th4| at pi/2) or the
///     result not finite.
ANTISWAY_API DynamicsStatus forward_dynamics(const CraneParams& p, const HoistParams& h, const Vec7& q,
                                             const Vec7& qd, const Vec3& force, const Vec7& disturbance,
                                             Vec7& qdd) noexcept;
// The same by the general solve: M formed from the Jacobian columns and factored as L D L^T.
// forward_dynamics solves the same equations by the structure of M (the fixed-length plant's
// block factorisation of rows 1-6 and the Schur complement of the rope row; docs/hoisting.md
// has the cost of each); this one is the reference the tests hold it to.
ANTISWAY_API DynamicsStatus forward_dynamics_dense(const CraneParams& p, const HoistParams& h, const Vec7& q,
                                                   const Vec7& qd, const Vec3& force, const Vec7& disturbance,
                                                   Vec7& qdd) noexcept;

// Mechanical energy T + V, potential measured from the trolley plane (z up); the drum's kinetic
// energy 1/2 drum_inertia l1d^2 is part of T.
ANTISWAY_API double kinetic_energy(const CraneParams& p, const HoistParams& h, const Vec7& q,
                                   const Vec7& qd) noexcept;
ANTISWAY_API double potential_energy(const CraneParams& p, const Vec7& q) noexcept;
/// Kinetic (with the drum's) plus potential energy E = T + V.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane (its l1 is not read: the rope length is q[6]).
/// q : array_like, shape (7,)
///     Coordinates [x, y, th1, th2, th3, th4, l1] [m, m, rad, rad, rad, rad, m], finite.
/// qd : array_like, shape (7,)
///     Rates [xd, yd, th1d, th2d, th3d, th4d, l1d] (l1d > 0 lowers), finite.
/// hoist : HoistParams, optional
///     The hoist; None (the default) means HoistParams().
///
/// Returns
/// -------
/// float
///     E [J], potential energy measured from the trolley plane.
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, hoist not a HoistParams, or an array has the wrong shape or
///     a non-finite entry; the message names the argument.
ANTISWAY_API double total_energy(const CraneParams& p, const HoistParams& h, const Vec7& q,
                                 const Vec7& qd) noexcept;

}  // namespace hoist
}  // namespace antisway
