#include "antisway/control/sway_filter_controller.hpp"

#include <cmath>
#include <limits>

#include "antisway/control/envelope.hpp"

namespace antisway {

template <>
const FieldTable<SwayFilterControllerConfig>& fields<SwayFilterControllerConfig>() {
  using C = SwayFilterControllerConfig;
  static const FieldTable<SwayFilterControllerConfig> table{
      "SwayFilterControllerConfig",
      "The sway filter as a controller: operator speed (or the reference's velocity) in, speed reference out.",
      {
          real_field<&C::speed_loop_time>("speed_loop_time", "s", Range::open_closed(0.0, 10.0),
                                          "time constant of the speed loop the controller closes on a force drive"),
      }};
  return table;
}

ConfigStatus SwayFilterControllerConfig::validate() const {
  if (auto c = check_fields(*this); !c.ok()) return c;
  for (auto c : {filter.validate(), limit.validate(), faults.validate(), nominal.validate()})
    if (!c.ok()) return c;
  return {};
}

void SwayFilterControllerConfig::throw_if_invalid() const { throw_if(validate()); }

namespace {
const SwayFilterControllerConfig& checked(const SwayFilterControllerConfig& c) {
  c.throw_if_invalid();
  return c;
}
}  // namespace

SwayFilterController::SwayFilterController(const SwayFilterControllerConfig& config)
    : config_(checked(config)),
      filter_(config.filter, config.nominal),
      guard_(config.faults, config.limit, config.filter.period) {}

void SwayFilterController::reset() noexcept {
  filter_.reset(0.0);
  guard_.reset();
  filtered_ = SwayFilterOutput{};
  held_speed_.setZero();
  started_ = false;
  stopping_ = false;
}

SwayFilterInput SwayFilterController::filter_input(const Measurement& m, const ReferenceSample& reference) const noexcept {
  SwayFilterInput in;
  for (int i = 0; i < 2; ++i)
    in.speed[i] = std::isnan(reference.operator_speed[i]) ? reference.vel[i] : reference.operator_speed[i];
  in.rope_length = m.rope_length;
  // Inside an envelope a stop stays the shaped one whose span the guard predicts.
  in.stop = reference.operator_stop && !envelope_;
  if (config_.filter.mode == SwayFilterMode::kClosedLoop) in.angles = m.q.segment<4>(kTh1);
  return in;
}

// The speed loop of a force drive: the moving mass brought to the speed within speed_loop_time,
// the nominal friction of eq. 1 at that speed fed forward.
Vec2 SwayFilterController::speed_loop_force(const Measurement& m, const Vec2& speed) const noexcept {
  const CraneParams& p = config_.nominal;
  const Vec2 mass(p.M1 + p.m1 + p.m2, p.M2 + p.m1 + p.m2);
  const Vec2 f_r(p.f_rx, p.f_ry), eps(p.eps_x, p.eps_y), k_r(p.k_rx, p.k_ry);
  Vec2 force;
  for (int j = 0; j < 2; ++j) {
    const double friction = f_r[j] * std::tanh(speed[j] / eps[j]) + k_r[j] * std::abs(speed[j]) * speed[j];
    force[j] = mass[j] * (speed[j] - m.qd[j]) / config_.speed_loop_time + friction;
  }
  return force;
}

// The envelope's guard on the filter's own output: this period's speed only if the stop after
// it keeps the trolley (at its measured position) where the planner allows; else zero speed.
void SwayFilterController::keep_in_envelope(const Measurement& m, double time, SwayFilterInput& in) noexcept {
  if (!envelope_) return;
  const SwayFilterSpan span = filter_.stop_span(in.speed, in.rope_length, time);
  const Vec2 trolley(m.q[kX], m.q[kY]);
  const bool allowed = envelope_->allows(trolley, trolley + span.low, trolley + span.high);
  if (!allowed) {
    in.speed.setZero();
    if (!stopping_) ++guard_stops_;
  }
  stopping_ = !allowed;
}

ControlStatus SwayFilterController::update(const Measurement& m, const ReferenceSample& reference, double time,
                                           ControlOutput& out) noexcept {
  constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();
  out.reference = reference;
  out.qdd_est = Vec6::Constant(kNotComputed);
  out.f_hat = out.s = Vec2::Constant(kNotComputed);
  if (guard_.admit(m, reference, time, out)) {
    if (!started_) filter_.reset(time);  // the ramp starts at rest at the first accepted sample
    started_ = true;
    SwayFilterOutput f;
    SwayFilterInput in = filter_input(m, reference);
    keep_in_envelope(m, time, in);
    filter_.update(in, time, f);
    if (guard_.accept(speed_loop_force(m, f.speed), out)) {
      filtered_ = f;
      held_speed_ = f.speed;
      out.e_a = out.e = Vec2(m.q[kX] - reference.pos[0], m.q[kY] - reference.pos[1]);
      out.speed = held_speed_;
      return out.status;
    }
  }
  out.unclipped = out.force;
  out.e = out.e_a = Vec2::Constant(kNotComputed);
  out.speed = out.status == ControlStatus::kFault ? Vec2::Zero() : held_speed_;
  return out.status;
}

}  // namespace antisway
