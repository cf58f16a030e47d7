// The rope-length reference: what the motion planner commands the hoist, next to the trolley's
// OnlineReference and independent of it (its own start time and duration, so hoisting may
// overlap the travel). It holds a length, plans a quintic from the current length, speed and
// acceleration to a goal length at rest (the trolley's move, quintic_duration and
// quintic_peaks), or follows a jog speed (the operator's hoist lever). Every switch starts
// from the current motion, so length, speed and acceleration stay continuous. Goals outside
// HoistParams' rope-length range are refused, never clipped; a jog brakes to rest at the limit
// it runs toward. Every call after construction is noexcept and allocation-free.
//
//   HoistReference ref(hoist_params, limits);        // throws ConfigError on bad limits
//   ref.reset(0.6, 0.0);
//   ref.set_goal(1.4, t);                            // or set_goal(1.4, t, duration)
//   HoistSample r = ref.sample(t);                   // once per control period, t increasing
#pragma once

#include "antisway/export.h"

#include <cstdint>
#include <limits>

#include "antisway/control/online_reference.hpp"
#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/model/hoist_dynamics.hpp"

namespace antisway {

// Limits of the rope-length motion.
/// inf means unlimited. A hoist move whose duration is derived needs a finite velocity
/// or acceleration limit; a hoist jog needs a finite acceleration limit.
struct ANTISWAY_API HoistLimits {
  double max_hoist_velocity = std::numeric_limits<double>::infinity();
  double max_hoist_acceleration = std::numeric_limits<double>::infinity();

  ConfigStatus validate() const;
};
template <>
ANTISWAY_API const FieldTable<HoistLimits>& fields<HoistLimits>();

// Outcome of a command; kOk and kLimited mean it took effect.
enum class HoistReferenceResult : std::uint8_t {
  kOk = 0,
  kLimited = 1,      // took effect, but a limit is not met (a given duration too short for the
                     // limits, a jog speed beyond max_hoist_velocity commanded at it, a jog that
                     // cannot run at all before the rope limit and brakes to it at once)
  kNonFinite = 2,    // NaN or Inf in the length, speed or time: refused
  kBadDuration = 3,  // a given duration not > 0 and finite: refused
  kNoLimits = 4,     // a duration to derive, or a jog, without the finite limits it needs: refused
  kOutOfRange = 5,   // a length outside [min_rope_length, max_rope_length] or a speed beyond
                     // kMaxAbsRate: refused
  kLeavesRange = 6,  // from the current motion the plan would pass a rope-length limit on its way
                     // (an overshoot of a re-plan, a reversal of a jog close to a limit): refused
};
ANTISWAY_API const char* to_string(HoistReferenceResult r) noexcept;

// Reference rope length [m], its rate [m/s] (positive lowers) and acceleration [m/s^2].
struct ANTISWAY_API HoistSample {
  double length = 0.0;
  double rate = 0.0;
  double acc = 0.0;
};

/// The rope-length reference: the hoist's motion plan, independent of the trolley's.
///
/// It holds a rope length, plans a quintic from the current length, speed and acceleration to a
/// goal length at rest (set_goal), or follows a jog speed (set_velocity) that changes with at most
/// max_hoist_acceleration and brakes to rest at the rope limit ahead. Every command starts from
/// the current motion, so length, speed and acceleration stay continuous; its start time and
/// duration are its own, so hoisting may overlap the travel. A refused command leaves the plan as
/// it was and says why (HoistReferenceResult); a goal outside [min_rope_length, max_rope_length]
/// is refused, never clipped.
///
/// Parameters
/// ----------
/// hoist : HoistParams
///     The hoist; its min_rope_length and max_rope_length bound every goal and jog.
/// limits : HoistLimits, optional
///     max_hoist_velocity and max_hoist_acceleration (default HoistLimits(): unlimited, so every
///     move needs a duration and a jog is refused).
///
/// Raises
/// ------
/// ValueError
///     If hoist is not a HoistParams or limits not a HoistLimits.
/// ConfigError
///     If hoist is invalid.
class ANTISWAY_API HoistReference {
 public:
  // Starts at rest at the middle of the rope range at t = 0 (call reset() to place it).
  explicit HoistReference(const HoistParams& hoist, const HoistLimits& limits = HoistLimits{});

  /// Hold `length` [m] at rest from time t on.
  ///
  /// Parameters
  /// ----------
  /// length : float
  ///     [m], in [min_rope_length, max_rope_length].
  /// t : float
  ///     Time [s], finite.
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If length is outside the rope range or not finite, or t not finite.
  HoistReferenceResult reset(double length, double t) noexcept;
  /// Plan a quintic to rest at `rope_length` from the reference's state at time t.
  ///
  /// Parameters
  /// ----------
  /// rope_length : float
  ///     Goal [m], in [min_rope_length, max_rope_length] (outside, OUT_OF_RANGE).
  /// t : float
  ///     Time the move starts [s] (at or after the latest sample time).
  /// duration : float, optional
  ///     [s], > 0; None (the default) derives the shortest within the limits.
  ///
  /// Returns
  /// -------
  /// HoistReferenceResult
  ///     OK or LIMITED when the command took effect; NON_FINITE, BAD_DURATION, NO_LIMITS,
  ///     OUT_OF_RANGE or LEAVES_RANGE when it was refused (the plan is then unchanged).
  HoistReferenceResult set_goal(double rope_length, double t,
                                double duration = std::numeric_limits<double>::quiet_NaN()) noexcept;
  /// Jog the hoist at `rate` from time t on.
  ///
  /// The speed changes as a cubic in time with the acceleration at most max_hoist_acceleration,
  /// so the acceleration stays continuous, is held, and brakes to rest at the rope limit ahead
  /// (reached with the acceleration limit, no overshoot). A rate beyond max_hoist_velocity is
  /// commanded at it (LIMITED); a jog into a limit with no room to reach its speed becomes a move to
  /// the limit (LIMITED).
  ///
  /// Parameters
  /// ----------
  /// rate : float
  ///     Rope speed [m/s], positive lowers, |rate| <= 100.
  /// t : float
  ///     Time the jog starts [s].
  ///
  /// Returns
  /// -------
  /// HoistReferenceResult
  ///     OK or LIMITED when the command took effect; NON_FINITE, BAD_DURATION, NO_LIMITS,
  ///     OUT_OF_RANGE or LEAVES_RANGE when it was refused (the plan is then unchanged).
  HoistReferenceResult set_velocity(double rate, double t) noexcept;

  /// Return the reference at time t (non-decreasing; an earlier t returns the latest state).
  ///
  /// Parameters
  /// ----------
  /// t : float
  ///     Time [s], finite.
  ///
  /// Returns
  /// -------
  /// HoistSample
  HoistSample sample(double t) noexcept;

  ReferenceMode mode() const noexcept { return mode_; }
  // When the current move ends; -inf when holding, +inf when jogging.
  double move_end() const noexcept;
  const HoistLimits& limits() const noexcept { return limits_; }

 private:
  struct Move {  // p(tau) = p0 + V tau + A/2 tau^2 + c3 tau^3 + c4 tau^4 + c5 tau^5, tau = (t - t0) / T
    double t0 = 0.0, T = 1.0, p0 = 0.0, goal = 0.0, V = 0.0, A = 0.0, c3 = 0.0, c4 = 0.0, c5 = 0.0;
  };
  struct Jog {  // speed change of duration T, then the held speed, then braking from t_brake
    double t0 = 0.0, T = 0.0, p0 = 0.0, v0 = 0.0, a0 = 0.0, dv = 0.0;
    double t_brake = std::numeric_limits<double>::infinity(), p_brake = 0.0, limit = 0.0, T_brake = 0.0;
  };
  void evaluate(double t, HoistSample& out) noexcept;
  void evaluate_jog(double t, HoistSample& out) noexcept;
  void plan_move(double t, double goal, double duration, const HoistSample& from) noexcept;
  bool plan_jog(double t, double target, const HoistSample& from) noexcept;
  struct Plan {  // what a refused command restores
    ReferenceMode mode;
    double hold;
    Move move;
    Jog jog;
  };
  Plan plan() const noexcept { return Plan{mode_, hold_, move_, jog_}; }
  void restore(const Plan& p) noexcept {
    mode_ = p.mode;
    hold_ = p.hold;
    move_ = p.move;
    jog_ = p.jog;
  }
  bool move_in_range() const noexcept;
  bool jog_in_range() noexcept;
  bool in_range(double length) const noexcept { return length >= min_length_ && length <= max_length_; }

  HoistLimits limits_;
  double min_length_, max_length_;
  ReferenceMode mode_ = ReferenceMode::kHold;
  double hold_;
  Move move_;
  Jog jog_;
  double t_last_ = 0.0;
};

// The shortest duration [s] of the jog's speed change from (v0, a0) to `target` whose
// acceleration stays within max_acceleration (1 ms at least): a(tau) = a0 (1 - tau)(1 - 3 tau)
// + 6 (target - v0) / T tau (1 - tau), whose peak over tau grows with 1/T (convex in it), found
// by bisection on 1/T. From rest it is 1.5 |target - v0| / max_acceleration.
ANTISWAY_API double hoist_jog_duration(double v0, double a0, double target, double max_acceleration) noexcept;

}  // namespace antisway
