#include "antisway/control/controlled_stop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace antisway {
namespace {

bool usable(double limit) { return limit > 0.0 && std::isfinite(limit); }

// An upper bound on the stop's duration from (v, a): the acceleration back to zero, the speed
// it leaves shed at the acceleration limit, and both jerk ramps of that, doubled.
double stop_horizon(const ReferenceSample& r, const ReferenceLimits& l) {
  double h = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double A = l.max_acceleration[i], J = l.max_jerk[i], a = std::abs(r.acc[i]);
    h = std::max(h, a / J + (std::abs(r.vel[i]) + a * a / (2.0 * J)) / A + 2.0 * A / J);
  }
  return 2.0 * h + 1.0;
}

// Whether the stop passes zero speed before its end: only when the speed the acceleration alone
// reaches on its way to zero (v + a |a| / 2J) lies beyond zero from v (a hard deceleration).
// Otherwise the speed keeps its sign and the positions lie between the start and the rest.
bool reverses(const ReferenceSample& r, const ReferenceLimits& l) {
  for (int i = 0; i < 2; ++i) {
    const double v = r.vel[i], v_stop = v + r.acc[i] * std::abs(r.acc[i]) / (2.0 * l.max_jerk[i]);
    if (v * v_stop < 0.0) return true;
  }
  return false;
}

// The span of a reversing stop, from the positions at a fine grid over its horizon (the copy is
// already stopping; its samples move forward in time).
void extend_span(OnlineReference& stopping, double t, double horizon, StopPrediction& p) {
  constexpr int kSteps = 256;
  for (int k = 1; k < kSteps; ++k) {
    const Vec2 pos = stopping.sample(t + horizon * k / kSteps).pos;
    p.low = p.low.cwiseMin(pos);
    p.high = p.high.cwiseMax(pos);
  }
}

}  // namespace

double braking_distance(double speed, double A, double J) noexcept {
  const double v = std::abs(speed);
  if (!std::isfinite(v)) return std::numeric_limits<double>::quiet_NaN();
  if (!(A > 0.0) || !(J > 0.0)) return std::numeric_limits<double>::infinity();
  if (v >= A * A / J) return 0.5 * v * (v / A + A / J);
  return v * std::sqrt(v / J);
}

double braking_time(double speed, double A, double J) noexcept {
  const double v = std::abs(speed);
  if (!std::isfinite(v)) return std::numeric_limits<double>::quiet_NaN();
  if (!(A > 0.0) || !(J > 0.0)) return std::numeric_limits<double>::infinity();
  if (v >= A * A / J) return v / A + A / J;
  return 2.0 * std::sqrt(v / J);
}

StopPrediction predict_stop(const OnlineReference& ref, double t) noexcept {
  StopPrediction p;
  const ReferenceLimits& l = ref.limits();
  for (int i = 0; i < 2; ++i) {
    if (!usable(l.max_acceleration[i]) || !usable(l.max_jerk[i])) {
      p.rest = p.distance = p.low = p.high = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
      return p;
    }
  }
  OnlineReference copy = ref;
  const ReferenceSample now = copy.sample(t);
  copy.set_velocity(Vec2::Zero(), t);
  const double horizon = stop_horizon(now, l);
  p.low = p.high = now.pos;
  if (reverses(now, l)) {
    OnlineReference scan = copy;
    extend_span(scan, t, horizon, p);
  }
  p.rest = copy.sample(t + horizon).pos;
  p.distance = p.rest - now.pos;
  p.low = p.low.cwiseMin(p.rest);
  p.high = p.high.cwiseMax(p.rest);
  return p;
}

ReferenceResult controlled_stop(OnlineReference& ref, double t) noexcept {
  return ref.set_velocity(Vec2::Zero(), t);
}

}  // namespace antisway
