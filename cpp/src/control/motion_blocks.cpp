#include "antisway/control/motion_blocks.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "antisway/control/controlled_stop.hpp"
#include "antisway/core/config.hpp"

namespace antisway {
namespace {

// A limit given to a block may exceed the axis' by rounding (a PLC's REAL) and still be the same.
constexpr double kLimitSlack = 1e-9;

void check_limit(const char* name, int component, double value) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw ConfigError(ConfigStatus::violation("ReferenceLimits", std::string(name) + "[" + std::to_string(component) + "]",
                                              value, "finite and > 0 for a motion axis"));
}

ReferenceLimits axis_limits(const ReferenceLimits& l, int c) {
  if (c != 0 && c != 1) throw ConfigError(ConfigStatus::violation("MotionAxis", "component", c, "0 (x) or 1 (y)"));
  check_limit("max_velocity", c, l.max_velocity[c]);
  check_limit("max_acceleration", c, l.max_acceleration[c]);
  check_limit("max_jerk", c, l.max_jerk[c]);
  ReferenceLimits out;
  out.max_velocity = Vec2::Constant(l.max_velocity[c]);
  out.max_acceleration = Vec2::Constant(l.max_acceleration[c]);
  out.max_jerk = Vec2::Constant(l.max_jerk[c]);
  return out;
}

bool above(double value, double limit) { return value > limit * (1.0 + kLimitSlack); }

}  // namespace

const char* to_string(McError e) noexcept {
  switch (e) {
    case McError::kNone: return "none";
    case McError::kInvalidParameter: return "invalid_parameter";
    case McError::kExceedsAxisLimit: return "exceeds_axis_limit";
    case McError::kOutOfRange: return "out_of_range";
    case McError::kAxisStopping: return "axis_stopping";
    case McError::kRefused: return "refused";
  }
  return "none";
}

// Without shaping the crane and the period are not used (no shaper, no move back).
MotionAxis::MotionAxis(const ReferenceLimits& limits, int component, double start, double t0)
    : MotionAxis(limits, component, start, t0, CraneParams{}, 1.0, Vec2::Zero(), OperatorReferenceOptions{}) {}

MotionAxis::MotionAxis(const ReferenceLimits& limits, int component, double start, double t0, const CraneParams& crane,
                       double period, const Vec2& rope_range)
    : MotionAxis(limits, component, start, t0, crane, period, rope_range, OperatorReferenceOptions{true, false}) {}

MotionAxis::MotionAxis(const ReferenceLimits& limits, int component, double start, double t0, const CraneParams& crane,
                       double period, const Vec2& rope_range, OperatorReferenceOptions options)
    : ref_(crane, axis_limits(limits, component), period, rope_range, options),
      v_max_(limits.max_velocity[component]),
      a_max_(limits.max_acceleration[component]),
      j_max_(limits.max_jerk[component]) {
  if (!(std::abs(start) <= kMaxAbsPosition))
    throw ConfigError(ConfigStatus::violation("MotionAxis", "start", start, "in [-1000, 1000]"));
  if (!std::isfinite(t0)) throw ConfigError(ConfigStatus::violation("MotionAxis", "t0", t0, "finite"));
  ref_.reset(Vec2(start, 0.0), t0);
}

MotionAxis::Sample MotionAxis::sample(double t, double rope_length, double rope_rate) noexcept {
  rope_length_ = rope_length;
  rope_rate_ = rope_rate;
  return sample(t);
}

MotionAxis::Sample MotionAxis::sample(double t) noexcept {
  const ReferenceSample r = ref_.sample(t, rope_length_, rope_rate_);
  return Sample{r.pos[0], r.vel[0], r.acc[0]};
}

std::uint64_t MotionAxis::move_absolute(double position, double velocity, double acceleration, double jerk, double t,
                                        McError& error) noexcept {
  error = McError::kNone;
  for (double v : {position, velocity, acceleration, jerk, t})
    if (!std::isfinite(v)) error = McError::kInvalidParameter;
  if (error == McError::kNone && !(velocity > 0.0 && acceleration > 0.0 && jerk > 0.0)) error = McError::kInvalidParameter;
  else if (error == McError::kNone && (above(velocity, v_max_) || above(acceleration, a_max_) || above(jerk, j_max_)))
    error = McError::kExceedsAxisLimit;
  else if (error == McError::kNone && std::abs(position) > kMaxAbsPosition) error = McError::kOutOfRange;
  else if (error == McError::kNone && stop_holder_ != 0) error = McError::kAxisStopping;
  if (error != McError::kNone) return 0;
  const Sample now = sample(t);
  bool met = false;
  double duration = quintic_duration(now.pos, now.vel, now.acc, position, velocity, acceleration, met);
  // From rest the quintic's jerk peaks at 60 d / T^3 (at both ends of the move).
  duration = std::max(duration, std::cbrt(60.0 * std::abs(position - now.pos) / jerk));
  if (!(duration > 0.0)) {  // at rest at the goal already
    ref_.reset(Vec2(position, 0.0), t);
  } else if (ref_.set_goal(Vec2(position, 0.0), t, Vec2(duration, duration)) > ReferenceResult::kLimited) {
    error = McError::kRefused;
    return 0;
  }
  target_speed_ = 0.0;
  return take_over();
}

std::uint64_t MotionAxis::move_velocity(double velocity, double t, McError& error) noexcept {
  error = McError::kNone;
  if (!std::isfinite(velocity) || !std::isfinite(t)) error = McError::kInvalidParameter;
  else if (above(std::abs(velocity), v_max_)) error = McError::kExceedsAxisLimit;
  else if (stop_holder_ != 0) error = McError::kAxisStopping;
  if (error != McError::kNone) return 0;
  if (ref_.jog(Vec2(velocity, 0.0), t) > ReferenceResult::kLimited) {
    error = McError::kRefused;
    return 0;
  }
  target_speed_ = velocity;
  return take_over();
}

std::uint64_t MotionAxis::stop(double t, McError& error) noexcept {
  error = std::isfinite(t) ? McError::kNone : McError::kInvalidParameter;
  if (error != McError::kNone) return 0;
  if (ref_.brake(t) > ReferenceResult::kLimited) {
    error = McError::kRefused;
    return 0;
  }
  target_speed_ = 0.0;
  stop_holder_ = take_over();
  return stop_holder_;
}

void MotionAxis::release_stop(std::uint64_t id) noexcept {
  if (stop_holder_ == id) stop_holder_ = 0;
}

bool MotionAxis::move_done(double t) const noexcept {
  return ref_.ramp().mode(0) != ReferenceMode::kJog && ref_.ramp().move_end(0) <= t;
}

bool MotionAxis::in_velocity(double t) noexcept {
  return ref_.ramp().mode(0) == ReferenceMode::kJog && sample(t).vel == target_speed_;
}

bool MotionAxis::at_rest(double t) noexcept {
  const Sample s = sample(t);
  return s.vel == 0.0 && s.acc == 0.0;
}

bool McBlock::begin(bool execute) noexcept {
  if (!execute && seen_ && (out_.done || out_.command_aborted || out_.error)) {
    out_.done = out_.command_aborted = out_.error = false;
    out_.error_id = McError::kNone;
    seen_ = false;
  }
  return execute && !last_execute_;
}

void McBlock::end(bool execute) noexcept {
  last_execute_ = execute;
  if (out_.done || out_.command_aborted || out_.error) seen_ = true;
}

void McBlock::start(std::uint64_t id, McError error) noexcept {
  out_ = McOutputs{};
  seen_ = false;
  id_ = id;
  if (id == 0) {
    out_.error = true;
    out_.error_id = error;
  } else {
    out_.busy = out_.active = true;
  }
}

bool McBlock::aborted(const MotionAxis& axis) noexcept {
  if (!out_.busy || axis.owner() == id_) return false;
  out_.busy = out_.active = out_.in_velocity = false;
  out_.command_aborted = true;
  return true;
}

void McBlock::finish() noexcept {
  out_.busy = out_.active = false;
  out_.done = true;
}

const McOutputs& McMoveAbsolute::call(MotionAxis& axis, bool execute, double position, double velocity,
                                      double acceleration, double jerk, double t) noexcept {
  if (begin(execute)) {
    McError e = McError::kNone;
    const std::uint64_t id = axis.move_absolute(position, velocity, acceleration, jerk, t, e);
    start(id, e);
  } else if (out_.busy && !aborted(axis) && axis.move_done(t)) {
    finish();
  }
  end(execute);
  return out_;
}

const McOutputs& McMoveVelocity::call(MotionAxis& axis, bool execute, double velocity, double t) noexcept {
  if (begin(execute)) {
    McError e = McError::kNone;
    const std::uint64_t id = axis.move_velocity(velocity, t, e);
    start(id, e);
  } else {
    aborted(axis);
  }
  if (out_.busy) out_.in_velocity = axis.in_velocity(t);
  end(execute);
  return out_;
}

const McOutputs& McStop::call(MotionAxis& axis, bool execute, double t) noexcept {
  if (begin(execute)) {
    McError e = McError::kNone;
    const std::uint64_t id = axis.stop(t, e);
    start(id, e);
  } else if (out_.busy && !aborted(axis) && axis.at_rest(t)) {
    finish();
  }
  if (!execute && !out_.busy) axis.release_stop(id_);
  end(execute);
  return out_;
}

}  // namespace antisway
