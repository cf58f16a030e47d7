// PLCopen motion blocks (Part 1) on the reference generator: an axis (one trolley axis of the
// reference) and the function blocks a PLC program calls every cycle to command it.
//
//   MC_MoveAbsolute  Execute, Position, Velocity, Acceleration, Jerk -> Done, Busy, Active,
//                    CommandAborted, Error, ErrorID
//   MC_MoveVelocity  Execute, Velocity -> InVelocity, Busy, Active, CommandAborted, Error, ErrorID
//   MC_Stop          Execute -> Done, Busy, Active, CommandAborted, Error, ErrorID
//
// Semantics of Part 1: a block acts on the rising edge of Execute; a later block that commands
// the same axis takes it over at once from the current position, speed and acceleration (buffer
// mode "aborting"), and the block it took over from reports CommandAborted. Done, Error and
// CommandAborted stay set while Execute stays TRUE and are reset when it is FALSE; one that
// comes while Execute is already FALSE is shown for one call. A motion goes on when Execute
// falls. While an MC_Stop holds Execute TRUE the axis refuses every motion block (ErrorID
// kAxisStopping); once it is at rest and Execute is FALSE the axis accepts them again.
//
// Velocity, Acceleration and Jerk of MC_MoveAbsolute set the move's duration (the quintic's
// peaks within them: quintic_duration, and from rest its jerk 60 d / T^3 within Jerk); above the
// axis' limits they are refused (kExceedsAxisLimit). MC_MoveVelocity and MC_Stop ramp with the
// axis' configured acceleration and jerk (OnlineReference's jog; MC_Stop is controlled_stop).
// An axis built with a crane shapes MC_MoveVelocity's jog on the crane's swing modes at the
// measured rope length, as the simulator does for a tracking law (OperatorReference); its
// InVelocity comes when the shaped speed reaches Velocity, and MC_Stop is never shaped.
//
// Everything after construction is noexcept and allocation-free: blocks are called from the
// PLC's cyclic task.
#pragma once

#include "antisway/export.h"

#include <cstdint>

#include <limits>

#include "antisway/control/operator_reference.hpp"

namespace antisway {

enum class McError : std::int32_t {
  kNone = 0,
  kInvalidParameter = 1,   // a non-finite input, or a velocity, acceleration or jerk not > 0
  kExceedsAxisLimit = 2,   // Velocity, Acceleration or Jerk above the axis' limit
  kOutOfRange = 3,         // a position beyond kMaxAbsPosition or a speed beyond kMaxAbsRate
  kAxisStopping = 4,       // an MC_Stop holds the axis
  kRefused = 5,            // the reference generator refused the command
};
ANTISWAY_API const char* to_string(McError e) noexcept;

/// One trolley axis of the reference, commanded by the motion blocks.
///
/// Parameters
/// ----------
/// limits : ReferenceLimits
///     Its component `component` gives the axis' velocity, acceleration and jerk limits (finite, > 0).
/// component : int
///     0: x (trolley), 1: y (bridge).
/// start : float, optional
///     The position it rests at from t0 [m] (default 0).
/// t0 : float, optional
///     [s] (default 0).
///
/// Raises
/// ------
/// ConfigError
///     A limit that is not finite and > 0 (the message names it).
class ANTISWAY_API MotionAxis {
 public:
  // `limits` component `component` (0: x, 1: y) gives the axis' limits; all three must be
  // finite and > 0 (throws ConfigError naming the field). At rest at `start` from t0.
  MotionAxis(const ReferenceLimits& limits, int component, double start, double t0);
  // The same with the jog shaped on `crane`'s swing modes over rope_range ([0, 0]: its l1) at
  // the control period `period` (throws ConfigError for a crane or period the shaper refuses).
  MotionAxis(const ReferenceLimits& limits, int component, double start, double t0, const CraneParams& crane,
             double period, const Vec2& rope_range);

  struct Sample {
    double pos = 0.0, vel = 0.0, acc = 0.0;
  };
  /// The axis at time t, once per cycle after its blocks.
  ///
  /// With the rope length and rate last given (a shaped jog).
  ///
  /// Parameters
  /// ----------
  /// t : float
  ///     [s], non-decreasing.
  ///
  /// Returns
  /// -------
  /// tuple of float
  ///     (position [m], velocity [m/s], acceleration [m/s^2]).
  Sample sample(double t) noexcept;
  // The same with the measured rope length and rate (NaN: the crane's l1), for a shaped jog.
  Sample sample(double t, double rope_length, double rope_rate) noexcept;

  // The commands the blocks issue; each returns the new command's id (0 when refused, `error`
  // then says why).
  std::uint64_t move_absolute(double position, double velocity, double acceleration, double jerk, double t,
                              McError& error) noexcept;
  std::uint64_t move_velocity(double velocity, double t, McError& error) noexcept;
  std::uint64_t stop(double t, McError& error) noexcept;
  void release_stop(std::uint64_t id) noexcept;

  std::uint64_t owner() const noexcept { return owner_; }
  bool move_done(double t) const noexcept;
  bool in_velocity(double t) noexcept;
  bool at_rest(double t) noexcept;
  double max_velocity() const noexcept { return v_max_; }
  double max_acceleration() const noexcept { return a_max_; }
  double max_jerk() const noexcept { return j_max_; }

 private:
  MotionAxis(const ReferenceLimits& limits, int component, double start, double t0, const CraneParams& crane,
             double period, const Vec2& rope_range, OperatorReferenceOptions options);
  std::uint64_t take_over() noexcept { return owner_ = ++last_id_; }

  OperatorReference ref_;  // component 0 is the axis; component 1 stays at rest
  double v_max_, a_max_, j_max_, target_speed_ = 0.0;
  double rope_length_ = std::numeric_limits<double>::quiet_NaN(), rope_rate_ = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t owner_ = 0, last_id_ = 0, stop_holder_ = 0;
};

// The outputs every block has (in_velocity: MC_MoveVelocity's, in place of done).
struct ANTISWAY_API McOutputs {
  bool done = false, busy = false, active = false, command_aborted = false, error = false, in_velocity = false;
  McError error_id = McError::kNone;
};

// What the three blocks share: the edge of Execute and the life of the outputs.
class ANTISWAY_API McBlock {
 public:
  const McOutputs& outputs() const noexcept { return out_; }

 protected:
  // Clears the outputs a FALSE Execute resets (once they have been seen), and says whether this
  // call is the rising edge.
  bool begin(bool execute) noexcept;
  void end(bool execute) noexcept;
  void start(std::uint64_t id, McError error) noexcept;
  // While busy: taken over by a later block?
  bool aborted(const MotionAxis& axis) noexcept;
  void finish() noexcept;

  McOutputs out_;
  std::uint64_t id_ = 0;
  bool last_execute_ = false, seen_ = false;
};

class ANTISWAY_API McMoveAbsolute : public McBlock {
 public:
  /// One cycle of MC_MoveAbsolute.
  ///
  /// Parameters
  /// ----------
  /// axis : MotionAxis
  ///     The axis it commands.
  /// execute : bool
  ///     Execute.
  /// position : float
  ///     [m].
  /// velocity : float
  ///     [m/s].
  /// acceleration : float
  ///     [m/s^2].
  /// jerk : float
  ///     [m/s^3], the peaks of the move within them.
  /// t : float
  ///     The cycle's time [s].
  ///
  /// Call it once per cycle, before MotionAxis.sample(t) of that cycle; it acts on the rising edge
  /// of execute, and a later block on the same axis takes over (this one then reports
  /// command_aborted).
  ///
  /// Returns
  /// -------
  /// McOutputs
  ///     done (in_velocity for MC_MoveVelocity), busy, active, command_aborted, error, error_id.
  const McOutputs& call(MotionAxis& axis, bool execute, double position, double velocity, double acceleration,
                        double jerk, double t) noexcept;
};

class ANTISWAY_API McMoveVelocity : public McBlock {
 public:
  /// One cycle of MC_MoveVelocity (the axis' acceleration and jerk).
  ///
  /// Parameters
  /// ----------
  /// axis : MotionAxis
  ///     The axis it commands.
  /// execute : bool
  ///     Execute.
  /// velocity : float
  ///     [m/s], signed.
  /// t : float
  ///     The cycle's time [s].
  ///
  /// Call it once per cycle, before MotionAxis.sample(t) of that cycle; it acts on the rising edge
  /// of execute, and a later block on the same axis takes over (this one then reports
  /// command_aborted).
  ///
  /// Returns
  /// -------
  /// McOutputs
  ///     done (in_velocity for MC_MoveVelocity), busy, active, command_aborted, error, error_id.
  const McOutputs& call(MotionAxis& axis, bool execute, double velocity, double t) noexcept;
};

class ANTISWAY_API McStop : public McBlock {
 public:
  /// One cycle of MC_Stop.
  ///
  /// Parameters
  /// ----------
  /// axis : MotionAxis
  ///     The axis it commands.
  /// execute : bool
  ///     Execute.
  /// t : float
  ///     The cycle's time [s].
  ///
  /// Call it once per cycle, before MotionAxis.sample(t) of that cycle; it acts on the rising edge
  /// of execute, and a later block on the same axis takes over (this one then reports
  /// command_aborted).
  ///
  /// Returns
  /// -------
  /// McOutputs
  ///     done (in_velocity for MC_MoveVelocity), busy, active, command_aborted, error, error_id.
  const McOutputs& call(MotionAxis& axis, bool execute, double t) noexcept;
};

}  // namespace antisway
