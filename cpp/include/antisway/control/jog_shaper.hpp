// The operator's jog as the reference of a tracking law (TDE-LQR, a PID, any law that tracks a
// position, velocity and acceleration): the jog ramp of OnlineReference convolved with the input
// shaper of both swing modes at the current rope length, the rule the sway filter applies to a
// speed (docs/operator.md, "The jog of a tracking law").
//
// Why: the ramp changes speed at max_acceleration, and a payload under a trolley accelerating at
// a hangs at about a / g from the vertical (0.031 rad at 0.3 m/s^2) for as long as the change
// lasts; a law that tracks the ramp can at most damp what is left after it. The shaped ramp
// splits each speed change into impulses half a damped swing period apart, so the swing of each
// part cancels that of the others, and the largest angle is a fraction of a / g. The shaped
// motion keeps the limits (its acceleration and jerk are weighted means of the ramp's, the
// weights positive and summing to 1).
//
// Shaping starts from the motion the law tracks at that moment (begin): the output is
//   r_s(t) = c(t) + S[r - c](t)
// with r the ramp, S the shaper (history at rest before begin) and c the coast of the state at
// begin: its acceleration brought to zero at the jerk limit, then its speed held. r - c is zero in
// position, velocity and acceleration at begin, so the law's reference is continuous in all three
// across the switch. The shaped motion ends where the ramp ends plus the coast's speed times the
// shaper's mean delay (it changes speed later): a host that leaves manual mode re-plans from
// output(), not from the ramp (OnlineReference::rebase).
//
// The output also carries the swing that the shaped part S[r - c] of the motion imposes
// (ReferenceSample::swing_angle/swing_rate): the linear double pendulum of each axis (both
// modes, the crane's air damping) under that acceleration, sampled with a zero-order hold at the
// period, at rest at begin. A law that follows the swing reference (TDE-LQR) then lets the
// payload take the swing the shaped motion needs instead of fighting it by moving the trolley
// off the shaped path; the shaper cancels both damped modes, so this swing ends with the shaped
// motion. Over a rope range (hoisting) the model would change with the length: no swing
// reference there (zero, as before).
//
//   JogShaper shaper(crane, limits, period, rope_range);   // allocates, may throw ConfigError
//   shaper.begin(law_reference, t);                        // entering manual mode
//   ReferenceSample r = shaper.shape(ramp.sample(t), t, rope_length, rope_rate);  // each cycle
#pragma once

#include "antisway/export.h"

#include "antisway/control/input_shaper.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/control/reference.hpp"
#include "antisway/model/params.hpp"

namespace antisway {

class ANTISWAY_API JogShaper {
 public:
  // The ZVD shaper of both swing modes of `crane` (designed over rope_range when it is not
  // [0, 0]), the coast at the jerk limits of `limits` (finite, as a jog needs).
  JogShaper(const CraneParams& crane, const ReferenceLimits& limits, double period, const Vec2& rope_range);

  // Shaping starts at t from the motion `from` (what the law tracked until now).
  void begin(const ReferenceSample& from, double t) noexcept;
  // The law's reference at t from the ramp's sample `ramp` at t (rope_length NaN: the crane's).
  ReferenceSample shape(const ReferenceSample& ramp, double t, double rope_length, double rope_rate) noexcept;
  void end() noexcept { active_ = false; }

  bool active() const noexcept { return active_; }
  // The last output of shape().
  const ReferenceSample& output() const noexcept { return out_; }
  const InputShaper& shaper() const noexcept { return shaper_; }

 private:
  // The coast of the state at begin, at t.
  ReferenceSample coast(double t) const noexcept;
  // The pendulum under the shaped acceleration held since the last call, advanced to t (whole
  // periods), written into out_.
  void advance_swing(const Vec2& shaped_acc, double t) noexcept;

  InputShaper shaper_;
  // Per axis the sampled linear pendulum, state (hook, payload, hook rate, payload rate).
  Mat4 swing_Ad_[2];
  Vec4 swing_Bd_[2];
  Vec4 swing_[2];
  Vec2 swing_acc_ = Vec2::Zero();
  double period_ = 0.0, swing_t_ = 0.0;
  bool swing_model_ = false;
  Vec2 jerk_;
  ReferenceSample from_, out_;
  double t0_ = 0.0;
  bool active_ = false;
};

}  // namespace antisway
