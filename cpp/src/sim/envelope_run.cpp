#include "antisway/sim/envelope_run.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "antisway/control/sway_filter_controller.hpp"
#include "antisway/sim/simulation.hpp"

namespace antisway {
namespace {

// Without a hoist the planner's hoist limits are never used: a move that would lift is refused
// by the dry run. They only have to be finite for its construction.
HoistLimits planner_hoist_limits(const SimulationConfig& c) {
  if (!c.hoists()) return HoistLimits{1.0, 1.0};
  return HoistLimits{c.reference.limits.max_hoist_velocity, c.reference.limits.max_hoist_acceleration};
}

// The largest error of one channel's reading: its bias, half its resolution and three standard
// deviations of its noise (the estimator filters the noise; this bounds it from above).
double channel_error(const SensorConfig& s, int i) {
  return std::abs(s.bias[i]) + 0.5 * s.resolution[i] + 3.0 * s.noise_std[i];
}

// How far the payload the controller believes in may lie from the true one, horizontally: the
// trolley's position error and each swing angle's error times its length (the longest rope of
// the envelope). With ideal sensors 0.
double payload_uncertainty(const SimulationConfig& c) {
  if (c.sensors.ideal()) return 0.0;
  const double l1 = c.envelope.rope_length[1], l2 = c.plant.l2;
  const SensorConfig& s = c.sensors;
  const double ex = channel_error(s, kX) + l1 * channel_error(s, kTh1) + l2 * channel_error(s, kTh3);
  const double ey = channel_error(s, kY) + l1 * channel_error(s, kTh2) + l2 * channel_error(s, kTh4);
  return std::hypot(ex, ey);
}

// How far the trolley may run past its reference, per axis: a controller that damps the swing
// moves the trolley under the payload, up to its quasi-static offset (l1 + l2) a / g at the
// braking deceleration a (the longest rope the run can have), plus the position reading's error.
// Zero for limits that are not finite (the planner refuses those).
Vec2 trolley_allowance(const SimulationConfig& c) {
  double l1 = c.plant.l1;
  if (c.hoists()) l1 = std::max(l1, std::min(c.envelope.rope_length[1], c.hoist.params.max_rope_length));
  Vec2 d = Vec2::Zero();
  for (int i = 0; i < 2; ++i) {
    const double a = c.reference.limits.max_acceleration[i];
    if (!std::isfinite(a)) continue;
    d[i] = (l1 + c.plant.l2) * a / c.plant.g + (c.sensors.ideal() ? 0.0 : channel_error(c.sensors, i));
  }
  return d;
}

// The envelope the planner keeps: the travel limits less the trolley's allowance, so that the
// true trolley stays within them; the margin grown by the payload's uncertainty, so that the true
// payload keeps the margin where the estimate does.
EnvelopeConfig planned_envelope(const SimulationConfig& c) {
  EnvelopeConfig e = c.envelope;
  const Vec2 d = trolley_allowance(c);
  e.x += Vec2(d[0], -d[0]);
  e.y += Vec2(d[1], -d[1]);
  e.margin += payload_uncertainty(c);
  return e;
}

ConfigStatus check_allowance(const SimulationConfig& c) {
  const Vec2 d = trolley_allowance(c);
  const Vec2* lim[2] = {&c.envelope.x, &c.envelope.y};
  for (int i = 0; i < 2; ++i)
    if (!((*lim[i])[1] - (*lim[i])[0] > 2.0 * d[i]))
      return ConfigStatus::sentence("SimulationConfig", i == 0 ? "envelope.x" : "envelope.y",
                                    "must be wider than twice the trolley's stop allowance (" + format_value(d[i]) +
                                        " m: (l1 + l2) max_acceleration / g and the position reading's error)");
  return {};
}

EnvelopePlanner make_planner(const SimulationConfig& c, double T) {
  return EnvelopePlanner(planned_envelope(c), c.plant.l2, c.reference.limits, planner_hoist_limits(c), T);
}

std::string zone_name(int zone) { return "envelope.zones[" + std::to_string(zone) + "]"; }

// Why the planner refused a move, in words that name the envelope's fields.
std::string refusal(const EnvelopePlan& p, const EnvelopeConfig& e) {
  switch (p.result) {
    case EnvelopeResult::kOutsideTravel:
      return "its goal lies outside the travel limits envelope.x, envelope.y less the trolley's stop allowance (" +
             format_value(e.x[0]) + " .. " + format_value(e.x[1]) + ", " + format_value(e.y[0]) + " .. " +
             format_value(e.y[1]) + " m)";
    case EnvelopeResult::kOutsideRope: return "its rope_length lies outside envelope.rope_length";
    case EnvelopeResult::kGoalInZone:
      return "at its goal the payload would be within the margin (" + format_value(e.margin) +
             " m: envelope.margin and the sensors' uncertainty) of " + zone_name(p.zone);
    case EnvelopeResult::kCannotClear:
      return "its path crosses " + zone_name(p.zone) + " and clearing it needs a rope of " +
             format_value(p.rope_length) + " m, below envelope.rope_length's minimum " +
             format_value(e.rope_length[0]) + " m";
    case EnvelopeResult::kHoistMoving: return "it comes while a lift or lowering of the previous move runs";
    case EnvelopeResult::kNotAtRest: return "it must lift over " + zone_name(p.zone) + " but the trolley is moving";
    default: return std::string("the planner refused it (") + to_string(p.result) + ")";
  }
}

ConfigStatus refuse_move(std::size_t k, const std::string& why) {
  return ConfigStatus::sentence("SimulationConfig", "reference.moves[" + std::to_string(k) + "]",
                                "is refused by the envelope: " + why);
}

ConfigStatus check_start(EnvelopePlanner& p, const SimulationConfig& c) {
  switch (p.reset(c.reference.start, c.plant.l1, 0.0)) {
    case EnvelopeResult::kOk: return {};
    case EnvelopeResult::kOutsideRope:
      return ConfigStatus::violation("SimulationConfig", "plant.l1", c.plant.l1,
                                     "within envelope.rope_length [" + format_value(c.envelope.rope_length[0]) + ", " +
                                         format_value(c.envelope.rope_length[1]) + "] m (the rope's start)");
    case EnvelopeResult::kGoalInZone:
      return ConfigStatus::sentence("SimulationConfig", "reference.start",
                                    "puts the payload (rope at plant.l1) within envelope.margin of a zone");
    default:
      return ConfigStatus::sentence("SimulationConfig", "reference.start",
                                    "must lie within the travel limits envelope.x, envelope.y less the trolley's "
                                    "stop allowance");
  }
}

// One move of the dry run: what the loop will give the planner at that sample.
ConfigStatus check_move(EnvelopePlanner& p, const SimulationConfig& c, std::size_t k, double t, double rope_now) {
  const Move& mv = c.reference.moves[k];
  if (!std::isnan(mv.duration[0]) || !std::isnan(mv.duration[1]))
    return refuse_move(k, "its duration must not be given (NaN): the planner derives it within reference.limits");
  const EnvelopePlan plan = p.move_to(mv.goal, mv.rope_length, t);
  if (plan.result != EnvelopeResult::kOk) return refuse_move(k, refusal(plan, p.envelope()));
  if (plan.rope_length < rope_now && !c.hoists())
    return refuse_move(k, "its path crosses " + zone_name(plan.zone) + " and must lift the payload to a rope of " +
                              format_value(plan.rope_length) + " m, but the run has no hoist (hoist.enabled)");
  return {};
}

}  // namespace

bool envelope_in_use(const EnvelopeConfig& e) noexcept {
  const EnvelopeConfig d;
  return !e.zones.empty() || e.x != d.x || e.y != d.y || e.rope_length != d.rope_length;
}

ConfigStatus check_envelope_run(const SimulationConfig& config, double T) {
  if (!envelope_in_use(config.envelope)) return {};
  if (auto s = config.envelope.validate(); !s.ok()) return s;
  if (auto s = check_allowance(config); !s.ok()) return s;
  std::optional<EnvelopePlanner> planner;
  try {
    planner.emplace(make_planner(config, T));
  } catch (const ConfigError& e) {
    return e.status();
  }
  if (auto s = check_start(*planner, config); !s.ok()) return s;
  const auto& moves = config.reference.moves;
  const std::int64_t samples = config.num_samples(T);
  double rope_now = config.plant.l1;
  std::size_t next = 0;
  for (std::int64_t k = 0; k < samples && next < moves.size(); ++k) {
    const double t = static_cast<double>(k) * T;
    for (; next < moves.size() && moves[next].at <= t + 1e-9 * T; ++next)
      if (auto s = check_move(*planner, config, next, t, rope_now); !s.ok()) return s;
    rope_now = planner->sample(t).hoist.length;
  }
  return {};
}

EnvelopeRun::EnvelopeRun(const SimulationConfig& config, double T) : config_(config) {
  if (envelope_in_use(config.envelope)) planner_.emplace(make_planner(config, T));
}

EnvelopeRun::~EnvelopeRun() {
  if (guarded_) guarded_->guard_with(nullptr);
}

void EnvelopeRun::bind(Controller& controller) noexcept {
  if (!planner_) return;
  guarded_ = dynamic_cast<SwayFilterController*>(&controller);
  if (guarded_) guarded_->guard_with(&*planner_);
}

std::int64_t EnvelopeRun::guard_stops() const noexcept {
  if (!planner_) return 0;
  return planner_->guard_stops() + (guarded_ ? guarded_->guard_stops() : 0);
}

void EnvelopeRun::reset() noexcept {
  if (!planner_) return;
  planner_->reset(config_.reference.start, config_.plant.l1, 0.0);
  last_ = EnvelopeSample{};
  last_.trolley.pos = config_.reference.start;
  last_.hoist.length = config_.plant.l1;
}

// The dry run accepted every move at this very sample, so the planner takes it here too.
void EnvelopeRun::apply(const Move& mv, double t, SimulationSummary& summary) noexcept {
  if (planner_ && planner_->move_to(mv.goal, mv.rope_length, t).result == EnvelopeResult::kOk) ++summary.moves_applied;
}

EnvelopeResult EnvelopeRun::jog(const Vec2& velocity, double t) noexcept {
  return planner_ ? planner_->jog(velocity, t) : EnvelopeResult::kGeneratorRefused;
}

EnvelopeResult EnvelopeRun::stop(double t) noexcept {
  return planner_ ? planner_->stop(t) : EnvelopeResult::kGeneratorRefused;
}

const ReferenceSample& EnvelopeRun::sample(double t) noexcept {
  if (planner_) last_ = planner_->sample(t);
  return last_.trolley;
}

}  // namespace antisway
