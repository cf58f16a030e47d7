#include "antisway/control/tde.hpp"

#include <cmath>

#include <algorithm>
#include <limits>

namespace antisway {

namespace {

// The mean over [0, t] and the value at t of a first-order lag from gap g (command - force) to
// the command c: force(s) = c - g exp(-s / lag).
DriveResponse lag_response(double c, double g, double lag, double t) noexcept {
  const double decay = -std::expm1(-t / lag);  // 1 - exp(-t / lag)
  return {c - g * (lag / t) * decay, c - g * (1.0 - decay)};
}

}  // namespace

DriveResponse drive_response(double start, double command, double lag, double rate, double T) noexcept {
  const double gap = command - start, dir = gap < 0.0 ? -1.0 : 1.0;
  // The ramp at the rate limit lasts until the gap is rate x lag (from then the lag is slower).
  const double ramp = rate < std::numeric_limits<double>::infinity() ? (std::abs(gap) - rate * lag) / rate : 0.0;
  if (!(ramp > 0.0)) {
    if (lag > 0.0) return lag_response(command, gap, lag, T);
    return {command, command};
  }
  if (ramp >= T) return {start + dir * rate * T / 2.0, start + dir * rate * T};
  // Ramp for `ramp` seconds, then the lag (or, without one, the command reached) for the rest.
  const double rest = T - ramp, ramp_area = start * ramp + dir * rate * ramp * ramp / 2.0;
  const DriveResponse tail = lag > 0.0 ? lag_response(command, dir * rate * lag, lag, rest) : DriveResponse{command, command};
  return {(ramp_area + tail.mean * rest) / T, tail.end};
}

double drive_band(double lag, double rate, double T) noexcept { return rate * (lag + T); }

Vec2 TdeBuffer::drive_force(const Measurement& m) const noexcept {
  Vec2 f = drive_end_;
  for (int i = 0; i < 2; ++i) {
    const double report = m.applied_force[i];
    if (drive_set_ && report == report) f[i] += report - drive_mean_[i];
  }
  return f;
}

Vec2 TdeBuffer::admissible(const Measurement& m, const Vec2& force) const noexcept {
  if (!drive_set_) return force;
  const Vec2 at = drive_force(m);
  Vec2 f = force;
  for (int i = 0; i < 2; ++i) {
    const double band = drive_band(drive_lag_[i], drive_rate_[i], period_);
    if (band < std::numeric_limits<double>::infinity()) f[i] = std::clamp(f[i], at[i] - band, at[i] + band);
  }
  return f;
}

void TdeBuffer::advance_drive(const Vec2& command) noexcept {
  if (!drive_set_) return;
  for (int i = 0; i < 2; ++i) {
    const DriveResponse r = drive_response(drive_end_[i], command[i], drive_lag_[i], drive_rate_[i], period_);
    drive_mean_[i] = r.mean;
    drive_end_[i] = r.end;
  }
}

Vec6 TdeBuffer::estimate(const Measurement& m) const noexcept {
  if (!primed_) return Vec6::Zero();
  const double h = period_ * gap_;
  if (method_ == AccelerationEstimate::kVelocityDifference) return (m.qd - qd_prev_) / h;
  if (history_ < 2) return Vec6::Zero();
  // Second difference on a possibly uneven grid (h_prev before the last sample, h after it).
  const double h_prev = period_ * gap_prev_;
  const Vec6 v_now = (m.q - q_prev_) / h, v_before = (q_prev_ - q_prev2_) / h_prev;
  return (v_now - v_before) * (2.0 / (h + h_prev));
}

void TdeBuffer::observe_time(double time) noexcept {
  if (!primed_) return;
  const double periods = (time - t_prev_) / period_;  // NaN when a time is unknown
  if (!(periods > 1.5)) return;
  const int n = periods < kMaxGap ? static_cast<int>(std::lround(periods)) : kMaxGap;
  if (n > gap_) gap_ = n;
}

void TdeBuffer::commit(const Measurement& m, const Vec2& applied_force, double time) noexcept {
  if (!primed_) {
    // First sample: the history is the initial measurement itself (a zero estimate next time
    // for the velocity difference; the position difference waits for a second sample).
    q_prev2_ = m.q;
    gap_prev_ = 1;
  } else {
    q_prev2_ = q_prev_;
    gap_prev_ = gap_;
  }
  q_prev_ = m.q;
  qd_prev_ = m.qd;
  drive_end_ = drive_force(m);  // the model corrected by this sample's report
  advance_drive(applied_force);
  force_prev_ = applied_force;
  t_prev_ = time;
  gap_ = 1;
  primed_ = true;
  if (history_ < 2) ++history_;
}

}  // namespace antisway
