// The online reference generator: what a crane's motion planner does between the operator and
// the controller. Per trolley axis it holds a position, plans the paper's quintic move
// (eq. 23-24) to a goal, or follows a jog velocity (an operator's joystick) with acceleration
// and jerk limits. A new command may come at any time, in the middle of a move or a jog: the
// new plan starts from the current position, velocity and acceleration, so all three stay
// continuous across the switch. Every call is noexcept and allocation-free; a refused command
// leaves the plan as it was and says why.
//
//   OnlineReference ref(limits);                     // throws ConfigError on bad limits
//   ref.reset(start, 0.0);
//   ref.set_goal(goal, t, duration);                 // or set_goal(goal, t): duration from limits
//   ReferenceSample r = ref.sample(t);               // once per control period, t increasing
#pragma once

#include "antisway/export.h"

#include <cstdint>
#include <limits>

#include "antisway/control/reference.hpp"
#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

// Limits of the generated motion per axis.
/// inf means unlimited. A move whose duration is derived (not given) needs a finite velocity or
/// acceleration limit; a jog needs finite acceleration and jerk limits.
struct ANTISWAY_API ReferenceLimits {
  Vec2 max_velocity = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 max_acceleration = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 max_jerk = Vec2::Constant(std::numeric_limits<double>::infinity());
  // The hoist's rope-length motion (HoistLimits of control/hoist_reference.hpp) [m/s, m/s^2].
  double max_hoist_velocity = std::numeric_limits<double>::infinity();
  double max_hoist_acceleration = std::numeric_limits<double>::infinity();

  ConfigStatus validate() const;
};
template <>
ANTISWAY_API const FieldTable<ReferenceLimits>& fields<ReferenceLimits>();

enum class ReferenceMode : std::uint8_t { kHold = 0, kMove = 1, kJog = 2 };

// Outcome of a command. Ordered so that kOk and kLimited mean the command took effect.
enum class ReferenceResult : std::uint8_t {
  kOk = 0,
  kLimited = 1,        // took effect, but a limit could not be met (a jog speed beyond max_velocity
                       // is commanded at max_velocity; a derived move from a state that already
                       // breaks a limit gets the shortest duration whose plan exceeds the
                       // limits least)
  kNonFinite = 2,      // NaN or Inf in the goal, velocity or time: refused
  kBadDuration = 3,    // a given duration is not > 0 and finite: refused
  kNoLimits = 4,       // a duration to derive, or a jog, without the finite limits it needs: refused
  kOutOfRange = 5,     // a goal or position beyond kMaxAbsPosition, or a jog speed beyond kMaxAbsRate: refused
};
ANTISWAY_API const char* to_string(ReferenceResult r) noexcept;

// A command as it travels from another thread (trivially copyable, for SpscMailbox).
struct ANTISWAY_API ReferenceCommand {
  enum class Kind : std::uint8_t { kGoal = 0, kVelocity = 1 } kind = Kind::kGoal;
  double value[2] = {0.0, 0.0};  // goal [m] or jog velocity [m/s]
  // Duration of a goal's move per axis [s]; NaN = derive from the limits.
  double duration[2] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
};

/// The online reference generator of the two trolley axes.
///
/// Per axis it holds a position, plans the paper's quintic move (eq. 23-24) to a goal, or follows
/// a jog velocity with acceleration and jerk limits. A new command may come at any time, in the
/// middle of a move or a jog: the new plan starts from the current position, velocity and
/// acceleration, so all three stay continuous. A refused command leaves the plan as it was and
/// says why (ReferenceResult); only a wrong argument type or shape raises.
///
/// Parameters
/// ----------
/// limits : ReferenceLimits, optional
///     Limits of the generated motion (default ReferenceLimits(): unlimited, so every move needs
///     a duration).
///
/// Raises
/// ------
/// ValueError
///     If limits is not a ReferenceLimits.
class ANTISWAY_API OnlineReference {
 public:
  explicit OnlineReference(const ReferenceLimits& limits = ReferenceLimits{});

  /// Hold `position` from time t on (both axes at rest).
  ///
  /// A non-finite position or time, or a position beyond kMaxAbsPosition, is refused
  /// (NON_FINITE, OUT_OF_RANGE: the state is unchanged); Python raises ValueError instead.
  ///
  /// Parameters
  /// ----------
  /// position : array_like, shape (2,)
  ///     [x, y] [m], finite, each in [-1000, 1000] (a scenario's range).
  /// t : float
  ///     Time [s], finite.
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If position does not have shape (2,), is not finite or out of range, or t is not finite.
  ReferenceResult reset(const Vec2& position, double t) noexcept;

  /// Plan a quintic move to `goal` from the reference's state at time t.
  ///
  /// Parameters
  /// ----------
  /// goal : array_like, shape (2,)
  ///     [x, y] [m], each in [-1000, 1000] (a scenario's range; beyond, OUT_OF_RANGE).
  /// t : float
  ///     Time the move starts [s] (at or after the latest sample time).
  /// duration : float or array_like of shape (2,), optional
  ///     Duration of each axis' move [s]; a float serves both axes. None (the default) or a NaN
  ///     entry derives the shortest duration within max_velocity and max_acceleration.
  ///
  /// Returns
  /// -------
  /// ReferenceResult
  ///     OK or LIMITED when the command took effect; NON_FINITE, BAD_DURATION, NO_LIMITS or
  ///     OUT_OF_RANGE when it was refused (the plan is then unchanged).
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If goal or duration has the wrong shape, or t is not a real number.
  ReferenceResult set_goal(const Vec2& goal, double t, const Vec2& duration) noexcept;
  ReferenceResult set_goal(const Vec2& goal, double t) noexcept;
  /// Jog: reach `velocity` with the acceleration and jerk limits, then hold it.
  ///
  /// Parameters
  /// ----------
  /// velocity : array_like, shape (2,)
  ///     [xd, yd] [m/s]; beyond max_velocity it is commanded at max_velocity (LIMITED); beyond
  ///     100 m/s it is refused (OUT_OF_RANGE).
  /// t : float
  ///     Time the jog starts [s].
  ///
  /// Returns
  /// -------
  /// ReferenceResult
  ///     OK or LIMITED when the command took effect; NON_FINITE, BAD_DURATION, NO_LIMITS or
  ///     OUT_OF_RANGE when it was refused (the plan is then unchanged).
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If velocity does not have shape (2,), or t is not a real number.
  ReferenceResult set_velocity(const Vec2& velocity, double t) noexcept;
  ReferenceResult apply(const ReferenceCommand& command, double t) noexcept;
  // Continues from the motion `state` at t instead of the plan (position, velocity and
  // acceleration per axis; operator_speed is not read): the acceleration brought to zero at the
  // jerk limit, then the speed held, so that a command at t plans from exactly that state. For a
  // host whose law tracked another reference than this one (a shaped jog, JogShaper) and now
  // hands it back. Refused as set_velocity refuses (kNonFinite, kOutOfRange, kNoLimits).
  ReferenceResult rebase(const ReferenceSample& state, double t) noexcept;

  /// Return the reference at time t.
  ///
  /// Call it with non-decreasing t (once per control period); an earlier t returns the state at
  /// the latest time seen.
  ///
  /// Parameters
  /// ----------
  /// t : float
  ///     Time [s], finite.
  ///
  /// Returns
  /// -------
  /// ReferenceSample
  ///     Position, velocity and acceleration of both axes.
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If t is not a finite real number.
  ReferenceSample sample(double t) noexcept;

  /// Return what an axis is doing.
  ///
  /// Parameters
  /// ----------
  /// axis : int
  ///     0 (x) or 1 (y).
  ///
  /// Returns
  /// -------
  /// str
  ///     'hold', 'move' or 'jog'.
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If axis is not 0 or 1.
  ReferenceMode mode(int axis) const noexcept { return axes_[axis].mode; }
  /// Return when the current move of an axis ends.
  ///
  /// Parameters
  /// ----------
  /// axis : int
  ///     0 (x) or 1 (y).
  ///
  /// Returns
  /// -------
  /// float
  ///     The time the move was planned plus its duration [s]; -inf when holding, +inf when jogging.
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If axis is not 0 or 1.
  double move_end(int axis) const noexcept;
  const ReferenceLimits& limits() const noexcept { return limits_; }

 private:
  struct Axis {
    ReferenceMode mode = ReferenceMode::kHold;
    double hold = 0.0;
    // Move: p(tau) = p0 + V tau + A/2 tau^2 + c3 tau^3 + c4 tau^4 + c5 tau^5, tau = (t - t0) / T,
    // V = v0 T, A = a0 T^2; from rest (V = A = 0) exactly eq. 23-24 (quintic_rest_to_rest).
    double t0 = 0.0, T = 1.0, p0 = 0.0, goal = 0.0, V = 0.0, A = 0.0, c3 = 0.0, c4 = 0.0, c5 = 0.0;
    bool from_rest = true;
    // Jog: from (p, v, a) at t_jog, three phases of constant jerk (to the peak acceleration, at
    // it, back to zero), the time-optimal change of speed under the acceleration and jerk
    // limits; then the target speed is held.
    double t_jog = 0.0, p = 0.0, v = 0.0, a = 0.0;
    double jerk[3] = {0.0, 0.0, 0.0}, phase[3] = {0.0, 0.0, 0.0}, v_target = 0.0;
  };
  void evaluate(int axis, double t, double& pos, double& vel, double& acc) noexcept;
  void plan_move(int axis, double t, double goal, double duration, double p0, double v0, double a0) noexcept;
  void plan_jog(int axis, double t, double target, double p0, double v0, double a0) noexcept;

  ReferenceLimits limits_;
  Axis axes_[2];
  double t_last_ = -std::numeric_limits<double>::infinity();
};

// The largest |velocity| [m/s] and |acceleration| [m/s^2] of the quintic move from (p0, v0, a0)
// to rest at `goal` in `duration` seconds (the move set_goal plans), exact up to rounding: what a
// drive's limits are checked against (the velocity peaks at an end or at a root of the
// acceleration, found by bracketed Newton steps).
ANTISWAY_API void quintic_peaks(double p0, double v0, double a0, double goal, double duration, double& peak_velocity,
                                double& peak_acceleration) noexcept;

// The shortest duration of a quintic move from (p0, v0, a0) to rest at `goal` within the
// velocity and acceleration limits (either may be +inf, not both), and whether it met them;
// when no duration meets them (a start above a limit), the one that exceeds them least.
// From rest it is max(15/8 |d| / v_max, sqrt(10 / sqrt(3) |d| / a_max)), the peaks of eq. 23.
ANTISWAY_API double quintic_duration(double p0, double v0, double a0, double goal, double max_velocity, double max_acceleration,
                        bool& met) noexcept;

}  // namespace antisway
