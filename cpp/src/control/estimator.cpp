// The real-time part of the state estimator (estimator_design.cpp computes what it uses).
#include <algorithm>
#include <cmath>
#include <limits>

#include "antisway/control/estimator.hpp"

namespace antisway {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The force that acted over the last period: the drive's report where it gives one, else the
// force the host says was commanded.
double acting_force(const SensorReading& r, const Vec2& commanded, int axis) noexcept {
  return std::isfinite(r.force[axis]) ? r.force[axis] : commanded[axis];
}
}  // namespace

double& StateEstimator::reg_at(Axis& a, int c, int j) noexcept {
  const Channel& ch = a.ch[c];
  return a.reg[static_cast<std::size_t>(ch.reg - 7 + (a.head[c] + j - 1) % ch.latency)];
}

void StateEstimator::reset() noexcept {
  k_ = 0;
  started_ = false;
  last_.setConstant(kNaN);
  rate_.setZero();
  for (int& s : since_) s = 0;
  for (int& e : elapsed_) e = 0;
  for (Axis& a : axes_) {
    a.s.setZero();
    std::fill(a.reg.begin(), a.reg.end(), 0.0);
    for (int& h : a.head) h = 0;
  }
}

EstimatorStatus StateEstimator::update(const SensorReading& r, const Vec2& force, Estimate& out) noexcept {
  EstimatorStatus status = EstimatorStatus::kOk;
  out.stale = 0;
  for (int i = 0; i < 6; ++i) {
    if (!sensors_.is_measured(i)) continue;
    const bool fresh = (r.fresh >> i) & 1u, valid = std::isfinite(r.value[i]);
    if (fresh && valid) since_[i] = 0;
    else ++since_[i];
    if (fresh && !valid) status = EstimatorStatus::kCoasting;
    if (since_[i] > coast_limit_[i]) out.stale |= static_cast<std::uint8_t>(1u << i);
  }
  if (config_.kind == EstimatorKind::kDifference) update_difference(r, out);
  else update_kalman(r, force, out);
  started_ = true;
  ++k_;
  if (out.stale) {
    out.q.setConstant(kNaN);
    out.qd.setConstant(kNaN);
    status = EstimatorStatus::kFault;
  }
  out.status = status;
  return status;
}

EstimatorStatus StateEstimator::update_difference(const SensorReading& r, Estimate& out) noexcept {
  const double beta = config_.filter_time_constant > 0.0 ? -std::expm1(-T_ / config_.filter_time_constant) : 1.0;
  for (int i = 0; i < 6; ++i) {
    const double y = r.value[i];
    const bool use = ((r.fresh >> i) & 1u) && std::isfinite(y);
    if (started_) ++elapsed_[i];
    if (use) {
      // The difference spans the periods since the last valid sample (a slow or dropped sensor).
      if (std::isfinite(last_[i]) && elapsed_[i] > 0) rate_[i] += beta * ((y - last_[i]) / (elapsed_[i] * T_) - rate_[i]);
      last_[i] = y;
      elapsed_[i] = 0;
    }
    out.q[i] = std::isfinite(y) ? y : kNaN;
    out.qd[i] = rate_[i];
  }
  out.force.setConstant(kNaN);
  return EstimatorStatus::kOk;
}

EstimatorStatus StateEstimator::update_kalman(const SensorReading& r, const Vec2& force, Estimate& out) noexcept {
  const int phase = static_cast<int>(k_ % cycle_);
  for (int axis = 0; axis < 2; ++axis) {
    Axis& a = axes_[axis];
    if (!started_) {  // start from the first readings, at rest, with no unknown force
      a.s.setZero();
      for (int c = 0; c < 3; ++c) {
        const double y = r.value[a.ch[c].coord];
        a.s[a.ch[c].row] = std::isfinite(y) ? y : 0.0;
      }
      for (int c = 0; c < 3; ++c)
        for (int j = 1; a.ch[c].measured && j <= a.ch[c].latency; ++j) reg_at(a, c, j) = a.s[a.ch[c].row];
    } else {
      // Predict through the last period: the newest register takes the state it leaves.
      for (int c = 0; c < 3; ++c) {
        const Channel& ch = a.ch[c];
        if (!ch.measured || ch.latency == 0) continue;
        a.head[c] = (a.head[c] + ch.latency - 1) % ch.latency;
        reg_at(a, c, 1) = a.s[ch.row];
      }
      const double u = config_.input == EstimatorInput::kForce ? acting_force(r, force, axis) : 0.0;
      a.s = a.Phi * a.s + a.G * u;
    }
    // Correct with the fresh valid samples; a dropped one is left out (its gain column unused).
    double innovation[3] = {0.0, 0.0, 0.0};
    bool any = false;
    for (int c = 0; c < 3; ++c) {
      const Channel& ch = a.ch[c];
      const double y = r.value[ch.coord];
      if (!ch.measured || !((r.fresh >> ch.coord) & 1u) || !std::isfinite(y)) continue;
      innovation[c] = y - (ch.latency == 0 ? a.s[ch.row] : reg_at(a, c, ch.latency));
      any = true;
    }
    if (any) {
      // Indexed through the vector, not a pointer, so that a checked build (_GLIBCXX_ASSERTIONS)
      // stops a read past the table.
      const std::size_t base = static_cast<std::size_t>(phase) * a.n * 3;
      for (int i = 0; i < a.n; ++i) {
        const std::size_t k = base + static_cast<std::size_t>(i) * 3;
        const double dx = a.gain[k] * innovation[0] + a.gain[k + 1] * innovation[1] + a.gain[k + 2] * innovation[2];
        if (i < 7) {
          a.s[i] += dx;
          continue;
        }
        for (int c = 0; c < 3; ++c) {  // which channel's register state i is
          const Channel& ch = a.ch[c];
          if (ch.measured && i >= ch.reg && i < ch.reg + ch.latency) reg_at(a, c, i - ch.reg + 1) += dx;
        }
      }
    }
    for (int c = 0; c < 3; ++c) {
      out.q[a.ch[c].coord] = a.s[c];
      out.qd[a.ch[c].coord] = a.s[3 + c];
    }
    out.force[axis] = a.s[6];
  }
  return EstimatorStatus::kOk;
}

}  // namespace antisway
