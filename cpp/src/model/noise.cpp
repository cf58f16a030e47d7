#include "antisway/model/noise.hpp"

#include <cmath>
#include <limits>

namespace antisway::noise {

double portable_log(double x) noexcept {
  if (x == 0.0) return -std::numeric_limits<double>::infinity();
  if (x == std::numeric_limits<double>::infinity()) return x;
  if (!(x > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  // x = m 2^e with m in [sqrt(1/2), sqrt(2)), by exact power-of-two scalings.
  int e = 0;
  while (x < 0x1p-1000) { x *= 0x1p+64; e -= 64; }
  while (x >= 0x1p+1000) { x *= 0x1p-64; e += 64; }
  while (x >= 1.4142135623730951) { x *= 0.5; ++e; }
  while (x < 0.7071067811865476) { x *= 2.0; --e; }
  // ln m = ln(1 + f) = 2 atanh(s), s = f / (2 + f); f = m - 1 is exact (Sterbenz). Written as
  // f - (f^2/2 - s (f^2/2 + R)), R = 2 (s^2/3 + s^4/5 + ...), so the large term f is exact and
  // only a small correction carries rounding error; R is summed smallest term first (Horner).
  const double f = x - 1.0;
  const double s = f / (2.0 + f), w = s * s;
  double r = 2.0 / 29.0;
  for (int k = 13; k >= 1; --k) r = 2.0 / (2 * k + 1) + w * r;
  r *= w;
  const double hfsq = 0.5 * f * f;
  // ln 2 split in a high part with trailing zero bits (so e * kLn2Hi is exact) and the rest.
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  const double de = static_cast<double>(e);
  return de * kLn2Hi - ((hfsq - (s * (hfsq + r) + de * kLn2Lo)) - f);
}

double gaussian(std::uint64_t seed, std::uint64_t index) noexcept {
  const std::uint64_t base = mix64(seed ^ mix64(index));
  for (std::uint64_t attempt = 0; attempt < 64; ++attempt) {
    const double u = symmetric_uniform(mix64(base + 2 * attempt));
    const double v = symmetric_uniform(mix64(base + 2 * attempt + 1));
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) {
      const double r2 = -2.0 * portable_log(s) / s;
      return u * std::sqrt(r2);  // sqrt is correctly rounded (IEEE 754): portable too
    }
  }
  return 0.0;  // probability 0.2146^64 ~ 1e-43
}

}  // namespace antisway::noise
