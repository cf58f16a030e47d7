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

ANTISWAY_API Mat6 mass_matrix(const CraneParams& p, const Vec6& q) noexcept;
ANTISWAY_API Vec6 coriolis(const CraneParams& p, const Vec6& q, const Vec6& qd) noexcept;
ANTISWAY_API Vec6 gravity(const CraneParams& p, const Vec6& q) noexcept;
ANTISWAY_API Vec6 resistance(const CraneParams& p, const Vec6& qd) noexcept;

// qdd = M^-1 (F - c - G - D - U_f), solved with a fixed-size Cholesky factorisation.
// On failure qdd is left untouched.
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
ANTISWAY_API double potential_energy(const CraneParams& p, const Vec6& q) noexcept;
ANTISWAY_API double total_energy(const CraneParams& p, const Vec6& q, const Vec6& qd) noexcept;
// The lowest potential energy (both pendulums hanging straight down).
ANTISWAY_API double minimum_potential_energy(const CraneParams& p) noexcept;

}  // namespace antisway
