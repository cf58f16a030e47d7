#include "antisway/sliding_mode.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace antisway {
namespace {

ConfigStatus check_vec2(const char* field, const Vec2& v, ParamRule rule) {
  for (int i = 0; i < 2; ++i)
    if (!satisfies(v[i], rule)) {
      const std::string name = std::string(field) + "[" + std::to_string(i) + "]";
      return {describe_violation("SlidingModeConfig", name.c_str(), v[i], rule)};
    }
  return {};
}

}  // namespace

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
  }
  return "unknown";
}

ConfigStatus FaultPolicy::validate() const {
  const struct { const char* name; double v; } fields[] = {
      {"max_abs_position", max_abs_position}, {"max_abs_angle", max_abs_angle},
      {"max_abs_velocity", max_abs_velocity}, {"max_abs_rate", max_abs_rate}};
  for (const auto& f : fields)
    if (!satisfies(f.v, ParamRule::kPositive)) return {describe_violation("FaultPolicy", f.name, f.v, ParamRule::kPositive)};
  if (max_abs_angle >= 1.5707963267948966)
    return {"FaultPolicy.max_abs_angle must be < pi/2 (the angle chart is singular there), got " + format_value(max_abs_angle)};
  if (max_hold_samples < 0 || max_hold_samples > 1000000)
    return {"FaultPolicy.max_hold_samples must be in [0, 1000000], got " + std::to_string(max_hold_samples)};
  return {};
}

MeasurementFault FaultPolicy::check(const Measurement& m) const noexcept {
  if (!m.q.allFinite() || !m.qd.allFinite()) return MeasurementFault::kNonFinite;
  if (std::abs(m.q[kX]) > max_abs_position || std::abs(m.q[kY]) > max_abs_position) return MeasurementFault::kOutOfRange;
  if (std::abs(m.qd[kX]) > max_abs_velocity || std::abs(m.qd[kY]) > max_abs_velocity) return MeasurementFault::kOutOfRange;
  for (int i = kTh1; i <= kTh4; ++i)
    if (std::abs(m.q[i]) > max_abs_angle || std::abs(m.qd[i]) > max_abs_rate) return MeasurementFault::kOutOfRange;
  return MeasurementFault::kNone;
}

ConfigStatus ActuatorLimit::validate() const {
  for (int i = 0; i < 2; ++i)
    if (std::isnan(max_force[i]) || !(max_force[i] > 0.0))
      return {"ActuatorLimit.max_force[" + std::to_string(i) + "] must be > 0 (inf disables it), got " +
              format_value(max_force[i])};
  return {};
}

ConfigStatus SlidingModeConfig::validate() const {
  for (auto c : {check_vec2("Gamma", Gamma, ParamRule::kPositive), check_vec2("M_const", M_const, ParamRule::kPositive),
                 check_vec2("Lambda", Lambda, ParamRule::kPositive), check_vec2("K", K, ParamRule::kPositive),
                 check_vec2("boundary_layer", boundary_layer, ParamRule::kPositive)})
    if (!c.ok()) return c;
  if (!satisfies(T, ParamRule::kPositive)) return {describe_violation("SlidingModeConfig", "T", T, ParamRule::kPositive)};
  for (auto c : {limit.validate(), faults.validate(), reference.validate(), nominal.validate()})
    if (!c.ok()) return c;
  return {};
}

void SlidingModeConfig::throw_if_invalid() const {
  const ConfigStatus st = validate();
  if (!st.ok()) throw std::invalid_argument(st.message);
}

SlidingModeConfig asmc_tde_defaults() { return SlidingModeConfig{}; }

SlidingModeConfig smc_sac_defaults() {
  SlidingModeConfig c;
  c.Lambda = Vec2(10.0, 13.0);
  c.K = Vec2(5.0, 10.0);
  return c;
}

SurfaceTerms sliding_surface(const Measurement& m, const ReferenceSample& r, const Vec2& Gamma, double l1,
                             double l2) noexcept {
  SurfaceTerms t;
  const Vec2 qa(m.q[kX], m.q[kY]), qda(m.qd[kX], m.qd[kY]);
  t.e_a = qa - r.pos;
  t.e = t.e_a - lumped_swing(m.q, l1, l2);
  t.ed = qda - r.vel - lumped_swing(m.qd, l1, l2);
  t.s = t.ed + Gamma.cwiseProduct(t.e);
  return t;
}

Vec2 switching_term(const Vec2& s, Switching kind, const Vec2& boundary_layer) noexcept {
  Vec2 out;
  for (int i = 0; i < 2; ++i) {
    if (kind == Switching::kSign) {
      out[i] = s[i] > 0.0 ? 1.0 : (s[i] < 0.0 ? -1.0 : 0.0);
    } else {
      const double r = s[i] / boundary_layer[i];
      out[i] = r > 1.0 ? 1.0 : (r < -1.0 ? -1.0 : r);
    }
  }
  return out;
}

void SampleGuard::reset() noexcept {
  last_time_ = -std::numeric_limits<double>::infinity();
  held_ = 0;
  latched_ = false;
  last_force_ = Vec2::Zero();
}

void SampleGuard::reject(MeasurementFault why, ControlOutput& out) noexcept {
  out.fault = why;
  if (!latched_ && held_ < policy_.max_hold_samples) {
    ++held_;
    out.force = last_force_;
    out.status = ControlStatus::kHoldingForce;
  } else {
    latched_ = true;
    last_force_ = Vec2::Zero();
    out.force = Vec2::Zero();
    out.status = ControlStatus::kFault;
  }
}

bool SampleGuard::admit(const Measurement& m, double time, ControlOutput& out) noexcept {
  if (latched_) {
    out.force = Vec2::Zero();
    out.status = ControlStatus::kFault;
    out.fault = MeasurementFault::kLatched;
    return false;
  }
  MeasurementFault why = MeasurementFault::kNone;
  if (!std::isfinite(time)) why = MeasurementFault::kNonFinite;
  else if (!(time > last_time_)) why = MeasurementFault::kTimeNotIncreasing;
  else why = policy_.check(m);
  if (why != MeasurementFault::kNone) {
    reject(why, out);
    return false;
  }
  last_time_ = time;
  return true;
}

bool SampleGuard::accept(const Vec2& law_force, ControlOutput& out) noexcept {
  if (!law_force.allFinite()) {
    reject(MeasurementFault::kNonFiniteForce, out);
    return false;
  }
  out.unclipped = law_force;
  out.force = law_force.cwiseMax(-limit_.max_force).cwiseMin(limit_.max_force);
  out.status = (out.force == law_force) ? ControlStatus::kOk : ControlStatus::kSaturated;
  out.fault = MeasurementFault::kNone;
  held_ = 0;
  last_force_ = out.force;
  return true;
}

}  // namespace antisway
