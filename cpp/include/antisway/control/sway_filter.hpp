// The sway filter of a speed-controlled crane: the operator's speed command (a joystick) goes
// in, a sway-free speed reference for the drives comes out, as in an industrial anti-sway
// product sitting in the speed-reference path.
//
//   operator speed ──► jog ramp (acceleration, jerk limits) ──► input shaper of both swing modes
//                      (re-timed each cycle from the current rope length) ──► + k d ──► drive
//
// Open loop, the shaper alone cancels the swing its ramp would excite. Closed loop, where the
// swing angles are measured, the horizontal offset d of the payload from the trolley is fed
// back as a speed, v = v_shaped + k d: the swing then obeys d'' + k d' + w^2 d = -v_shaped'
// (trolley speed imposed by the drive), so k = 2 zeta_c w adds the damping ratio zeta_c to the
// slow mode, and the shaper is designed for that damped mode, so that it alone still leaves no
// swing and the feedback only acts on what the model misses (a gust, a wrong mass, a length
// error).
//
// An operator stop (SwayFilterInput::stop) is not shaped: shaping the braking would trail it by
// the shaper's delay (2.4-3x the braking distance). The output brakes at the limits from its
// shaped speed and then moves back so as to cancel the slow swing the braking leaves
// (StopBackMotion, the plan at the current rope length); closed loop still feeds the swing back,
// its deviation from the swing that planned motion imposes (SlowSwingReference).
//
// The swing frequencies come from the current rope length l1 and the crane's hook and payload
// masses and rigging length (the double pendulum below a trolley whose speed the drive
// imposes, pendulum_modes()). The shaper reads a ring buffer of past ramped speeds at the
// delays of the current frequencies: a changing length re-times the impulses without
// restarting the buffer. Construction validates and allocates; update() is noexcept,
// allocation-free and bounded, and reports through a status.
//
//   SwayFilter filter(config, crane);                    // throws ConfigError
//   SwayFilterInput in; in.speed = joystick; in.rope_length = l1; in.angles = measured;
//   filter.update(in, t, out);                           // once per period, out.speed to the drive
#pragma once

#include "antisway/export.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "antisway/control/input_shaper.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/control/stop_back.hpp"
#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/core/types.hpp"
#include "antisway/model/params.hpp"

namespace antisway {

enum class SwayFilterMode : std::uint8_t {
  kOpenLoop = 0,    // shaping alone (no sway sensor)
  kClosedLoop = 1,  // shaping and the measured swing fed back
};

/// min_rope_length < max_rope_length, and the range holds the crane's l1.
struct ANTISWAY_API SwayFilterConfig {
  double period = 0.002;  // [s]
  SwayFilterMode mode = SwayFilterMode::kOpenLoop;
  ShaperKind shaper = ShaperKind::kZvd;
  double ei_tolerance = 0.05;
  // The range of the hook rope length l1 the filter serves (the ring buffer is sized for the
  // slowest swing, at max_rope_length) [m].
  double min_rope_length = 0.5;
  double max_rope_length = 30.0;
  // Damping ratio the closed loop adds to the slow swing mode. The shaper of the damped mode
  // puts more of the speed change into its first impulse as the damping grows (ZVD: 0.25 at
  // zeta 0, 0.34 at 0.1, 0.53 at 0.3), and so more swing while the speed changes: 0.1 keeps the
  // swing of a shaped stop near the open loop's (benchmarks/sway_filter_jog.cpp, docs/operator.md).
  double feedback_damping = 0.1;
  // Limits of the ramped operator speed per axis.
  Vec2 max_velocity = Vec2::Constant(1.0);      // [m/s]
  Vec2 max_acceleration = Vec2::Constant(0.3);  // [m/s^2]
  Vec2 max_jerk = Vec2::Constant(0.5);          // [m/s^3]

  ConfigStatus validate() const;
};
template <>
ANTISWAY_API const FieldTable<SwayFilterConfig>& fields<SwayFilterConfig>();

/// The two swing frequencies of the double pendulum under an imposed trolley motion, slow first.
///
/// The undamped double pendulum, hook m1 on l1 and payload m2 on l2 below it:
/// w^2 = g ((m1 + m2)(l1 + l2) -+ sqrt((m1 + m2)^2 (l1 + l2)^2 - 4 m1 (m1 + m2) l1 l2)) / (2 m1 l1 l2),
/// the slow one from the product of both (g^2 (m1 + m2) / (m1 l1 l2)) to avoid cancellation.
///
/// Parameters
/// ----------
/// l1, l2 : float
///     Hook rope and rigging lengths [m].
/// m1, m2 : float
///     Hook and payload masses [kg].
/// g : float
///     Gravity [m/s^2].
///
/// Returns
/// -------
/// tuple of float
///     (slow, fast) [rad/s]; NaN for an input that is not > 0 and finite.
ANTISWAY_API std::array<double, 2> pendulum_modes(double l1, double l2, double m1, double m2, double g) noexcept;

// What the filter is given each cycle.
struct ANTISWAY_API SwayFilterInput {
  Vec2 speed = Vec2::Zero();  // the operator's speed command [m/s]
  // The current hook rope length l1 [m]; NaN: the crane's l1 (a crane without a hoist encoder).
  double rope_length = std::numeric_limits<double>::quiet_NaN();
  // The measured swing angles th1 .. th4 [rad] (the order of q[2..5]); NaN where there is no
  // sway sensor (closed loop then runs open loop this cycle and says so).
  Vec4 angles = Vec4::Constant(std::numeric_limits<double>::quiet_NaN());
  // An operator stop (held true until the next command): the output speed brakes at the limits
  // from where it is, unshaped, then moves back so as to cancel the slow swing the braking
  // leaves (StopBackMotion, at this cycle's rope length); the speed input is not read meanwhile.
  // Back to false, the filter continues from the stop's speed.
  bool stop = false;
};

// Ordered by severity; update() reports the most severe condition of the cycle.
enum class SwayFilterStatus : std::uint8_t {
  kOk = 0,
  kSpeedLimited = 1,       // the operator speed or the output beyond max_velocity: held at it
  /// Closed loop without a reading of the four angles: one that is NaN or infinite, or of
  /// magnitude pi/2 or beyond (where the chart is singular), counts as no reading; this call
  /// is open loop (no correction).
  kNoAngles = 2,
  kRopeOutOfRange = 3,     // rope length outside [min, max]_rope_length or not finite (NaN is not
                           // this): the filter is timed for the nearest end of the range
  kNonFiniteSpeed = 4,     // NaN or Inf operator speed: the last valid command is kept
};
ANTISWAY_API const char* to_string(SwayFilterStatus s) noexcept;

struct ANTISWAY_API SwayFilterOutput {
  Vec2 speed = Vec2::Zero();       // the speed reference for the drives [m/s]
  Vec2 ramped = Vec2::Zero();      // the operator speed after the jog ramp (in a stop: the stop's) [m/s]
  Vec2 shaped = Vec2::Zero();      // the ramped speed after the shaper (in a stop: the stop's) [m/s]
  Vec2 correction = Vec2::Zero();  // the swing feedback k d [m/s] (zero open loop)
  double rope_length = 0.0;        // the length the filter was timed for [m]
  std::array<double, 2> omega{};   // the swing frequencies at that length [rad/s]
  SwayFilterStatus status = SwayFilterStatus::kOk;
};

// The displacements [m] per axis, from the trolley's position now, that the filter's output
// would sweep on the way to rest: [low, high] (low <= 0 <= high).
struct ANTISWAY_API SwayFilterSpan {
  Vec2 low = Vec2::Zero(), high = Vec2::Zero();
};

/// The sway filter: the operator's speed in, a sway-free speed reference out.
///
/// The speed is ramped within max_acceleration and max_jerk, shaped for both swing modes at the
/// current rope length (the impulses re-timed each call from the same buffer), and in closed loop
/// the payload's measured offset from the trolley is fed back as a speed (docs/operator.md).
///
/// Parameters
/// ----------
/// config : SwayFilterConfig
///     Period, mode, shaper, rope range, feedback damping and the speed limits.
/// crane : CraneParams
///     The crane: its hook and payload masses, rigging length l2, g and damping set the swing modes;
///     its l1 is the rope length when update() is given none.
///
/// Raises
/// ------
/// ConfigError
///     If the configuration or the crane is invalid, or the rope range does not hold the crane's l1.
class ANTISWAY_API SwayFilter {
 public:
  // Validates the configuration and the crane, designs the shaper amplitudes from the crane's
  // damping and sizes the ring buffer for max_rope_length (throws ConfigError).
  SwayFilter(const SwayFilterConfig& config, const CraneParams& crane);

  /// One period of the filter at time t (called once per period, t increasing).
  ///
  /// In C++ it writes `out` and returns its status.
  ///
  /// Parameters
  /// ----------
  /// speed : array_like, shape (2,)
  ///     The operator's speed command per trolley axis [m/s].
  /// t : float
  ///     Time [s].
  /// rope_length : float, optional
  ///     The current hook rope length l1 [m]; None: the crane's l1.
  /// angles : array_like, shape (4,), optional
  ///     The measured swing angles th1 .. th4 [rad]; None: no sway sensor (closed loop then runs open
  ///     loop for this call and says so in the status).
  /// stop : bool, optional
  ///     The operator stop, held while true: the output brakes at the limits unshaped from this
  ///     period's motion, then moves back so that the braking's slow swing cancels; when it falls, the
  ///     filter carries on from the stop's speed.
  ///
  /// Returns
  /// -------
  /// SwayFilterOutput
  ///     speed (the reference for the drives), ramped, shaped and correction (numpy arrays [m/s]),
  ///     rope_length (the length it was timed for [m]), omega (the two swing frequencies [rad/s]) and
  ///     status (SwayFilterStatus); out["speed"] reads a field by name, as from a dict.
  SwayFilterStatus update(const SwayFilterInput& in, double t, SwayFilterOutput& out) noexcept;
  /// At rest: the buffer filled with zero speed, the ramp at rest from time t.
  ///
  /// Parameters
  /// ----------
  /// t : float, optional
  ///     Time [s] (default 0).
  void reset(double t = 0.0) noexcept;

  // Where the shaped output would take the trolley if the operator's speed were `speed` for the
  // period update(t) runs and zero from the next one, at this rope length (NaN: the crane's l1):
  // the ramp's stop from one period ahead (predict_stop) plus the ramped speeds still waiting in
  // the shaper, their positive and negative parts apart, so the span holds every partial path.
  // The swing feedback is not in it (a bounded offset). The filter is unchanged; noexcept, no
  // allocation, one pass over a fixed number of impulses.
  SwayFilterSpan stop_span(const Vec2& speed, double rope_length, double t) const noexcept;

  const SwayFilterConfig& config() const noexcept { return config_; }
  /// The shaper's duration at rope length l1, the longer axis' [s].
  ///
  /// Parameters
  /// ----------
  /// l1 : float
  ///     Hook rope length [m].
  ///
  /// Returns
  /// -------
  /// float
  ///     How long after its ramp the reference still moves [s].
  double delay(double l1) const noexcept;
  std::size_t capacity() const noexcept { return ring_.size(); }

 private:
  // Per axis the shaper of each mode: amplitudes (summing to 1) and impulse times in half damped
  // periods (0, 1, 2); the damping ratio of each mode sets the damped frequency.
  struct ModeShaper {
    std::array<double, 3> amplitude{};
    int count = 0;
    double zeta = 0.0;
  };
  double slow_zeta(int axis) const noexcept;
  Vec2 ramp(const Vec2& speed, double t, SwayFilterStatus& status) noexcept;
  Vec2 shape(const std::array<double, 2>& omega) const noexcept;
  Vec2 read(double delay_periods) const noexcept;
  double timed_length(double rope_length) const noexcept;
  Vec2 clipped(const Vec2& speed) const noexcept;
  Vec4 waiting(double delay_periods) const noexcept;
  SwayFilterSpan ramp_stop_span(const Vec2& speed, double t) const noexcept;
  Vec2 feedback(const SwayFilterInput& in, double l1, double omega_slow, SwayFilterStatus& status) const noexcept;
  void begin_stop(const SwayFilterInput& in, double t, double l1, SwayFilterOutput& out, SwayFilterStatus& status) noexcept;
  Vec2 shaped_speed(const SwayFilterInput& in, double t, const std::array<double, 2>& omega, SwayFilterOutput& out,
                    SwayFilterStatus& status) noexcept;
  Vec2 stop_speed(const SwayFilterInput& in, double t, double l1, SwayFilterOutput& out, SwayFilterStatus& status) noexcept;
  void leave_stop(double t) noexcept;
  void fill(const Vec2& speed) noexcept;

  SwayFilterConfig config_;
  CraneParams crane_;
  std::array<std::array<ModeShaper, 2>, 2> modes_{};  // [axis][slow, fast]
  OnlineReference jog_;
  Vec2 target_ = Vec2::Zero();
  std::vector<Vec2> ring_;
  // Per ring entry: the running sums of T times the positive (x, y) and negative (x, y) parts of
  // the ramped speeds up to it [m], so the travel still waiting in the shaper is two lookups.
  std::vector<Vec4> travel_;
  long long last_ = -1;
  StopBackMotion stop_;
  // The slow swing the stop's own motion imposes (zero out of a stop): closed loop feeds back
  // only the measured swing's deviation from it, so the feedback does not undo the move back.
  SlowSwingReference planned_;
  Vec4 planned_swing_ = Vec4::Zero();
  bool stopping_ = false;
  Vec2 last_shaped_ = Vec2::Zero();  // the output's shaped speed of the last update [m/s]
};

}  // namespace antisway
