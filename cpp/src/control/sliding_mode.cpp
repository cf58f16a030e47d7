#include "antisway/control/sliding_mode.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "antisway/control/tde_lqr.hpp"  // moving_mass

namespace antisway {

template <>
const FieldTable<SlidingModeConfig>& fields<SlidingModeConfig>() {
  using C = SlidingModeConfig;
  const Range pos = Range::positive();
  static const FieldTable<SlidingModeConfig> table{
      "SlidingModeConfig",
      "Gains of ASMC-TDE (eq. 10) and of the SMC-SAC baseline (eq. 25); the defaults are Table 1's ASMC-TDE gains.",
      {
          real_field<&C::Gamma>("Gamma", "1/s", pos, "sliding surface slope per axis (eq. 8)"),
          real_field<&C::M_const>("M_const", "kg", pos, "nominal inertia of the actuated subsystem (TDE, eq. 12)"),
          real_field<&C::Lambda>("Lambda", "m/s^2", pos, "switching gain per axis"),
          real_field<&C::K>("K", "1/s", pos, "linear gain on s per axis"),
          real_field<&C::T>("T", "s", Range::closed(1e-5, 1.0), "control period the controller is designed for"),
          choice_field<&C::switching>("switching", {"sign", "saturation"},
                                      "switching function: sign(s) as in the paper, or sat(s / phi)"),
          real_field<&C::boundary_layer>("boundary_layer", "m/s", pos, "phi of sat(s / phi), used with saturation"),
          choice_field<&C::acceleration>("acceleration", {"velocity_difference", "position_second_difference"},
                                         "how the TDE estimates the accelerations it cannot measure"),
      }};
  return table;
}

ConfigStatus SlidingModeConfig::validate() const {
  if (auto c = check_fields(*this); !c.ok()) return c;
  for (auto c : {limit.validate(), faults.validate(), nominal.validate()})
    if (!c.ok()) return c;
  return {};
}

void SlidingModeConfig::throw_if_invalid() const { throw_if(validate()); }

SlidingModeConfig asmc_tde_defaults() { return SlidingModeConfig{}; }

SlidingModeConfig smc_sac_defaults() {
  SlidingModeConfig c;
  c.Lambda = Vec2(10.0, 13.0);
  c.K = Vec2(5.0, 10.0);
  return c;
}

namespace {

// The layer phi an axis needs on its drive (0: none, the ideal drive): the larger of
//   lag:  K + Lambda / phi <= 1 / (4 lag), the surface's loop s' = -(K + Lambda / phi) s behind
//         the drive's lag critically damped at most (inf when K alone exceeds it: no switching);
//   rate: m Lambda^2 / phi <= R, the switching force's rate at the layer's edge.
double drive_layer(const SlidingModeConfig& c, int i, SurfaceLoop loop) {
  if (loop == SurfaceLoop::kThroughTde) {
    const double limit = drive_surface_limit(c)[i];
    if (!(limit < std::numeric_limits<double>::infinity())) return 0.0;
    const double room = limit - c.K[i];
    return room > 0.0 ? c.Lambda[i] / room : std::numeric_limits<double>::infinity();
  }
  const double lag = c.limit.lag[i], rate = c.limit.rate_limit[i], L = c.Lambda[i];
  double layer = 0.0;
  if (lag > 0.0) {
    const double room = 1.0 / (4.0 * lag) - c.K[i];
    layer = room > 0.0 ? L / room : std::numeric_limits<double>::infinity();
  }
  if (rate < std::numeric_limits<double>::infinity()) layer = std::max(layer, moving_mass(c.nominal, i) * L * L / rate);
  return layer;
}

}  // namespace

Vec2 drive_surface_limit(const SlidingModeConfig& c) {
  Vec2 limit = Vec2::Constant(std::numeric_limits<double>::infinity());
  for (int i = 0; i < 2; ++i) {
    if (c.limit.lag[i] > 0.0) limit[i] = 1.0 / (4.0 * c.limit.lag[i]);
    const double rate = c.limit.rate_limit[i];
    if (rate < std::numeric_limits<double>::infinity())
      limit[i] = std::min(limit[i], rate / (moving_mass(c.nominal, i) * c.Lambda[i]));
  }
  return limit;
}

SwitchingLaw drive_switching(const SlidingModeConfig& c, SurfaceLoop loop) {
  const Vec2 layer(drive_layer(c, 0, loop), drive_layer(c, 1, loop));
  if (!(layer.maxCoeff() > 0.0)) return {c.switching, c.boundary_layer};
  // sign(s) is sat(s / phi) with a layer of zero width.
  const Vec2 configured = c.switching == Switching::kSign ? Vec2::Zero() : c.boundary_layer;
  return {Switching::kSaturation, configured.cwiseMax(layer)};
}

Vec2 surface_rate(const SlidingModeConfig& c, SurfaceLoop loop) {
  const SwitchingLaw law = drive_switching(c, loop);
  Vec2 k;
  for (int i = 0; i < 2; ++i) {
    const double layer = law.kind == Switching::kSign ? 0.0 : law.boundary_layer[i];
    k[i] = layer > 0.0 ? c.K[i] + c.Lambda[i] / layer : std::numeric_limits<double>::infinity();
  }
  return k;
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
    if (kind == Switching::kSign || !(boundary_layer[i] > 0.0)) {  // a layer of zero width is sign(s)
      out[i] = s[i] > 0.0 ? 1.0 : (s[i] < 0.0 ? -1.0 : 0.0);
    } else {
      const double r = s[i] / boundary_layer[i];
      out[i] = r > 1.0 ? 1.0 : (r < -1.0 ? -1.0 : r);
    }
  }
  return out;
}

}  // namespace antisway
