#include "antisway/control/sway_filter.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "antisway/control/controlled_stop.hpp"

namespace antisway {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The most periods the ring buffer may hold (8 MB of speeds per filter).
constexpr double kMaxFilterSamples = 5.0e5;

ConfigStatus check_rope_range(const SwayFilterConfig& c) {
  if (!(c.min_rope_length < c.max_rope_length))
    return ConfigStatus::sentence("SwayFilterConfig", "max_rope_length",
                                  "must be > min_rope_length (" + format_value(c.min_rope_length) + " m), got " +
                                      format_value(c.max_rope_length) + " m");
  return {};
}

}  // namespace

const char* to_string(SwayFilterStatus s) noexcept {
  switch (s) {
    case SwayFilterStatus::kOk: return "ok";
    case SwayFilterStatus::kSpeedLimited: return "speed_limited";
    case SwayFilterStatus::kNoAngles: return "no_angles";
    case SwayFilterStatus::kRopeOutOfRange: return "rope_out_of_range";
    case SwayFilterStatus::kNonFiniteSpeed: return "non_finite_speed";
  }
  return "ok";
}

template <>
const FieldTable<SwayFilterConfig>& fields<SwayFilterConfig>() {
  using C = SwayFilterConfig;
  static const FieldTable<SwayFilterConfig> table{
      "SwayFilterConfig",
      "Sway filter of a speed-controlled crane: operator speed in, sway-free speed reference out.",
      {
          real_field<&C::period>("period", "s", Range::open_closed(0.0, 1.0), "the filter's period T"),
          choice_field<&C::mode>("mode", {"open_loop", "closed_loop"},
                                 "shaping alone, or shaping and the measured swing fed back"),
          choice_field<&C::shaper>("shaper", {"zv", "zvd", "ei", "none"}, "the shaper of each swing mode"),
          real_field<&C::ei_tolerance>("ei_tolerance", "", Range::open_closed(0.0, 0.5),
                                       "residual vibration the EI shaper accepts at the nominal frequency"),
          real_field<&C::min_rope_length>("min_rope_length", "m", Range::open_closed(0.0, 1.0e3),
                                          "shortest hook rope length served"),
          real_field<&C::max_rope_length>("max_rope_length", "m", Range::open_closed(0.0, 1.0e3),
                                          "longest hook rope length served (sizes the buffer)"),
          real_field<&C::feedback_damping>("feedback_damping", "", Range::closed(0.0, 0.45),
                                           "damping ratio the closed loop adds to the slow swing mode"),
          real_field<&C::max_velocity>("max_velocity", "m/s", Range::open_closed(0.0, kMaxAbsRate),
                                       "speed limit per axis"),
          real_field<&C::max_acceleration>("max_acceleration", "m/s^2", Range::open_closed(0.0, 1.0e3),
                                           "acceleration limit of the ramped operator speed"),
          real_field<&C::max_jerk>("max_jerk", "m/s^3", Range::open_closed(0.0, 1.0e4),
                                   "jerk limit of the ramped operator speed"),
      }};
  return table;
}

ConfigStatus SwayFilterConfig::validate() const {
  const ConfigStatus s = check_fields(*this);
  if (!s.ok()) return s;
  return check_rope_range(*this);
}

std::array<double, 2> pendulum_modes(double l1, double l2, double m1, double m2, double g) noexcept {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double v : {l1, l2, m1, m2, g})
    if (!(v > 0.0) || !std::isfinite(v)) return {nan, nan};
  const double m = m1 + m2, L = l1 + l2, den = 2.0 * m1 * l1 * l2;
  const double root = std::sqrt(m * m * L * L - 4.0 * m1 * m * l1 * l2);
  const double fast2 = g * (m * L + root) / den;
  const double product = g * g * m / (m1 * l1 * l2);
  return {std::sqrt(product / fast2), std::sqrt(fast2)};
}

SwayFilter::SwayFilter(const SwayFilterConfig& config, const CraneParams& crane)
    : config_(config),
      crane_(crane),
      jog_(ReferenceLimits{config.max_velocity, config.max_acceleration, config.max_jerk}),
      stop_(ReferenceLimits{config.max_velocity, config.max_acceleration, config.max_jerk}) {
  throw_if(config_.validate());
  throw_if(crane_.validate());
  if (!(crane_.l1 >= config_.min_rope_length && crane_.l1 <= config_.max_rope_length))
    throw ConfigError(ConfigStatus::sentence(
        "SwayFilterConfig", "min_rope_length, max_rope_length",
        "must hold the crane's l1 = " + format_value(crane_.l1) + " m (got [" + format_value(config_.min_rope_length) +
            ", " + format_value(config_.max_rope_length) + "] m)"));
  for (int axis = 0; axis < 2; ++axis) {
    const std::array<SwingMode, 2> plant = swing_modes(crane_, axis);
    for (int j = 0; j < 2; ++j) {
      SwingMode design{1.0, plant[j].zeta};
      if (j == 0 && config_.mode == SwayFilterMode::kClosedLoop) design.zeta += config_.feedback_damping;
      const ImpulseSequence s = mode_shaper(config_.shaper, design, config_.ei_tolerance);
      ModeShaper& m = modes_[axis][j];
      m.count = s.count;
      m.zeta = design.zeta;
      for (int i = 0; i < s.count; ++i) m.amplitude[i] = s.amplitude[i];
    }
  }
  const double samples = std::ceil(delay(config_.max_rope_length) / config_.period) + 2.0;
  if (!(samples <= kMaxFilterSamples))
    throw ConfigError(ConfigStatus::sentence("SwayFilterConfig", "period, max_rope_length",
                                             "give a shaper of " + format_value(samples) + " periods (at most " +
                                                 format_value(kMaxFilterSamples) + ")"));
  ring_.assign(static_cast<std::size_t>(samples), Vec2::Zero());
  travel_.assign(ring_.size(), Vec4::Zero());
  reset(0.0);
}

double SwayFilter::delay(double l1) const noexcept {
  const std::array<double, 2> w = pendulum_modes(l1, crane_.l2, crane_.m1, crane_.m2, crane_.g);
  double longest = 0.0;
  for (int axis = 0; axis < 2; ++axis) {
    double d = 0.0;
    for (int j = 0; j < 2; ++j) {
      const ModeShaper& m = modes_[axis][j];
      d += (m.count - 1) * kPi / (w[j] * std::sqrt(1.0 - m.zeta * m.zeta));
    }
    longest = std::max(longest, d);
  }
  return longest;
}

void SwayFilter::reset(double t) noexcept {
  std::fill(ring_.begin(), ring_.end(), Vec2::Zero());
  std::fill(travel_.begin(), travel_.end(), Vec4::Zero());
  last_ = static_cast<long long>(ring_.size()) - 1;
  target_.setZero();
  jog_.reset(Vec2::Zero(), std::isfinite(t) ? t : 0.0);
  stopping_ = false;
  planned_swing_.setZero();
  last_shaped_.setZero();
}

// The operator's speed held at max_velocity per axis.
Vec2 SwayFilter::clipped(const Vec2& speed) const noexcept {
  Vec2 target = speed;
  for (int i = 0; i < 2; ++i)
    if (std::abs(target[i]) > config_.max_velocity[i]) target[i] = std::copysign(config_.max_velocity[i], target[i]);
  return target;
}

Vec2 SwayFilter::ramp(const Vec2& speed, double t, SwayFilterStatus& status) noexcept {
  if (!speed.allFinite()) {
    status = SwayFilterStatus::kNonFiniteSpeed;
  } else {
    const Vec2 target = clipped(speed);
    if (target != speed) status = std::max(status, SwayFilterStatus::kSpeedLimited);
    if (target != target_) {
      jog_.set_velocity(target, t);
      target_ = target;
    }
  }
  return jog_.sample(t).vel;
}

// The length the filter is timed for: the given one (NaN: the crane's l1), held within the range.
double SwayFilter::timed_length(double rope_length) const noexcept {
  const double l1 = std::isnan(rope_length) ? crane_.l1 : rope_length;
  if (l1 >= config_.min_rope_length && l1 <= config_.max_rope_length) return l1;
  return l1 > config_.max_rope_length ? config_.max_rope_length : config_.min_rope_length;
}

Vec2 SwayFilter::read(double delay_periods) const noexcept {
  const long long n = static_cast<long long>(ring_.size());
  const double d = std::clamp(delay_periods, 0.0, static_cast<double>(n - 2));
  const long long w = static_cast<long long>(std::floor(d));
  const double f = d - static_cast<double>(w);
  const Vec2& a = ring_[static_cast<std::size_t>((last_ - w) % n)];
  const Vec2& b = ring_[static_cast<std::size_t>((last_ - w - 1) % n)];
  return (1.0 - f) * a + f * b;
}

Vec2 SwayFilter::shape(const std::array<double, 2>& omega) const noexcept {
  Vec2 out = Vec2::Zero();
  for (int axis = 0; axis < 2; ++axis) {
    const ModeShaper& slow = modes_[axis][0];
    const ModeShaper& fast = modes_[axis][1];
    const double half_slow = kPi / (omega[0] * std::sqrt(1.0 - slow.zeta * slow.zeta)) / config_.period;
    const double half_fast = kPi / (omega[1] * std::sqrt(1.0 - fast.zeta * fast.zeta)) / config_.period;
    for (int i = 0; i < slow.count; ++i)
      for (int j = 0; j < fast.count; ++j)
        out[axis] += slow.amplitude[i] * fast.amplitude[j] * read(i * half_slow + j * half_fast)[axis];
  }
  return out;
}

Vec2 SwayFilter::feedback(const SwayFilterInput& in, double l1, double omega_slow,
                          SwayFilterStatus& status) const noexcept {
  if (config_.mode != SwayFilterMode::kClosedLoop) return Vec2::Zero();
  // An angle at or beyond pi/2 (where the chart is singular; 1e300 from a broken sensor) is no
  // reading, as NaN is: sin() would turn it into a correction of any sign with status OK.
  constexpr double kHalfPi = 1.57079632679489661923;
  if (!(in.angles.cwiseAbs().maxCoeff() < kHalfPi)) {
    status = std::max(status, SwayFilterStatus::kNoAngles);
    return Vec2::Zero();
  }
  const Vec4 a = in.angles - planned_swing_;
  // The payload's horizontal offset from the trolley (model/dynamics.hpp, body_positions); in a
  // stop the offset of the swing beyond the one the stop's motion imposes.
  const Vec2 d(l1 * std::sin(a[0]) * std::cos(a[1]) + crane_.l2 * std::sin(a[2]) * std::cos(a[3]),
               l1 * std::sin(a[1]) + crane_.l2 * std::sin(a[3]));
  return 2.0 * config_.feedback_damping * omega_slow * d;
}

// The ramp's speed into the ring buffer and the shaper's output from it.
Vec2 SwayFilter::shaped_speed(const SwayFilterInput& in, double t, const std::array<double, 2>& omega,
                              SwayFilterOutput& out, SwayFilterStatus& status) noexcept {
  const Vec2 ramped = ramp(in.speed, t, status);
  const std::size_t before = static_cast<std::size_t>(last_ % static_cast<long long>(ring_.size()));
  last_ += 1;
  const std::size_t at = static_cast<std::size_t>(last_ % static_cast<long long>(ring_.size()));
  ring_[at] = ramped;
  const Vec2 step = config_.period * ramped;
  travel_[at] = travel_[before] + Vec4(std::max(step[0], 0.0), std::max(step[1], 0.0), std::min(step[0], 0.0),
                                       std::min(step[1], 0.0));
  out.ramped = ramped;
  return shape(omega);
}

// The operator stop's start: the shaped speed of this cycle (so the output is continuous) and
// the braking from it, at the acceleration the shaper had, with the move back for the slow
// swing at this rope length.
void SwayFilter::begin_stop(const SwayFilterInput& in, double t, double l1, SwayFilterOutput& out,
                            SwayFilterStatus& status) noexcept {
  ReferenceSample from;
  from.vel = shaped_speed(in, t, out.omega, out, status);
  from.acc = (from.vel - last_shaped_) / config_.period;
  stop_.begin(from, t, out.omega[0]);
  CraneParams crane = crane_;
  crane.l1 = l1;
  planned_.begin(crane, l1, t);
  stopping_ = true;
}

// The operator stop's speed, and the swing its motion imposes.
Vec2 SwayFilter::stop_speed(const SwayFilterInput& in, double t, double l1, SwayFilterOutput& out,
                            SwayFilterStatus& status) noexcept {
  if (!stopping_) begin_stop(in, t, l1, out, status);
  ReferenceSample s = stop_.sample(t);
  planned_.advance(s.acc, t, s);
  planned_swing_ = s.swing_angle;
  out.ramped = s.vel;
  return s.vel;
}

// The ring buffer holding `speed` throughout, as after a long run at it (the running sums of
// its travel rising by one period's step per entry).
void SwayFilter::fill(const Vec2& speed) noexcept {
  const long long n = static_cast<long long>(ring_.size());
  const Vec2 step = config_.period * speed;
  const Vec4 part(std::max(step[0], 0.0), std::max(step[1], 0.0), std::min(step[0], 0.0), std::min(step[1], 0.0));
  for (long long age = 0; age < n; ++age) {
    const std::size_t at = static_cast<std::size_t>((last_ - age + n) % n);
    ring_[at] = speed;
    travel_[at] = static_cast<double>(n - 1 - age) * part;
  }
}

// Out of a stop: the ramp and the shaper continue from the stop's speed at t.
void SwayFilter::leave_stop(double t) noexcept {
  const ReferenceSample s = stop_.sample(t);
  ReferenceSample from = jog_.sample(t);
  from.vel = s.vel;
  from.acc = s.acc;
  jog_.rebase(from, t);
  target_ = s.vel;
  fill(s.vel);
  planned_swing_.setZero();
  stopping_ = false;
}

SwayFilterStatus SwayFilter::update(const SwayFilterInput& in, double t, SwayFilterOutput& out) noexcept {
  SwayFilterStatus status = SwayFilterStatus::kOk;
  const double l1 = timed_length(in.rope_length);
  if (!std::isnan(in.rope_length) && l1 != in.rope_length) status = SwayFilterStatus::kRopeOutOfRange;
  out.omega = pendulum_modes(l1, crane_.l2, crane_.m1, crane_.m2, crane_.g);
  out.rope_length = l1;
  if (stopping_ && !in.stop) leave_stop(t);
  out.shaped = in.stop ? stop_speed(in, t, l1, out, status) : shaped_speed(in, t, out.omega, out, status);
  last_shaped_ = out.shaped;
  out.correction = feedback(in, l1, out.omega[0], status);
  out.speed = out.shaped + out.correction;
  for (int i = 0; i < 2; ++i) {
    if (std::abs(out.speed[i]) > config_.max_velocity[i]) {
      out.speed[i] = std::copysign(config_.max_velocity[i], out.speed[i]);
      status = std::max(status, SwayFilterStatus::kSpeedLimited);
    }
  }
  out.status = status;
  return status;
}

// The travel of the ramped speeds already in the ring that the outputs of the next update()
// and later still read at this delay (with read()'s interpolation): the positive x, y and the
// negative x, y parts [m].
Vec4 SwayFilter::waiting(double delay_periods) const noexcept {
  const long long n = static_cast<long long>(ring_.size());
  const double d = std::clamp(delay_periods, 0.0, static_cast<double>(n - 2));
  const long long w = static_cast<long long>(std::floor(d));
  const double f = d - static_cast<double>(w);
  const Vec4& now = travel_[static_cast<std::size_t>(last_ % n)];
  const Vec4& a = travel_[static_cast<std::size_t>((last_ - w + n) % n)];
  const Vec4& b = travel_[static_cast<std::size_t>((last_ - w - 1 + n) % n)];
  return (1.0 - f) * (now - a) + f * (now - b);
}

// The ramp's own path: this period toward `speed`, then its stop at the limits, from its
// position at t; widened by one period of its speed on the side it moves to (the outputs sum
// the speeds per period, one more than the integral from t holds).
SwayFilterSpan SwayFilter::ramp_stop_span(const Vec2& speed, double t) const noexcept {
  OnlineReference ahead = jog_;
  const Vec2 target = speed.allFinite() ? clipped(speed) : target_;
  if (target != target_) ahead.set_velocity(target, t);
  const ReferenceSample now = ahead.sample(t);
  const Vec2 next = ahead.sample(t + config_.period).pos - now.pos;
  const StopPrediction stop = predict_stop(ahead, t + config_.period);
  const Vec2 slack = config_.period * now.vel;
  SwayFilterSpan s;
  s.low = (stop.low - now.pos).cwiseMin(next).cwiseMin(Vec2::Zero()) + slack.cwiseMin(Vec2::Zero());
  s.high = (stop.high - now.pos).cwiseMax(next).cwiseMax(Vec2::Zero()) + slack.cwiseMax(Vec2::Zero());
  return s;
}

SwayFilterSpan SwayFilter::stop_span(const Vec2& speed, double rope_length, double t) const noexcept {
  SwayFilterSpan s = ramp_stop_span(speed, t);
  const double l1 = timed_length(rope_length);
  const std::array<double, 2> omega = pendulum_modes(l1, crane_.l2, crane_.m1, crane_.m2, crane_.g);
  for (int axis = 0; axis < 2; ++axis) {
    const ModeShaper& slow = modes_[axis][0];
    const ModeShaper& fast = modes_[axis][1];
    const double half_slow = kPi / (omega[0] * std::sqrt(1.0 - slow.zeta * slow.zeta)) / config_.period;
    const double half_fast = kPi / (omega[1] * std::sqrt(1.0 - fast.zeta * fast.zeta)) / config_.period;
    double up = 0.0, down = 0.0;
    for (int i = 0; i < slow.count; ++i)
      for (int j = 0; j < fast.count; ++j) {
        const Vec4 w = waiting(i * half_slow + j * half_fast);
        up += slow.amplitude[i] * fast.amplitude[j] * w[axis];
        down += slow.amplitude[i] * fast.amplitude[j] * w[2 + axis];
      }
    s.low[axis] += down;
    s.high[axis] += up;
  }
  return s;
}

}  // namespace antisway
