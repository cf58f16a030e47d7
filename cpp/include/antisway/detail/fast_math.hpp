// The fast kernels of the plant dynamics: two-lane vectors (SSE2 through GCC/Clang vector
// extensions, with a portable fallback), and branch-free sin/cos and tanh of two arguments from
// basic IEEE operations. Why they exist and how accurate they are: docs/performance.md and
// benchmarks/check_accuracy.cpp (within 3 ulp of the correctly rounded values). Internal to the
// library: not part of the public API.
#pragma once

#include <cstdint>
#include <cstring>

#if defined(__GNUC__) || defined(__clang__)
#define ANTISWAY_ALWAYS_INLINE inline __attribute__((always_inline))
#define ANTISWAY_NOINLINE __attribute__((noinline))
#else
#define ANTISWAY_ALWAYS_INLINE inline
#define ANTISWAY_NOINLINE
#endif

namespace antisway::detail {

// ---------------------------------------------------------------------------------------------
// Two-lane vectors. Lane 0 is the hook link, lane 1 the payload link.
// ---------------------------------------------------------------------------------------------
#if (defined(__GNUC__) || defined(__clang__)) && !defined(ANTISWAY_NO_VECTOR_EXTENSIONS)
using D2 = double __attribute__((vector_size(16)));
using U2 = std::uint64_t __attribute__((vector_size(16)));
#else
// Fallback: the same operations lane by lane (compilers without GCC vector extensions).
template <class T>
struct Lanes {
  T v[2];
  T operator[](int i) const noexcept { return v[i]; }
  T& operator[](int i) noexcept { return v[i]; }
};
#define ANTISWAY_LANES_OP(op)                                                                          \
  template <class T>                                                                                   \
  inline Lanes<T> operator op(Lanes<T> a, Lanes<T> b) noexcept { return {{a.v[0] op b.v[0], a.v[1] op b.v[1]}}; } \
  template <class T>                                                                                   \
  inline Lanes<T> operator op(Lanes<T> a, T b) noexcept { return {{a.v[0] op b, a.v[1] op b}}; }        \
  template <class T>                                                                                   \
  inline Lanes<T> operator op(T a, Lanes<T> b) noexcept { return {{a op b.v[0], a op b.v[1]}}; }
ANTISWAY_LANES_OP(+)
ANTISWAY_LANES_OP(-)
ANTISWAY_LANES_OP(*)
ANTISWAY_LANES_OP(/)
ANTISWAY_LANES_OP(&)
ANTISWAY_LANES_OP(|)
ANTISWAY_LANES_OP(^)
#undef ANTISWAY_LANES_OP
template <class T>
inline Lanes<T> operator-(Lanes<T> a) noexcept { return {{-a.v[0], -a.v[1]}}; }
template <class T>
inline Lanes<T> operator~(Lanes<T> a) noexcept { return {{~a.v[0], ~a.v[1]}}; }
template <class T>
inline Lanes<T> operator<<(Lanes<T> a, int n) noexcept { return {{a.v[0] << n, a.v[1] << n}}; }
using D2 = Lanes<double>;
using U2 = Lanes<std::uint64_t>;
#endif

inline D2 d2(double a, double b) noexcept { return D2{a, b}; }
inline U2 bits_of(D2 v) noexcept {
  U2 u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}
inline D2 from_bits(U2 u) noexcept {
  D2 v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}
inline D2 abs2(D2 v) noexcept { return from_bits(bits_of(v) & ~bits_of(d2(-0.0, -0.0))); }  // clear the sign bits
inline D2 sign_bits(D2 v) noexcept { return from_bits(bits_of(v) & bits_of(d2(-0.0, -0.0))); }
inline D2 min2(D2 v, double m) noexcept { return d2(v[0] > m ? m : v[0], v[1] > m ? m : v[1]); }  // NaN stays

constexpr double kShifter = 6755399441055744.0;  // 1.5 * 2^52: x + kShifter - kShifter rounds x to an integer
constexpr std::uint64_t kOne = 1, kTwo = 2, kBias = 1023, kExpMask = 0x7ff;

// ---------------------------------------------------------------------------------------------
// sin and cos of two angles, from basic IEEE operations and without branches:
//   x = k pi/2 + r,  k = round(x 2/pi),  r by a three-part Cody-Waite reduction (exact for
//   |k| < 2^20),  sin r = r + r^3 S(r^2),  cos r = 1 - r^2/2 + r^4 C(r^2),  |r| <= pi/4,
// with the Taylor polynomials to r^17 and r^16 (truncation below 1e-19) by Estrin's scheme;
// 1 - r^2/2 carries its rounding error along. The quadrant k mod 4 then swaps and negates.
// Within 1.5 ulp of sinl/cosl on |x| <= 8 (benchmarks/check_accuracy.cpp sweeps it); used for
// |x| <= 8 rad only (every physically meaningful swing angle: the chart is singular at pi/2),
// anything else, NaN and infinities included, goes to libm.
// ---------------------------------------------------------------------------------------------
constexpr double kTrigFastLimit = 8.0;

inline void sincos2(D2 x, D2& s, D2& c) noexcept {
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kPio2Hi = 0x1.921fb54400000p+0;  // pi/2 in three parts of 33, 33, 53 bits
  constexpr double kPio2Mid = 0x1.0b4611a600000p-34;
  constexpr double kPio2Lo = 0x1.3198a2e037073p-69;
  const D2 shifted = x * kTwoOverPi + kShifter;
  const D2 kd = shifted - kShifter;
  const D2 r = ((x - kd * kPio2Hi) - kd * kPio2Mid) - kd * kPio2Lo;
  const D2 z = r * r, z2 = z * z, z4 = z2 * z2;
  // S(z) = sum_{j=0..7} (-1)^(j+1) z^j / (2j+3)!
  const D2 sa = -1.0 / 6.0 + z * (1.0 / 120.0);
  const D2 sb = -1.0 / 5040.0 + z * (1.0 / 362880.0);
  const D2 sc = -1.0 / 39916800.0 + z * (1.0 / 6227020800.0);
  const D2 sd = -1.0 / 1307674368000.0 + z * (1.0 / 355687428096000.0);
  const D2 S = (sa + z2 * sb) + z4 * (sc + z2 * sd);
  // C(z) = sum_{j=0..6} (-1)^j z^j / (2j+4)!
  const D2 ca = 1.0 / 24.0 - z * (1.0 / 720.0);
  const D2 cb = 1.0 / 40320.0 - z * (1.0 / 3628800.0);
  const D2 cc = 1.0 / 479001600.0 - z * (1.0 / 87178291200.0);
  const D2 C = (ca + z2 * cb) + z4 * (cc + z2 * (1.0 / 20922789888000.0));
  const D2 sin_r = r + r * z * S;
  const D2 hz = 0.5 * z, w = 1.0 - hz;
  const D2 cos_r = w + (((1.0 - w) - hz) + z2 * C);  // (1 - w) - hz: the rounding error of w
  // Quadrant from k's low bits in `shifted`: odd k swaps sin and cos; sin is negated for
  // k mod 4 in {2, 3}, cos for k mod 4 in {1, 2}.
  const U2 kb = bits_of(shifted), sb_ = bits_of(sin_r), cb_ = bits_of(cos_r);
  const U2 swap = U2{0, 0} - (kb & kOne);  // all ones where k is odd
  const U2 sin_bits = (sb_ & ~swap) | (cb_ & swap);
  const U2 cos_bits = (cb_ & ~swap) | (sb_ & swap);
  s = from_bits(sin_bits ^ ((kb & kTwo) << 62));
  c = from_bits(cos_bits ^ (((kb + kOne) & kTwo) << 62));
}

// Small angles, where an anti-sway controlled crane spends its life: no reduction (k = 0) and
// shorter Taylor polynomials. Up to 1/4 rad to x^13 and x^14, up to 1/16 rad to x^9 and x^10
// (truncation below 1e-19 relative in both tiers).
constexpr double kTrigSmallLimit = 0.25, kTrigTinyLimit = 0.0625;

inline void sincos2_small(D2 r, D2& s, D2& c) noexcept {
  const D2 z = r * r, z2 = z * z, z4 = z2 * z2;
  const D2 S = (-1.0 / 6.0 + z * (1.0 / 120.0)) + z2 * (-1.0 / 5040.0 + z * (1.0 / 362880.0)) +
               z4 * (-1.0 / 39916800.0 + z * (1.0 / 6227020800.0));
  const D2 C = (1.0 / 24.0 - z * (1.0 / 720.0)) + z2 * (1.0 / 40320.0 - z * (1.0 / 3628800.0)) +
               z4 * (1.0 / 479001600.0 - z * (1.0 / 87178291200.0));
  s = r + r * z * S;
  const D2 hz = 0.5 * z, w = 1.0 - hz;
  c = w + (((1.0 - w) - hz) + z2 * C);
}

inline void sincos2_tiny(D2 r, D2& s, D2& c) noexcept {
  const D2 z = r * r, z2 = z * z;
  const D2 S = (-1.0 / 6.0 + z * (1.0 / 120.0)) + z2 * (-1.0 / 5040.0 + z * (1.0 / 362880.0));
  const D2 C = (1.0 / 24.0 - z * (1.0 / 720.0)) + z2 * (1.0 / 40320.0 - z * (1.0 / 3628800.0));
  s = r + r * z * S;
  const D2 hz = 0.5 * z, w = 1.0 - hz;
  c = w + (((1.0 - w) - hz) + z2 * C);
}

// ---------------------------------------------------------------------------------------------
// tanh of two arguments (the smooth Coulomb friction of both trolley axes), from basic IEEE
// operations and without branches (libm's tanh goes through expm1 and costs about as much as the
// rest of the friction law). With a = min(|x|, 20) (tanh rounds to +-1 from 19.1 on):
//   tanh(|x|) = -e / (2 + e),  e = expm1(-2a),
//   expm1(y) = 2^k (1 + p) - 1 = 2^k p + (2^k - 1),  y = k ln2 + r,  |r| <= ln2/2,
// where p = expm1(r) is the Taylor polynomial to r^13 (truncation below 1e-17 relative) by
// Estrin's scheme; 2^k p and 2^k - 1 are exact, so the result carries a few roundings only:
// within 3 ulp of tanhl (benchmarks/check_accuracy.cpp sweeps it). NaN propagates.
// ---------------------------------------------------------------------------------------------
inline D2 tanh2(D2 x) noexcept {
  constexpr double kInvLn2 = 0x1.71547652b82fep+0;
  constexpr double kLn2Hi = 0x1.62e42ff000000p-1;  // ln2 in two parts of 32 and 53 bits
  constexpr double kLn2Lo = -0x1.718432a1b0e26p-35;
  const D2 y = -2.0 * min2(abs2(x), 20.0);
  const D2 shifted = y * kInvLn2 + kShifter;
  const D2 kd = shifted - kShifter;  // k = round(y / ln2), in [-58, 0]
  const D2 r = (y - kd * kLn2Hi) - kd * kLn2Lo;
  // s(r) = sum_{j=0..11} r^j / (j+2)!, so expm1(r) = r + r^2 s(r).
  const D2 r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const D2 p01 = 1.0 / 2.0 + r * (1.0 / 6.0);
  const D2 p23 = 1.0 / 24.0 + r * (1.0 / 120.0);
  const D2 p45 = 1.0 / 720.0 + r * (1.0 / 5040.0);
  const D2 p67 = 1.0 / 40320.0 + r * (1.0 / 362880.0);
  const D2 p89 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0);
  const D2 pab = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
  const D2 s = (p01 + r2 * p23) + r4 * (p45 + r2 * p67) + r8 * (p89 + r2 * pab);
  const D2 pr = r + r2 * s;  // expm1(r)
  // 2^k from k's bits in the low word of `shifted` (no float-to-int conversion, NaN-safe).
  const D2 two_k = from_bits(((bits_of(shifted) + kBias) & kExpMask) << 52);
  const D2 e = two_k * pr + (two_k - 1.0);  // expm1(y)
  return from_bits(bits_of(-e / (2.0 + e)) | bits_of(sign_bits(x)));
}

}  // namespace antisway::detail
