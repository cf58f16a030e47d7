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
#include "antisway/model/params.hpp"

namespace antisway {

/// The distance of the time-optimal stop from speed |v| at the acceleration and jerk limits.
///
/// From zero acceleration, with the acceleration at most A and the jerk at most J: for
/// |v| >= A^2 / J the jerk goes to -A, a plateau, and back to 0; otherwise the acceleration is a
/// triangle of peak sqrt(|v| J). The average speed of a profile symmetric in time is |v| / 2, times
/// its duration. +inf for a limit that is not > 0; NaN for a non-finite speed.
///
/// Parameters
/// ----------
/// speed : float
///     [m/s].
/// max_acceleration : float
///     [m/s^2].
/// max_jerk : float
///     [m/s^3].
///
/// Returns
/// -------
/// float
///     [m]: |v| (|v|/A + A/J)/2 for |v| >= A^2/J, else |v| sqrt(|v|/J).
ANTISWAY_API double braking_distance(double speed, double max_acceleration, double max_jerk) noexcept;
/// The duration of that stop.
///
/// |v| / A + A / J, or 2 sqrt(|v| / J).
///
/// Parameters
/// ----------
/// speed : float
///     [m/s].
/// max_acceleration : float
///     [m/s^2].
/// max_jerk : float
///     [m/s^3].
///
/// Returns
/// -------
/// float
///     [s].
ANTISWAY_API double braking_time(double speed, double max_acceleration, double max_jerk) noexcept;

struct ANTISWAY_API StopPrediction {
  Vec2 rest = Vec2::Zero();      // where each axis comes to rest [m]
  Vec2 distance = Vec2::Zero();  // rest - the position at t, signed [m]
  // The span of positions each axis passes on its way to rest (a stop from a state that is
  // decelerating hard may pass zero speed and come back): [low, high] per axis.
  Vec2 low = Vec2::Zero(), high = Vec2::Zero();
};

/// Where a controlled stop at t would bring the reference to rest (the reference is unchanged).
///
/// The reference is copied; no allocation.
///
/// Parameters
/// ----------
/// reference : OnlineReference
///     The reference generator.
/// t : float
///     Time [s].
///
/// Returns
/// -------
/// StopPrediction
///     rest, distance, and the span of positions passed (low, high), per axis [m]; NaN without finite
///     acceleration and jerk limits or without a finite t.
ANTISWAY_API StopPrediction predict_stop(const OnlineReference& ref, double t) noexcept;

/// Start the controlled stop: the reference ramps to rest from its state at t within its limits.
///
/// It is set_velocity(0) of the reference.
///
/// Parameters
/// ----------
/// reference : OnlineReference
///     The reference generator (changed).
/// t : float
///     Time [s].
///
/// Returns
/// -------
/// ReferenceResult
///     OK or LIMITED when the stop took effect; NO_LIMITS without finite acceleration and jerk limits.
ANTISWAY_API ReferenceResult controlled_stop(OnlineReference& ref, double t) noexcept;

// The move back that cancels the swing a stop at the limits leaves. Braking at A from speed v
// leaves the slow swing mode (frequency w, under an imposed trolley motion) swinging with the
// phasor (w / g) integral a(t) exp(i w t) dt; a rest-to-rest quintic move by d per axis, started
// at `at` once every axis is at rest, adds d P(T) exp(i w at), with P(T) the phasor of the unit
// quintic of duration T. The plan takes |d| = |S| / |P(T)| against the direction of travel (so
// the trolley never passes the braking's rest point), the shortest T that keeps that move
// within the velocity, acceleration and jerk limits (found as a fixed point, |P| falls with T),
// and the first start time whose phase makes the two phasors cancel.
struct ANTISWAY_API StopBackPlan {
  bool axis[2] = {false, false};  // whether the axis has a move back
  Vec2 at = Vec2::Zero();         // its start time [s] (>= the rest of both axes)
  Vec2 goal = Vec2::Zero();       // where it ends [m]
  Vec2 duration = Vec2::Zero();   // its duration [s]
  Vec2 rest = Vec2::Zero();       // the braking's rest point [m]
  double rest_time = 0.0;         // when both axes are at rest after the braking [s]
};

// The move back for `stopping` (a reference that controlled_stop started at t) with the slow
// swing frequency w [rad/s]. An axis without a usable plan (w not > 0, no
// residual, no fixed point within the limits) gets none. noexcept, no allocation, a fixed grid.
ANTISWAY_API StopBackPlan plan_stop_back(const OnlineReference& stopping, double t, double w) noexcept;

// The slow swing mode's response to a planned trolley motion, per axis: the linear double
// pendulum under an imposed trolley acceleration a, M th'' + K th = -m a (hook and payload
// angles, undamped), projected on its slow mode shape phi (K phi = w^2 M phi):
//   eta'' + w^2 eta = -b a,  b = phi' m / phi' M phi,  th = phi eta,
// integrated exactly over each period with a held. What the planned stop (braking, move back)
// swings the payload by; it ends at rest when the move back cancels the braking's phasor.
class ANTISWAY_API SlowSwingReference {
 public:
  // The mode of `crane` with the hook's rope at l1 (NaN: the crane's); at rest.
  void begin(const CraneParams& crane, double l1, double t) noexcept;
  void end() noexcept { active_ = false; }
  bool active() const noexcept { return active_; }
  // The swing at t (non-decreasing) after the acceleration `acc` of the previous sample, held
  // since then; written into r.swing_angle and r.swing_rate.
  void advance(const Vec2& acc, double t, ReferenceSample& r) noexcept;
  double frequency() const noexcept { return w_; }

 private:
  double w_ = 0.0, b_ = 0.0, t_ = 0.0;
  Vec2 phi_ = Vec2::Zero();  // (hook, payload) per unit eta
  Vec2 eta_ = Vec2::Zero(), eta_rate_ = Vec2::Zero(), acc_ = Vec2::Zero();
  bool active_ = false;
};

}  // namespace antisway
