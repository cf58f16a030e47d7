#include "antisway/control/jog_shaper.hpp"

#include <cmath>

#include "antisway/control/lqr.hpp"
#include "antisway/control/tde_lqr.hpp"

namespace antisway {
namespace {

ShaperConfig zvd_over(const Vec2& rope_range) {
  ShaperConfig c;
  c.kind = ShaperKind::kZvd;
  c.rope_range = rope_range;
  return c;
}

// The swing part of pendulum_axis_model (angles and their rates, the trolley acceleration as
// input) for `axis` with its own air damping, sampled with a zero-order hold at T.
void sampled_pendulum(const CraneParams& crane, int axis, double T, Mat4& Ad, Vec4& Bd) {
  CraneParams p = crane;
  if (axis == 1) {
    p.d_1 = p.d_2;
    p.d_3 = p.d_4;
  }
  Mat6 A;
  Vec6 B;
  pendulum_axis_model(p, A, B);
  Eigen::MatrixXd Ad_full, Bd_full;
  zero_order_hold(A.bottomRightCorner<4, 4>(), B.tail<4>(), T, Ad_full, Bd_full);
  Ad = Ad_full;
  Bd = Bd_full.col(0);
}

}  // namespace

JogShaper::JogShaper(const CraneParams& crane, const ReferenceLimits& limits, double period, const Vec2& rope_range)
    : shaper_(zvd_over(rope_range), crane, period), period_(period), jerk_(limits.max_jerk) {
  swing_model_ = rope_range == Vec2::Zero();
  for (int i = 0; i < 2; ++i) {
    swing_[i].setZero();
    swing_Ad_[i].setIdentity();
    swing_Bd_[i].setZero();
    if (swing_model_) sampled_pendulum(crane, i, period, swing_Ad_[i], swing_Bd_[i]);
  }
}

void JogShaper::begin(const ReferenceSample& from, double t) noexcept {
  shaper_.reset();
  from_ = from;
  from_.operator_speed = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  out_ = from_;
  out_.swing_angle.setZero();
  out_.swing_rate.setZero();
  t0_ = t;
  for (Vec4& x : swing_) x.setZero();
  swing_acc_.setZero();
  swing_t_ = t;
  active_ = true;
}

// A bound on the periods one call advances the pendulum by, so that a call costs bounded time (a
// host that calls shape() every period needs one); after a longer gap the model lags behind t.
constexpr long kMaxSwingSteps = 1000;

void JogShaper::advance_swing(const Vec2& shaped_acc, double t) noexcept {
  if (!swing_model_ || !std::isfinite(t)) return;
  const double periods = (t - swing_t_) / period_;
  const long steps = periods < 0.5 ? 0 : periods > static_cast<double>(kMaxSwingSteps) ? kMaxSwingSteps : std::lround(periods);
  for (long k = 0; k < steps; ++k)
    for (int i = 0; i < 2; ++i) swing_[i] = swing_Ad_[i] * swing_[i] + swing_Bd_[i] * swing_acc_[i];
  if (steps > 0) swing_t_ += static_cast<double>(steps) * period_;
  swing_acc_ = shaped_acc;
  for (int i = 0; i < 2; ++i) {
    out_.swing_angle[i] = swing_[i][0];      // hook, axis i (q[2 + i])
    out_.swing_angle[2 + i] = swing_[i][1];  // payload, axis i (q[4 + i])
    out_.swing_rate[i] = swing_[i][2];
    out_.swing_rate[2 + i] = swing_[i][3];
  }
}

ReferenceSample JogShaper::coast(double t) const noexcept {
  ReferenceSample c;
  const double tau = t > t0_ ? t - t0_ : 0.0;
  for (int i = 0; i < 2; ++i) {
    const double a0 = from_.acc[i];
    const double ramp = a0 != 0.0 ? std::abs(a0) / jerk_[i] : 0.0, j = -std::copysign(jerk_[i], a0);
    const double d = tau < ramp ? tau : ramp;  // within the ramp of the acceleration to zero
    double p = from_.pos[i] + d * (from_.vel[i] + d * (0.5 * a0 + d * j / 6.0));
    double v = from_.vel[i] + d * (a0 + 0.5 * d * j);
    const double a = tau < ramp ? a0 + d * j : 0.0;
    p += v * (tau - d);
    c.pos[i] = p;
    c.vel[i] = v;
    c.acc[i] = a;
  }
  return c;
}

ReferenceSample JogShaper::shape(const ReferenceSample& ramp, double t, double rope_length, double rope_rate) noexcept {
  const ReferenceSample c = coast(t);
  ReferenceSample deviation;
  deviation.pos = ramp.pos - c.pos;
  deviation.vel = ramp.vel - c.vel;
  deviation.acc = ramp.acc - c.acc;
  const ReferenceSample s = shaper_.shape(deviation, t, rope_length, rope_rate);
  out_.pos = c.pos + s.pos;
  out_.vel = c.vel + s.vel;
  out_.acc = c.acc + s.acc;
  out_.operator_speed = ramp.operator_speed;
  advance_swing(s.acc, t);
  return out_;
}

}  // namespace antisway
