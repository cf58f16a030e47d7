#include "antisway/control/tde.hpp"

#include <cmath>

#include <algorithm>

namespace antisway {

Vec2 report_weight(const Vec2& gamma) noexcept {
  return Vec2(std::min(1.0, kReportWeightPerLag * gamma[0]), std::min(1.0, kReportWeightPerLag * gamma[1]));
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
  force_prev_ = applied_force;
  t_prev_ = time;
  gap_ = 1;
  primed_ = true;
  if (history_ < 2) ++history_;
}

}  // namespace antisway
