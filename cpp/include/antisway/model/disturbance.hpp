// External disturbance D(t) of eq. 2, one 6-vector per instant: none, harmonic per coordinate,
// Gaussian white noise held per control period, or a sampled table.
#pragma once

#include "antisway/export.h"

#include <cstdint>
#include <vector>

#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

// Rows of a table disturbance (a 16 MB table took 964 MB and 47 s to load before the cap).
inline constexpr int kMaxTableRows = 100'000;

enum class DisturbanceKind : int { kNone = 0, kHarmonic = 1, kWhiteNoise = 2, kTable = 3 };

/// External disturbance D(t) of eq. 2, immutable.
///
/// D has 6 entries, like q: forces on x, y [N] and generalised torques on th1 .. th4 [N m]. Build
/// one with the static constructors none(), harmonic(), white_noise(), table() or
/// paper_harmonic() (Table 1); Python has no public constructor.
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

  /// Return the zero disturbance.
  ///
  /// Returns
  /// -------
  /// Disturbance
  ///     D(t) = 0, kind 'none'.
  static Disturbance none() { return {}; }
  /// Return a harmonic disturbance D_i = amplitude_i sin(omega_i t + phase_i).
  ///
  /// Parameters
  /// ----------
  /// amplitude : array_like, shape (6,)
  ///     Amplitudes [N, N, N m, N m, N m, N m], finite.
  /// omega : array_like, shape (6,)
  ///     Angular frequencies [rad/s], finite.
  /// phase : array_like, shape (6,)
  ///     Phases [rad], finite.
  ///
  /// Returns
  /// -------
  /// Disturbance
  ///     Kind 'harmonic'.
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If an argument does not have shape (6,) or has a non-finite entry (the message names it).
  static Disturbance harmonic(const Vec6& amplitude, const Vec6& omega, const Vec6& phase);
  /// Return Gaussian white noise, one value per control period.
  ///
  /// The value of control period k (the simulator's sample index: t in [k T, (k + 1) T)) is
  /// N(0, stddev_i^2) from a seeded counter-based generator: the same seed gives the same numbers
  /// on every platform, whatever T. Evaluate it with at(t, interval) or sample(times, intervals).
  ///
  /// Parameters
  /// ----------
  /// stddev : array_like, shape (6,)
  ///     Standard deviation per coordinate [N, N, N m, N m, N m, N m], each >= 0 and finite.
  /// seed : int
  ///     Seed of the generator, in [0, 2**64).
  ///
  /// Returns
  /// -------
  /// Disturbance
  ///     Kind 'white_noise'.
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If an argument has the wrong type or shape (the message names it).
  /// ConfigError
  ///     If a standard deviation is negative or not finite.
  static Disturbance white_noise(const Vec6& stddev, std::uint64_t seed);
  /// Return a sampled disturbance, linearly interpolated and held beyond the ends.
  ///
  /// Parameters
  /// ----------
  /// times : sequence of float, shape (n,)
  ///     Sample times [s], strictly increasing and finite, n >= 1.
  /// values : array_like, shape (n, 6)
  ///     D at those times [N, N, N m, N m, N m, N m], finite.
  ///
  /// Returns
  /// -------
  /// Disturbance
  ///     Kind 'table'.
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If times is not 1-D, values does not have shape (len(times), 6), times is empty or not
  ///     increasing, or an entry is not finite (the message names the argument).
  static Disturbance table(std::vector<double> times, std::vector<double> values);
  /// Return the harmonic disturbance of Table 1 of the paper.
  ///
  /// Returns
  /// -------
  /// Disturbance
  ///     D = [8 sin(105 pi t + pi/6), 8 sin(85 pi t + 2 pi/3), 0.4 sin(85 pi t), 0.4 sin(85 pi t),
  ///     0.4 sin(100 pi t), 0.4 sin(100 pi t)] [N, N, N m, N m, N m, N m].
  static Disturbance paper_harmonic();

  ConfigStatus validate() const;

  /// Evaluate D at one time.
  ///
  /// Parameters
  /// ----------
  /// t : float
  ///     Time [s].
  /// interval : int, optional
  ///     The control period the time falls in (the simulator's sample index k, t in
  ///     [k T, (k + 1) T)), in [0, 2**62]. Required for white noise, which is a function of it
  ///     only, so every RK4 stage of one control period sees that period's value; the other
  ///     kinds are functions of t only and ignore it (default None).
  ///
  /// Returns
  /// -------
  /// numpy.ndarray, shape (6,)
  ///     D [N, N, N m, N m, N m, N m].
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If t is not a finite real number, or interval is missing (white noise) or not an integer in
  ///     range.
  Vec6 at(double t, std::int64_t interval) const noexcept;
};

// The fixed fields of a disturbance (kind, the four 6-vectors, the 64-bit seed); the table's
// times and values are its variable-length columns beside them.
template <>
ANTISWAY_API const FieldTable<Disturbance>& fields<Disturbance>();

// The keys of a disturbance table per kind, the arguments of its factory ("paper_harmonic":
// Table 1's harmonic, no keys); the first `required` of them must be given.
struct ANTISWAY_API DisturbanceKindKeys {
  const char* kind;
  std::vector<const char*> keys;
  std::size_t required;
};
ANTISWAY_API const std::vector<DisturbanceKindKeys>& disturbance_kind_keys();

// D at the RK4 stage times of a simulation with control period T and `substeps` RK4 steps per
// period: t_k + i h / 2, i = 0 .. 2 substeps, h = T / substeps, t_k = k T. A harmonic
// disturbance needs no libm in the loop: at the start of each period the phase of every distinct
// (omega, phase) is carried from the last period by a rotation through omega T (sin, cos of
// omega T tabulated at construction) and re-anchored to libm's sin, cos of omega t_k + phase (the
// argument Disturbance::at uses) every kReanchorPeriods periods and whenever periods are skipped;
// the stage values of the period follow by the angle-addition formula
// sin(a + b) = sin a cos b + cos a sin b with sin, cos of omega i h / 2 tabulated too. The values
// differ from std::sin at the stage times by a few ulp of the phase (docs/performance.md,
// tests/cpp/test_disturbance_eval.cpp); at an anchor period the first stage is bit-identical to
// Disturbance::at. A time that is not a stage time of its period falls back to Disturbance::at,
// as do the other kinds. The disturbance must outlive the evaluator.
class ANTISWAY_API DisturbanceEvaluator {
 public:
  // Allocates the tables (18 (2 substeps + 1) doubles); T > 0, substeps >= 1.
  DisturbanceEvaluator(const Disturbance& disturbance, double T, int substeps);

  // D(tau) in control period k (tau in [k T, (k + 1) T]); no allocation, no libm in the loop
  // beyond the first call of a period.
  Vec6 at(double tau, std::int64_t k) noexcept;

  // Rotations between anchors: the phasor's error grows by ~1 ulp per period, so 32 periods
  // keep it within a few 1e-15 (measured in the test), and the anchor's libm sin and cos cost
  // 1/32 of what they would per period.
  static constexpr std::int64_t kReanchorPeriods = 32;

 private:
  void begin_period(std::int64_t k) noexcept;

  const Disturbance* d_;
  double T_ = 0.0, half_h_ = 0.0, inv_half_h_ = 0.0;
  int stages_ = 0;                    // 2 substeps + 1 offsets
  bool harmonic_ = false;
  int groups_ = 0;                    // distinct (omega, phase) pairs
  int group_of_[6] = {0, 0, 0, 0, 0, 0};
  double omega_[6] = {}, phase_[6] = {};
  // Per coordinate c (coordinates of one group carry the same numbers, so the loops over c
  // run without gathers and vectorise): offsets [6 i + c], rotation and phasor.
  std::vector<double> sin_off_, cos_off_;
  double sin_T_[6] = {}, cos_T_[6] = {};   // sin, cos of omega_c T
  std::int64_t k_ = -1;               // period of s0_, c0_ and of stage_
  double s0_[6] = {}, c0_[6] = {};     // sin, cos of omega_c t_k + phase_c
  std::vector<Vec6> stage_;           // D at the stage times of period k_
};

}  // namespace antisway
