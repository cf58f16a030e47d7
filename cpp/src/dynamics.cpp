#include "antisway/dynamics.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace antisway {
namespace {

// A squared Cholesky pivot below this fraction of the largest diagonal entry of M means
// |cos th2| or |cos th4| below ~1e-6: the angle chart is numerically singular there.
constexpr double kSingularPivotRatio = 1e-14;

// ---------------------------------------------------------------------------------------------
// Kinematics. The pendulum links, from which M, c and G all follow:
//   hook    p1 = (x, y, 0) + r1,  r1 = l1 (S1 C2, S2, -C1 C2)
//   payload p2 = p1 + r2,         r2 = l2 (S3 C4, S4, -C3 C4)
// u1 = dr1/dth1, u2 = dr1/dth2, v3 = dr2/dth3, v4 = dr2/dth4 are the Jacobian columns;
// a1 = (d/dt J1) qd and a2 = (d/dt J2) qd the velocity-product accelerations of r1 and r2.
// For point masses M = sum m J^T J and c = sum m J^T (Jdot qd) (Lagrange's equations).
//
// Performance notes (docs/performance.md): each sine and cosine is evaluated once (the
// compiler pairs std::sin and std::cos of one angle into one sincos call); the two
// angle-difference terms cos(th1 - th3), sin(th1 - th3) come from the addition theorems; M is
// built as its 16 structurally non-zero upper-triangle entries (M12 = M23 = M25 = M34 = M56 = 0
// identically), and the forward dynamics never forms the 6x6 matrix: it eliminates the
// constant diagonal trolley block (a Schur complement) and factors the remaining 4x4 block with
// an unrolled LDL^T, all in scalars on the stack.
// ---------------------------------------------------------------------------------------------

struct Trig {
  double s1, c1, s2, c2, s3, c3, s4, c4;
};

inline Trig trig_of(const Vec6& q) noexcept {
  Trig t;
  t.s1 = std::sin(q[kTh1]);
  t.c1 = std::cos(q[kTh1]);
  t.s2 = std::sin(q[kTh2]);
  t.c2 = std::cos(q[kTh2]);
  t.s3 = std::sin(q[kTh3]);
  t.c3 = std::cos(q[kTh3]);
  t.s4 = std::sin(q[kTh4]);
  t.c4 = std::cos(q[kTh4]);
  return t;
}

// The Jacobian columns of the two links (u1.y = v3.y = 0 identically).
struct Links {
  double u1x, u1z;        // dr1/dth1 = (u1x, 0, u1z)
  double u2x, u2y, u2z;   // dr1/dth2
  double v3x, v3z;        // dr2/dth3 = (v3x, 0, v3z)
  double v4x, v4y, v4z;   // dr2/dth4
};

inline Links links_of(const CraneParams& p, const Trig& t) noexcept {
  const double a = p.l1, b = p.l2;
  Links k;
  k.u1x = a * t.c1 * t.c2;
  k.u1z = a * t.s1 * t.c2;
  k.u2x = -a * t.s1 * t.s2;
  k.u2y = a * t.c2;
  k.u2z = a * t.c1 * t.s2;
  k.v3x = b * t.c3 * t.c4;
  k.v3z = b * t.s3 * t.c4;
  k.v4x = -b * t.s3 * t.s4;
  k.v4y = b * t.c4;
  k.v4z = b * t.c3 * t.s4;
  return k;
}

// The structurally non-zero entries of the upper triangle of M (docs/model.md):
//   trolley block diag(m11, m22), coupling m13 m14 m15 m16 / m24 m26, swing block m33 .. m66.
struct Inertia {
  double m11, m22;
  double m13, m14, m15, m16, m24, m26;
  double m33, m35, m36, m44, m45, m46, m55, m66;
};

inline Inertia inertia_of(const CraneParams& p, const Trig& t, const Links& k) noexcept {
  const double mA = p.m1 + p.m2, m2 = p.m2;
  const double l12 = p.l1 * p.l2 * m2;
  // Addition theorems: cos(th1 - th3), sin(th1 - th3) from the sines and cosines at hand.
  const double c13 = t.c1 * t.c3 + t.s1 * t.s3;
  const double s13 = t.s1 * t.c3 - t.c1 * t.s3;
  Inertia M;
  M.m11 = p.M1 + mA;
  M.m22 = p.M2 + mA;
  M.m13 = mA * k.u1x;
  M.m14 = mA * k.u2x;
  M.m15 = m2 * k.v3x;
  M.m16 = m2 * k.v4x;
  M.m24 = mA * k.u2y;
  M.m26 = m2 * k.v4y;
  M.m33 = mA * k.u2y * k.u2y;  // (m1+m2) l1^2 C2^2 = (m1+m2) |u1|^2
  M.m44 = mA * p.l1 * p.l1;
  M.m55 = m2 * k.v4y * k.v4y;  // m2 l2^2 C4^2 = m2 |v3|^2
  M.m66 = m2 * p.l2 * p.l2;
  M.m35 = l12 * t.c2 * t.c4 * c13;
  M.m36 = l12 * t.c2 * t.s4 * s13;
  M.m45 = -l12 * t.s2 * t.c4 * s13;
  M.m46 = l12 * (t.c2 * t.c4 + t.s2 * t.s4 * c13);
  return M;
}

inline void fill_mass_matrix(const Inertia& I, Mat6& M) noexcept {
  M << I.m11, 0.0, I.m13, I.m14, I.m15, I.m16,
       0.0, I.m22, 0.0, I.m24, 0.0, I.m26,
       I.m13, 0.0, I.m33, 0.0, I.m35, I.m36,
       I.m14, I.m24, 0.0, I.m44, I.m45, I.m46,
       I.m15, 0.0, I.m35, I.m45, I.m55, 0.0,
       I.m16, I.m26, I.m36, I.m46, 0.0, I.m66;
}

// c = m1 J1^T a1 + m2 J2^T (a1 + a2), written out per coordinate.
inline void coriolis_of(const CraneParams& p, const Trig& t, const Links& k, const Vec6& qd, double c[6]) noexcept {
  const double w1 = qd[kTh1], w2 = qd[kTh2], w3 = qd[kTh3], w4 = qd[kTh4];
  const double a = p.l1, b = p.l2;
  const double w12 = w1 * w1 + w2 * w2, w34 = w3 * w3 + w4 * w4;
  const double p12 = 2.0 * w1 * w2, p34 = 2.0 * w3 * w4;
  const double a1x = a * (-t.s1 * t.c2 * w12 - t.c1 * t.s2 * p12);
  const double a1y = -a * t.s2 * w2 * w2;
  const double a1z = a * (t.c1 * t.c2 * w12 - t.s1 * t.s2 * p12);
  const double a2x = b * (-t.s3 * t.c4 * w34 - t.c3 * t.s4 * p34);
  const double a2y = -b * t.s4 * w4 * w4;
  const double a2z = b * (t.c3 * t.c4 * w34 - t.s3 * t.s4 * p34);
  const double m1 = p.m1, m2 = p.m2;
  // What the payload cable carries (payload bias acceleration times m2) and the hook cable.
  const double px = m2 * (a1x + a2x), py = m2 * (a1y + a2y), pz = m2 * (a1z + a2z);
  const double hx = m1 * a1x + px, hy = m1 * a1y + py, hz = m1 * a1z + pz;
  c[kX] = hx;
  c[kY] = hy;
  c[kTh1] = k.u1x * hx + k.u1z * hz;
  c[kTh2] = k.u2x * hx + k.u2y * hy + k.u2z * hz;
  c[kTh3] = k.v3x * px + k.v3z * pz;
  c[kTh4] = k.v4x * px + k.v4y * py + k.v4z * pz;
}

// G = dV/dq with V = g sum m z: the z-components of the Jacobian columns.
inline void gravity_of(const CraneParams& p, const Links& k, double G[6]) noexcept {
  const double mAg = (p.m1 + p.m2) * p.g, m2g = p.m2 * p.g;
  G[kX] = 0.0;
  G[kY] = 0.0;
  G[kTh1] = mAg * k.u1z;
  G[kTh2] = mAg * k.u2z;
  G[kTh3] = m2g * k.v3z;
  G[kTh4] = m2g * k.v4z;
}

// ---------------------------------------------------------------------------------------------
// tanh for the smooth Coulomb friction of both trolley axes, from basic IEEE operations and
// without branches, so the two axes are evaluated side by side in one SIMD register (libm's
// tanh goes through expm1 and costs about as much as the rest of the friction law). With
// a = min(|x|, 20) (tanh rounds to +-1 from 19.1 on):
//   tanh(|x|) = -e / (2 + e),  e = expm1(-2a),
//   expm1(y) = 2^k (1 + p) - 1 = 2^k p + (2^k - 1),  y = k ln2 + r,  |r| <= ln2/2,
// where p = expm1(r) is the Taylor polynomial to r^13 (truncation error below 1e-17 relative,
// evaluated by Estrin's scheme);
// 2^k p and 2^k - 1 are exact, so the result carries a few roundings only. NaN propagates.
// benchmarks/check_accuracy.cpp sweeps it against libm through resistance().
// ---------------------------------------------------------------------------------------------
inline void friction_tanh2(const double x[2], double out[2]) noexcept {
  constexpr double kInvLn2 = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln2 rounded to 32 significant bits
  constexpr double kLn2Lo = 1.90821492927058770002e-10;  // ln2 - kLn2Hi
  constexpr double kShifter = 6755399441055744.0;          // 1.5 * 2^52: adding it rounds to an integer
  for (int i = 0; i < 2; ++i) {
    const double ax = std::abs(x[i]);
    const double y = -2.0 * (ax > 20.0 ? 20.0 : ax);  // NaN stays NaN
    const double shifted = y * kInvLn2 + kShifter;
    const double kd = shifted - kShifter;               // k = round(y / ln2), in [-58, 0]
    const double r = (y - kd * kLn2Hi) - kd * kLn2Lo;
    // s(r) = sum_{j=0..11} r^j / (j+2)!, so expm1(r) = r + r^2 s(r); Estrin's scheme keeps the
    // dependency chain at four multiply-add levels (this sits on the RK4 critical path).
    const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    const double p01 = 1.0 / 2.0 + r * (1.0 / 6.0);
    const double p23 = 1.0 / 24.0 + r * (1.0 / 120.0);
    const double p45 = 1.0 / 720.0 + r * (1.0 / 5040.0);
    const double p67 = 1.0 / 40320.0 + r * (1.0 / 362880.0);
    const double p89 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0);
    const double pab = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
    const double q03 = p01 + r2 * p23, q47 = p45 + r2 * p67, q8b = p89 + r2 * pab;
    const double s = q03 + r4 * q47 + r8 * q8b;
    const double pr = r + r * r * s;                    // expm1(r)
    // 2^k from k's bits in the low word of `shifted` (no float-to-int conversion of a NaN).
    std::uint64_t kbits;
    std::memcpy(&kbits, &shifted, sizeof kbits);
    const std::uint64_t ebits = ((kbits + 1023u) & 0x7ffu) << 52;
    double two_k;
    std::memcpy(&two_k, &ebits, sizeof two_k);
    const double e = two_k * pr + (two_k - 1.0);        // expm1(y)
    out[i] = std::copysign(-e / (2.0 + e), x[i]);
  }
}

inline void resistance_of(const CraneParams& p, const Vec6& qd, double u[6]) noexcept {
  const double vx = qd[kX], vy = qd[kY];
  // Multiplying by 1/eps keeps the division off the RK4 critical path (the parameters are known
  // early); it differs from vx / eps by at most one rounding.
  const double arg[2] = {vx * (1.0 / p.eps_x), vy * (1.0 / p.eps_y)};
  double th[2];
  friction_tanh2(arg, th);
  u[kX] = p.f_rx * th[0] + p.k_rx * std::abs(vx) * vx + p.d_x * vx;
  u[kY] = p.f_ry * th[1] + p.k_ry * std::abs(vy) * vy + p.d_y * vy;
  u[kTh1] = p.d_1 * qd[kTh1];
  u[kTh2] = p.d_2 * qd[kTh2];
  u[kTh3] = p.d_3 * qd[kTh3];
  u[kTh4] = p.d_4 * qd[kTh4];
}

// x * 0 is 0 for a finite x and NaN for +-inf and NaN, so a sum of such products is 0 exactly
// when every term is finite (and, unlike a plain sum, it cannot overflow).
inline double finite_probe(const double* v, int n) noexcept {
  double acc = 0.0;
  for (int i = 0; i < n; ++i) acc += v[i] * 0.0;
  return acc;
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
  Vec6 u;
  resistance_of(p, qd, u.data());
  return u;
}

void compute_terms(const CraneParams& p, const Vec6& q, const Vec6& qd, DynamicsTerms& out) noexcept {
  const Trig t = trig_of(q);
  const Links k = links_of(p, t);
  fill_mass_matrix(inertia_of(p, t, k), out.M);
  coriolis_of(p, t, k, qd, out.c.data());
  gravity_of(p, k, out.G.data());
  resistance_of(p, qd, out.Uf.data());
}

Mat6 mass_matrix(const CraneParams& p, const Vec6& q) noexcept {
  const Trig t = trig_of(q);
  Mat6 M;
  fill_mass_matrix(inertia_of(p, t, links_of(p, t)), M);
  return M;
}

Vec6 coriolis(const CraneParams& p, const Vec6& q, const Vec6& qd) noexcept {
  const Trig t = trig_of(q);
  Vec6 c;
  coriolis_of(p, t, links_of(p, t), qd, c.data());
  return c;
}

Vec6 gravity(const CraneParams& p, const Vec6& q) noexcept {
  const Trig t = trig_of(q);
  Vec6 G;
  gravity_of(p, links_of(p, t), G.data());
  return G;
}

// Solves M qdd = r, r = F - c - G - D - U_f, without forming M.
//
// With the trolley block A = diag(m11, m22) (constant) and the coupling B (4x2, rows th1..th4),
//   S = M_uu - B A^-1 B^T                 (Schur complement, 4x4 SPD)
//   qdd_u = S^-1 (r_u - B A^-1 r_a),   qdd_a = A^-1 (r_a - B^T qdd_u).
// This is exactly the Cholesky factorisation of M in its natural order (the first two pivots are
// m11 and m22), so the pivots tested for singularity are the ones of the 6x6 factorisation:
// LDL^T of S gives the squared Cholesky pivots d0 .. d3 directly.
DynamicsStatus forward_dynamics(const CraneParams& p, const Vec6& q, const Vec6& qd,
                                const Vec2& force, const Vec6& disturbance, Vec6& qdd) noexcept {
  const Trig t = trig_of(q);
  const Links k = links_of(p, t);
  const Inertia I = inertia_of(p, t, k);
  double c[6], G[6], U[6], r[6];
  coriolis_of(p, t, k, qd, c);
  gravity_of(p, k, G);
  resistance_of(p, qd, U);
  for (int i = 0; i < 6; ++i) r[i] = -(c[i] + G[i] + disturbance[i] + U[i]);
  r[kX] += force[0];
  r[kY] += force[1];

  // Schur complement of the trolley block (a = 1/m11, b = 1/m22), upper triangle, order th1..th4.
  const double a = 1.0 / I.m11, b = 1.0 / I.m22;
  const double ax3 = a * I.m13, ax4 = a * I.m14, ax5 = a * I.m15, ax6 = a * I.m16;
  const double by4 = b * I.m24, by6 = b * I.m26;
  const double S00 = I.m33 - ax3 * I.m13;
  const double S01 = -ax3 * I.m14;
  const double S02 = I.m35 - ax3 * I.m15;
  const double S03 = I.m36 - ax3 * I.m16;
  const double S11 = I.m44 - ax4 * I.m14 - by4 * I.m24;
  const double S12 = I.m45 - ax4 * I.m15;
  const double S13 = I.m46 - ax4 * I.m16 - by4 * I.m26;
  const double S22 = I.m55 - ax5 * I.m15;
  const double S23 = -ax5 * I.m16;
  const double S33 = I.m66 - ax6 * I.m16 - by6 * I.m26;

  // LDL^T of S, unrolled. e_ij = L_ij d_j is kept next to L_ij to save multiplications.
  const double d0 = S00;
  const double i0 = 1.0 / d0;
  const double L10 = S01 * i0, L20 = S02 * i0, L30 = S03 * i0;
  const double d1 = S11 - L10 * S01;
  const double i1 = 1.0 / d1;
  const double e21 = S12 - L20 * S01, e31 = S13 - L30 * S01;
  const double L21 = e21 * i1, L31 = e31 * i1;
  const double d2 = S22 - L20 * S02 - L21 * e21;
  const double i2 = 1.0 / d2;
  const double e32 = S23 - L30 * S02 - L31 * e21;
  const double L32 = e32 * i2;
  const double d3 = S33 - L30 * S03 - L31 * e31 - L32 * e32;

  // Singularity: Eigen's LLT refused a pivot <= 0; the size test catches the tiny positive
  // pivots floating point leaves at exactly pi/2. Same rule as the 6x6 factorisation had.
  auto max2 = [](double u, double v) { return u > v ? u : v; };  // all finite here
  const double max_diag = max2(max2(max2(I.m11, I.m22), max2(I.m33, I.m44)), max2(I.m55, I.m66));
  const double floor = kSingularPivotRatio * max_diag;
  if (!(d0 >= floor && d1 >= floor && d2 >= floor && d3 >= floor && I.m11 >= floor && I.m22 >= floor)) {
    // A non-finite q (or parameter) makes M, hence a pivot, NaN: report that, not a singularity.
    const double probe[6] = {d0, d1, d2, d3, I.m11, I.m22};
    return finite_probe(probe, 6) != 0.0 ? DynamicsStatus::kNonFinite : DynamicsStatus::kSingularMassMatrix;
  }
  const double i3 = 1.0 / d3;

  // Right-hand side of the reduced system, then forward substitution, diagonal, back substitution.
  const double ra = r[kX] * a, rb = r[kY] * b;
  const double y0 = r[kTh1] - I.m13 * ra;
  const double y1 = r[kTh2] - I.m14 * ra - I.m24 * rb - L10 * y0;
  const double y2 = r[kTh3] - I.m15 * ra - L20 * y0 - L21 * y1;
  const double y3 = r[kTh4] - I.m16 * ra - I.m26 * rb - L30 * y0 - L31 * y1 - L32 * y2;
  const double z3 = y3 * i3;
  const double z2 = y2 * i2 - L32 * z3;
  const double z1 = y1 * i1 - L21 * z2 - L31 * z3;
  const double z0 = y0 * i0 - L10 * z1 - L20 * z2 - L30 * z3;
  double sol[6];
  sol[kX] = ra - ax3 * z0 - ax4 * z1 - ax5 * z2 - ax6 * z3;
  sol[kY] = rb - by4 * z1 - by6 * z3;
  sol[kTh1] = z0;
  sol[kTh2] = z1;
  sol[kTh3] = z2;
  sol[kTh4] = z3;
  // With M finite and its pivots bounded away from 0, a non-finite F, D, qd (through c and U_f)
  // or an overflow shows up here: every entry of r reaches the solution with a non-zero factor.
  if (finite_probe(sol, 6) != 0.0) return DynamicsStatus::kNonFinite;
  for (int i = 0; i < 6; ++i) qdd[i] = sol[i];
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
