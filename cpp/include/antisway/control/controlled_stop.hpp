// The controlled stop: the reference ramped to rest within its limits from whatever state it is
// in (a move, a jog, a re-plan in progress), the fault reaction that brings a crane at speed to
// rest while the controller keeps damping the swing. The ramp is the reference generator's own
// jog to zero speed (OnlineReference::set_velocity), the time-optimal change of speed under the
// acceleration and jerk limits, so a stop and its prediction are the same arithmetic.
//
//   controlled_stop(ref, t);                         // from now on the reference ramps to rest
//   StopPrediction p = predict_stop(ref, t);         // where it would come to rest (ref unchanged)
//   braking_distance(v, a_max, j_max)                // the distance at the limits from speed v
#pragma once

#include "antisway/export.h"

#include "antisway/control/online_reference.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

// The distance [m] of the time-optimal stop from speed |v| at zero acceleration with the
// acceleration at most A and the jerk at most J (the braking distance at the limits):
//   |v| >= A^2 / J: |v| (|v| / A + A / J) / 2   (jerk to -A, a plateau, jerk back to 0)
//   otherwise:      |v| sqrt(|v| / J)           (a triangle of acceleration, peak sqrt(|v| J))
// The average speed of a profile symmetric in time is |v| / 2, times its duration. +inf for a
// limit that is not > 0; NaN for a non-finite speed.
ANTISWAY_API double braking_distance(double speed, double max_acceleration, double max_jerk) noexcept;
// The duration [s] of that stop: |v| / A + A / J, or 2 sqrt(|v| / J).
ANTISWAY_API double braking_time(double speed, double max_acceleration, double max_jerk) noexcept;

struct ANTISWAY_API StopPrediction {
  Vec2 rest = Vec2::Zero();      // where each axis comes to rest [m]
  Vec2 distance = Vec2::Zero();  // rest - the position at t, signed [m]
  // The span of positions each axis passes on its way to rest (a stop from a state that is
  // decelerating hard may pass zero speed and come back): [low, high] per axis.
  Vec2 low = Vec2::Zero(), high = Vec2::Zero();
};

// Where `ref` would come to rest if stopped at t (it is copied; `ref` is unchanged). Needs the
// finite acceleration and jerk limits a jog needs (NaN otherwise). noexcept, no allocation.
ANTISWAY_API StopPrediction predict_stop(const OnlineReference& ref, double t) noexcept;

// Starts the stop: the reference ramps to rest from its state at t (set_velocity(0)).
ANTISWAY_API ReferenceResult controlled_stop(OnlineReference& ref, double t) noexcept;

}  // namespace antisway
