#include "antisway/model/hoist_dynamics.hpp"

#include <cmath>

#include "antisway/detail/fast_math.hpp"
#include "antisway/detail/hoist_kernel.hpp"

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

constexpr double kSingularPivotRatio = 1e-14;  // as the fixed-length plant's (dynamics.cpp)

// The sines and cosines of the four angles, as the fixed-length plant computes them: the inline
// two-lane kernels (within 3 ulp, benchmarks/check_accuracy.cpp) up to 8 rad, libm beyond.
struct Angles {
  double s[4], c[4];  // th1, th2, th3, th4
};

Angles angles_of(const Vec7& q) noexcept {
  const double x[4] = {q[kTh1], q[kTh2], q[kTh3], q[kTh4]};
  Angles a;
  const bool fast = std::abs(x[0]) <= detail::kTrigFastLimit && std::abs(x[1]) <= detail::kTrigFastLimit &&
                    std::abs(x[2]) <= detail::kTrigFastLimit && std::abs(x[3]) <= detail::kTrigFastLimit;
  if (!fast) {  // also a NaN: libm propagates it
    for (int i = 0; i < 4; ++i) a.s[i] = std::sin(x[i]), a.c[i] = std::cos(x[i]);
    return a;
  }
  detail::D2 sA, cA, sB, cB;
  detail::sincos2(detail::d2(x[0], x[2]), sA, cA);
  detail::sincos2(detail::d2(x[1], x[3]), sB, cB);
  a.s[0] = sA[0], a.c[0] = cA[0], a.s[2] = sA[1], a.c[2] = cA[1];
  a.s[1] = sB[0], a.c[1] = cB[0], a.s[3] = sB[1], a.c[3] = cB[1];
  return a;
}

// One pendulum link at angles (a, b): its unit direction e = (Sa Cb, Sb, -Ca Cb), the columns
// ua = de/da, ub = de/db, the rate de/dt and the velocity-product part of d2e/dt2.
struct Link {
  Vec3d e, ua, ub, rate, acc;
};

Link link_of(double sa, double ca, double sb, double cb, double ad, double bd) noexcept {
  const double W = ad * ad + bd * bd, P = 2.0 * ad * bd;
  Link k;
  k.e = Vec3d(sa * cb, sb, -ca * cb);
  k.ua = Vec3d(ca * cb, 0.0, sa * cb);
  k.ub = Vec3d(-sa * sb, cb, ca * sb);
  k.rate = k.ua * ad + k.ub * bd;
  k.acc = Vec3d(-(sa * cb * W + ca * sb * P), -sb * bd * bd, ca * cb * W - sa * sb * P);
  return k;
}

// The columns of the Jacobians: J1 (the hook's) has col[i] for i in {x, y, th1, th2, l1} and 0
// for th3, th4; J2 (the payload's) is J1 plus col[th3], col[th4]. With them and the
// velocity-product accelerations a1, a2, for point masses m1 at the hook and m2 at the payload:
//   M_ij = sum over the bodies whose Jacobian has both columns of m col_i . col_j (+ the diagonal
//          masses M1, M2, drum_inertia), i.e. (m1 + m2) for two hook columns, m2 otherwise;
//   c_i  = col_i . (m1 a1 + m2 a2) for a hook column, col_i . (m2 a2) for a payload column;
//   G_i  = g times the z component of col_i, weighted alike.
struct Kinematics {
  Vec3d col[7];
  Vec3d a1, a2;
};

constexpr bool is_payload_column(int i) noexcept { return i == kTh3 || i == kTh4; }

Kinematics kinematics_of(const CraneParams& p, const Vec7& q, const Vec7& qd) noexcept {
  const double l1 = q[kL1], l1d = qd[kL1];
  const Angles a = angles_of(q);
  const Link hook = link_of(a.s[0], a.c[0], a.s[1], a.c[1], qd[kTh1], qd[kTh2]);
  const Link load = link_of(a.s[2], a.c[2], a.s[3], a.c[3], qd[kTh3], qd[kTh4]);
  Kinematics k;
  k.col[kX] = Vec3d(1.0, 0.0, 0.0);
  k.col[kY] = Vec3d(0.0, 1.0, 0.0);
  k.col[kTh1] = l1 * hook.ua;
  k.col[kTh2] = l1 * hook.ub;
  k.col[kTh3] = p.l2 * load.ua;
  k.col[kTh4] = p.l2 * load.ub;
  k.col[kL1] = hook.e;
  // d2/dt2 (l1 e1) = l1dd e1 + 2 l1d de1/dt + l1 d2e1/dt2: its velocity-product part is the
  // fixed-length one, l1 hook.acc, plus 2 l1d de1/dt, the Coriolis acceleration of the rope's
  // length change.
  k.a1 = l1 * hook.acc + 2.0 * l1d * hook.rate;
  k.a2 = k.a1 + p.l2 * load.acc;
  return k;
}

void fill_mass_matrix(const CraneParams& p, const HoistParams& h, const Kinematics& k, Mat7& M) noexcept {
  const double mA = p.m1 + p.m2;
  for (int j = 0; j < 7; ++j)
    for (int i = 0; i <= j; ++i) {
      const double m = is_payload_column(i) || is_payload_column(j) ? p.m2 : mA;
      M(i, j) = M(j, i) = m * k.col[i].dot(k.col[j]);
    }
  M(kX, kX) += p.M1;
  M(kY, kY) += p.M2;
  M(kL1, kL1) += h.drum_inertia;
}

Vec7 coriolis_of(const CraneParams& p, const Kinematics& k) noexcept {
  const Vec3d payload = p.m2 * k.a2, both = p.m1 * k.a1 + payload;
  Vec7 c;
  for (int i = 0; i < 7; ++i) c[i] = k.col[i].dot(is_payload_column(i) ? payload : both);
  return c;
}

Vec7 gravity_of(const CraneParams& p, const Kinematics& k) noexcept {
  const double mA = p.m1 + p.m2;
  Vec7 G;
  for (int i = 0; i < 7; ++i) G[i] = p.g * (is_payload_column(i) ? p.m2 : mA) * k.col[i].z();
  return G;
}

Vec7 resistance_of(const CraneParams& p, const HoistParams& h, const Vec7& qd) noexcept {
  Vec7 u;
  u.head<6>() = antisway::resistance(p, qd.head<6>());
  const double v = qd[kL1];
  u[kL1] = h.f_rh * std::tanh(v / h.eps_h) + h.d_h * v;
  return u;
}

// M = L D L^T (L unit lower triangular, D diagonal: the squared Cholesky pivots), without a
// square root and with one division per column; false when a pivot is below `floor` (also for
// a NaN). Then M x = r by the two triangular substitutions and the diagonal.
struct Ldlt {
  double L[7][7];
  double inv_d[7];
};

bool factor(const Mat7& M, double floor, Ldlt& f) noexcept {
  double Ld[7][7];  // L[j][k] d_k
  for (int j = 0; j < 7; ++j) {
    double d = M(j, j);
    for (int k = 0; k < j; ++k) d -= f.L[j][k] * Ld[j][k];
    if (!(d >= floor)) return false;
    f.inv_d[j] = 1.0 / d;
    for (int i = j + 1; i < 7; ++i) {
      double v = M(i, j);
      for (int k = 0; k < j; ++k) v -= f.L[i][k] * Ld[j][k];
      Ld[i][j] = v;
      f.L[i][j] = v * f.inv_d[j];
    }
  }
  return true;
}

Vec7 solve(const Ldlt& f, const Vec7& r) noexcept {
  Vec7 x;
  for (int i = 0; i < 7; ++i) {
    double v = r[i];
    for (int k = 0; k < i; ++k) v -= f.L[i][k] * x[k];
    x[i] = v;
  }
  for (int i = 6; i >= 0; --i) {
    double v = x[i] * f.inv_d[i];
    for (int k = i + 1; k < 7; ++k) v -= f.L[k][i] * x[k];
    x[i] = v;
  }
  return x;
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
  return detail::hoist_forward_dynamics(p, h, q, qd, force, disturbance, qdd);
}

DynamicsStatus forward_dynamics_dense(const CraneParams& p, const HoistParams& h, const Vec7& q, const Vec7& qd,
                                      const Vec3& force, const Vec7& disturbance, Vec7& qdd) noexcept {
  Terms t;
  compute_terms(p, h, q, qd, t);
  Vec7 r = -(t.c + t.G + disturbance + t.Uf);
  r[kX] += force[0];
  r[kY] += force[1];
  r[kL1] += force[2];
  if (!t.M.allFinite() || !r.allFinite()) return DynamicsStatus::kNonFinite;
  if (!(q[kL1] > 0.0)) return DynamicsStatus::kSingularMassMatrix;
  // A squared pivot below kSingularPivotRatio of the largest diagonal entry: the angle chart is
  // numerically singular (|th2| or |th4| at pi/2).
  Ldlt f;
  if (!factor(t.M, kSingularPivotRatio * t.M.diagonal().maxCoeff(), f)) return DynamicsStatus::kSingularMassMatrix;
  const Vec7 sol = solve(f, r);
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
