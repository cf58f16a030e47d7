#include "antisway/control/operator_reference.hpp"

#include <cmath>

namespace antisway {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool jog_limits(const ReferenceLimits& l) noexcept { return l.max_acceleration.allFinite() && l.max_jerk.allFinite(); }

const ReferenceLimits& checked(const ReferenceLimits& l, const OperatorReferenceOptions& o) {
  if (ConfigStatus s = l.validate(); !s.ok()) throw ConfigError(s);
  if ((o.shape_jogs || o.move_back) && !jog_limits(l))
    throw ConfigError(ConfigStatus::sentence("OperatorReferenceOptions", o.shape_jogs ? "shape_jogs" : "move_back",
                                             "needs finite ReferenceLimits.max_acceleration and max_jerk"));
  return l;
}

bool took_effect(ReferenceResult r) noexcept { return r == ReferenceResult::kOk || r == ReferenceResult::kLimited; }

}  // namespace

OperatorReference::OperatorReference(const CraneParams& crane, const ReferenceLimits& limits, double period,
                                     const Vec2& rope_range, OperatorReferenceOptions options)
    : crane_(crane), options_(options), period_(period), ramp_(checked(limits, options)) {
  if (options.shape_jogs) jog_shaper_.emplace(crane, limits, period, rope_range);
}

OperatorReferenceOptions operator_reference_options(const Controller& law, bool shapeable, bool fixed_rope,
                                                    bool stop_flag) noexcept {
  OperatorReferenceOptions o;
  o.shape_jogs = shapeable && !law.shapes_reference();
  o.move_back = shapeable && fixed_rope && (law.shapes_reference() ? stop_flag : law.follows_swing_reference());
  o.stop_from_tracked = o.move_back && law.shapes_reference();
  return o;
}

ReferenceResult OperatorReference::reset(const Vec2& position, double t) noexcept {
  const ReferenceResult r = ramp_.reset(position, t);
  if (r != ReferenceResult::kOk) return r;
  clear_stop_back();
  operator_stop_ = false;
  if (jog_shaper_) jog_shaper_->end();
  operator_speed_ = Vec2::Constant(kNaN);
  micro_speed_ = 1.0;
  rope_length_ = kNaN;
  rope_rate_ = kNaN;
  return r;
}

void OperatorReference::set_rope(double rope_length, double rope_rate) noexcept {
  rope_length_ = rope_length;
  rope_rate_ = rope_rate;
}

void OperatorReference::clear_stop_back() noexcept {
  stop_back_ = StopBackPlan{};
  swing_reference_.end();
}

void OperatorReference::end_stop_back(double t) noexcept {
  apply_stop_back(t);
  clear_stop_back();
  operator_stop_ = false;
}

ReferenceResult OperatorReference::set_micro_speed(double scale) noexcept {
  if (std::isnan(scale)) return ReferenceResult::kNonFinite;
  if (!(scale > 0.0 && scale <= 1.0)) return ReferenceResult::kOutOfRange;
  micro_speed_ = scale;
  return ReferenceResult::kOk;
}

ReferenceResult OperatorReference::set_goal(const Vec2& goal, double t, const Vec2& duration) noexcept {
  end_stop_back(t);
  leave_jog_shaping(t);
  operator_speed_ = Vec2::Constant(kNaN);
  return ramp_.set_goal(goal, t, duration);
}

ReferenceResult OperatorReference::set_goal(const Vec2& goal, double t) noexcept {
  end_stop_back(t);
  leave_jog_shaping(t);
  operator_speed_ = Vec2::Constant(kNaN);
  return ramp_.set_goal(goal, t);
}

// Shaping starts from the ramp's motion at the first jog of a manual spell; later jogs of the
// spell change the ramp the shaper already follows.
ReferenceResult OperatorReference::jog(const Vec2& velocity, double t) noexcept {
  end_stop_back(t);
  const Vec2 speed = micro_speed_ * velocity;
  if (jog_shaper_ && !jog_shaper_->active()) jog_shaper_->begin(ramp_.sample(t), t);
  const ReferenceResult r = ramp_.set_velocity(speed, t);
  if (took_effect(r)) operator_speed_ = speed;
  return r;
}

ReferenceResult OperatorReference::inch(const Vec2& step, double t) noexcept {
  end_stop_back(t);
  leave_jog_shaping(t);
  operator_speed_ = Vec2::Constant(kNaN);
  return ramp_.set_goal(ramp_.sample(t).pos + step, t);
}

ReferenceResult OperatorReference::brake(double t) noexcept {
  end_stop_back(t);
  leave_jog_shaping(t);
  operator_speed_ = Vec2::Zero();
  return controlled_stop(ramp_, t);
}

ReferenceResult OperatorReference::stop(double t) noexcept {
  const ReferenceResult r = brake(t);
  if (options_.move_back && took_effect(r)) plan_stop_back(t);
  operator_stop_ = true;
  return r;
}

ReferenceResult OperatorReference::stop(double t, const ReferenceSample& tracked) noexcept {
  if (!options_.stop_from_tracked) return stop(t);
  ReferenceSample from = tracked;
  from.pos = tracked.pos + period_ * tracked.vel + 0.5 * period_ * period_ * tracked.acc;
  from.vel = tracked.vel + period_ * tracked.acc;
  end_stop_back(t);
  leave_jog_shaping(t);
  ramp_.rebase(from, t);
  return stop(t);
}

// Out of the shaped jog: the generator continues from the shaped motion the law tracked, so that
// the next plan (a move, a stop, an inching) starts from it.
void OperatorReference::leave_jog_shaping(double t) noexcept {
  if (!shaping()) return;
  const ReferenceSample shaped = jog_shaper_->shape(ramp_.sample(t), t, rope_length_, rope_rate_);
  ramp_.rebase(shaped, t);
  jog_shaper_->end();
}

// The move back that cancels the slow swing the braking leaves, at the measured rope length, and
// the swing this planned motion imposes as the swing reference (until the next command).
void OperatorReference::plan_stop_back(double t) noexcept {
  swing_reference_.begin(crane_, rope_length_, t);
  stop_back_ = antisway::plan_stop_back(ramp_, t, swing_reference_.frequency());
  if (!stop_back_.axis[0] && !stop_back_.axis[1]) swing_reference_.end();
}

// Each axis's move back at its time; the other axis keeps its plan (at rest, or its own move
// back re-planned to the same goal and end time from its state, the same quintic).
void OperatorReference::apply_stop_back(double t) noexcept {
  for (int i = 0; i < 2; ++i) {
    if (!stop_back_.axis[i] || t + 1e-9 * period_ < stop_back_.at[i]) continue;
    const int j = 1 - i;
    Vec2 goal, duration;
    goal[i] = stop_back_.goal[i];
    duration[i] = stop_back_.duration[i];
    const double left = ramp_.move_end(j) - t;
    const bool moving = ramp_.mode(j) == ReferenceMode::kMove && left > 0.0;
    const ReferenceSample now = ramp_.sample(t);
    goal[j] = moving ? last_goal_back_[j] : now.pos[j];
    duration[j] = moving ? left : 1.0;
    ramp_.set_goal(goal, t, duration);
    last_goal_back_[i] = goal[i];
    stop_back_.axis[i] = false;
  }
}

ReferenceSample OperatorReference::sample(double t, double rope_length, double rope_rate) noexcept {
  apply_stop_back(t);
  set_rope(rope_length, rope_rate);
  ReferenceSample r = ramp_.sample(t);
  r.operator_speed = operator_speed_;
  r.operator_stop = operator_stop_;
  if (swing_reference_.active()) swing_reference_.advance(r.acc, t, r);
  if (shaping()) r = jog_shaper_->shape(r, t, rope_length, rope_rate);
  return r;
}

}  // namespace antisway
