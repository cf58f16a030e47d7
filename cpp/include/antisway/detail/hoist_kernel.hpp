// The structured forward dynamics of the crane with a hoist, beside the fixed-length plant's
// kernels it reuses (defined in src/model/dynamics.cpp). hoist::forward_dynamics calls it;
// hoist::forward_dynamics_dense is the general solve it is checked against.
#pragma once

#include "antisway/model/hoist_dynamics.hpp"

namespace antisway::detail {

// qdd = M^-1 (F - c - G - D - U_f) of the 7-DOF plant, by the 6-DOF plant's block
// factorisation of the first six rows (CraneParams.l1 = q[6]) and the Schur complement of the
// rope row: with b = M(0..5, l1) and m77 = M(l1, l1),
//   l1dd = (r7 - b . M6^-1 r6) / (m77 - b . M6^-1 b),   qdd6 = M6^-1 r6 - M6^-1 b l1dd,
// where r6 carries the rope-speed terms of c. Same status rules as hoist::forward_dynamics.
DynamicsStatus hoist_forward_dynamics(const CraneParams& p, const HoistParams& h, const hoist::Vec7& q,
                                      const hoist::Vec7& qd, const hoist::Vec3& force, const hoist::Vec7& disturbance,
                                      hoist::Vec7& qdd) noexcept;

}  // namespace antisway::detail
