#include "antisway/model/dynamics.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "antisway/detail/fast_math.hpp"
#include "antisway/detail/hoist_kernel.hpp"

// How this file is fast (docs/performance.md has the measurements and profiles):
//  * Each sine and cosine is evaluated once per evaluation, the four angles together by inline
//    polynomial kernels (a libm sincos call is ~100 instructions, many of them saving and
//    restoring the floating-point environment), with shorter polynomials for the small angles a
//    crane under anti-sway control keeps; likewise the friction tanh of both trolley axes. All
//    stay within 3 ulp of the correctly rounded values (benchmarks/check_accuracy.cpp).
//  * The two links (hook: th1, th2; payload: th3, th4) have the same kinematics, so they are
//    computed side by side in the two lanes of one 128-bit vector (SSE2, part of every x86-64;
//    GCC/Clang vector extensions, with a portable two-element fallback for other compilers).
//    The hook-payload couplings of M are dot products of those link columns: the same numbers as
//    the angle-difference closed forms of docs/model.md, from products already at hand.
//  * M is never formed for the forward dynamics: only its 16 structurally non-zero upper-triangle
//    entries are computed (M12 = M23 = M25 = M34 = M56 = 0 identically), the constant diagonal
//    trolley block is eliminated (Schur complement) and the remaining 4x4 block is solved by 2x2
//    blocks in closed form, all in registers, no temporaries of Eigen type.
namespace antisway {
namespace {

using namespace detail;  // the two-lane vectors and the sin/cos/tanh kernels

// A squared Cholesky pivot below this fraction of the largest diagonal entry of M means
// |cos th2| or |cos th4| below ~1e-6: the angle chart is numerically singular there.
constexpr double kSingularPivotRatio = 1e-14;

// The angles in lanes: A = (th1, th3) (in the x-z planes), B = (th2, th4) (out of them).
struct Trig {
  D2 sA, cA, sB, cB;
};

// Beyond 8 rad and for infinities: libm (kept out of line, it is never on the hot path).
ANTISWAY_NOINLINE Trig trig_libm(const double x[4]) noexcept {
  Trig t;
  t.sA = d2(std::sin(x[0]), std::sin(x[1]));
  t.cA = d2(std::cos(x[0]), std::cos(x[1]));
  t.sB = d2(std::sin(x[2]), std::sin(x[3]));
  t.cB = d2(std::cos(x[2]), std::cos(x[3]));
  return t;
}

ANTISWAY_ALWAYS_INLINE Trig trig_of(const Vec6& q) noexcept {
  const double x[4] = {q[kTh1], q[kTh3], q[kTh2], q[kTh4]};
  auto max2 = [](double u, double v) { return u > v ? u : v; };
  const double m = max2(max2(std::abs(x[0]), std::abs(x[1])), max2(std::abs(x[2]), std::abs(x[3])));
  // A NaN may take any branch: it propagates through each of them.
  if (!(m <= kTrigFastLimit)) return trig_libm(x);
  Trig t;
  const D2 xa = d2(x[0], x[1]), xb = d2(x[2], x[3]);
  if (m <= kTrigTinyLimit) {
    sincos2_tiny(xa, t.sA, t.cA);
    sincos2_tiny(xb, t.sB, t.cB);
  } else if (m <= kTrigSmallLimit) {
    sincos2_small(xa, t.sA, t.cA);
    sincos2_small(xb, t.sB, t.cB);
  } else {
    sincos2(xa, t.sA, t.cA);
    sincos2(xb, t.sB, t.cB);
  }
  return t;
}

// ---------------------------------------------------------------------------------------------
// Kinematics. The pendulum links, from which M, c and G all follow:
//   hook    p1 = (x, y, 0) + r1,  r1 = l1 (S1 C2, S2, -C1 C2)
//   payload p2 = p1 + r2,         r2 = l2 (S3 C4, S4, -C3 C4)
// u1 = dr1/dth1, u2 = dr1/dth2, v3 = dr2/dth3, v4 = dr2/dth4 are the Jacobian columns;
// a1 = (d/dt J1) qd and a2 = (d/dt J2) qd the velocity-product accelerations of r1 and r2.
// For point masses M = sum m J^T J and c = sum m J^T (Jdot qd) (Lagrange's equations).
// In lanes: UA = (u1, v3) = L (C_A C_B, 0, S_A C_B), UB = (u2, v4) = L (-S_A S_B, C_B, C_A S_B).
// ---------------------------------------------------------------------------------------------
struct Links {
  D2 Ax, Az;      // (u1, v3): x and z components (y is 0)
  D2 Bx, By, Bz;  // (u2, v4)
  D2 LsB;         // (l1 S2, l2 S4)
};

inline Links links_at(const Trig& t, double l1, double l2) noexcept {
  const D2 L = d2(l1, l2);
  const D2 LcB = L * t.cB;
  Links k;
  k.LsB = L * t.sB;
  k.Ax = LcB * t.cA;
  k.Az = LcB * t.sA;
  k.Bx = -(k.LsB * t.sA);
  k.By = LcB;
  k.Bz = k.LsB * t.cA;
  return k;
}

inline Links links_of(const CraneParams& p, const Trig& t) noexcept { return links_at(t, p.l1, p.l2); }

// The structurally non-zero entries of the upper triangle of M (docs/model.md).
struct Inertia {
  double m11, m22;
  D2 X_A;   // (M13, M15): x row against th1, th3
  D2 X_B;   // (M14, M16): x row against th2, th4
  D2 Y_B;   // (M24, M26): y row against th2, th4 (M23 = M25 = 0)
  D2 D_A;   // (M33, M55)
  D2 D_B;   // (M44, M66)
  double m35, m36, m45, m46;  // hook-payload coupling
};

inline Inertia inertia_of(const CraneParams& p, const Links& k) noexcept {
  const double mA = p.m1 + p.m2, m2 = p.m2;
  const D2 mass = d2(mA, m2);  // the mass each link's Jacobian carries into M
  Inertia M;
  M.m11 = p.M1 + mA;
  M.m22 = p.M2 + mA;
  M.X_A = mass * k.Ax;
  M.X_B = mass * k.Bx;
  M.Y_B = mass * k.By;
  M.D_A = mass * k.By * k.By;  // (m1+m2) l1^2 C2^2 = (m1+m2) |u1|^2, m2 l2^2 C4^2
  M.D_B = mass * d2(p.l1 * p.l1, p.l2 * p.l2);
  // m2 times the dot products of the hook columns (lane 0) with the payload columns (lane 1);
  // they equal the closed forms of docs/model.md (e.g. M35 = m2 l1 l2 C2 C4 cos(th1 - th3)).
  M.m35 = m2 * (k.Ax[0] * k.Ax[1] + k.Az[0] * k.Az[1]);
  M.m36 = m2 * (k.Ax[0] * k.Bx[1] + k.Az[0] * k.Bz[1]);
  M.m45 = m2 * (k.Bx[0] * k.Ax[1] + k.Bz[0] * k.Az[1]);
  M.m46 = m2 * (k.Bx[0] * k.Bx[1] + k.By[0] * k.By[1] + k.Bz[0] * k.Bz[1]);
  return M;
}

inline void fill_mass_matrix(const Inertia& I, Mat6& M) noexcept {
  const double m13 = I.X_A[0], m15 = I.X_A[1], m14 = I.X_B[0], m16 = I.X_B[1], m24 = I.Y_B[0], m26 = I.Y_B[1];
  const double m33 = I.D_A[0], m55 = I.D_A[1], m44 = I.D_B[0], m66 = I.D_B[1];
  M << I.m11, 0.0, m13, m14, m15, m16,
       0.0, I.m22, 0.0, m24, 0.0, m26,
       m13, 0.0, m33, 0.0, I.m35, I.m36,
       m14, m24, 0.0, m44, I.m45, I.m46,
       m15, 0.0, I.m35, I.m45, m55, 0.0,
       m16, m26, I.m36, I.m46, 0.0, m66;
}

// c = m1 J1^T a1 + m2 J2^T (a1 + a2). In lanes, with (w_A, w_B) the rates of (th1, th2) in
// lane 0 and of (th3, th4) in lane 1:
//   a = L (-S_A C_B W - C_A S_B P,  -S_B w_B^2,  C_A C_B W - S_A S_B P),
//   W = w_A^2 + w_B^2, P = 2 w_A w_B,
// the payload cable carries p = m2 (a1 + a2), the hook cable h = m1 a1 + p, and
//   (c_th1, c_th3) = UA . (h, p),  (c_th2, c_th4) = UB . (h, p),  (c_x, c_y) = (h_x, h_y).
// The generalised-force vectors in lanes: T = (x, y), A = (th1, th3), B = (th2, th4).
struct Lanes6 {
  D2 T, A, B;
};

inline void store(const Lanes6& v, double out[6]) noexcept {
  out[kX] = v.T[0];
  out[kY] = v.T[1];
  out[kTh1] = v.A[0];
  out[kTh3] = v.A[1];
  out[kTh2] = v.B[0];
  out[kTh4] = v.B[1];
}

// The same with the hook cable's vector h = m1 a1 + m2 a2 (the hoist's rope row reads it).
ANTISWAY_ALWAYS_INLINE Lanes6 coriolis_of(const CraneParams& p, const Links& k, const Vec6& qd, double h[3]) noexcept {
  const D2 wA = d2(qd[kTh1], qd[kTh3]), wB = d2(qd[kTh2], qd[kTh4]);
  const D2 W = wA * wA + wB * wB, P = 2.0 * wA * wB;
  const D2 ax = -(k.Az * W + k.Bz * P);
  const D2 ay = -(k.LsB * wB * wB);
  const D2 az = k.Ax * W + k.Bx * P;
  const double m1 = p.m1, m2 = p.m2;
  const double px = m2 * (ax[0] + ax[1]), py = m2 * (ay[0] + ay[1]), pz = m2 * (az[0] + az[1]);
  const double hx = m1 * ax[0] + px, hy = m1 * ay[0] + py, hz = m1 * az[0] + pz;
  h[0] = hx, h[1] = hy, h[2] = hz;
  const D2 Hx = d2(hx, px), Hy = d2(hy, py), Hz = d2(hz, pz);
  return Lanes6{d2(hx, hy), k.Ax * Hx + k.Az * Hz, k.Bx * Hx + k.By * Hy + k.Bz * Hz};
}

inline Lanes6 coriolis_of(const CraneParams& p, const Links& k, const Vec6& qd) noexcept {
  double h[3];
  return coriolis_of(p, k, qd, h);
}

// G = dV/dq with V = g sum m z: the z-components of the Jacobian columns.
inline Lanes6 gravity_of(const CraneParams& p, const Links& k) noexcept {
  const D2 mg = d2((p.m1 + p.m2) * p.g, p.m2 * p.g);
  return Lanes6{d2(0.0, 0.0), mg * k.Az, mg * k.Bz};
}

inline Lanes6 resistance_of(const CraneParams& p, const Vec6& qd) noexcept {
  const D2 v = d2(qd[kX], qd[kY]);
  // Multiplying by 1/eps keeps a division off the RK4 critical path (the parameters are known
  // early); it differs from v / eps by at most one rounding.
  const D2 th = tanh2(v * (1.0 / d2(p.eps_x, p.eps_y)));
  const D2 fT = d2(p.f_rx, p.f_ry) * th + d2(p.k_rx, p.k_ry) * abs2(v) * v + d2(p.d_x, p.d_y) * v;
  return Lanes6{fT, d2(p.d_1, p.d_3) * d2(qd[kTh1], qd[kTh3]), d2(p.d_2, p.d_4) * d2(qd[kTh2], qd[kTh4])};
}

// x * 0 is 0 for a finite x and NaN for +-inf and NaN, so a sum of such products is 0 exactly
// when every term is finite (and, unlike a plain sum, it cannot overflow). The array is taken by
// reference with its size and walked by a range-for: a (pointer, count) pair once let a count one
// too large read past a stack array, which no test and no bounds sanitizer saw.
template <std::size_t N>
inline double finite_probe(const double (&v)[N]) noexcept {
  double acc = 0.0;
  for (const double x : v) acc += x * 0.0;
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
  store(resistance_of(p, qd), u.data());
  return u;
}

void compute_terms(const CraneParams& p, const Vec6& q, const Vec6& qd, DynamicsTerms& out) noexcept {
  const Links k = links_of(p, trig_of(q));
  fill_mass_matrix(inertia_of(p, k), out.M);
  store(coriolis_of(p, k, qd), out.c.data());
  store(gravity_of(p, k), out.G.data());
  store(resistance_of(p, qd), out.Uf.data());
}

Mat6 mass_matrix(const CraneParams& p, const Vec6& q) noexcept {
  Mat6 M;
  fill_mass_matrix(inertia_of(p, links_of(p, trig_of(q))), M);
  return M;
}

Vec6 coriolis(const CraneParams& p, const Vec6& q, const Vec6& qd) noexcept {
  Vec6 c;
  store(coriolis_of(p, links_of(p, trig_of(q)), qd), c.data());
  return c;
}

Vec6 gravity(const CraneParams& p, const Vec6& q) noexcept {
  Vec6 G;
  store(gravity_of(p, links_of(p, trig_of(q))), G.data());
  return G;
}

// The block factorisation of M used by the solves below, without forming M.
//
// With the trolley block A = diag(m11, m22) (constant) and the coupling B (4x2, rows th1..th4),
//   S = M_uu - B A^-1 B^T                 (Schur complement of A, 4x4 SPD)
//   qdd_u = S^-1 (r_u - B A^-1 r_a),   qdd_a = A^-1 r_a - A^-1 B^T qdd_u.
// S is solved by 2x2 blocks, the x-z-plane angles P = (th1, th3) first, then R = (th2, th4):
//   K = S_PP^-1 S_PR,  R' = S_RR - S_PR^T K  (2x2 inverses in closed form),
// which is the block form of the Cholesky factorisation of M in the order (x, y, th1, th3, th2,
// th4): two divisions on the dependency chain instead of four, and the 2x2 blocks map onto the
// two SIMD lanes. The squared Cholesky pivots of that order are m11, m22, S_11, det S_PP / S_11,
// R'_22, det R' / R'_22 (indices of q); they are tested for singularity without dividing.
namespace {

struct MassFactor {
  double a, b;          // 1 / m11, 1 / m22
  D2 aXA, aXB, bYB;     // rows of A^-1 B^T
  double S11, S13, S33, S12, S14, S23, S34;
  D2 K1, K3;
  double R22, R24, R44, iP, iR;
};

ANTISWAY_ALWAYS_INLINE DynamicsStatus factor_mass(const Inertia& I, MassFactor& f) noexcept {
  // Schur complement of the trolley block (a = 1/m11, b = 1/m22). Names: S11 = S(th1, th1),
  // S13 = S(th1, th3), S12 = S(th1, th2), ...
  const D2 ab = 1.0 / d2(I.m11, I.m22);
  f.a = ab[0];
  f.b = ab[1];
  const double a = f.a, b = f.b;
  f.aXA = a * I.X_A;
  f.aXB = a * I.X_B;
  f.bYB = b * I.Y_B;
  const D2 SdA = I.D_A - f.aXA * I.X_A;                    // (S11, S33)
  const D2 SdB = I.D_B - f.aXB * I.X_B - f.bYB * I.Y_B;    // (S22, S44)
  const D2 Sab = -(f.aXA * I.X_B);                         // (S12, S34)
  const double S11 = SdA[0], S33 = SdA[1], S22 = SdB[0], S44 = SdB[1], S12 = Sab[0], S34 = Sab[1];
  const double S13 = I.m35 - f.aXA[0] * I.X_A[1];
  const double S14 = I.m36 - f.aXA[0] * I.X_B[1];
  const double S23 = I.m45 - f.aXB[0] * I.X_A[1];
  const double S24 = I.m46 - f.aXB[0] * I.X_B[1] - f.bYB[0] * I.Y_B[1];

  // Block P = (th1, th3): K = adj(S_PP) S_PR / det, by rows: K_1 = (K12, K14), K_3 = (K32, K34).
  const double detP = S11 * S33 - S13 * S13;
  const double iP = 1.0 / detP;
  const D2 Q1 = d2(S12, S14), Q3 = d2(S23, S34);  // rows th1 and th3 of S_PR
  const D2 K1 = (S33 * Q1 - S13 * Q3) * iP, K3 = (S11 * Q3 - S13 * Q1) * iP;
  // Block R = (th2, th4): R' = S_RR - S_PR^T K.
  const D2 R2 = d2(S22, S24) - (S12 * K1 + S23 * K3);  // (R22, R24)
  const double R22 = R2[0], R24 = R2[1];
  const double R44 = S44 - (S14 * K1[1] + S34 * K3[1]);
  const double detR = R22 * R44 - R24 * R24;

  // Singularity: a pivot <= 0 fails the factorisation (Eigen's LLT refused those); the size test
  // catches the tiny positive pivots floating point leaves at exactly pi/2.
  auto max2 = [](double u, double v) { return u > v ? u : v; };
  const double max_diag = max2(max2(max2(I.m11, I.m22), max2(I.D_A[0], I.D_A[1])), max2(I.D_B[0], I.D_B[1]));
  const double floor = kSingularPivotRatio * max_diag;
  if (!(S11 >= floor && detP >= floor * S11 && R22 >= floor && detR >= floor * R22 && I.m11 >= floor &&
        I.m22 >= floor)) {
    // A non-finite q (or parameter) makes M, hence a pivot, NaN: report that, not a singularity.
    const double probe[4] = {S11, detP, R22, detR};
    return finite_probe(probe) != 0.0 ? DynamicsStatus::kNonFinite : DynamicsStatus::kSingularMassMatrix;
  }
  f.S11 = S11;
  f.S13 = S13;
  f.S33 = S33;
  f.S12 = S12;
  f.S14 = S14;
  f.S23 = S23;
  f.S34 = S34;
  f.K1 = K1;
  f.K3 = K3;
  f.R22 = R22;
  f.R24 = R24;
  f.R44 = R44;
  f.iP = iP;
  f.iR = 1.0 / detR;
  return DynamicsStatus::kOk;
}

// M x = r for r in lanes (T: x, y; A: th1, th3; B: th2, th4); x in the order of q.
ANTISWAY_ALWAYS_INLINE void solve_mass(const Inertia& I, const MassFactor& f, D2 rT, D2 rA, D2 rB,
                                       double sol[6]) noexcept {
  // y = r_u - B A^-1 r_a, then the two block substitutions, in lanes (A: th1, th3; B: th2, th4).
  const double ra = rT[0] * f.a, rb = rT[1] * f.b;
  const D2 yA = rA - I.X_A * ra;
  const D2 yB = rB - I.X_B * ra - I.Y_B * rb;
  const D2 zB = yB - (f.K1 * yA[0] + f.K3 * yA[1]);
  const D2 xB = (d2(f.R44, f.R22) * zB - f.R24 * d2(zB[1], zB[0])) * f.iR;  // (qdd_th2, qdd_th4)
  const D2 wA = yA - (d2(f.S12, f.S23) * xB[0] + d2(f.S14, f.S34) * xB[1]);
  const D2 xA = (d2(f.S33, f.S11) * wA - f.S13 * d2(wA[1], wA[0])) * f.iP;  // (qdd_th1, qdd_th3)
  const D2 pA = f.aXA * xA, pB = f.aXB * xB, pY = f.bYB * xB;
  sol[kX] = ra - (pA[0] + pA[1]) - (pB[0] + pB[1]);
  sol[kY] = rb - (pY[0] + pY[1]);
  sol[kTh1] = xA[0];
  sol[kTh2] = xB[0];
  sol[kTh3] = xA[1];
  sol[kTh4] = xB[1];
}

}  // namespace

// Solves M qdd = r, r = F - c - G - D - U_f, by the block factorisation above.
DynamicsStatus forward_dynamics(const CraneParams& p, const Vec6& q, const Vec6& qd,
                                const Vec2& force, const Vec6& disturbance, Vec6& qdd) noexcept {
  // The friction tanh first: it depends on qd only and is the longest chain from the previous
  // RK4 stage's result to this one's; issued first, it overlaps with the trigonometry of q.
  const Lanes6 U = resistance_of(p, qd);
  const Links k = links_of(p, trig_of(q));
  const Inertia I = inertia_of(p, k);
  const Lanes6 c = coriolis_of(p, k, qd);
  const Lanes6 G = gravity_of(p, k);
  // r = F - c - G - D - U_f (G has no trolley rows).
  const D2 rT = d2(force[0], force[1]) - ((c.T + d2(disturbance[kX], disturbance[kY])) + U.T);
  const D2 rA = -(((c.A + G.A) + d2(disturbance[kTh1], disturbance[kTh3])) + U.A);
  const D2 rB = -(((c.B + G.B) + d2(disturbance[kTh2], disturbance[kTh4])) + U.B);
  MassFactor f;
  if (const DynamicsStatus st = factor_mass(I, f); st != DynamicsStatus::kOk) return st;
  double sol[6] = {};  // value-initialised: finite_probe reads the whole array, whatever its size
  solve_mass(I, f, rT, rA, rB, sol);
  // With M finite and its pivots bounded away from 0, a non-finite F, D, qd (through c and U_f)
  // or an overflow shows up in the solution: every entry of r reaches it with a non-zero factor.
  if (finite_probe(sol) != 0.0) return DynamicsStatus::kNonFinite;
  for (int i = 0; i < 6; ++i) qdd[i] = sol[i];
  return DynamicsStatus::kOk;
}

DynamicsStatus force_response(const CraneParams& p, const Vec6& q, const Vec6& qd, Eigen::Matrix<double, 6, 2>& X_F,
                              Vec6& qdd_0) noexcept {
  const Lanes6 U = resistance_of(p, qd);
  const Links k = links_of(p, trig_of(q));
  const Inertia I = inertia_of(p, k);
  const Lanes6 c = coriolis_of(p, k, qd);
  const Lanes6 G = gravity_of(p, k);
  MassFactor f;
  if (const DynamicsStatus st = factor_mass(I, f); st != DynamicsStatus::kOk) return st;
  const D2 zero = d2(0.0, 0.0);
  double x0[6] = {}, ex[6] = {}, ey[6] = {};  // value-initialised, as sol above
  solve_mass(I, f, -(c.T + U.T), -((c.A + G.A) + U.A), -((c.B + G.B) + U.B), x0);
  solve_mass(I, f, d2(1.0, 0.0), zero, zero, ex);
  solve_mass(I, f, d2(0.0, 1.0), zero, zero, ey);
  if (finite_probe(x0) != 0.0 || finite_probe(ex) != 0.0 || finite_probe(ey) != 0.0)
    return DynamicsStatus::kNonFinite;
  for (int i = 0; i < 6; ++i) {
    qdd_0[i] = x0[i];
    X_F(i, 0) = ex[i];
    X_F(i, 1) = ey[i];
  }
  return DynamicsStatus::kOk;
}

// ---------------------------------------------------------------------------------------------
// The crane with a hoist (detail/hoist_kernel.hpp): the rope length q[6] is CraneParams.l1 of the
// kernels above, so their M, c (at l1d = 0), G and U_f are rows 1-6 of the 7-DOF plant's
// (docs/hoisting.md, "Reduction to the fixed-length plant"); what the hoist adds is computed
// here from the same link columns: the coupling column b = M(0..5, l1), the rope-speed terms
// of c (2 l1d de1/dt on every body below the hook) and the rope row.
namespace {

struct RopeTerms {
  double b[6];    // M(i, l1): mA e1 on x, y; 0 on th1, th2; m2 (payload column . e1) on th3, th4
  Lanes6 dc;      // c(l1d) - c(0): col_i . (w_i 2 l1d de1/dt)
  double c7, G7;  // the rope row of c and G
};

ANTISWAY_ALWAYS_INLINE RopeTerms rope_terms(const CraneParams& p, const Trig& t, const Links& k, const hoist::Vec7& qd,
                                            const double h[3]) noexcept {
  const double mA = p.m1 + p.m2, m2 = p.m2;
  const double s1 = t.sA[0], c1 = t.cA[0], s2 = t.sB[0], c2 = t.cB[0];
  const double ex = s1 * c2, ey = s2, ez = -c1 * c2;  // e1, the hook rope's direction
  const double w1 = qd[kTh1], w2 = qd[kTh2], l1d = qd[hoist::kL1];
  // de1/dt = (C1 C2, 0, S1 C2) th1d + (-S1 S2, C2, C1 S2) th2d; times 2 l1d.
  const double rx = 2.0 * l1d * (c1 * c2 * w1 - s1 * s2 * w2), ry = 2.0 * l1d * c2 * w2,
               rz = 2.0 * l1d * (s1 * c2 * w1 + c1 * s2 * w2);
  RopeTerms r;
  r.b[kX] = mA * ex;
  r.b[kY] = mA * ey;
  r.b[kTh1] = r.b[kTh2] = 0.0;  // the rope is orthogonal to its own swing
  r.b[kTh3] = m2 * (k.Ax[1] * ex + k.Az[1] * ez);
  r.b[kTh4] = m2 * (k.Bx[1] * ex + k.By[1] * ey + k.Bz[1] * ez);
  const D2 mass = d2(mA, m2);
  r.dc.T = mA * d2(rx, ry);
  r.dc.A = mass * (k.Ax * rx + k.Az * rz);
  r.dc.B = mass * (k.Bx * rx + k.By * ry + k.Bz * rz);
  // The rope row: e1 . h, h = m1 a1 + m2 a2 with the velocity-product accelerations of
  // coriolis_of (the rope-speed part 2 l1d de1/dt is orthogonal to e1), and G7 = g mA e1_z.
  r.c7 = ex * h[0] + ey * h[1] + ez * h[2];
  r.G7 = p.g * mA * ez;
  return r;
}

}  // namespace

DynamicsStatus detail::hoist_forward_dynamics(const CraneParams& crane, const HoistParams& h, const hoist::Vec7& q,
                                              const hoist::Vec7& qd, const hoist::Vec3& force,
                                              const hoist::Vec7& disturbance, hoist::Vec7& qdd) noexcept {
  const double l1 = q[hoist::kL1], l1d = qd[hoist::kL1];
  if (!(l1 > 0.0)) return std::isnan(l1) ? DynamicsStatus::kNonFinite : DynamicsStatus::kSingularMassMatrix;
  const CraneParams& p = crane;  // its l1 is not read: the link columns and M44 take q[6]
  const Vec6 q6 = q.head<6>(), qd6 = qd.head<6>();
  const Lanes6 U = resistance_of(p, qd6);
  const double Uh = h.f_rh * tanh2(d2(l1d / h.eps_h, 0.0))[0] + h.d_h * l1d;
  const Trig t = trig_of(q6);
  const Links k = links_at(t, l1, p.l2);
  Inertia I = inertia_of(p, k);
  I.D_B[0] = (p.m1 + p.m2) * (l1 * l1);  // M44 = (m1 + m2) l1^2 with the rope's length
  double hook_cable[3];
  const Lanes6 c = coriolis_of(p, k, qd6, hook_cable);
  const Lanes6 G = gravity_of(p, k);
  const RopeTerms rt = rope_terms(p, t, k, qd, hook_cable);
  const D2 rT = d2(force[0], force[1]) - (((c.T + rt.dc.T) + d2(disturbance[kX], disturbance[kY])) + U.T);
  const D2 rA = -((((c.A + rt.dc.A) + G.A) + d2(disturbance[kTh1], disturbance[kTh3])) + U.A);
  const D2 rB = -((((c.B + rt.dc.B) + G.B) + d2(disturbance[kTh2], disturbance[kTh4])) + U.B);
  const double r7 = force[2] - (((rt.c7 + rt.G7) + disturbance[hoist::kL1]) + Uh);
  MassFactor f;
  if (const DynamicsStatus st = factor_mass(I, f); st != DynamicsStatus::kOk) return st;
  double x[6] = {}, z[6] = {};
  solve_mass(I, f, rT, rA, rB, x);
  solve_mass(I, f, d2(rt.b[kX], rt.b[kY]), d2(0.0, rt.b[kTh3]), d2(0.0, rt.b[kTh4]), z);
  double bx = 0.0, bz = 0.0;
  for (int i = 0; i < 6; ++i) bx += rt.b[i] * x[i], bz += rt.b[i] * z[i];
  const double m77 = p.m1 + p.m2 + h.drum_inertia, schur = m77 - bz;
  // The last squared pivot of the Cholesky factorisation in this order, tested as the others.
  if (!(schur >= kSingularPivotRatio * m77))
    return std::isfinite(schur) ? DynamicsStatus::kSingularMassMatrix : DynamicsStatus::kNonFinite;
  const double l1dd = (r7 - bx) / schur;
  double sol[7] = {};
  for (int i = 0; i < 6; ++i) sol[i] = x[i] - z[i] * l1dd;
  sol[6] = l1dd;
  if (finite_probe(sol) != 0.0) return DynamicsStatus::kNonFinite;
  for (int i = 0; i < 7; ++i) qdd[i] = sol[i];
  return DynamicsStatus::kOk;
}

}  // namespace antisway
