// External disturbance D(t) of eq. 2, one 6-vector per instant: none, harmonic per coordinate,
// Gaussian white noise held per control period, or a sampled table.
#pragma once

#include "antisway/export.h"

#include <cstdint>
#include <vector>

#include "antisway/core/config.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

// Rows of a table disturbance (a 16 MB table took 964 MB and 47 s to load before the cap).
inline constexpr int kMaxTableRows = 100'000;

enum class DisturbanceKind : int { kNone = 0, kHarmonic = 1, kWhiteNoise = 2, kTable = 3 };

struct ANTISWAY_API Disturbance {
  DisturbanceKind kind = DisturbanceKind::kNone;
  // Harmonic: D_i(t) = amplitude_i sin(omega_i t + phase_i).
  Vec6 amplitude = Vec6::Zero();
  Vec6 omega = Vec6::Zero();  // [rad/s]
  Vec6 phase = Vec6::Zero();  // [rad]
  // White noise: N(0, stddev_i^2), one value per control period (the simulator's sample index
  // is the noise interval), from the seeded counter-based generator of noise.hpp (same seed,
  // same numbers on every platform).
  Vec6 stddev = Vec6::Zero();
  std::uint64_t seed = 0;
  // Table: linear interpolation between (times[k], values[6k .. 6k+5]), held beyond the ends.
  std::vector<double> times;
  std::vector<double> values;

  static Disturbance none() { return {}; }
  static Disturbance harmonic(const Vec6& amplitude, const Vec6& omega, const Vec6& phase);
  static Disturbance white_noise(const Vec6& stddev, std::uint64_t seed);
  static Disturbance table(std::vector<double> times, std::vector<double> values);
  // Table 1 of the paper: 8 sin(105 pi t + pi/6), 8 sin(85 pi t + 2 pi/3), 0.4 sin(85 pi t) (x2),
  // 0.4 sin(100 pi t) (x2).
  static Disturbance paper_harmonic();

  ConfigStatus validate() const;

  // D(t) in control period `interval` (the simulator's sample index k, t in [k T, (k+1) T)):
  // white noise is a function of the interval only, so every RK4 stage of one control period
  // sees that period's value; the other kinds are functions of t only.
  Vec6 at(double t, std::int64_t interval) const noexcept;
};

}  // namespace antisway
