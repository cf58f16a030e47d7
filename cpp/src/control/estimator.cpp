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
  rope_.reset();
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
  return update(r, force, std::numeric_limits<double>::quiet_NaN(), out);
}

void StateEstimator::schedule_axis(Axis& a, const RopeGridPoint& at, int phase) noexcept {
  const double w = at.weight, v = 1.0 - w;
  const std::size_t lo = static_cast<std::size_t>(at.index), hi = lo + 1;
  for (std::size_t i = 0; i < 49; ++i) a.Phi_now.data()[i] = v * a.rope_phi[lo * 49 + i] + w * a.rope_phi[hi * 49 + i];
  for (std::size_t i = 0; i < 7; ++i) a.G_now[static_cast<Eigen::Index>(i)] = v * a.rope_g[lo * 7 + i] + w * a.rope_g[hi * 7 + i];
  const std::size_t table = static_cast<std::size_t>(cycle_) * a.n * 3, row = static_cast<std::size_t>(phase) * a.n * 3;
  for (std::size_t i = 0; i < a.gain_now.size(); ++i)
    a.gain_now[i] = v * a.rope_gain[lo * table + row + i] + w * a.rope_gain[hi * table + row + i];
}

EstimatorStatus StateEstimator::update(const SensorReading& r, const Vec2& force, double rope_length,
                                       Estimate& out) noexcept {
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
  const double l1 = rope_.length(rope_length, config_.nominal.l1);
  const RopeGridPoint at = locate_rope_length(rope_nodes_, l1);
  const bool scheduled = !rope_nodes_.empty() && rope_.measured();
  if (config_.kind == EstimatorKind::kDifference) update_difference(r, out);
  else update_kalman(r, force, out, scheduled ? &at : nullptr);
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

// Predict through the last period: the newest register takes the state it leaves.
void StateEstimator::predict(Axis& a, double u, bool scheduled) noexcept {
  for (int c = 0; c < 3; ++c) {
    const Channel& ch = a.ch[c];
    if (!ch.measured || ch.latency == 0) continue;
    a.head[c] = (a.head[c] + ch.latency - 1) % ch.latency;
    reg_at(a, c, 1) = a.s[ch.row];
  }
  if (scheduled) a.s = a.Phi_now * a.s + a.G_now * u;
  else a.s = a.Phi * a.s + a.G * u;
}

EstimatorStatus StateEstimator::update_kalman(const SensorReading& r, const Vec2& force, Estimate& out,
                                              const RopeGridPoint* rope) noexcept {
  const int phase = static_cast<int>(k_ % cycle_);
  for (int axis = 0; axis < 2; ++axis) {
    Axis& a = axes_[axis];
    // On a measured rope the model and gain of its length (the state carried over), else the
    // nominal design's table.
    if (rope) schedule_axis(a, *rope, phase);
    const std::vector<double>& gain = rope ? a.gain_now : a.gain;
    const std::size_t first = rope ? 0 : static_cast<std::size_t>(phase) * a.n * 3;
    if (!started_) {  // start from the first readings, at rest, with no unknown force
      a.s.setZero();
      for (int c = 0; c < 3; ++c) {
        const double y = r.value[a.ch[c].coord];
        a.s[a.ch[c].row] = std::isfinite(y) ? y : 0.0;
      }
      for (int c = 0; c < 3; ++c)
        for (int j = 1; a.ch[c].measured && j <= a.ch[c].latency; ++j) reg_at(a, c, j) = a.s[a.ch[c].row];
    } else {
      predict(a, config_.input == EstimatorInput::kForce ? acting_force(r, force, axis) : 0.0, rope != nullptr);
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
      for (int i = 0; i < a.n; ++i) {
        const std::size_t k = first + static_cast<std::size_t>(i) * 3;
        const double dx = gain[k] * innovation[0] + gain[k + 1] * innovation[1] + gain[k + 2] * innovation[2];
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
