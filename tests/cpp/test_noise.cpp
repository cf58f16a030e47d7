// The portable noise generator (noise.hpp): the SplitMix64 mixer, the logarithm written from
// IEEE basic operations, the Gaussian sampler's statistics and golden values, and the white-noise
// disturbance built on it.
#include <gtest/gtest.h>

#include <utility>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "antisway/model/disturbance.hpp"
#include "antisway/model/noise.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {

double from_bits(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

TEST(Noise, Mix64IsSplitMix64) {
  // The published SplitMix64 sequence from state 0: its first two outputs are the mixer applied
  // to 0 and to the golden-ratio increment (the generator adds the increment before mixing).
  EXPECT_EQ(noise::mix64(0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(noise::mix64(0x9E3779B97F4A7C15ULL), 0x6E789E6AA1B965F4ULL);
  static_assert(noise::mix64(0) == 0xE220A8397B1DCDAFULL, "mix64 must stay constexpr");
}

TEST(Noise, SymmetricUniformRange) {
  EXPECT_EQ(noise::symmetric_uniform(0), -1.0);
  EXPECT_EQ(noise::symmetric_uniform(~0ULL), 1.0 - 0x1p-52);
  EXPECT_EQ(noise::symmetric_uniform(1ULL << 63), 0.0);
}

// Accuracy target: within 4e-16 relative of glibc's std::log (which is itself within ~0.5 ulp),
// i.e. "1 ulp-ish" for results in the upper half of their binade and 2 ulp in the lower half.
// (noise.cpp sums the atanh series smallest term first and splits ln 2 in two parts; an earlier
// version that summed largest term first reached 4.5 ulp and failed this test.)
TEST(Noise, PortableLogMatchesStdLog) {
  std::mt19937_64 rng(20240601);
  double worst = 0.0, worst_x = 0.0;
  int above = 0, total = 0;
  auto check = [&](double x) {
    const double p = noise::portable_log(x), s = std::log(x);
    ++total;
    if (s == 0.0) {
      EXPECT_EQ(p, 0.0) << std::hexfloat << x;
      return;
    }
    const double rel = std::abs(p - s) / std::abs(s);
    if (rel > worst) {
      worst = rel;
      worst_x = x;
    }
    if (rel > 4e-16) ++above;
  };
  for (int i = 0; i < 150000; ++i) {
    // Every positive finite double, uniformly over the bit patterns: all exponents, subnormals too.
    check(from_bits(rng() % 0x7FEFFFFFFFFFFFFFULL + 1));
    // Subnormals and the bottom of the normal range explicitly.
    check(std::ldexp(1.0 + static_cast<double>(rng() >> 11) * 0x1p-53, -1074 + static_cast<int>(rng() % 60)));
    // Around 1, where ln x -> 0 (relative accuracy is hardest there).
    check(0.5 + static_cast<double>(rng() >> 11) * 0x1p-53 * 1.5);
    // The range the Gaussian sampler uses: s in (0, 1).
    check(static_cast<double>((rng() >> 11) + 1) * 0x1p-53);
  }
  for (double x : {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::max(), 1.0, 2.0, 0.5, std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0),
                   1.4142135623730951, 0.7071067811865476, 1e-300, 1e300})
    check(x);
  EXPECT_LE(worst, 4e-16) << "worst relative error " << worst << " at x = " << std::hexfloat << worst_x << ", "
                          << std::defaultfloat << above << " of " << total << " samples above 4e-16";
}

// portable_log exists so that the noise streams are the same bits on every platform and in every
// version: its operations are pinned, not only its accuracy. At these inputs (found by a search of
// 4e8 arguments near the ends of the reduced range [sqrt(1/2), sqrt(2)), where the truncated
// series' first omitted term, 2/29 w^14, is largest) the 13-term series rounds to the neighbour of
// the correctly rounded log (0.48-0.62 ulp off) and one more term would round correctly: a change
// of the series' length changes these results, hence some Gaussian draws, hence Scenario 2.
TEST(Noise, PortableLogKeepsItsBitsWhereTheSeriesLengthShows) {
  EXPECT_EQ(noise::portable_log(0x1.6b4122e7410d0p-1), -0x1.5f755a50d8c76p-2);  // correctly rounded: ...c77
  EXPECT_EQ(noise::portable_log(0x1.6b3079f4af1acp-1), -0x1.5fa4521ccf515p-2);  // ...516
  EXPECT_EQ(noise::portable_log(0x1.68ede0ec11b97p+0), 0x1.5fbf9eb44b40bp-2);   // correctly rounded
}

// The reduction to m 2^e at its edges (the scaling thresholds 2^-1000 and 2^1000, the ends of
// [sqrt(1/2), sqrt(2)) and their neighbours): every result is pinned to its bits (these are also
// the correctly rounded logs), so that an edge moved by one double shows.
TEST(Noise, PortableLogKeepsItsBitsAtTheEdgesOfItsReduction) {
  const std::pair<double, double> golden[] = {
      {0x1p-1000, -0x1.5a92d6d005c94p+9},
      {0x1.fffffffffffffp-1001, -0x1.5a92d6d005c94p+9},
      {0x1.0000000000001p-1000, -0x1.5a92d6d005c94p+9},
      {0x1p+1000, 0x1.5a92d6d005c94p+9},
      {0x1.fffffffffffffp+999, 0x1.5a92d6d005c94p+9},
      {0x1.6a09e667f3bcdp+0, 0x1.62e42fefa39fp-2},
      {0x1.6a09e667f3bccp+0, 0x1.62e42fefa39eep-2},
      {0x1.6a09e667f3bcdp-1, -0x1.62e42fefa39eep-2},
      {0x1.6a09e667f3bccp-1, -0x1.62e42fefa39f1p-2},
      {0x1.6a09e667f3bcep-1, -0x1.62e42fefa39ebp-2},
      {0x1.6a09e667f3bcdp-1000, -0x1.5a667a4a07d4cp+9},
      {0x1.6a09e667f3bcdp+999, 0x1.5a667a4a07d4cp+9},
      {0x1.6a09e667f3bccp-1001, -0x1.5abf335603bdbp+9},
      // Reduced to 0x1.6a09e667f3bcdp-1 x 2^32, the low end of the range; taken as the high end
      // (0x1.6a09e667f3bcdp+0 x 2^31) it rounds one ulp up (a search of both ends x 2^-1100..1100).
      {0x1.6a09e667f3bcdp+31, 0x1.5d589f2fe5107p+4},
  };
  for (const auto& [x, ln] : golden) EXPECT_EQ(noise::portable_log(x), ln) << std::hexfloat << x;
}

TEST(Noise, PortableLogIsNeverGrosslyWrong) {
  // A looser bound over other inputs: 8 ulp-ish.
  std::mt19937_64 rng(77);
  for (int i = 0; i < 200000; ++i) {
    const double x = from_bits(rng() % 0x7FEFFFFFFFFFFFFFULL + 1);
    const double s = std::log(x);
    if (s == 0.0) continue;
    ASSERT_LE(std::abs(noise::portable_log(x) - s), 1e-15 * std::abs(s)) << std::hexfloat << x;
  }
  // Exact special points and values.
  EXPECT_EQ(noise::portable_log(1.0), 0.0);
  EXPECT_EQ(noise::portable_log(2.0), 0x1.62e42fefa39efp-1);
  EXPECT_EQ(noise::portable_log(0.5), -0x1.62e42fefa39efp-1);
  EXPECT_EQ(noise::portable_log(std::numeric_limits<double>::denorm_min()), -0x1.74385446d71c3p+9);
  EXPECT_EQ(noise::portable_log(0.0), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(noise::portable_log(-1.0)));
  EXPECT_TRUE(std::isnan(noise::portable_log(std::numeric_limits<double>::quiet_NaN())));
}

TEST(Noise, GaussianMomentsOverOneMillionSamples) {
  // n = 1e6 standard normal samples. Standard errors: mean 1/sqrt(n) = 1.0e-3; variance
  // sqrt(2/n) = 1.41e-3; third moment sqrt(15/n) = 3.9e-3; fourth moment sqrt(96/n) = 9.8e-3;
  // fraction within 1 sigma sqrt(p(1-p)/n) = 4.7e-4. Every bound below is 5 standard errors.
  const int n = 1000000;
  const std::uint64_t seed = 0x5EED;
  double s1 = 0.0, s2 = 0.0, s3 = 0.0, s4 = 0.0;
  int within = 0;
  for (int i = 0; i < n; ++i) {
    const double g = noise::gaussian(seed, static_cast<std::uint64_t>(i));
    ASSERT_TRUE(std::isfinite(g));
    s1 += g;
    s2 += g * g;
    s3 += g * g * g;
    s4 += g * g * g * g;
    within += std::abs(g) < 1.0;
  }
  const double mean = s1 / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 5 * 1.0e-3);
  EXPECT_NEAR(var, 1.0, 5 * 1.41e-3);
  EXPECT_NEAR(s3 / n, 0.0, 5 * 3.9e-3);
  EXPECT_NEAR(s4 / n, 3.0, 5 * 9.8e-3);
  EXPECT_NEAR(static_cast<double>(within) / n, 0.6826894921370859, 5 * 4.7e-4);
}

TEST(Noise, GaussianGoldenValues) {
  // Computed once with this generator (x86-64, GCC 12, -ffp-contract=off on noise.cpp) and
  // pasted bit-exactly: any change of the mixer, the index layout, the polar method or the
  // logarithm changes them. The generator promises the same bits on every platform.
  struct Golden {
    std::uint64_t seed, index;
    double value;
  };
  const Golden golden[] = {
      {0x0ULL, 0x0ULL, -0x1.3e60ec5a807f2p-1},                  // -0.62183321575889594
      {0x0ULL, 0x1ULL, 0x1.bd752d0afb24p+0},                   // 1.7400692130860449
      {0x0ULL, 0x2ULL, 0x1.dde5437d2824cp-4},                   // 0.11667372095917833
      {0x0ULL, 0x3e8ULL, 0x1.53555f01da605p+0},                 // 1.3255214099430088
      {0x0ULL, 0x75bcd15ULL, -0x1.04705319bb0ap+1},             // -2.034677875102787
      {0x1ULL, 0x0ULL, -0x1.e52ee2565e4acp-1},                  // -0.94762332252789383
      {0x1ULL, 0x1ULL, -0x1.f1d910dbb5684p+0},                  // -1.9447184120557788
      {0x2aULL, 0x2ULL, 0x1.3f1e3f2fabp-3},                     // 0.15581940998288246
      {0x2aULL, 0x3e8ULL, -0x1.95f289fed73a7p+0},               // -1.5857321021241917
      {0xdeadbeefULL, 0x3e8ULL, 0x1.35312beb6e5afp+1},          // 2.4155630969587132
      {0xffffffffffffffffULL, 0x3e8ULL, 0x1.9ba37da020f64p-5},  // 0.050248856890020815
      {0xffffffffffffffffULL, 0xffffffffffffffffULL, 0x1.27cbe60f743f1p-1},  // 0.57772749842308546
  };
  for (const Golden& g : golden)
    EXPECT_EQ(noise::gaussian(g.seed, g.index), g.value)
        << "seed " << g.seed << " index " << g.index << ": got " << std::hexfloat << noise::gaussian(g.seed, g.index);
}

TEST(Noise, GaussianIsAPureFunctionOfSeedAndIndex) {
  // Same (seed, index) -> same bits, in any order of evaluation; neighbouring seeds and indices
  // give unrelated values.
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const double a = noise::gaussian(9, i);
    noise::gaussian(9, i + 12345);  // no hidden state
    EXPECT_EQ(a, noise::gaussian(9, i));
  }
  int equal = 0;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    equal += noise::gaussian(9, i) == noise::gaussian(10, i);
    equal += noise::gaussian(9, i) == noise::gaussian(9, i + 1);
  }
  EXPECT_EQ(equal, 0);
  // Successive indices are uncorrelated: lag-1 correlation within 5 sigma (1/sqrt(n)).
  const int n = 100000;
  double sxy = 0.0, sxx = 0.0;
  double prev = noise::gaussian(4, 0);
  for (int i = 1; i <= n; ++i) {
    const double g = noise::gaussian(4, static_cast<std::uint64_t>(i));
    sxy += prev * g;
    sxx += g * g;
    prev = g;
  }
  EXPECT_NEAR(sxy / sxx, 0.0, 5.0 / std::sqrt(static_cast<double>(n)));
}

TEST(Noise, WhiteNoiseDisturbanceUsesSixIndicesPerInterval) {
  Vec6 sd;
  sd << 1.0, 2.0, 0.1, 0.2, 0.3, 0.0;
  const Disturbance d = Disturbance::white_noise(sd, 1234);
  ASSERT_TRUE(d.validate().ok()) << d.validate().message;
  for (std::int64_t k : {0, 1, 2, 499, 500, 100000}) {
    const Vec6 v = d.at(0.002 * static_cast<double>(k) + 0.0007, k);
    for (int i = 0; i < 6; ++i)
      EXPECT_EQ(v[i], sd[i] * noise::gaussian(1234, static_cast<std::uint64_t>(6 * k + i))) << k << " " << i;
    // A function of the interval only: any time within it gives the same value.
    EXPECT_EQ(d.at(0.002 * static_cast<double>(k), k), d.at(0.002 * static_cast<double>(k) + 0.0019, k)) << k;
  }
  // Held over each interval, changing between intervals.
  EXPECT_EQ(d.at(0.0101, 5), d.at(0.0119, 5));
  EXPECT_NE(d.at(0.0101, 5), d.at(0.0121, 6));
}

}  // namespace
}  // namespace antisway
