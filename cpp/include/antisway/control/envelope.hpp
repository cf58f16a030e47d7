// The envelope of a crane and the planner that keeps the reference inside it: travel limits of
// the trolley, a rope-length range, and no-go zones the payload must never enter.
//
// Geometry: z up, the trolley rail at z = 0. A zone occupies x in [a, b], y in [c, d] and
// everything below its top z_top. The payload hangs at depth l1 + l2 below the trolley (the hook
// rope and the rigging), and its swing is allowed for as a disc of radius (l1 + l2)
// sin(swing_allowance) around the trolley's position; `margin` is the clearance kept from every
// zone, above its top and beside it.
//
// The planner (configuration-time checks, then noexcept commands and a noexcept cycle):
//   * move_to(goal, rope_length): a straight travel (both axes on one quintic); a path whose
//     swept payload crosses a zone lifts over it when the hoist can (lift, travel, lower, one
//     after the other), or is refused before it starts with the reason and the zone;
//   * jog(velocity): the operator's speed, with the same guard;
//   * sample(t), once per period: the phases advance, and the guard predicts, from the state one
//     period ahead, where a controlled stop would take the trolley (predict_stop, the span it
//     passes); when that span would leave the travel limits or come within the margin of a zone
//     at the payload's depth, the reference is stopped now. So a stop within the envelope is
//     always possible (soft approach: the speed near a limit is what a stop allows), and a jog
//     toward a zone or a limit stops short of it.
//
//   EnvelopePlanner planner(envelope, l2, trolley_limits, hoist_limits, T);   // throws ConfigError
//   planner.reset(start, rope_length, 0.0);
//   EnvelopePlan p = planner.move_to(goal, NaN, t);                          // p.result, p.zone
//   EnvelopeSample s = planner.sample(t);                                     // every period
#pragma once

#include "antisway/export.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "antisway/control/hoist_reference.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

inline constexpr int kMaxZones = 16;

/// A no-go zone: x in [a, b], y in [c, d] and everything below z_top (z up, the
/// trolley rail at 0); the payload stays above it with the envelope's margin.
struct ANTISWAY_API EnvelopeZone {
  Vec2 x = Vec2(-1.0, 1.0);  // [a, b], a < b [m]
  Vec2 y = Vec2(-1.0, 1.0);  // [c, d], c < d [m]
  double z_top = -1.0;      // the zone lies below this height (z up, rail at 0) [m]

  ConfigStatus validate() const;
};
template <>
ANTISWAY_API const FieldTable<EnvelopeZone>& fields<EnvelopeZone>();

/// Travel limits of the trolley, the rope range and up to 16 no-go zones. The default
/// is not in use; with a zone or a narrower range the run's moves go through the
/// envelope planner (docs/operator.md).
struct ANTISWAY_API EnvelopeConfig {
  Vec2 x = Vec2(-kMaxAbsPosition, kMaxAbsPosition);  // travel limits of the trolley [min, max] [m]
  Vec2 y = Vec2(-kMaxAbsPosition, kMaxAbsPosition);
  Vec2 rope_length = Vec2(0.5, 30.0);                 // hook rope range [min, max] [m]
  double margin = 0.3;                                // clearance from every zone [m]
  double swing_allowance = 0.05;                      // swing angle allowed for [rad]
  std::vector<EnvelopeZone> zones;                    // at most kMaxZones

  // Every field in range, each [min, max] with min < max, every zone valid ("zones[1].x").
  ConfigStatus validate() const;
};
template <>
ANTISWAY_API const FieldTable<EnvelopeConfig>& fields<EnvelopeConfig>();

// Outcome of a command. kOk: it took effect; anything else: refused, the plan unchanged.
enum class EnvelopeResult : std::uint8_t {
  kOk = 0,
  kNonFinite = 1,        // NaN or Inf in the goal, speed, rope length or time
  kOutsideTravel = 2,    // the goal beyond the travel limits
  kOutsideRope = 3,      // the goal rope length outside the rope range
  kGoalInZone = 4,       // at the goal (at the lower of the travel and goal lengths) the payload is in a zone's margin
  kCannotClear = 5,      // the path crosses a zone the hoist cannot lift the payload over
  kHoistMoving = 6,      // a lift or a lowering is in progress: wait for it
  kNotAtRest = 7,        // a move that lifts over a zone starts with the trolley at rest
  kGeneratorRefused = 8, // the reference generator refused the command (its own result)
};
ANTISWAY_API const char* to_string(EnvelopeResult r) noexcept;

struct ANTISWAY_API EnvelopePlan {
  EnvelopeResult result = EnvelopeResult::kOk;
  int zone = -1;  // the zone behind kGoalInZone or kCannotClear, or the highest one lifted over
  // The rope length the travel runs at [m] (the lift's length when it lifts; for kCannotClear
  // the length the zone would need, below the rope range).
  double rope_length = std::numeric_limits<double>::quiet_NaN();
};

enum class EnvelopePhase : std::uint8_t { kIdle = 0, kLift = 1, kTravel = 2, kLower = 3, kJog = 4, kStopping = 5 };
ANTISWAY_API const char* to_string(EnvelopePhase p) noexcept;

struct ANTISWAY_API EnvelopeSample {
  ReferenceSample trolley;
  HoistSample hoist;
  EnvelopePhase phase = EnvelopePhase::kIdle;
  bool guard_stop = false;  // the guard stopped the reference in this cycle
};

// Whether the payload, its trolley at `trolley` and hook rope `rope_length`, comes within
// `clearance` of zone z (its disc of swing beside the zone, its depth below z_top + clearance).
ANTISWAY_API bool payload_in_zone(const EnvelopeZone& z, const Vec2& trolley, double rope_length, double rigging,
                                  double swing_allowance, double clearance) noexcept;

/// The envelope planner: the reference kept inside travel limits, a rope range and no-go zones.
///
/// A move lifts over a zone its payload would cross (lift, travel, lower) or is refused with the
/// reason before it starts; every sample() the guard stops the reference when a controlled stop
/// from one period ahead would leave the travel limits or come within a zone's margin
/// (docs/operator.md, "The envelope planner").
///
/// Parameters
/// ----------
/// envelope : dict
///     EnvelopeConfig's keys: x, y, rope_length ([min, max] each), margin, swing_allowance and zones
///     (a list of {'x': [a, b], 'y': [c, d], 'z_top': h}); or an object whose to_dict(deep=True) is
///     such a dict.
/// rigging : float
///     The rigging length l2 below the hook [m].
/// trolley_limits : ReferenceLimits
///     Finite velocity, acceleration and jerk limits of the trolley axes.
/// hoist_limits : HoistLimits
///     Finite velocity and acceleration limits of the rope length.
/// period : float
///     The sample period [s].
///
/// Raises
/// ------
/// ConfigError
///     A value out of range (the message names it, e.g. envelope.zones[1].x) or a limit missing.
class ANTISWAY_API EnvelopePlanner {
 public:
  // `rigging`: l2 [m]; `trolley` needs finite velocity, acceleration and jerk limits (the guard
  // stops with them); `hoist` finite velocity and acceleration limits. Throws ConfigError.
  EnvelopePlanner(const EnvelopeConfig& envelope, double rigging, const ReferenceLimits& trolley,
                  const HoistLimits& hoist, double period);

  /// At rest at position with rope_length from t.
  ///
  /// Parameters
  /// ----------
  /// position : array_like, shape (2,)
  ///     Trolley position [m].
  /// rope_length : float
  ///     Hook rope length l1 [m].
  /// t : float, optional
  ///     Time [s].
  ///
  /// Returns
  /// -------
  /// EnvelopeResult
  ///     OK, or why it was refused (outside the ranges, non-finite).
  EnvelopeResult reset(const Vec2& position, double rope_length, double t) noexcept;
  /// Plan the move to goal, lifting over a zone the payload would cross.
  ///
  /// Parameters
  /// ----------
  /// goal : array_like, shape (2,)
  ///     Trolley goal [m].
  /// t : float
  ///     Time [s].
  /// rope_length : float, optional
  ///     The rope length at the goal [m]; None: as it is now.
  ///
  /// Returns
  /// -------
  /// EnvelopePlan
  ///     result, zone and rope_length.
  EnvelopePlan move_to(const Vec2& goal, double rope_length, double t) noexcept;
  /// Follow the operator's speed under the guard.
  ///
  /// Parameters
  /// ----------
  /// velocity : array_like, shape (2,)
  ///     [m/s].
  /// t : float
  ///     Time [s].
  ///
  /// Returns
  /// -------
  /// EnvelopeResult
  ///     OK, or why it was refused.
  EnvelopeResult jog(const Vec2& velocity, double t) noexcept;
  /// A controlled stop of the trolley (a lift or lowering in progress finishes).
  ///
  /// Parameters
  /// ----------
  /// t : float
  ///     Time [s].
  ///
  /// Returns
  /// -------
  /// EnvelopeResult
  ///     OK, or why it was refused.
  EnvelopeResult stop(double t) noexcept;
  /// One period: the phases advance and the guard runs.
  ///
  /// Parameters
  /// ----------
  /// t : float
  ///     Time [s], increasing by the period.
  ///
  /// Returns
  /// -------
  /// EnvelopeSample
  ///     trolley, hoist, phase and guard_stop.
  EnvelopeSample sample(double t) noexcept;

  // Whether a trolley at `from` may sweep the box [low, high] (which holds `from`): the guard's
  // test for a speed the planner does not plan itself (the sway filter's output,
  // SwayFilterController::guard_with). The box must keep within the travel limits and its
  // payload, at the current rope length, outside every zone's margin, except that a trolley
  // already beyond (a tracking error past the planned limit) may move anywhere that takes it no
  // further out and no closer to the zone.
  bool allows(const Vec2& from, const Vec2& low, const Vec2& high) const noexcept;
  /// The first zone whose clearance the payload would be in.
  ///
  /// Parameters
  /// ----------
  /// trolley : array_like, shape (2,)
  ///     Trolley position [m].
  /// rope_length : float
  ///     Hook rope length [m].
  /// clearance : float
  ///     [m].
  ///
  /// Returns
  /// -------
  /// int
  ///     The zone's index, or -1.
  int zone_at(const Vec2& trolley, double rope_length, double clearance) const noexcept;
  EnvelopePhase phase() const noexcept { return phase_; }
  std::int64_t guard_stops() const noexcept { return guard_stops_; }
  const EnvelopeConfig& envelope() const noexcept { return envelope_; }

 private:
  bool within_travel(const Vec2& low, const Vec2& high) const noexcept;
  bool span_clear(const Vec2& low, const Vec2& high, double rope_length) const noexcept;
  int first_crossed(const Vec2& from, const Vec2& to, double rope_length) const noexcept;
  EnvelopePlan lift_plan(const Vec2& from, const Vec2& goal, double rope_now) const noexcept;
  EnvelopeResult start_travel(double t) noexcept;
  void advance_phase(double t) noexcept;
  bool guard(double t) noexcept;

  EnvelopeConfig envelope_;
  std::array<EnvelopeZone, kMaxZones> zones_{};
  int zone_count_ = 0;
  double rigging_, period_;
  OnlineReference trolley_;
  HoistReference hoist_;
  EnvelopePhase phase_ = EnvelopePhase::kIdle;
  Vec2 goal_ = Vec2::Zero();
  double travel_rope_ = 0.0, goal_rope_ = 0.0, rope_now_ = 0.0;
  bool straight_from_rest_ = false;  // the travel in progress started at rest: its path was checked
  std::int64_t guard_stops_ = 0;
};

}  // namespace antisway
