// The reference of the two trolley axes: one sample (the input of every controller's update)
// and the paper's quintic rest-to-rest move (eq. 23-24) as a closed form.
#pragma once

#include "antisway/export.h"
#include <limits>

#include "antisway/core/config.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

/// The reference of the two trolley axes at one instant, immutable.
///
/// The input of every controller's update(); OnlineReference.sample() returns one.
///
/// Parameters
/// ----------
/// pos : array_like, shape (2,), optional
///     Position [x_r, y_r] [m] (default [0, 0]).
/// vel : array_like, shape (2,), optional
///     Velocity [m/s] (default [0, 0]).
/// acc : array_like, shape (2,), optional
///     Acceleration [m/s^2] (default [0, 0]).
///
/// Non-finite entries are accepted: a controller given one rejects that sample
/// (MeasurementFault.NON_FINITE_REFERENCE).
///
/// Raises
/// ------
/// ValueError
///     If an argument does not have shape (2,) (the message names it).
struct ANTISWAY_API ReferenceSample {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  Vec2 acc = Vec2::Zero();
  // The operator's speed command per trolley axis in manual mode, before any ramp [m/s]; NaN in
  // automatic mode. A sway filter shapes it; the other laws track pos, vel and acc.
  Vec2 operator_speed = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  // The swing the planned motion itself imposes, in the state's angle order (q[2..5], qd[2..5]):
  // zero but during a shaped jog and a stop's move back, where a law that tracks the swing state
  // (TDE-LQR) follows the pendulum's response to the planned motion instead of fighting it.
  Vec4 swing_angle = Vec4::Zero();
  Vec4 swing_rate = Vec4::Zero();
  // An operator stop is in force (from the stop command to the next command). A law that shapes
  // its own speed or reference (the sway filter, ZVD-PD) then follows the stop unshaped: the
  // braking at the limits and the move back already cancel the swing.
  bool operator_stop = false;

  bool all_finite() const noexcept { return pos.allFinite() && vel.allFinite() && acc.allFinite(); }
};

/// Quintic rest-to-rest reference per trolley axis (eq. 23-24), immutable.
///
/// x_r(t) = x0 + (xd - x0) (10 tau^3 - 15 tau^4 + 6 tau^5), tau = t / T_x, with zero velocity and
/// acceleration at both ends; the start is held before t = 0, the goal after t = T_x (likewise y).
/// OnlineReference plans the same polynomial, and this closed form is its independent check.
///
/// Parameters
/// ----------
/// start : array_like, shape (2,), optional
///     Start position [x0, y0] [m], each in [-1000, 1000] (default [0, 0]).
/// goal : array_like, shape (2,), optional
///     Goal position [m], each in [-1000, 1000] (default [3, 3]).
/// duration : array_like, shape (2,), optional
///     Travel times [T_x, T_y] [s], each > 0 and finite (default [30, 20]).
///
/// Raises
/// ------
/// ValueError
///     If an argument has the wrong shape; the message names it, e.g. "QuinticReference.start".
/// ConfigError
///     If a value is out of range (owner 'QuinticReference').
struct ANTISWAY_API QuinticReference {
  Vec2 start = Vec2::Zero();
  Vec2 goal = Vec2(3.0, 3.0);
  Vec2 duration = Vec2(30.0, 20.0);  // T_x, T_y [s]

  ConfigStatus validate() const;
  /// Evaluate the reference at one time.
  ///
  /// Parameters
  /// ----------
  /// t : float
  ///     Time [s], not NaN; before 0 the start is held, after the travel time the goal.
  ///
  /// Returns
  /// -------
  /// tuple of numpy.ndarray
  ///     (position [m], velocity [m/s], acceleration [m/s^2]), each shape (2,).
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If t is not a real number or is NaN.
  ReferenceSample sample(double t) const noexcept;
};

// One axis of eq. 23-24 at time t after the start of the move: the single place the paper's
// polynomial is written.
ANTISWAY_API void quintic_rest_to_rest(double start, double goal, double duration, double t, double& pos, double& vel,
                          double& acc) noexcept;

}  // namespace antisway
