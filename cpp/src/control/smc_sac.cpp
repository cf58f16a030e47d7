#include "antisway/control/smc_sac.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "antisway/control/rope_schedule.hpp"
#include "antisway/control/tde_lqr.hpp"  // moving_mass
#include "antisway/model/dynamics.hpp"

namespace antisway {

namespace {

// The largest |s| per axis up to which the reaching term K s stays linear on a rate-limited
// drive (docs/controllers.md, "SMC-SAC on a slow drive"). The term asks the force a K s (a the
// law's force per unit acceleration: the axis' moving mass for the model reading, M_const for
// the plain one), which the surface loop s' = -k s changes at a K k |s|. A rate limiter R passes
// a signal of amplitude A at frequency w unchanged while A w <= R; beyond it its describing
// function lags by up to 90 degrees, which a PD loop on the trolley's double integrator does not
// survive for a large enough error. Holding K s to |s| <= R / (a K k) keeps the term within the
// drive's slew at the loop's rate; outside, s reaches at the constant rate K s_max (a nested
// saturation, Teel 1992). Infinite (the paper's law, bit for bit) on a drive without a rate limit.
Vec2 linear_reach(SmcSacReading reading, const SlidingModeConfig& c) {
  const Vec2 k = surface_rate(c, SurfaceLoop::kDirect);
  Vec2 reach = Vec2::Constant(std::numeric_limits<double>::infinity());
  for (int i = 0; i < 2; ++i) {
    const double a = reading == SmcSacReading::kModel ? moving_mass(c.nominal, i) : c.M_const[i];
    const double rate = c.limit.rate_limit[i], demand = a * c.K[i] * k[i];
    if (std::isfinite(rate) && std::isfinite(k[i]) && demand > 0.0) reach[i] = rate / demand;
  }
  return reach;
}

// s held to [-reach, reach] per axis; s itself where reach is infinite (the paper's law).
Vec2 within(const Vec2& s, const Vec2& reach) noexcept {
  Vec2 out = s;
  for (int i = 0; i < 2; ++i)
    if (std::isfinite(reach[i])) out[i] = std::clamp(s[i], -reach[i], reach[i]);
  return out;
}

}  // namespace

SmcSac::SmcSac(SmcSacReading reading, const SlidingModeConfig& config)
    : reading_(reading), config_(config), tde_(config.T, config.acceleration), guard_(config.faults, config.limit, config.T) {
  config_.throw_if_invalid();
  tde_.set_drive(config_.limit.rate_limit, config_.limit.lag);
  switching_ = drive_switching(config_);
  reach_ = linear_reach(reading_, config_);
}

void SmcSac::reset() noexcept {
  speed_.reset();
  tde_.reset();
  guard_.reset();
}

// Finds F with P qdd(F) = w, P = [I_2, -L], L qdd_u = qdd_lu, for the nominal model's
// qdd(F) = X_F F + qdd_0 (force_response: M's structured factorisation, three solves):
// (P X_F) F = w - P qdd_0.
bool SmcSac::model_force(const Measurement& m, const Vec2& w, Vec2& force, Vec2& qdd_a) const noexcept {
  CraneParams p = config_.nominal;
  p.l1 = rope_length_or(m, p.l1);  // the model on the rope as measured
  Eigen::Matrix<double, 6, 2> X_F;
  Vec6 qdd_0;
  if (force_response(p, m.q, m.qd, X_F, qdd_0) != DynamicsStatus::kOk) return false;
  // P x = (x_x - l1 x_th1 - l2 x_th3, x_y - l1 x_th2 - l2 x_th4) for a column x.
  auto P = [&p](const auto& x) { return Vec2(x[kX] - p.l1 * x[kTh1] - p.l2 * x[kTh3], x[kY] - p.l1 * x[kTh2] - p.l2 * x[kTh4]); };
  Mat2 A;
  A.col(0) = P(X_F.col(0));
  A.col(1) = P(X_F.col(1));
  const double scale = A.cwiseAbs().maxCoeff();
  if (!(std::abs(A.determinant()) > 1e-12 * scale * scale)) return false;
  force = A.inverse() * (w - P(qdd_0));  // 2x2 closed form, no allocation
  const Vec6 qdd = X_F * force + qdd_0;
  qdd_a = Vec2(qdd[kX], qdd[kY]);
  return true;
}

ControlStatus SmcSac::update(const Measurement& m, const ReferenceSample& reference, double time,
                          ControlOutput& out) noexcept {
  const SlidingModeConfig& c = config_;
  const ControlStatus status = guarded_update(guard_, tde_, m, reference, time, out,
                        [&](const ReferenceSample& r, const Vec6& qdd_est, Vec2& force) noexcept {
                          const double l1 = rope_length_or(m, c.nominal.l1), l1_rate = rope_rate_or_zero(m);
                          const SurfaceTerms st = hoisting_surface(m, r, c.Gamma, l1, c.nominal.l2, l1_rate);
                          const Vec2 sw = switching_term(st.s, switching_.kind, switching_.boundary_layer);
                          // Everything of u = qdd_ac - Lambda_s sw - K_s s except qdd_lu.
                          const Vec2 w = r.acc - c.Gamma.cwiseProduct(st.ed) - c.Lambda.cwiseProduct(sw) -
                                         c.K.cwiseProduct(within(st.s, reach_));
                          out.s = st.s;
                          out.e = st.e;
                          out.e_a = st.e_a;
                          if (reading_ == SmcSacReading::kModel) {
                            Vec2 qdd_a;
                            // P qdd = w + the rope-rate part of qdd_lu (zero on a fixed rope).
                            const Vec2 w_model = l1_rate == 0.0 ? w : Vec2(w + 2.0 * l1_rate * Vec2(m.qd[kTh1], m.qd[kTh2]));
                            if (!model_force(m, w_model, force, qdd_a)) return MeasurementFault::kModelSingular;
                            out.f_hat = force - c.M_const.cwiseProduct(qdd_a);  // f_a of eq. 6 as the model sees it
                            speed_.advance(m, qdd_a, c.T);
                          } else {
                            const Vec2 u = w + hoisting_lumped_acceleration(m, qdd_est, l1, c.nominal.l2, l1_rate);
                            force = c.M_const.cwiseProduct(u);
                            out.f_hat = Vec2::Zero();
                            speed_.advance(m, u, c.T);
                          }
                          return MeasurementFault::kNone;
                        });
  out.speed = speed_.output(status);
  return status;
}

}  // namespace antisway
