#include "antisway/dynamics.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace antisway {
namespace {

using Vec3 = Eigen::Matrix<double, 3, 1>;

// A squared Cholesky pivot below this fraction of the largest diagonal entry of M means
// |cos th2| or |cos th4| below ~1e-6: the angle chart is numerically singular there.
constexpr double kSingularPivotRatio = 1e-14;

// Kinematics of the two pendulum links, from which M, c and G all follow.
//   hook    p1 = (x, y, 0) + r1,  r1 = l1 (S1 C2, S2, -C1 C2)
//   payload p2 = p1 + r2,         r2 = l2 (S3 C4, S4, -C3 C4)
// u1 = dr1/dth1, u2 = dr1/dth2, v3 = dr2/dth3, v4 = dr2/dth4 are the Jacobian columns;
// a1 = (d/dt J1) qd and a2 = (d/dt J2) qd the velocity-product accelerations of r1 and r2.
// For point masses, M = sum m J^T J and c = sum m J^T (Jdot qd) (Lagrange's equations).
struct LinkKinematics {
  Vec3 u1, u2, v3, v4;
};

inline void link_jacobians(const CraneParams& p, const Vec6& q, LinkKinematics& k, double trig[8]) noexcept {
  const double s1 = std::sin(q[kTh1]), c1 = std::cos(q[kTh1]);
  const double s2 = std::sin(q[kTh2]), c2 = std::cos(q[kTh2]);
  const double s3 = std::sin(q[kTh3]), c3 = std::cos(q[kTh3]);
  const double s4 = std::sin(q[kTh4]), c4 = std::cos(q[kTh4]);
  const double a = p.l1, b = p.l2;
  k.u1 = Vec3(a * c1 * c2, 0.0, a * s1 * c2);
  k.u2 = Vec3(-a * s1 * s2, a * c2, a * c1 * s2);
  k.v3 = Vec3(b * c3 * c4, 0.0, b * s3 * c4);
  k.v4 = Vec3(-b * s3 * s4, b * c4, b * c3 * s4);
  trig[0] = s1; trig[1] = c1; trig[2] = s2; trig[3] = c2;
  trig[4] = s3; trig[5] = c3; trig[6] = s4; trig[7] = c4;
}

inline void fill_mass_matrix(const CraneParams& p, const LinkKinematics& k, Mat6& M) noexcept {
  const double mA = p.m1 + p.m2, m2 = p.m2;
  M(0, 0) = p.M1 + mA;
  M(1, 1) = p.M2 + mA;
  M(0, 1) = 0.0;
  M(0, 2) = mA * k.u1.x();
  M(0, 3) = mA * k.u2.x();
  M(0, 4) = m2 * k.v3.x();
  M(0, 5) = m2 * k.v4.x();
  M(1, 2) = mA * k.u1.y();
  M(1, 3) = mA * k.u2.y();
  M(1, 4) = m2 * k.v3.y();
  M(1, 5) = m2 * k.v4.y();
  M(2, 2) = mA * k.u1.squaredNorm();
  M(2, 3) = mA * k.u1.dot(k.u2);
  M(2, 4) = m2 * k.u1.dot(k.v3);
  M(2, 5) = m2 * k.u1.dot(k.v4);
  M(3, 3) = mA * k.u2.squaredNorm();
  M(3, 4) = m2 * k.u2.dot(k.v3);
  M(3, 5) = m2 * k.u2.dot(k.v4);
  M(4, 4) = m2 * k.v3.squaredNorm();
  M(4, 5) = m2 * k.v3.dot(k.v4);
  M(5, 5) = m2 * k.v4.squaredNorm();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < i; ++j) M(i, j) = M(j, i);
}

inline void fill_coriolis(const CraneParams& p, const Vec6& qd, const LinkKinematics& k,
                          const double t[8], Vec6& c) noexcept {
  const double s1 = t[0], c1 = t[1], s2 = t[2], c2 = t[3], s3 = t[4], c3 = t[5], s4 = t[6], c4 = t[7];
  const double w1 = qd[kTh1], w2 = qd[kTh2], w3 = qd[kTh3], w4 = qd[kTh4];
  const double a = p.l1, b = p.l2;
  const double w12 = w1 * w1 + w2 * w2, w34 = w3 * w3 + w4 * w4;
  const Vec3 a1(a * (-s1 * c2 * w12 - 2.0 * c1 * s2 * w1 * w2), -a * s2 * w2 * w2,
                a * (c1 * c2 * w12 - 2.0 * s1 * s2 * w1 * w2));
  const Vec3 a2(b * (-s3 * c4 * w34 - 2.0 * c3 * s4 * w3 * w4), -b * s4 * w4 * w4,
                b * (c3 * c4 * w34 - 2.0 * s3 * s4 * w3 * w4));
  const Vec3 payload = a1 + a2;                          // payload bias acceleration
  const Vec3 hook_side = p.m1 * a1 + p.m2 * payload;     // what the hook cable carries
  const Vec3 payload_side = p.m2 * payload;
  c[kX] = hook_side.x();
  c[kY] = hook_side.y();
  c[kTh1] = k.u1.dot(hook_side);
  c[kTh2] = k.u2.dot(hook_side);
  c[kTh3] = k.v3.dot(payload_side);
  c[kTh4] = k.v4.dot(payload_side);
}

inline void fill_gravity(const CraneParams& p, const LinkKinematics& k, Vec6& G) noexcept {
  // G = dV/dq with V = g * sum m z: the z-components of the Jacobian columns.
  const double mA = p.m1 + p.m2;
  G[kX] = 0.0;
  G[kY] = 0.0;
  G[kTh1] = mA * p.g * k.u1.z();
  G[kTh2] = mA * p.g * k.u2.z();
  G[kTh3] = p.m2 * p.g * k.v3.z();
  G[kTh4] = p.m2 * p.g * k.v4.z();
}

}  // namespace

const char* to_string(DynamicsStatus s) noexcept {
  switch (s) {
    case DynamicsStatus::kOk: return "ok";
    case DynamicsStatus::kSingularMassMatrix: return "singular mass matrix (|th2| or |th4| at pi/2)";
    case DynamicsStatus::kNonFinite: return "non-finite state, input or result";
    case DynamicsStatus::kInvalidStep: return "integration step must be > 0 and finite";
  }
  return "unknown";
}

Vec6 resistance(const CraneParams& p, const Vec6& qd) noexcept {
  const double vx = qd[kX], vy = qd[kY];
  Vec6 u;
  u[kX] = p.f_rx * std::tanh(vx / p.eps_x) + p.k_rx * std::abs(vx) * vx + p.d_x * vx;
  u[kY] = p.f_ry * std::tanh(vy / p.eps_y) + p.k_ry * std::abs(vy) * vy + p.d_y * vy;
  u[kTh1] = p.d_1 * qd[kTh1];
  u[kTh2] = p.d_2 * qd[kTh2];
  u[kTh3] = p.d_3 * qd[kTh3];
  u[kTh4] = p.d_4 * qd[kTh4];
  return u;
}

void compute_terms(const CraneParams& p, const Vec6& q, const Vec6& qd, DynamicsTerms& out) noexcept {
  LinkKinematics k;
  double trig[8];
  link_jacobians(p, q, k, trig);
  fill_mass_matrix(p, k, out.M);
  fill_coriolis(p, qd, k, trig, out.c);
  fill_gravity(p, k, out.G);
  out.Uf = resistance(p, qd);
}

Mat6 mass_matrix(const CraneParams& p, const Vec6& q) noexcept {
  LinkKinematics k;
  double trig[8];
  link_jacobians(p, q, k, trig);
  Mat6 M;
  fill_mass_matrix(p, k, M);
  return M;
}

Vec6 coriolis(const CraneParams& p, const Vec6& q, const Vec6& qd) noexcept {
  LinkKinematics k;
  double trig[8];
  link_jacobians(p, q, k, trig);
  Vec6 c;
  fill_coriolis(p, qd, k, trig, c);
  return c;
}

Vec6 gravity(const CraneParams& p, const Vec6& q) noexcept {
  LinkKinematics k;
  double trig[8];
  link_jacobians(p, q, k, trig);
  Vec6 G;
  fill_gravity(p, k, G);
  return G;
}

DynamicsStatus forward_dynamics(const CraneParams& p, const Vec6& q, const Vec6& qd,
                                const Vec2& force, const Vec6& disturbance, Vec6& qdd) noexcept {
  DynamicsTerms t;
  compute_terms(p, q, qd, t);
  Vec6 rhs = -(t.c + t.G + disturbance + t.Uf);
  rhs[kX] += force[0];
  rhs[kY] += force[1];
  if (!rhs.allFinite() || !t.M.allFinite()) return DynamicsStatus::kNonFinite;
  const Eigen::LLT<Mat6> llt(t.M);
  // The diagonal of M holds (m1+m2) l1^2 C2^2 and m2 l2^2 C4^2; it loses rank at th = pi/2.
  // Floating point leaves a tiny positive pivot at exactly pi/2, so test the pivots' size too.
  if (llt.info() != Eigen::Success) return DynamicsStatus::kSingularMassMatrix;
  const double min_pivot = llt.matrixLLT().diagonal().minCoeff();
  if (min_pivot * min_pivot < kSingularPivotRatio * t.M.diagonal().maxCoeff())
    return DynamicsStatus::kSingularMassMatrix;
  const Vec6 sol = llt.solve(rhs);
  if (!sol.allFinite()) return DynamicsStatus::kNonFinite;
  qdd = sol;
  return DynamicsStatus::kOk;
}

double kinetic_energy(const CraneParams& p, const Vec6& q, const Vec6& qd) noexcept {
  return 0.5 * qd.dot(mass_matrix(p, q) * qd);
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
