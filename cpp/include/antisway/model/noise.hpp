// A portable, counter-based Gaussian generator: value(seed, index) is a pure function built only
// from integer arithmetic and correctly rounded IEEE operations (+, -, *, /, sqrt), so it is
// bit-identical on every platform and standard library (no std::normal_distribution, no libm).
#pragma once

#include "antisway/export.h"

#include <cstdint>

namespace antisway::noise {

// SplitMix64 finaliser: a bijective 64-bit mixer (Steele, Lea, Flood 2014).
constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Uniform in [-1, 1) from the top 53 bits (the polar method rejects the endpoint).
inline double symmetric_uniform(std::uint64_t bits) noexcept {
  return static_cast<double>(bits >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

// Natural logarithm from basic operations only: x = m 2^e with m in [sqrt(1/2), sqrt(2)),
// ln m = 2 atanh(s), s = (m - 1) / (m + 1), with the exact part separated (see noise.cpp).
// Within about 1 ulp of a correctly rounded log (tests/cpp/test_noise.cpp measures it).
ANTISWAY_API double portable_log(double x) noexcept;

// Standard normal sample number `index` of stream `seed` (Marsaglia's polar method).
ANTISWAY_API double gaussian(std::uint64_t seed, std::uint64_t index) noexcept;

}  // namespace antisway::noise
