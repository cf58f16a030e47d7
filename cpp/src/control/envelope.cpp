#include "antisway/control/envelope.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "antisway/control/controlled_stop.hpp"

namespace antisway {
namespace {

// Heights and lengths closer than this count as equal (the lift plans the rope exactly to the
// margin above a zone's top).
constexpr double kTolerance = 1e-9;

ConfigStatus check_interval(const char* owner, const std::string& field, const Vec2& v) {
  if (v[0] < v[1]) return {};
  return ConfigStatus::sentence(owner, field,
                                "must be [min, max] with min < max, got [" + format_value(v[0]) + ", " +
                                    format_value(v[1]) + "]");
}

// The gap per axis between the box [low, high] and the zone's rectangle (0 where they overlap).
Vec2 box_gap(const EnvelopeZone& z, const Vec2& low, const Vec2& high) {
  return Vec2(std::max({z.x[0] - high[0], 0.0, low[0] - z.x[1]}), std::max({z.y[0] - high[1], 0.0, low[1] - z.y[1]}));
}

double point_rect_distance(const EnvelopeZone& z, const Vec2& p) { return box_gap(z, p, p).norm(); }

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + s * d - p).norm();
}

// Whether the segment a-b meets the rectangle (Liang-Barsky clipping).
bool segment_meets_rect(const EnvelopeZone& z, const Vec2& a, const Vec2& b) {
  double lo = 0.0, hi = 1.0;
  const Vec2 d = b - a;
  const double bounds[2][2] = {{z.x[0], z.x[1]}, {z.y[0], z.y[1]}};
  for (int i = 0; i < 2; ++i) {
    if (d[i] == 0.0) {
      if (a[i] < bounds[i][0] || a[i] > bounds[i][1]) return false;
      continue;
    }
    double s0 = (bounds[i][0] - a[i]) / d[i], s1 = (bounds[i][1] - a[i]) / d[i];
    if (s0 > s1) std::swap(s0, s1);
    lo = std::max(lo, s0);
    hi = std::min(hi, s1);
    if (lo > hi) return false;
  }
  return true;
}

double segment_rect_distance(const EnvelopeZone& z, const Vec2& a, const Vec2& b) {
  if (segment_meets_rect(z, a, b)) return 0.0;
  double d = std::min(point_rect_distance(z, a), point_rect_distance(z, b));
  for (double cx : {z.x[0], z.x[1]})
    for (double cy : {z.y[0], z.y[1]}) d = std::min(d, point_segment_distance(Vec2(cx, cy), a, b));
  return d;
}

// Whether the payload at this rope length hangs below the zone's top plus the clearance.
bool below_top(const EnvelopeZone& z, double rope_length, double rigging, double clearance) {
  return -(rope_length + rigging) < z.z_top + clearance - kTolerance;
}

double swing_radius(double rope_length, double rigging, double swing_allowance) {
  return (rope_length + rigging) * std::sin(swing_allowance);
}

bool at_rest(const ReferenceSample& r) { return r.vel.isZero(0.0) && r.acc.isZero(0.0); }

}  // namespace

const char* to_string(EnvelopeResult r) noexcept {
  switch (r) {
    case EnvelopeResult::kOk: return "ok";
    case EnvelopeResult::kNonFinite: return "non_finite";
    case EnvelopeResult::kOutsideTravel: return "outside_travel";
    case EnvelopeResult::kOutsideRope: return "outside_rope";
    case EnvelopeResult::kGoalInZone: return "goal_in_zone";
    case EnvelopeResult::kCannotClear: return "cannot_clear";
    case EnvelopeResult::kHoistMoving: return "hoist_moving";
    case EnvelopeResult::kNotAtRest: return "not_at_rest";
    case EnvelopeResult::kGeneratorRefused: return "generator_refused";
  }
  return "ok";
}

const char* to_string(EnvelopePhase p) noexcept {
  switch (p) {
    case EnvelopePhase::kIdle: return "idle";
    case EnvelopePhase::kLift: return "lift";
    case EnvelopePhase::kTravel: return "travel";
    case EnvelopePhase::kLower: return "lower";
    case EnvelopePhase::kJog: return "jog";
    case EnvelopePhase::kStopping: return "stopping";
  }
  return "idle";
}

template <>
const FieldTable<EnvelopeZone>& fields<EnvelopeZone>() {
  using Z = EnvelopeZone;
  const Range position = Range::closed(-kMaxAbsPosition, kMaxAbsPosition);
  static const FieldTable<EnvelopeZone> table{
      "EnvelopeZone",
      "A no-go zone: x in [a, b], y in [c, d], everything below z_top (z up, rail at 0).",
      {
          real_field<&Z::x>("x", "m", position, "[a, b] of the zone along x, a < b"),
          real_field<&Z::y>("y", "m", position, "[c, d] of the zone along y, c < d"),
          real_field<&Z::z_top>("z_top", "m", position, "top of the zone (z up, the rail at 0)"),
      }};
  return table;
}

ConfigStatus EnvelopeZone::validate() const {
  ConfigStatus s = check_fields(*this);
  if (s.ok()) s = check_interval("EnvelopeZone", "x", x);
  if (s.ok()) s = check_interval("EnvelopeZone", "y", y);
  return s;
}

template <>
const FieldTable<EnvelopeConfig>& fields<EnvelopeConfig>() {
  using E = EnvelopeConfig;
  static const FieldTable<EnvelopeConfig> table{
      "EnvelopeConfig",
      "The crane's envelope: travel limits, rope range, clearance and swing allowance of the no-go zones.",
      {
          real_field<&E::x>("x", "m", Range::closed(-kMaxAbsPosition, kMaxAbsPosition), "travel limits [min, max] along x"),
          real_field<&E::y>("y", "m", Range::closed(-kMaxAbsPosition, kMaxAbsPosition), "travel limits [min, max] along y"),
          real_field<&E::rope_length>("rope_length", "m", Range::open_closed(0.0, 1e3), "hook rope range [min, max]"),
          real_field<&E::margin>("margin", "m", Range::closed(0.0, 100.0), "clearance kept from every zone"),
          real_field<&E::swing_allowance>("swing_allowance", "rad", Range::closed(0.0, 0.5),
                                          "swing angle allowed for beside a zone"),
      }};
  return table;
}

ConfigStatus EnvelopeConfig::validate() const {
  ConfigStatus s = check_fields(*this);
  if (s.ok()) s = check_interval("EnvelopeConfig", "x", x);
  if (s.ok()) s = check_interval("EnvelopeConfig", "y", y);
  if (s.ok()) s = check_interval("EnvelopeConfig", "rope_length", rope_length);
  if (!s.ok()) return s;
  if (zones.size() > static_cast<std::size_t>(kMaxZones))
    return ConfigStatus::violation("EnvelopeConfig", "zones", static_cast<double>(zones.size()),
                                   "at most " + std::to_string(kMaxZones) + " zones");
  for (std::size_t k = 0; k < zones.size(); ++k) {
    ConfigStatus z = zones[k].validate();
    if (!z.ok()) {
      const std::string prefix = "EnvelopeConfig.zones[" + std::to_string(k) + "].";
      z.message = prefix + z.message.substr(std::string("EnvelopeZone.").size());
      z.owner = "EnvelopeConfig";
      z.field = prefix.substr(std::string("EnvelopeConfig.").size()) + z.field;
      return z;
    }
  }
  return {};
}

bool payload_in_zone(const EnvelopeZone& z, const Vec2& trolley, double rope_length, double rigging,
                     double swing_allowance, double clearance) noexcept {
  if (!below_top(z, rope_length, rigging, clearance)) return false;
  const Vec2 gap = box_gap(z, trolley, trolley);
  if (gap.isZero(0.0)) return true;
  return gap.norm() < swing_radius(rope_length, rigging, swing_allowance) + clearance - kTolerance;
}

namespace {

ConfigStatus check_planner_limits(const ReferenceLimits& trolley, const HoistLimits& hoist, double rigging,
                                  double period) {
  ConfigStatus s = trolley.validate();
  if (!s.ok()) return s;
  s = hoist.validate();
  if (!s.ok()) return s;
  const char* names[3] = {"max_velocity", "max_acceleration", "max_jerk"};
  const Vec2* values[3] = {&trolley.max_velocity, &trolley.max_acceleration, &trolley.max_jerk};
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 2; ++i)
      if (!std::isfinite((*values[k])[i]))
        return ConfigStatus::violation("ReferenceLimits", std::string(names[k]) + "[" + std::to_string(i) + "]",
                                       (*values[k])[i], "finite for the envelope's guard (it stops with it)");
  if (!std::isfinite(hoist.max_hoist_velocity) || !std::isfinite(hoist.max_hoist_acceleration))
    return ConfigStatus::sentence("HoistLimits", "max_hoist_velocity, max_hoist_acceleration",
                                  "must be finite for the envelope's lifts");
  if (!(rigging >= 0.0 && rigging < 1e3))
    return ConfigStatus::violation("EnvelopePlanner", "rigging", rigging, "in [0, 1000)");
  if (!(period > 0.0 && period <= 1.0))
    return ConfigStatus::violation("EnvelopePlanner", "period", period, "in (0, 1]");
  return {};
}

HoistParams hoist_range(const EnvelopeConfig& e) {
  HoistParams h;
  h.min_rope_length = e.rope_length[0];
  h.max_rope_length = e.rope_length[1];
  return h;
}

}  // namespace

EnvelopePlanner::EnvelopePlanner(const EnvelopeConfig& envelope, double rigging, const ReferenceLimits& trolley,
                                 const HoistLimits& hoist, double period)
    : envelope_(envelope), rigging_(rigging), period_(period), trolley_(trolley),
      hoist_((throw_if(envelope.validate()), hoist_range(envelope)), hoist) {
  throw_if(check_planner_limits(trolley, hoist, rigging, period));
  zone_count_ = static_cast<int>(envelope_.zones.size());
  for (int k = 0; k < zone_count_; ++k) zones_[k] = envelope_.zones[k];
  reset(Vec2(0.5 * (envelope_.x[0] + envelope_.x[1]), 0.5 * (envelope_.y[0] + envelope_.y[1])),
        envelope_.rope_length[0], 0.0);
}

int EnvelopePlanner::zone_at(const Vec2& trolley, double rope_length, double clearance) const noexcept {
  for (int k = 0; k < zone_count_; ++k)
    if (payload_in_zone(zones_[k], trolley, rope_length, rigging_, envelope_.swing_allowance, clearance)) return k;
  return -1;
}

bool EnvelopePlanner::within_travel(const Vec2& low, const Vec2& high) const noexcept {
  return low[0] >= envelope_.x[0] && high[0] <= envelope_.x[1] && low[1] >= envelope_.y[0] && high[1] <= envelope_.y[1];
}

bool EnvelopePlanner::span_clear(const Vec2& low, const Vec2& high, double rope_length) const noexcept {
  const double reach = swing_radius(rope_length, rigging_, envelope_.swing_allowance) + envelope_.margin;
  for (int k = 0; k < zone_count_; ++k) {
    if (!below_top(zones_[k], rope_length, rigging_, envelope_.margin)) continue;
    const Vec2 gap = box_gap(zones_[k], low, high);
    if (gap.isZero(0.0) || gap.norm() < reach - kTolerance) return false;
  }
  return true;
}

bool EnvelopePlanner::allows(const Vec2& from, const Vec2& low, const Vec2& high) const noexcept {
  const Vec2 lo(std::min(envelope_.x[0], from[0]), std::min(envelope_.y[0], from[1]));
  const Vec2 hi(std::max(envelope_.x[1], from[0]), std::max(envelope_.y[1], from[1]));
  if (!(low[0] >= lo[0] && low[1] >= lo[1] && high[0] <= hi[0] && high[1] <= hi[1])) return false;
  const double reach = swing_radius(rope_now_, rigging_, envelope_.swing_allowance) + envelope_.margin;
  for (int k = 0; k < zone_count_; ++k) {
    if (!below_top(zones_[k], rope_now_, rigging_, envelope_.margin)) continue;
    const double gap = box_gap(zones_[k], low, high).norm();
    if (gap < reach - kTolerance && gap < box_gap(zones_[k], from, from).norm()) return false;
  }
  return true;
}

int EnvelopePlanner::first_crossed(const Vec2& from, const Vec2& to, double rope_length) const noexcept {
  const double reach = swing_radius(rope_length, rigging_, envelope_.swing_allowance) + envelope_.margin;
  for (int k = 0; k < zone_count_; ++k) {
    if (!below_top(zones_[k], rope_length, rigging_, envelope_.margin)) continue;
    if (segment_rect_distance(zones_[k], from, to) < reach - kTolerance) return k;
  }
  return -1;
}

// The rope length the travel from -> goal runs at: the current one if the path is clear, else
// the longest that hangs the payload `margin` above every zone the path crosses.
EnvelopePlan EnvelopePlanner::lift_plan(const Vec2& from, const Vec2& goal, double rope_now) const noexcept {
  EnvelopePlan plan;
  plan.rope_length = rope_now;
  const double reach = swing_radius(rope_now, rigging_, envelope_.swing_allowance) + envelope_.margin;
  for (int k = 0; k < zone_count_; ++k) {
    const EnvelopeZone& z = zones_[k];
    if (!below_top(z, rope_now, rigging_, envelope_.margin)) continue;
    if (!(segment_rect_distance(z, from, goal) < reach - kTolerance)) continue;
    const double needed = -z.z_top - envelope_.margin - rigging_;
    if (needed < envelope_.rope_length[0]) return EnvelopePlan{EnvelopeResult::kCannotClear, k, needed};
    if (needed < plan.rope_length) {
      plan.rope_length = needed;
      plan.zone = k;
    }
  }
  return plan;
}

EnvelopeResult EnvelopePlanner::reset(const Vec2& position, double rope_length, double t) noexcept {
  if (!position.allFinite() || !std::isfinite(rope_length) || !std::isfinite(t)) return EnvelopeResult::kNonFinite;
  if (!within_travel(position, position)) return EnvelopeResult::kOutsideTravel;
  if (!(rope_length >= envelope_.rope_length[0] && rope_length <= envelope_.rope_length[1]))
    return EnvelopeResult::kOutsideRope;
  if (zone_at(position, rope_length, envelope_.margin) >= 0) return EnvelopeResult::kGoalInZone;
  trolley_.reset(position, t);
  hoist_.reset(rope_length, t);
  rope_now_ = travel_rope_ = goal_rope_ = rope_length;
  goal_ = position;
  phase_ = EnvelopePhase::kIdle;
  return EnvelopeResult::kOk;
}

EnvelopePlan EnvelopePlanner::move_to(const Vec2& goal, double rope_length, double t) noexcept {
  if (phase_ == EnvelopePhase::kLift || phase_ == EnvelopePhase::kLower) return EnvelopePlan{EnvelopeResult::kHoistMoving};
  if (!goal.allFinite() || std::isinf(rope_length) || !std::isfinite(t)) return EnvelopePlan{EnvelopeResult::kNonFinite};
  if (!within_travel(goal, goal)) return EnvelopePlan{EnvelopeResult::kOutsideTravel};
  const double goal_rope = std::isnan(rope_length) ? rope_now_ : rope_length;
  if (!(goal_rope >= envelope_.rope_length[0] && goal_rope <= envelope_.rope_length[1]))
    return EnvelopePlan{EnvelopeResult::kOutsideRope};
  const ReferenceSample now = trolley_.sample(t);
  EnvelopePlan plan = lift_plan(now.pos, goal, rope_now_);
  if (plan.result != EnvelopeResult::kOk) return plan;
  const int at_goal = zone_at(goal, std::max(plan.rope_length, goal_rope), envelope_.margin);
  if (at_goal >= 0) return EnvelopePlan{EnvelopeResult::kGoalInZone, at_goal, goal_rope};
  const bool lifts = plan.rope_length < rope_now_;
  if (lifts && !at_rest(now)) return EnvelopePlan{EnvelopeResult::kNotAtRest, plan.zone, plan.rope_length};
  goal_ = goal;
  goal_rope_ = goal_rope;
  travel_rope_ = plan.rope_length;
  if (lifts) {
    if (hoist_.set_goal(travel_rope_, t) > HoistReferenceResult::kLimited)
      return EnvelopePlan{EnvelopeResult::kGeneratorRefused, plan.zone, plan.rope_length};
    phase_ = EnvelopePhase::kLift;
    return plan;
  }
  plan.result = start_travel(t);
  return plan;
}

// The travel to goal_: both axes on one quintic of the longer axis' shortest duration, so that
// from rest the path is the straight segment the zones were checked against.
EnvelopeResult EnvelopePlanner::start_travel(double t) noexcept {
  const ReferenceSample now = trolley_.sample(t);
  const ReferenceLimits& l = trolley_.limits();
  double duration = 0.0;
  for (int i = 0; i < 2; ++i) {
    bool met = false;
    duration = std::max(duration, quintic_duration(now.pos[i], now.vel[i], now.acc[i], goal_[i], l.max_velocity[i],
                                                   l.max_acceleration[i], met));
  }
  straight_from_rest_ = at_rest(now);
  if (!(duration > 0.0)) {  // already there, at rest
    phase_ = EnvelopePhase::kTravel;
    return EnvelopeResult::kOk;
  }
  if (trolley_.set_goal(goal_, t, Vec2::Constant(duration)) > ReferenceResult::kLimited)
    return EnvelopeResult::kGeneratorRefused;
  phase_ = EnvelopePhase::kTravel;
  return EnvelopeResult::kOk;
}

EnvelopeResult EnvelopePlanner::jog(const Vec2& velocity, double t) noexcept {
  if (phase_ == EnvelopePhase::kLift || phase_ == EnvelopePhase::kLower) return EnvelopeResult::kHoistMoving;
  if (!velocity.allFinite() || !std::isfinite(t)) return EnvelopeResult::kNonFinite;
  if (trolley_.set_velocity(velocity, t) > ReferenceResult::kLimited) return EnvelopeResult::kGeneratorRefused;
  phase_ = velocity.isZero(0.0) ? EnvelopePhase::kStopping : EnvelopePhase::kJog;
  return EnvelopeResult::kOk;
}

EnvelopeResult EnvelopePlanner::stop(double t) noexcept {
  if (!std::isfinite(t)) return EnvelopeResult::kNonFinite;
  if (controlled_stop(trolley_, t) > ReferenceResult::kLimited) return EnvelopeResult::kGeneratorRefused;
  // A lift or a lowering in progress runs to its end (the hoist's path was checked); no travel follows.
  if (phase_ == EnvelopePhase::kLift) goal_ = trolley_.sample(t).pos;
  if (phase_ != EnvelopePhase::kLift && phase_ != EnvelopePhase::kLower) phase_ = EnvelopePhase::kStopping;
  return EnvelopeResult::kOk;
}

void EnvelopePlanner::advance_phase(double t) noexcept {
  switch (phase_) {
    case EnvelopePhase::kLift:
      if (t >= hoist_.move_end() && start_travel(t) != EnvelopeResult::kOk) phase_ = EnvelopePhase::kStopping;
      return;
    case EnvelopePhase::kTravel:
      if (t < std::max(trolley_.move_end(0), trolley_.move_end(1))) return;
      if (std::abs(goal_rope_ - travel_rope_) > kTolerance && hoist_.set_goal(goal_rope_, t) <= HoistReferenceResult::kLimited)
        phase_ = EnvelopePhase::kLower;
      else
        phase_ = EnvelopePhase::kIdle;
      return;
    case EnvelopePhase::kLower:
      if (t >= hoist_.move_end()) phase_ = EnvelopePhase::kIdle;
      return;
    default: return;
  }
}

// From the state one period ahead under the current plan, where would a stop take the trolley?
// If that span leaves the envelope, stop now: the stop from now was found safe a period ago.
bool EnvelopePlanner::guard(double t) noexcept {
  const bool checked = phase_ == EnvelopePhase::kTravel && straight_from_rest_;
  if (checked || (phase_ != EnvelopePhase::kJog && phase_ != EnvelopePhase::kTravel)) return false;
  OnlineReference ahead = trolley_;
  const Vec2 now = ahead.sample(t).pos;
  ahead.sample(t + period_);
  const StopPrediction stop = predict_stop(ahead, t + period_);
  const Vec2 low = stop.low.cwiseMin(now), high = stop.high.cwiseMax(now);
  if (within_travel(low, high) && span_clear(low, high, rope_now_)) return false;
  controlled_stop(trolley_, t);
  phase_ = EnvelopePhase::kStopping;
  ++guard_stops_;
  return true;
}

EnvelopeSample EnvelopePlanner::sample(double t) noexcept {
  EnvelopeSample s;
  advance_phase(t);
  s.guard_stop = guard(t);
  s.trolley = trolley_.sample(t);
  s.hoist = hoist_.sample(t);
  rope_now_ = s.hoist.length;
  if (phase_ == EnvelopePhase::kStopping && at_rest(s.trolley)) phase_ = EnvelopePhase::kIdle;
  s.phase = phase_;
  return s;
}

}  // namespace antisway
