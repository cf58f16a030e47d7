#include "antisway/control/shaped.hpp"

#include <cmath>

namespace antisway {

template <>
const FieldTable<ShapedPdConfig>& fields<ShapedPdConfig>() {
  using C = ShapedPdConfig;
  static const FieldTable<ShapedPdConfig> table{
      "ShapedPdConfig",
      "Input-shaping baseline: the shaped reference tracked by a PID trolley loop with feed-forward.",
      {
          real_field<&C::T>("T", "s", Range::closed(1e-5, 1.0), "control period the controller is designed for"),
          real_field<&C::Kp>("Kp", "N/m", Range::non_negative(), "proportional gain on the shaped position error"),
          real_field<&C::Kd>("Kd", "N s/m", Range::non_negative(), "derivative gain on the shaped velocity error"),
          real_field<&C::Ki>("Ki", "N/(m s)", Range::non_negative(), "integral gain on the shaped position error"),
          flag_field<&C::friction_feedforward>("friction_feedforward",
                                               "add the nominal friction of eq. 1 at the shaped velocity"),
          flag_field<&C::inertia_feedforward>("inertia_feedforward",
                                              "add (M + m1 + m2) times the shaped acceleration"),
      }};
  return table;
}

ConfigStatus ShapedPdConfig::validate() const {
  if (auto c = check_fields(*this); !c.ok()) return c;
  for (auto c : {shaper.validate(), limit.validate(), faults.validate(), nominal.validate()})
    if (!c.ok()) return c;
  return {};
}

void ShapedPdConfig::throw_if_invalid() const { throw_if(validate()); }

namespace {
const char* shaped_name(ShaperKind k, bool pd) noexcept {
  switch (k) {
    case ShaperKind::kZv: return pd ? "zv_pd" : "zv_asmc_tde";
    case ShaperKind::kZvd: return pd ? "zvd_pd" : "zvd_asmc_tde";
    case ShaperKind::kEi: return pd ? "ei_pd" : "ei_asmc_tde";
    case ShaperKind::kNone: return pd ? "pd" : "unshaped_asmc_tde";
  }
  return pd ? "zvd_pd" : "zvd_asmc_tde";
}

// The reference a shaping law tracks: the shaped one, but in an operator stop the stop itself
// (its braking at the limits and its move back cancel the swing; shaping it would trail the
// braking by the shaper's delay). The shaper is seeded with the stop each period, as if at rest
// there, so that shaping resumes from where the stop is when it ends.
ReferenceSample law_reference(InputShaper& shaper, const ReferenceSample& reference, double time,
                              const Measurement& m) noexcept {
  if (!reference.operator_stop) return shaper.shape(reference, time, m.rope_length, m.rope_rate);
  shaper.reset();
  shaper.shape(reference, time);
  return reference;
}

const ShapedPdConfig& checked(const ShapedPdConfig& c) {
  c.throw_if_invalid();
  return c;
}
}  // namespace

ShapedPd::ShapedPd(const ShapedPdConfig& config)
    : config_(checked(config)), shaper_(config.shaper, config.nominal, config.T), guard_(config.faults, config.limit, config.T) {}

const char* ShapedPd::name() const noexcept { return shaped_name(config_.shaper.kind, true); }

void ShapedPd::reset() noexcept {
  shaper_.reset();
  guard_.reset();
  integral_.setZero();
  swing_rate_.setZero();
  started_ = false;
}

// The force the reference's planned swing needs beside m_a a, from the trolley rows of the mass
// matrix at small angles: (m1 + m2) l1 th1'' + m2 l2 th3'' on x, th2 and th4 on y; the angular
// accelerations from the change of the planned swing rate over the period.
Vec2 ShapedPd::swing_force(const ReferenceSample& r) noexcept {
  const CraneParams& p = config_.nominal;
  const Vec4 acc = (r.swing_rate - swing_rate_) / config_.T;
  swing_rate_ = r.swing_rate;
  const double hook = (p.m1 + p.m2) * p.l1, payload = p.m2 * p.l2;
  return Vec2(hook * acc[0] + payload * acc[2], hook * acc[1] + payload * acc[3]);
}

ControlStatus ShapedPd::update(const Measurement& m, const ReferenceSample& reference, double time,
                               ControlOutput& out) noexcept {
  constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();
  // Only a finite, plausible sample enters the shaper's history; the guard rejects the others.
  const bool usable = reference.all_finite() && std::isfinite(time) &&
                      config_.faults.check(reference, config_.T) == MeasurementFault::kNone;
  out.reference = usable ? law_reference(shaper_, reference, time, m) : reference;
  out.qdd_est = Vec6::Constant(kNotComputed);  // no acceleration estimate in this loop
  out.f_hat = out.s = Vec2::Constant(kNotComputed);
  if (!guard_.admit(m, out.reference, time, out)) {
    out.unclipped = out.force;
    out.e = out.e_a = Vec2::Constant(kNotComputed);
    return out.status;
  }
  const ShapedPdConfig& c = config_;
  const CraneParams& p = c.nominal;
  const ReferenceSample& r = out.reference;
  const double dt = started_ ? time - t_prev_ : 0.0;
  const Vec2 e(r.pos[0] - m.q[kX], r.pos[1] - m.q[kY]);
  const Vec2 ed(r.vel[0] - m.qd[kX], r.vel[1] - m.qd[kY]);
  const Vec2 integral = integral_ + dt * e;
  const Vec2 mass(p.M1 + p.m1 + p.m2, p.M2 + p.m1 + p.m2);
  const Vec2 f_r(p.f_rx, p.f_ry), eps(p.eps_x, p.eps_y), k_r(p.k_rx, p.k_ry);
  Vec2 ff = Vec2::Zero();
  for (int j = 0; j < 2; ++j) {
    if (c.inertia_feedforward) ff[j] += mass[j] * r.acc[j];
    if (c.friction_feedforward) ff[j] += f_r[j] * std::tanh(r.vel[j] / eps[j]) + k_r[j] * std::abs(r.vel[j]) * r.vel[j];
  }
  if (r.operator_stop) ff += swing_force(r);
  else swing_rate_.setZero();
  const Vec2 force = ff + c.Kp.cwiseProduct(e) + c.Kd.cwiseProduct(ed) + c.Ki.cwiseProduct(integral);
  out.e_a = out.e = -e;  // q_a - q_s: the loop's own error (against the shaped reference)
  if (guard_.accept(force, out)) {
    // Conditional integration: a clipped command does not wind the integral up.
    if (out.status == ControlStatus::kOk) integral_ = integral;
    t_prev_ = time;
    started_ = true;
  }
  return out.status;
}

ShapedAsmcTde::ShapedAsmcTde(const SlidingModeConfig& config, const ShaperConfig& shaper)
    : inner_(config), shaper_(shaper, config.nominal, config.T) {}

const char* ShapedAsmcTde::name() const noexcept { return shaped_name(shaper_.config().kind, false); }

void ShapedAsmcTde::reset() noexcept {
  inner_.reset();
  shaper_.reset();
}

ControlStatus ShapedAsmcTde::update(const Measurement& m, const ReferenceSample& reference, double time,
                                    ControlOutput& out) noexcept {
  // As ShapedPd: an unusable sample goes to the inner controller unshaped, which rejects it.
  const bool usable = reference.all_finite() && std::isfinite(time) &&
                      inner_.config().faults.check(reference, inner_.config().T) == MeasurementFault::kNone;
  return inner_.update(m, usable ? law_reference(shaper_, reference, time, m) : reference, time, out);
}

}  // namespace antisway
