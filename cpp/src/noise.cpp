#include "antisway/noise.hpp"

#include <cmath>
#include <limits>

namespace antisway::noise {

double portable_log(double x) noexcept {
  if (x == 0.0) return -std::numeric_limits<double>::infinity();
  if (!(x > 0.0) || x == std::numeric_limits<double>::infinity()) return std::numeric_limits<double>::quiet_NaN();
  // Scale subnormals into the normal range with exact power-of-two multiplications.
  int e = 0;
  while (x < 0x1p-1000) { x *= 0x1p+64; e -= 64; }
  while (x >= 0x1p+1000) { x *= 0x1p-64; e += 64; }
  while (x >= 1.4142135623730951) { x *= 0.5; ++e; }
  while (x < 0.7071067811865476) { x *= 2.0; --e; }
  const double z = (x - 1.0) / (x + 1.0), z2 = z * z;
  double term = z, sum = 0.0;
  for (int k = 1; k <= 41; k += 2) {  // z^41 / 41 < 1e-33: far below one ulp
    sum += term / k;
    term *= z2;
  }
  constexpr double kLn2 = 0.6931471805599453;
  return 2.0 * sum + e * kLn2;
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
