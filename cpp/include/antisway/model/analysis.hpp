// Small-angle analysis of the closed loop on the sliding surface (paper eq. 15-20).
#pragma once

#include "antisway/export.h"

#include <Eigen/Core>

#include "antisway/model/params.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

/// Matrix B of eq. 16-20: swing dynamics on the sliding surface, linearised at rest.
///
/// On s = 0 with e = 0, qdd_a = K_u qdd_u and the swing obeys
/// (M_ua K_u + M_uu) qdd_u + (C_ua K_u + C_uu + d) qd_u + K_G q_u = 0, linearised at rest
/// (C_ua = C_uu = 0 there). K_u uses the controller's nominal lengths (l1n, l2n); the rest is
/// the plant's.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The true plant.
/// l1n, l2n : float, optional
///     The controller's nominal lengths [m] in K_u, > 0; None (the default) takes the plant's l1, l2.
///
/// Returns
/// -------
/// numpy.ndarray, shape (8, 8)
///     B = [[0, I], [-H_a K_G, -H_a d]] for z = [q_u, qd_u] = [th1..th4, th1d..th4d],
///     H_a = (M_ua K_u + M_uu)^-1; its eigenvalues are the zero dynamics of ASMC-TDE.
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, or l1n or l2n is not a real number > 0.
ANTISWAY_API Mat8 zero_dynamics_matrix(const CraneParams& plant, double l1n, double l2n);
inline Mat8 zero_dynamics_matrix(const CraneParams& plant) { return zero_dynamics_matrix(plant, plant.l1, plant.l2); }

// Eigenvalues of B (complex, unordered).
ANTISWAY_API Eigen::Matrix<std::complex<double>, 8, 1> zero_dynamics_eigenvalues(const Mat8& B);

}  // namespace antisway
