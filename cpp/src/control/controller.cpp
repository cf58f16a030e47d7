#include "antisway/control/controller.hpp"

#include <cmath>

namespace antisway {

const char* to_string(ControlStatus s) noexcept {
  switch (s) {
    case ControlStatus::kOk: return "ok";
    case ControlStatus::kSaturated: return "saturated";
    case ControlStatus::kHoldingForce: return "holding last force (invalid sample)";
    case ControlStatus::kFault: return "fault latched (zero force until reset)";
  }
  return "unknown";
}

const char* to_string(MeasurementFault f) noexcept {
  switch (f) {
    case MeasurementFault::kNone: return "none";
    case MeasurementFault::kNonFinite: return "non-finite measurement or time";
    case MeasurementFault::kOutOfRange: return "measurement outside the plausibility bounds";
    case MeasurementFault::kTimeNotIncreasing: return "time not increasing";
    case MeasurementFault::kNonFiniteForce: return "control law produced a non-finite force";
    case MeasurementFault::kModelSingular: return "nominal model singular at this state";
    case MeasurementFault::kLatched: return "fault latched: sample ignored until reset()";
    case MeasurementFault::kNonFiniteReference: return "non-finite reference sample";
    case MeasurementFault::kTimeJump: return "time ahead of the last accepted sample by more than max_time_step periods";
  }
  return "unknown";
}

template <>
const FieldTable<FaultPolicy>& fields<FaultPolicy>() {
  using F = FaultPolicy;
  static const FieldTable<FaultPolicy> table{
      "FaultPolicy",
      "Plausibility bounds of a measurement and of the reference, and the hold-then-latch policy for invalid samples.",
      {
          real_field<&F::max_abs_position>("max_abs_position", "m", Range::positive(), "largest plausible |x|, |y|, also of the reference position"),
          real_field<&F::max_abs_angle>("max_abs_angle", "rad", Range{0.0, 1.5707963267948966, false, false, false},
                                        "largest plausible |th_i| (the angle chart is singular at pi/2)"),
          real_field<&F::max_abs_velocity>("max_abs_velocity", "m/s", Range::positive(), "largest plausible |xd|, |yd|, also of the reference velocity (and, per period T, of its acceleration)"),
          real_field<&F::max_abs_rate>("max_abs_rate", "rad/s", Range::positive(), "largest plausible |d th_i / dt|"),
          integer_field<&F::max_hold_samples>("max_hold_samples", "samples", Range::closed(0.0, 1e6),
                                              "invalid samples in a row that hold the last force before the fault latches"),
          real_field<&F::max_time_step>("max_time_step", "periods", Range::closed(1.0, 1e6),
                                        "largest forward step of the sample time beyond the samples held since the "
                                        "last accepted one"),
      }};
  return table;
}

ConfigStatus FaultPolicy::validate() const { return check_fields(*this); }

MeasurementFault FaultPolicy::check(const Measurement& m) const noexcept {
  if (!m.q.allFinite() || !m.qd.allFinite() || m.applied_force.array().isInf().any()) return MeasurementFault::kNonFinite;
  if (std::abs(m.q[kX]) > max_abs_position || std::abs(m.q[kY]) > max_abs_position) return MeasurementFault::kOutOfRange;
  if (std::abs(m.qd[kX]) > max_abs_velocity || std::abs(m.qd[kY]) > max_abs_velocity) return MeasurementFault::kOutOfRange;
  for (int i = kTh1; i <= kTh4; ++i)
    if (std::abs(m.q[i]) > max_abs_angle || std::abs(m.qd[i]) > max_abs_rate) return MeasurementFault::kOutOfRange;
  return MeasurementFault::kNone;
}

MeasurementFault FaultPolicy::check(const ReferenceSample& r, double period) const noexcept {
  const double max_abs_acceleration = max_abs_velocity / period;  // NaN for a NaN period: no bound
  for (int i = 0; i < 2; ++i)
    if (std::abs(r.pos[i]) > max_abs_position || std::abs(r.vel[i]) > max_abs_velocity ||
        std::abs(r.acc[i]) > max_abs_acceleration || std::abs(r.operator_speed[i]) > max_abs_velocity)
      return MeasurementFault::kOutOfRange;  // a NaN operator speed (automatic mode) passes
  // The swing reference enters a law's error like the measured swing: the same bounds.
  if (!r.swing_angle.allFinite() || !r.swing_rate.allFinite()) return MeasurementFault::kNonFiniteReference;
  for (int i = 0; i < 4; ++i)
    if (std::abs(r.swing_angle[i]) > max_abs_angle || std::abs(r.swing_rate[i]) > max_abs_rate)
      return MeasurementFault::kOutOfRange;
  return MeasurementFault::kNone;
}

template <>
const FieldTable<ActuatorLimit>& fields<ActuatorLimit>() {
  static const FieldTable<ActuatorLimit> table{
      "ActuatorLimit",
      "The drive per trolley axis as the controller knows it: its force limit (the command is clipped), rate limit and lag (modelled); +inf and 0, the paper's case, disable them.",
      {real_field<&ActuatorLimit::max_force>("max_force", "N", Range::positive_or_inf(),
                                             "largest |F| the drive applies; the command is clipped and reported"),
       real_field<&ActuatorLimit::rate_limit>("rate_limit", "N/s", Range::positive_or_inf(),
                                              "the drive's rate limit as the TDE-based laws model it (inf: none)"),
       real_field<&ActuatorLimit::lag>("lag", "s", Range::closed(0.0, 1.0),
                                       "the drive's lag as the TDE-based laws model it (0: none)")}};
  return table;
}

ConfigStatus ActuatorLimit::validate() const { return check_fields(*this); }

}  // namespace antisway
