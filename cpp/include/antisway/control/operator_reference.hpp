// The operator's reference path of one crane's trolley axes: automatic moves, the joystick jog
// (with micro-speed), inching and the operator stop, as one real-time component every
// interface uses (the simulator's ClosedLoop, the C ABI, the controller FMU, the RT host), so
// that a law gets the same reference whichever host runs it (docs/operator.md, "Interfaces").
//
// Under it is the reference generator (OnlineReference, the raw ramp and the quintic moves).
// On top, for the law it feeds:
// - shape_jogs (a law that tracks the reference, not one that shapes its own): in manual mode
//   the jog ramp is shaped on both swing modes at the measured rope length (JogShaper); leaving
//   manual re-plans from the shaped motion the law tracked (OnlineReference::rebase), so every
//   switch is continuous in position, velocity and acceleration.
// - move_back (a law that follows the swing reference, TDE-LQR): an operator stop brakes at the
//   limits, then moves back so that the braking's slow swing is cancelled (plan_stop_back), and
//   the sample carries the swing that planned motion imposes (SlowSwingReference).
// A stop is never shaped: it brakes at the limits from the motion the law tracks.
//
//   OperatorReference ref(crane, limits, period, rope_range, options);  // allocates, may throw
//   ref.reset(start, t0);
//   ref.jog(velocity, t); ref.inch(step, t); ref.stop(t); ref.set_goal(goal, t);  // any time
//   ReferenceSample r = ref.sample(t, rope_length, rope_rate);                    // each cycle
//
// Every call after construction is noexcept and allocation-free; a refused command leaves the
// plan as it was and says why (ReferenceResult). Call with non-decreasing t; the commands of a
// cycle come before its sample().
#pragma once

#include "antisway/export.h"

#include <limits>
#include <optional>

#include "antisway/control/controlled_stop.hpp"
#include "antisway/control/controller.hpp"
#include "antisway/control/jog_shaper.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/model/params.hpp"

namespace antisway {

// What the reference does for the law it feeds (Controller::shapes_reference,
// Controller::follows_swing_reference).
struct ANTISWAY_API OperatorReferenceOptions {
  bool shape_jogs = false;  // shape the jog on the swing modes (needs finite acceleration and jerk limits)
  bool move_back = false;   // an operator stop moves back to cancel the braking's slow swing
  // an operator stop brakes from the motion the law tracked, not the ramp's (a law that shapes its
  // own reference trails the ramp by its shaper's delay)
  bool stop_from_tracked = false;
};

// What `law` gets, the one rule every host applies. Where the host plans the operator's motion
// (`shapeable`: finite jog limits, no envelope guarding the raw jog, shaping not switched off), a
// law that tracks the reference gets the shaped jog and, on a fixed rope, the move back if it
// follows the swing reference; a law that shapes its own reference gets the move back on a fixed
// rope where its host passes the stop on (`stop_flag`: ReferenceSample::operator_stop reaches
// it, so it follows the stop unshaped), braking from the motion it tracked.
ANTISWAY_API OperatorReferenceOptions operator_reference_options(const Controller& law, bool shapeable, bool fixed_rope,
                                                                 bool stop_flag) noexcept;

class ANTISWAY_API OperatorReference {
 public:
  // The generator within `limits`; with shape_jogs the ZVD shaper of `crane`'s swing modes over
  // rope_range ([0, 0]: the crane's l1) at `period`. Throws ConfigError for bad limits, or for
  // shape_jogs without finite acceleration and jerk limits.
  OperatorReference(const CraneParams& crane, const ReferenceLimits& limits, double period, const Vec2& rope_range,
                    OperatorReferenceOptions options);

  // At rest at `position` from t, automatic mode, micro-speed 1, the rope not yet measured.
  ReferenceResult reset(const Vec2& position, double t) noexcept;

  // Automatic: a quintic move to `goal` from the motion the law tracks (duration per axis, NaN
  // derives it within the limits).
  ReferenceResult set_goal(const Vec2& goal, double t, const Vec2& duration) noexcept;
  ReferenceResult set_goal(const Vec2& goal, double t) noexcept;
  // Manual: the joystick speed per axis [m/s] times the micro-speed, ramped within the limits
  // (shaped with shape_jogs).
  ReferenceResult jog(const Vec2& velocity, double t) noexcept;
  // Manual: a short move by `step` [m] from the reference's position, its duration derived.
  ReferenceResult inch(const Vec2& step, double t) noexcept;
  // The operator stop: to rest at the limits, then (move_back) the move back. The sample says
  // so (ReferenceSample::operator_stop) until the next command.
  ReferenceResult stop(double t) noexcept;
  // The operator stop given the reference the law tracked in the previous period (its
  // ControlOutput::reference): with stop_from_tracked the braking starts from that motion, carried
  // on to t; otherwise as stop(t).
  ReferenceResult stop(double t, const ReferenceSample& tracked) noexcept;
  // A stop without a move back (an emergency stop, a fault reaction): to rest at the limits.
  ReferenceResult brake(double t) noexcept;
  // The scale of later jogs, in (0, 1]; refused (kOutOfRange, kNonFinite) otherwise.
  ReferenceResult set_micro_speed(double scale) noexcept;
  // Ends a pending move back and its swing reference (as any command does); the parts of the
  // move back due by t start first.
  void end_stop_back(double t) noexcept;
  // The rope as measured now, for the commands before the next sample() (NaN: the crane's l1).
  void set_rope(double rope_length, double rope_rate) noexcept;

  // The law's reference at t; rope_length and rope_rate as measured (NaN: the crane's l1).
  ReferenceSample sample(double t, double rope_length, double rope_rate) noexcept;

  double micro_speed() const noexcept { return micro_speed_; }
  bool shaping() const noexcept { return jog_shaper_ && jog_shaper_->active(); }
  bool moving_back() const noexcept { return swing_reference_.active(); }
  const StopBackPlan& stop_back() const noexcept { return stop_back_; }
  const OnlineReference& ramp() const noexcept { return ramp_; }
  const OperatorReferenceOptions& options() const noexcept { return options_; }

 private:
  void apply_stop_back(double t) noexcept;
  void leave_jog_shaping(double t) noexcept;
  void plan_stop_back(double t) noexcept;
  void clear_stop_back() noexcept;

  CraneParams crane_;
  OperatorReferenceOptions options_;
  double period_;
  OnlineReference ramp_;
  std::optional<JogShaper> jog_shaper_;
  // The move back after an operator stop; an axis is cleared once its move starts, all by the
  // next command.
  StopBackPlan stop_back_;
  Vec2 last_goal_back_ = Vec2::Zero();
  SlowSwingReference swing_reference_;
  Vec2 operator_speed_ = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  double micro_speed_ = 1.0;
  bool operator_stop_ = false;  // from an operator stop until the next command
  double rope_length_ = std::numeric_limits<double>::quiet_NaN(), rope_rate_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace antisway
