#include "antisway/control/jog_shaper.hpp"

#include <cmath>

namespace antisway {
namespace {

ShaperConfig zvd_over(const Vec2& rope_range) {
  ShaperConfig c;
  c.kind = ShaperKind::kZvd;
  c.rope_range = rope_range;
  return c;
}

}  // namespace

JogShaper::JogShaper(const CraneParams& crane, const ReferenceLimits& limits, double period, const Vec2& rope_range)
    : shaper_(zvd_over(rope_range), crane, period), jerk_(limits.max_jerk) {}

void JogShaper::begin(const ReferenceSample& from, double t) noexcept {
  shaper_.reset();
  from_ = from;
  from_.operator_speed = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  out_ = from_;
  t0_ = t;
  active_ = true;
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
  return out_;
}

}  // namespace antisway
