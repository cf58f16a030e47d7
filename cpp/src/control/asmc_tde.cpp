#include "antisway/control/asmc_tde.hpp"

#include "antisway/control/rope_schedule.hpp"

namespace antisway {

AsmcTde::AsmcTde(const SlidingModeConfig& config)
    : config_(config), tde_(config.T, config.acceleration), guard_(config.faults, config.limit, config.T) {
  config_.throw_if_invalid();
  tde_.set_drive(config_.limit.rate_limit, config_.limit.lag);
  switching_ = drive_switching(config_, SurfaceLoop::kThroughTde);
}

void AsmcTde::reset() noexcept {
  speed_.reset();
  tde_.reset();
  guard_.reset();
}

ControlStatus AsmcTde::update(const Measurement& m, const ReferenceSample& reference, double time,
                          ControlOutput& out) noexcept {
  const SlidingModeConfig& c = config_;
  const ControlStatus status = guarded_update(guard_, tde_, m, reference, time, out,
                        [&](const ReferenceSample& r, const Vec6& qdd, Vec2& force) noexcept {
                          const double l1 = rope_length_or(m, c.nominal.l1), l1_rate = rope_rate_or_zero(m);
                          const SurfaceTerms st = hoisting_surface(m, r, c.Gamma, l1, c.nominal.l2, l1_rate);
                          const Vec2 qdd_a(qdd[kX], qdd[kY]);
                          const Vec2 qdd_lu = hoisting_lumped_acceleration(m, qdd, l1, c.nominal.l2, l1_rate);
                          const Vec2 qdd_ac = r.acc + qdd_lu - c.Gamma.cwiseProduct(st.ed);
                          const Vec2 f_hat = tde_.acting_force(m) - c.M_const.cwiseProduct(qdd_a);  // eq. 12
                          const Vec2 sw = switching_term(st.s, switching_.kind, switching_.boundary_layer);
                          const Vec2 u = qdd_ac - c.Lambda.cwiseProduct(sw) - c.K.cwiseProduct(st.s);
                          force = f_hat + c.M_const.cwiseProduct(u);  // eq. 10
                          speed_.advance(m, u, c.T);
                          out.s = st.s;
                          out.e = st.e;
                          out.e_a = st.e_a;
                          out.f_hat = f_hat;
                          return MeasurementFault::kNone;
                        });
  out.speed = speed_.output(status);
  return status;
}

}  // namespace antisway
