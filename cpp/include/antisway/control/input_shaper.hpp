// Input shaping, the anti-sway technique of industrial cranes (docs/input_shaping.md): the
// reference is convolved with a short sequence of impulses whose times and amplitudes cancel
// the residual swing of the pendulum modes it was designed for.
//
//   modes   = swing_modes(nominal, axis)          the two swing modes of the linearised double
//                                                  pendulum at rest (trolley motion as input)
//   per mode: ZV (2 impulses), ZVD (3) or EI (3)  designed on that mode's frequency and damping
//   shaper  = convolution of the two mode shapers  (up to 9 impulses per axis)
//   r_s(t)  = sum_i A_i r(t - t_i)                 on position, velocity and acceleration alike
//
// InputShaper applies it to the per-cycle ReferenceSample: a ring buffer of past samples, sized
// at construction from the longest delay, holds what the convolution needs; shape() is
// noexcept, allocates nothing and runs in bounded time.
#pragma once

#include "antisway/export.h"

#include <array>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "antisway/control/reference.hpp"
#include "antisway/control/rope_schedule.hpp"
#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/model/params.hpp"

namespace antisway {

enum class ShaperKind : int {
  kZv = 0,   // zero vibration: 2 impulses, half a damped period long
  kZvd = 1,  // zero vibration and derivative: 3 impulses, one damped period
  kEi = 2,   // extra insensitive: 3 impulses, one period, residual = tolerance at the nominal frequency
  kNone = 3,  // no shaping: one unit impulse (the unshaped baseline the others are measured against)
};
ANTISWAY_API const char* to_string(ShaperKind k) noexcept;

/// Designed on the two swing modes of the nominal double pendulum at construction
/// (docs/input_shaping.md).
struct ANTISWAY_API ShaperConfig {
  ShaperKind kind = ShaperKind::kZvd;
  double ei_tolerance = 0.05;  // V of the EI shaper: the residual vibration it accepts at the nominal frequency
  // The hook rope lengths the shaper is designed over [m]: one impulse sequence per node of
  // rope_grid(min, max), its times and amplitudes interpolated at the measured length every
  // cycle (a variable-delay shaper). [0, 0]: no range, the single sequence at the nominal l1.
  Vec2 rope_range = Vec2::Zero();

  ConfigStatus validate() const;
};
template <>
ANTISWAY_API const FieldTable<ShaperConfig>& fields<ShaperConfig>();

// A damped swing mode: natural frequency omega [rad/s] and damping ratio zeta.
struct ANTISWAY_API SwingMode {
  double omega = 0.0;
  double zeta = 0.0;
};
/// The two swing modes of each axis of the linearised double pendulum at rest.
///
/// The eigenvalues of the swing part of pendulum_axis_model (trolley acceleration as input), x
/// with d_1, d_3 and y with d_2, d_4: what the input shapers are designed on. In C++ one axis per
/// call (0 = x: th1, th3; 1 = y: th2, th4), slow mode first.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The (nominal) crane.
///
/// Returns
/// -------
/// numpy.ndarray, shape (2, 2, 2)
///     [axis x/y][mode slow/fast][natural frequency omega rad/s, damping ratio zeta].
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams.
/// ConfigError
///     If the parameters give no two under-damped swing modes.
ANTISWAY_API std::array<SwingMode, 2> swing_modes(const CraneParams& p, int axis);

constexpr int kMaxImpulses = 9;  // 3 x 3: two convolved three-impulse shapers

// An impulse sequence, times increasing from 0, amplitudes summing to 1.
struct ANTISWAY_API ImpulseSequence {
  int count = 0;
  std::array<double, kMaxImpulses> time{};
  std::array<double, kMaxImpulses> amplitude{};

  double duration() const noexcept { return count > 0 ? time[count - 1] : 0.0; }
};
// The shaper of one mode, its amplitudes summing to 1. Throws ConfigError when the mode is damped
// too heavily for that kind to have positive impulses (EI: zeta above about 0.5; any kind: zeta
// within about 1e-5 of 1).
ANTISWAY_API ImpulseSequence mode_shaper(ShaperKind kind, const SwingMode& mode, double ei_tolerance);
// The convolution of two sequences (count a.count * b.count, at most kMaxImpulses), sorted by time.
ANTISWAY_API ImpulseSequence convolve(const ImpulseSequence& a, const ImpulseSequence& b);
/// Residual vibration of a damped mode after an impulse sequence, relative to one unit impulse.
///
/// exp(-zeta omega t_N) |sum_i A_i exp(zeta omega t_i) exp(j omega_d t_i)|, omega_d =
/// omega sqrt(1 - zeta^2): 0 for a ZV or ZVD shaper at its design frequency.
///
/// Parameters
/// ----------
/// times, amplitudes : array_like, shape (n,)
///     Impulse times [s] (increasing, the last t_N) and amplitudes, 1 <= n <= 9.
/// omega : float
///     Natural frequency of the mode [rad/s].
/// zeta : float
///     Damping ratio of the mode, in [0, 1).
///
/// Returns
/// -------
/// float
///     The residual vibration (1 for a single unit impulse).
///
/// Raises
/// ------
/// ValueError
///     If the arrays have different or unsupported lengths, or omega, zeta are not numbers.
ANTISWAY_API double residual_vibration(const ImpulseSequence& s, const SwingMode& mode) noexcept;

class ANTISWAY_API InputShaper {
 public:
  // Designs the sequences of both axes from `nominal` and sizes the ring buffer for `period`
  // (allocates, may throw ConfigError); shape() does neither.
  InputShaper(const ShaperConfig& config, const CraneParams& nominal, double period);

  // The shaped reference at `time`, the raw sample `raw` being the reference of this cycle.
  // Samples are placed on the grid t_first + n T; a cycle the host skipped repeats the last
  // sample, a time that does not advance is not stored (the last output is recomputed). Before
  // the first sample the reference is taken to have rested at it.
  ReferenceSample shape(const ReferenceSample& raw, double time) noexcept;
  // The same on a rope of measured length rope_length [m] changing at rope_rate [m/s]: with a
  // rope range, the impulses of that length (the last measured one while it is NaN); without a
  // range, or before any length is measured, shape(raw, time) bit for bit. The shaped velocity
  // and acceleration are the derivatives of the shaped position with the impulses moving at
  // rope_rate (docs/input_shaping.md, "A changing rope length").
  ReferenceSample shape(const ReferenceSample& raw, double time, double rope_length, double rope_rate) noexcept;
  void reset() noexcept;

  const ShaperConfig& config() const noexcept { return config_; }
  const ImpulseSequence& impulses(int axis) const noexcept { return seq_[axis]; }
  const std::array<SwingMode, 2>& modes(int axis) const noexcept { return modes_[axis]; }
  // The longest delay of the two axes [s] (the shaped move ends this much later), at nominal l1.
  double delay() const noexcept;
  // With a rope range: the sequence of an axis at rope length l1, interpolated between the two
  // grid nodes around it, in the order of the product of the two mode shapers (not sorted by
  // time); impulses(axis) without one.
  ImpulseSequence impulses_at(int axis, double l1) const noexcept;
  const std::vector<double>& rope_nodes() const noexcept { return rope_nodes_; }
  std::size_t capacity() const noexcept { return ring_.size(); }

 private:
  // Sample n, clamped to those the ring holds: [max(0, last - capacity + 1), last]. shape() reads
  // at most capacity - 2 samples back (capacity is ceil(delay / T) + 2), so the oldest is spare.
  const ReferenceSample& at(long long n) const noexcept;
  void store(const ReferenceSample& r) noexcept;
  void advance(const ReferenceSample& raw, double time) noexcept;
  // Position, velocity and acceleration of an axis' reference whole + frac periods back.
  Eigen::Vector3d delayed(int axis, long long whole, double frac) const noexcept;
  ReferenceSample fixed_sum() const noexcept;
  ReferenceSample scheduled_sum(double l1, double rate) const noexcept;

  ShaperConfig config_;
  double period_;
  std::array<std::array<SwingMode, 2>, 2> modes_;
  std::array<ImpulseSequence, 2> seq_;
  // Per axis and impulse: the delay in periods as whole + fraction (linear interpolation).
  std::array<std::array<long long, kMaxImpulses>, 2> whole_{};
  std::array<std::array<double, kMaxImpulses>, 2> frac_{};
  std::vector<double> rope_nodes_;
  std::array<std::vector<ImpulseSequence>, 2> rope_seq_;  // per axis and node, unsorted
  RopeLength rope_;
  std::vector<ReferenceSample> ring_;
  long long last_ = -1;  // index of the newest stored sample, -1 before the first
  double t_first_ = 0.0;
};

}  // namespace antisway
