#include "antisway/control/controlled_stop.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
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

using Phasor = std::complex<double>;
constexpr int kPhasorSteps = 512;
constexpr double kTwoPi = 6.28318530717958647692;

// The phasor integral a(s) exp(i w s) ds of the unit rest-to-rest quintic of duration T
// (a = (60 u - 180 u^2 + 120 u^3) / T^2, u = s / T), by the midpoint rule.
Phasor unit_quintic_phasor(double T, double w) {
  Phasor sum = 0.0;
  const double ds = T / kPhasorSteps;
  for (int k = 0; k < kPhasorSteps; ++k) {
    const double u = (k + 0.5) / kPhasorSteps;
    const double a = (60.0 * u - 180.0 * u * u + 120.0 * u * u * u) / (T * T);
    sum += a * std::polar(1.0, w * u * T);
  }
  return sum * ds;
}

// The shortest duration of a quintic by |d| within the limits: its peaks are 15/8 |d| / T,
// 10 / sqrt(3) |d| / T^2 and 60 |d| / T^3.
double quintic_min_duration(double d, double V, double A, double J) {
  const double m = std::abs(d);
  return std::max({15.0 / 8.0 * m / V, std::sqrt(10.0 / std::sqrt(3.0) * m / A), std::cbrt(60.0 * m / J)});
}

// The move back of one axis for the residual phasor S (the smallest fixed point of
// |d| = |S| / |P(T)|, T = T_min(|d|), iterated from below); false without one.
bool move_back(Phasor S, double w, double V, double A, double J, double& d, double& T) {
  if (!(std::abs(S) > 0.0)) return false;
  T = 0.0;
  for (int it = 0; it < 64; ++it) {
    const double p = std::abs(unit_quintic_phasor(std::max(T, 1e-3), w));
    if (!(p > 0.0)) return false;
    const double next = quintic_min_duration(std::abs(S) / p, V, A, J);
    if (std::abs(next - T) <= 1e-9 * next) {
      T = next;
      d = std::abs(S) / p;
      return true;
    }
    T = next;
  }
  return false;
}

}  // namespace

StopBackPlan plan_stop_back(const OnlineReference& stopping, double t, double w) noexcept {
  StopBackPlan plan;
  const ReferenceLimits& l = stopping.limits();
  if (!(w > 0.0) || !std::isfinite(w)) return plan;
  for (int i = 0; i < 2; ++i)
    if (!usable(l.max_acceleration[i]) || !usable(l.max_jerk[i])) return plan;
  OnlineReference copy = stopping;
  const ReferenceSample now = copy.sample(t);
  const double horizon = stop_horizon(now, l);
  // The braking's phasor per axis, and where and when it comes to rest.
  Phasor S[2] = {0.0, 0.0};
  const double dt = horizon / kPhasorSteps;
  double rest_time = t;
  for (int k = 0; k < kPhasorSteps; ++k) {
    const double tk = t + (k + 0.5) * dt;
    const ReferenceSample r = copy.sample(tk);
    for (int i = 0; i < 2; ++i) {
      S[i] += r.acc[i] * std::polar(1.0, w * tk) * dt;
      if (r.vel[i] != 0.0 || r.acc[i] != 0.0) rest_time = tk + dt;
    }
  }
  plan.rest = copy.sample(t + horizon).pos;
  plan.rest_time = rest_time;
  const double period = kTwoPi / w;
  for (int i = 0; i < 2; ++i) {
    const double travel = plan.rest[i] - now.pos[i];
    double d = 0.0, T = 0.0;
    // The swing (w / g) |S| and the move's cancel in the same units: d = |S| / |P(T)|.
    if (travel == 0.0 || !move_back(S[i], w, l.max_velocity[i], l.max_acceleration[i], l.max_jerk[i], d, T)) continue;
    const double signed_d = travel > 0.0 ? -d : d;
    // d P(T) exp(i w at) = -S: the start's phase.
    const double phase = std::arg(-S[i] / (signed_d * unit_quintic_phasor(T, w)));
    const double wait = std::fmod(std::fmod(phase - w * rest_time, kTwoPi) + kTwoPi, kTwoPi) / w;
    plan.axis[i] = true;
    plan.at[i] = rest_time + std::min(wait, period);
    plan.goal[i] = plan.rest[i] + signed_d;
    plan.duration[i] = T;
  }
  return plan;
}

void SlowSwingReference::begin(const CraneParams& p, double l1, double t) noexcept {
  const double L1 = std::isfinite(l1) ? l1 : p.l1, mA = p.m1 + p.m2;
  const double M11 = mA * L1 * L1, M12 = p.m2 * L1 * p.l2, M22 = p.m2 * p.l2 * p.l2;
  const double K11 = mA * p.g * L1, K22 = p.m2 * p.g * p.l2;
  // Slow frequency from the characteristic polynomial det(K - w^2 M) = 0, the smaller root.
  const double a = M11 * M22 - M12 * M12, bq = -(K11 * M22 + K22 * M11), c = K11 * K22;
  const double disc = std::sqrt(bq * bq - 4.0 * a * c);
  const double w2 = 2.0 * c / (-bq + disc);  // the smaller root, without cancellation
  w_ = std::sqrt(w2);
  phi_ = Vec2(1.0, (K11 - w2 * M11) / (w2 * M12));
  const double modal_mass = M11 + 2.0 * M12 * phi_[1] + M22 * phi_[1] * phi_[1];
  b_ = (mA * L1 + p.m2 * p.l2 * phi_[1]) / modal_mass;
  eta_.setZero();
  eta_rate_.setZero();
  acc_.setZero();
  t_ = t;
  active_ = std::isfinite(w_) && w_ > 0.0 && std::isfinite(b_);
}

void SlowSwingReference::advance(const Vec2& acc, double t, ReferenceSample& r) noexcept {
  if (!active_) return;
  const double h = t - t_;
  if (h > 0.0) {
    const double cw = std::cos(w_ * h), sw = std::sin(w_ * h);
    for (int i = 0; i < 2; ++i) {
      const double rest = -b_ * acc_[i] / (w_ * w_), e = eta_[i] - rest;
      eta_[i] = rest + e * cw + eta_rate_[i] / w_ * sw;
      eta_rate_[i] = -e * w_ * sw + eta_rate_[i] * cw;
    }
    t_ = t;
  }
  acc_ = acc;
  for (int i = 0; i < 2; ++i) {
    r.swing_angle[i] = phi_[0] * eta_[i];      // hook, axis i (q[2 + i])
    r.swing_angle[2 + i] = phi_[1] * eta_[i];  // payload, axis i (q[4 + i])
    r.swing_rate[i] = phi_[0] * eta_rate_[i];
    r.swing_rate[2 + i] = phi_[1] * eta_rate_[i];
  }
}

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
    if (!usable(l.max_acceleration[i]) || !usable(l.max_jerk[i]) || !std::isfinite(t)) {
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
