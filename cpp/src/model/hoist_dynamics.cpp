#include "antisway/model/hoist_dynamics.hpp"

#include <Eigen/Cholesky>
#include <cmath>

// The point-mass Jacobian form of Lagrange's equations, as for the fixed-length plant
// (docs/model.md): for a point at p(q) with v = J qd, T = 1/2 m |v|^2 contributes m J^T J to M
// and m J^T (Jdot qd) to c; V = m g z contributes m g (row z of J)^T to G. The rope length
// enters the hook's position p1 = (x, y, 0) + l1 e1(th1, th2), so J gets the column e1 for l1
// and Jdot qd the rope-speed term 2 l1d de1/dt (docs/hoisting.md).
namespace antisway {

template <>
const FieldTable<HoistParams>& fields<HoistParams>() {
  using H = HoistParams;
  const Range length = Range::open_closed(0.0, 1e3), coeff = Range::closed(0.0, 1e7);
  static const FieldTable<HoistParams> table{
      "HoistParams",
      "The hoist of the crane with a variable rope length: reflected drum inertia, friction, rope-length limits.",
      {
          real_field<&H::drum_inertia>("drum_inertia", "kg", Range::closed(0.0, 1e6),
                                       "drum, gear and motor inertia reflected onto the rope"),
          real_field<&H::f_rh>("f_rh", "N", coeff, "Coulomb friction of the hoist (f_rh tanh(l1d / eps_h))"),
          real_field<&H::eps_h>("eps_h", "m/s", Range::open_closed(0.0, 1e3),
                                "velocity scale of the hoist's smooth Coulomb friction"),
          real_field<&H::d_h>("d_h", "N s/m", coeff, "viscous friction of the hoist"),
          real_field<&H::min_rope_length>("min_rope_length", "m", length,
                                          "shortest hook rope length (upper limit), < max_rope_length"),
          real_field<&H::max_rope_length>("max_rope_length", "m", length, "longest hook rope length (lower limit)"),
      }};
  return table;
}

ConfigStatus HoistParams::validate() const {
  if (auto s = check_fields(*this); !s.ok()) return s;
  if (!(min_rope_length < max_rope_length))
    return ConfigStatus::violation("HoistParams", "min_rope_length", min_rope_length,
                                   "< max_rope_length (" + format_value(max_rope_length) + " m)");
  return {};
}

void HoistParams::throw_if_invalid() const { throw_if(validate()); }

namespace hoist {
namespace {

using Vec3d = Eigen::Vector3d;
using Jac = Eigen::Matrix<double, 3, 7>;

constexpr double kSingularPivotRatio = 1e-14;  // as the fixed-length plant's (dynamics.cpp)

// One pendulum link at angles (a, b): its unit direction e = (Sa Cb, Sb, -Ca Cb), the columns
// ua = de/da, ub = de/db, the rate de/dt and the velocity-product part of d2e/dt2.
struct Link {
  Vec3d e, ua, ub, rate, acc;
};

Link link_of(double a, double b, double ad, double bd) noexcept {
  const double sa = std::sin(a), ca = std::cos(a), sb = std::sin(b), cb = std::cos(b);
  const double W = ad * ad + bd * bd, P = 2.0 * ad * bd;
  Link k;
  k.e = Vec3d(sa * cb, sb, -ca * cb);
  k.ua = Vec3d(ca * cb, 0.0, sa * cb);
  k.ub = Vec3d(-sa * sb, cb, ca * sb);
  k.rate = k.ua * ad + k.ub * bd;
  k.acc = Vec3d(-(sa * cb * W + ca * sb * P), -sb * bd * bd, ca * cb * W - sa * sb * P);
  return k;
}

// The Jacobians of the hook (J1) and the payload (J2) and their velocity-product accelerations.
struct Kinematics {
  Jac J1, J2;
  Vec3d a1, a2;
};

Kinematics kinematics_of(const CraneParams& p, const Vec7& q, const Vec7& qd) noexcept {
  const double l1 = q[kL1], l1d = qd[kL1];
  const Link hook = link_of(q[kTh1], q[kTh2], qd[kTh1], qd[kTh2]);
  const Link load = link_of(q[kTh3], q[kTh4], qd[kTh3], qd[kTh4]);
  Kinematics k;
  k.J1.setZero();
  k.J1(0, kX) = 1.0;
  k.J1(1, kY) = 1.0;
  k.J1.col(kTh1) = l1 * hook.ua;
  k.J1.col(kTh2) = l1 * hook.ub;
  k.J1.col(kL1) = hook.e;
  k.J2 = k.J1;
  k.J2.col(kTh3) = p.l2 * load.ua;
  k.J2.col(kTh4) = p.l2 * load.ub;
  // d2/dt2 (l1 e1) = l1dd e1 + 2 l1d de1/dt + l1 d2e1/dt2: its velocity-product part is the
  // fixed-length one, l1 hook.acc, plus 2 l1d de1/dt, the Coriolis acceleration of the rope's
  // length change.
  k.a1 = l1 * hook.acc + 2.0 * l1d * hook.rate;
  k.a2 = k.a1 + p.l2 * load.acc;
  return k;
}

void fill_mass_matrix(const CraneParams& p, const HoistParams& h, const Kinematics& k, Mat7& M) noexcept {
  M.noalias() = p.m1 * k.J1.transpose() * k.J1;
  M.noalias() += p.m2 * k.J2.transpose() * k.J2;
  M(kX, kX) += p.M1;
  M(kY, kY) += p.M2;
  M(kL1, kL1) += h.drum_inertia;
  // The products leave M symmetric only to rounding; mirror the upper triangle so it is exactly.
  M.triangularView<Eigen::StrictlyLower>() = M.transpose();
}

Vec7 coriolis_of(const CraneParams& p, const Kinematics& k) noexcept {
  Vec7 c;
  c.noalias() = k.J1.transpose() * (p.m1 * k.a1);
  c.noalias() += k.J2.transpose() * (p.m2 * k.a2);
  return c;
}

Vec7 gravity_of(const CraneParams& p, const Kinematics& k) noexcept {
  return p.g * (p.m1 * k.J1.row(2).transpose() + p.m2 * k.J2.row(2).transpose());
}

Vec7 resistance_of(const CraneParams& p, const HoistParams& h, const Vec7& qd) noexcept {
  Vec7 u;
  u.head<6>() = antisway::resistance(p, qd.head<6>());
  const double v = qd[kL1];
  u[kL1] = h.f_rh * std::tanh(v / h.eps_h) + h.d_h * v;
  return u;
}

}  // namespace

void compute_terms(const CraneParams& p, const HoistParams& h, const Vec7& q, const Vec7& qd, Terms& out) noexcept {
  const Kinematics k = kinematics_of(p, q, qd);
  fill_mass_matrix(p, h, k, out.M);
  out.c = coriolis_of(p, k);
  out.G = gravity_of(p, k);
  out.Uf = resistance_of(p, h, qd);
}

Mat7 mass_matrix(const CraneParams& p, const HoistParams& h, const Vec7& q) noexcept {
  Mat7 M;
  fill_mass_matrix(p, h, kinematics_of(p, q, Vec7::Zero()), M);
  return M;
}

Vec7 coriolis(const CraneParams& p, const Vec7& q, const Vec7& qd) noexcept {
  return coriolis_of(p, kinematics_of(p, q, qd));
}

Vec7 gravity(const CraneParams& p, const Vec7& q) noexcept { return gravity_of(p, kinematics_of(p, q, Vec7::Zero())); }

Vec7 resistance(const CraneParams& p, const HoistParams& h, const Vec7& qd) noexcept {
  return resistance_of(p, h, qd);
}

DynamicsStatus forward_dynamics(const CraneParams& p, const HoistParams& h, const Vec7& q, const Vec7& qd,
                                const Vec3& force, const Vec7& disturbance, Vec7& qdd) noexcept {
  Terms t;
  compute_terms(p, h, q, qd, t);
  Vec7 r = -(t.c + t.G + disturbance + t.Uf);
  r[kX] += force[0];
  r[kY] += force[1];
  r[kL1] += force[2];
  if (!t.M.allFinite() || !r.allFinite()) return DynamicsStatus::kNonFinite;
  if (!(q[kL1] > 0.0)) return DynamicsStatus::kSingularMassMatrix;
  const Eigen::LLT<Mat7> llt(t.M);
  // A squared pivot below kSingularPivotRatio of the largest diagonal entry: the angle chart is
  // numerically singular (|th2| or |th4| at pi/2).
  const double floor = kSingularPivotRatio * t.M.diagonal().maxCoeff();
  if (llt.info() != Eigen::Success || !(llt.matrixLLT().diagonal().array().square() >= floor).all())
    return DynamicsStatus::kSingularMassMatrix;
  const Vec7 sol = llt.solve(r);
  if (!sol.allFinite()) return DynamicsStatus::kNonFinite;
  qdd = sol;
  return DynamicsStatus::kOk;
}

double kinetic_energy(const CraneParams& p, const HoistParams& h, const Vec7& q, const Vec7& qd) noexcept {
  return 0.5 * qd.dot(mass_matrix(p, h, q) * qd);
}

double potential_energy(const CraneParams& p, const Vec7& q) noexcept {
  const double c1 = std::cos(q[kTh1]), c2 = std::cos(q[kTh2]), c3 = std::cos(q[kTh3]), c4 = std::cos(q[kTh4]);
  return -(p.m1 + p.m2) * p.g * q[kL1] * c1 * c2 - p.m2 * p.g * p.l2 * c3 * c4;
}

double total_energy(const CraneParams& p, const HoistParams& h, const Vec7& q, const Vec7& qd) noexcept {
  return kinetic_energy(p, h, q, qd) + potential_energy(p, q);
}

}  // namespace hoist
}  // namespace antisway
