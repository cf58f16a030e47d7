// What every controller shares: the measurement, the output, the status of an update, the
// fault policy, and the real-time interface the simulator and the RT host call:
//   status = controller.update(measurement, reference_sample, t, out);   // every period T
// The reference sample is an input of each cycle (from an OnlineReference, a planner, an
// operator): no controller holds a trajectory, so a new goal never needs a new controller.
#pragma once

#include "antisway/export.h"

#include <cstdint>
#include <limits>

#include "antisway/control/reference.hpp"
#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

// One sample of the sensors: all six coordinates and their rates, and the force the drives
// report they applied: per axis the mean force over the last control period [t_{k-1}, t_k]
// [N], as a VFD reports its torque; NaN where the drive does not report it (the TDE-based laws
// then take the force they commanded, as in the paper).
struct ANTISWAY_API Measurement {
  Vec6 q = Vec6::Zero();
  Vec6 qd = Vec6::Zero();
  Vec2 applied_force = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  // Hook rope length l1 and its rate from the hoist encoder [m, m/s]; NaN on a crane without a
  // hoist (the laws then take the nominal l1 and a zero rate).
  double rope_length = std::numeric_limits<double>::quiet_NaN();
  double rope_rate = std::numeric_limits<double>::quiet_NaN();
};

// Result of one update(). Ordered by severity.
enum class ControlStatus : std::uint8_t {
  kOk = 0,
  kSaturated = 1,      // the command was clipped to the actuator limit (see ControlOutput::unclipped)
  kHoldingForce = 2,   // invalid sample: the last valid force is held (bounded, see FaultPolicy)
  kFault = 3,          // too many invalid samples: zero force, latched until reset()
};
ANTISWAY_API const char* to_string(ControlStatus s) noexcept;

// Why the last sample was rejected (kNone if it was accepted).
enum class MeasurementFault : std::uint8_t {
  kNone = 0,
  kNonFinite = 1,        // NaN or Inf in q, qd or time, or Inf in applied_force
  kOutOfRange = 2,       // the measurement or the reference beyond FaultPolicy's plausibility bounds
  kTimeNotIncreasing = 3,
  kNonFiniteForce = 4,   // the control law produced a non-finite force (overflow)
  kModelSingular = 5,    // a model-based law met a singular matrix
  kLatched = 6,          // a fault is latched: the sample is ignored until reset()
  kNonFiniteReference = 7,  // the reference sample of this cycle holds NaN or Inf
  kTimeJump = 8,         // time ahead of the last accepted sample by more than FaultPolicy::max_time_step
};
ANTISWAY_API const char* to_string(MeasurementFault f) noexcept;

/// What one update() of a controller gives, immutable.
///
/// Caller-owned in C++, so the real-time path never allocates.
///
/// On a rejected sample (status HOLDING_FORCE or FAULT) only force, status, fault and reference
/// are meaningful: s, e, e_a, f_hat and qdd_est are NaN (not computed) and unclipped = force.
/// What s, e and f_hat hold depends on the controller (see its update()).
struct ANTISWAY_API ControlOutput {
  Vec2 force = Vec2::Zero();      // command to apply, [Fx, Fy] [N]
  Vec2 unclipped = Vec2::Zero();  // the law's command before the actuator limit
  Vec2 s = Vec2::Zero();          // sliding surface (eq. 8)
  Vec2 e = Vec2::Zero();          // combined error e = q_a - q_r - q_lu (eq. 7)
  Vec2 e_a = Vec2::Zero();        // tracking error q_a - q_r
  Vec2 f_hat = Vec2::Zero();      // lumped-term estimate (TDE, or the model's for SMC-SAC)
  Vec6 qdd_est = Vec6::Zero();    // acceleration estimate from the TDE buffer
  ReferenceSample reference;      // the reference sample this update() was given
  // Trolley speed command for a speed-commanded drive (ActuatorConfig::mode speed) [m/s]; NaN
  // from a controller that commands force only (Controller::commands_speed() false).
  Vec2 speed = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  ControlStatus status = ControlStatus::kOk;
  MeasurementFault fault = MeasurementFault::kNone;
};

// Plausibility bounds and the hold-then-latch policy for invalid samples.
/// An invalid sample (non-finite, out of these bounds, time not increasing or jumping ahead, a
/// non-finite reference or law output) does not enter the TDE history and is bridged by holding
/// the last valid force for up to max_hold_samples consecutive samples (status HOLDING_FORCE);
/// one more and the controller commands zero force and latches a fault until reset().
struct ANTISWAY_API FaultPolicy {
  double max_abs_position = kMaxAbsPosition;  // |x|, |y| [m], also of the reference position
  double max_abs_angle = 1.5;        // |th_i| [rad]; the angle chart is singular at pi/2
  double max_abs_velocity = kMaxAbsRate;      // |xd|, |yd| [m/s], also of the reference velocity
  double max_abs_rate = 1.0e2;       // |th_i dot| [rad/s]
  int max_hold_samples = 5;          // 10 ms at T = 2 ms
  // Largest forward step of the sample time, in control periods beyond the samples held since
  // the last accepted one: a time stamp far ahead (1e308, a clock jump) is one bad sample,
  // bridged like any other, instead of a reference jump that rejects every sample after it.
  // A step is a jump when it exceeds (held + max_time_step) T by more than 1e-9 relative (the
  // rounding of sample times summed by the host).
  double max_time_step = 10.0;       // [periods]

  ConfigStatus validate() const;
  MeasurementFault check(const Measurement& m) const noexcept;
  // kOutOfRange when the reference leaves the bounds a measurement has: |pos| or |operator_speed|
  // beyond max_abs_position / max_abs_velocity, |acc| beyond max_abs_velocity / period (that speed
  // gained in one period), a swing reference beyond max_abs_angle / max_abs_rate (non-finite:
  // kNonFiniteReference), so no wild reference sample turns into a wild force; else kNone.
  MeasurementFault check(const ReferenceSample& r, double period) const noexcept;
};
template <>
ANTISWAY_API const FieldTable<FaultPolicy>& fields<FaultPolicy>();

// Optional actuator limit per axis.
/// inf (the default, as in the paper) disables the limit of that axis.
struct ANTISWAY_API ActuatorLimit {
  Vec2 max_force = Vec2::Constant(std::numeric_limits<double>::infinity());
  // The drive as the controller knows it (ActuatorConfig's rate_limit and lag; defaults: an
  // ideal drive). The TDE-based laws predict from it the force the drive applied and keep their
  // command within what the drive can follow (docs/controllers.md, "TDE on the applied force").
  Vec2 rate_limit = Vec2::Constant(std::numeric_limits<double>::infinity());  // [N/s]
  Vec2 lag = Vec2::Zero();                                                    // [s]
  ConfigStatus validate() const;
};
template <>
ANTISWAY_API const FieldTable<ActuatorLimit>& fields<ActuatorLimit>();

/// Real-time controller interface; subclass it to write a controller in Python.
///
/// The base class of AsmcTde, SmcSac and TdeLqr. A Python subclass defines
/// update(self, q, qd, reference, t) returning the force [Fx, Fy] [N] (a length-2 sequence, or a
/// dict with key "force"), optionally reset(self), and its period (here, or as a class attribute
/// or property `period`); it then runs in _simulate like the built-in controllers, behind the same
/// fault policy: an invalid measurement or a non-finite force holds the last force, then latches
/// zero force; an exception in update stops the run and is raised by _simulate.
///
/// update() is noexcept, allocates nothing, takes no lock and runs in bounded time; configuration
/// errors are caught at construction, never there. A C++ controller derives from it the same way
/// and runs in the simulator like the built-in ones (examples/custom_controller/).
///
/// Parameters
/// ----------
/// period : float, optional
///     Sampling period T [s] (default None: the subclass defines `period`).
/// name : str, optional
///     Name of the controller (default 'python'; a subclass may define `name` instead).
/// faults : FaultPolicy, optional
///     Plausibility bounds and the hold-then-latch policy (default FaultPolicy()).
/// limit : ActuatorLimit, optional
///     Actuator limit applied to the force returned by update (default ActuatorLimit(): none).
///
/// Raises
/// ------
/// ValueError
///     If an argument has the wrong type.
class ANTISWAY_API Controller {
 public:
  virtual ~Controller() = default;
  /// Compute the force of one control sample.
  ///
  /// Call it once every period T with the sample's time; samples that never arrive are
  /// accounted for from the time stamps. An invalid sample (non-finite, outside the plausibility bounds, time not increasing,
  /// a non-finite reference) is handled by the fault policy (status and fault), never raised.
  /// In C++ the measurement m (q, qd, the applied force) is the one taken at `time`; update()
  /// writes `out` and returns its status.
  ///
  /// Parameters
  /// ----------
  /// q : array_like, shape (6,)
  ///     Measured coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad].
  /// qd : array_like, shape (6,)
  ///     Measured rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s].
  /// reference : ReferenceSample
  ///     The reference of this instant (e.g. OnlineReference.sample(t)); a non-finite entry is
  ///     rejected as NON_FINITE_REFERENCE.
  /// t : float
  ///     Sample time [s].
  /// applied_force : array_like, shape (2,), optional
  ///     The force the drives report they applied, per axis the mean over the last period [N]; NaN
  ///     (or omitted) where not reported: the TDE-based laws then use the force they commanded.
  ///
  /// Returns
  /// -------
  /// ControlOutput
  ///     force, unclipped, e_a, qdd_est, status and fault as ControlOutput describes them; here
  ///     s is {s}
  ///     e is {e}
  ///     f_hat is {f_hat}
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If q or qd does not have shape (6,), reference is not a ReferenceSample, or t is not a real
  ///     number.
  virtual ControlStatus update(const Measurement& m, const ReferenceSample& reference, double time,
                               ControlOutput& out) noexcept = 0;
  // Clears the history and a latched fault; the next update() is treated as the first sample.
  virtual void reset() noexcept = 0;
  // Sampling period T the controller was designed for [s].
  virtual double period() const noexcept = 0;
  virtual const char* name() const noexcept = 0;
  // Whether ControlOutput::speed is set, so the controller can run on a speed-commanded drive.
  virtual bool commands_speed() const noexcept { return false; }
  // Whether the law shapes the reference it is given (an input shaper on it): the simulator then
  // gives it the operator's jog as the ramp, since shaping it again would add the shaper's delay.
  virtual bool shapes_reference() const noexcept { return false; }
  // Whether the law tracks the swing of the reference (ReferenceSample::swing_angle and
  // swing_rate) beside its position: the swing a shaped jog imposes (JogShaper), and the move
  // back of an operator stop that cancels the braking's swing (control/controlled_stop.hpp),
  // which the law follows instead of damping the swing into the travel.
  virtual bool follows_swing_reference() const noexcept { return false; }
};

}  // namespace antisway
