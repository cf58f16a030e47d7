// The crane's kinematics and mechanical energy (antisway/model/dynamics.hpp): the positions of
// the hook and the payload (the crane FMU's outputs) and the kinetic and potential energy
// (Plant::energy(), the bindings, the energy-balance tests). They are not part of the equations
// of motion's per-step evaluation, so they use libm's sines and cosines; the kinetic energy takes
// the mass matrix of the equations of motion (dynamics.cpp).
#include <cmath>

#include "antisway/model/dynamics.hpp"

namespace antisway {

double kinetic_energy(const CraneParams& p, const Vec6& q, const Vec6& qd) noexcept {
  return 0.5 * qd.dot(mass_matrix(p, q) * qd);
}

BodyPositions body_positions(const CraneParams& p, const Vec6& q) noexcept {
  const double s1 = std::sin(q[kTh1]), c1 = std::cos(q[kTh1]), s2 = std::sin(q[kTh2]), c2 = std::cos(q[kTh2]);
  const double s3 = std::sin(q[kTh3]), c3 = std::cos(q[kTh3]), s4 = std::sin(q[kTh4]), c4 = std::cos(q[kTh4]);
  BodyPositions b;
  b.hook = Eigen::Vector3d(q[kX] + p.l1 * s1 * c2, q[kY] + p.l1 * s2, -p.l1 * c1 * c2);
  b.payload = b.hook + Eigen::Vector3d(p.l2 * s3 * c4, p.l2 * s4, -p.l2 * c3 * c4);
  return b;
}

double potential_energy(const CraneParams& p, const Vec6& q) noexcept {
  const double c1 = std::cos(q[kTh1]), c2 = std::cos(q[kTh2]);
  const double c3 = std::cos(q[kTh3]), c4 = std::cos(q[kTh4]);
  return -(p.m1 + p.m2) * p.g * p.l1 * c1 * c2 - p.m2 * p.g * p.l2 * c3 * c4;
}

double total_energy(const CraneParams& p, const Vec6& q, const Vec6& qd) noexcept {
  return kinetic_energy(p, q, qd) + potential_energy(p, q);
}

double minimum_potential_energy(const CraneParams& p) noexcept {
  return -(p.m1 + p.m2) * p.g * p.l1 - p.m2 * p.g * p.l2;
}

}  // namespace antisway
