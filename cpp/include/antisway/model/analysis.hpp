// Small-angle analysis of the closed loop on the sliding surface (paper eq. 15-20).
#pragma once

#include "antisway/export.h"

#include <Eigen/Core>

#include "antisway/model/params.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

// The 8x8 matrix B of eq. 19: on s = 0 with e = 0, qdd_a = K_u qdd_u and the swing obeys
//   (M_ua K_u + M_uu) qdd_u + (C_ua K_u + C_uu + d) qd_u + K_G q_u = 0
// linearised at rest (C_ua = C_uu = 0 there), z = [q_u, qd_u]:
//   B = [[0, I], [-H_a K_G, -H_a d]],  H_a = (M_ua K_u + M_uu)^-1.
// K_u uses the controller's nominal lengths (l1n, l2n); the rest is the plant's.
ANTISWAY_API Mat8 zero_dynamics_matrix(const CraneParams& plant, double l1n, double l2n);
inline Mat8 zero_dynamics_matrix(const CraneParams& plant) { return zero_dynamics_matrix(plant, plant.l1, plant.l2); }

// Eigenvalues of B (complex, unordered).
ANTISWAY_API Eigen::Matrix<std::complex<double>, 8, 1> zero_dynamics_eigenvalues(const Mat8& B);

}  // namespace antisway
