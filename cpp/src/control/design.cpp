#include "antisway/control/design.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "antisway/control/input_shaper.hpp"

namespace antisway {
namespace {

// The prototype of the similarity: Table 1's lightest moving mass (x: M1 + m1 + m2) [kg].
constexpr double kLabLightMass = 25.0;
// The shaped loops' design on the lab crane (docs/input_shaping.md): bandwidth, damping and the
// integral gain per unit of Kp.
constexpr double kLabLoopBandwidth = 5.0, kLoopDamping = 0.9, kLabIntegralRate = 0.8;

std::vector<double> values(const Vec2& v) { return {v[0], v[1]}; }
std::vector<double> values(const Vec6& v) { return {v[0], v[1], v[2], v[3], v[4], v[5]}; }

// Six significant digits: a rule's sentence, not its value.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

struct Scales {
  double rho, mu;
};

void design_sliding(SlidingModeConfig& c, const Scales& s, const char* family, std::vector<DesignRule>& rules) {
  const std::string f = family;
  const std::string r = num(s.rho);
  c.Gamma *= s.rho;
  c.K *= s.rho;
  c.boundary_layer /= s.rho;
  c.M_const *= s.mu;
  rules.push_back({f, "Gamma", values(c.Gamma), "Table 1's Gamma [1/s] times rho = " + r + ": the surface's time constant in the crane's own time"});
  rules.push_back({f, "K", values(c.K), "Table 1's K [1/s] times rho = " + r});
  rules.push_back({f, "Lambda", values(c.Lambda), "Table 1's Lambda [m/s^2], unchanged: an acceleration, the same under similarity at the same g"});
  rules.push_back({f, "boundary_layer", values(c.boundary_layer), "0.05 m/s divided by rho = " + r + ": a speed, length / time = g / w"});
  rules.push_back({f, "M_const", values(c.M_const), "0.7 kg times mu = " + num(s.mu) +
                                                     ": the TDE lag gamma = M / m_x per sample of Table 1 (0.028) on the lighter axis, the same M on both axes as Table 1"});
}

void design_tde_lqr(TdeLqrConfig& c, const Scales& s, std::vector<DesignRule>& rules) {
  const double r2 = s.rho * s.rho;
  c.Q[0] *= r2 * r2;
  c.Q[1] *= r2;
  c.Q[4] /= r2;
  c.Q[5] /= r2;
  c.M_const *= s.mu;
  rules.push_back({"tde_lqr", "Q", values(c.Q),
                   "[400 rho^4, 40 rho^2, 200, 200, 20 / rho^2, 20 / rho^2], rho = " + num(s.rho) +
                       ": the lab's weights in the crane's units of length g / w^2 and time 1 / w (R = 1 on the acceleration), the first two on the payload's position and speed"});
  rules.push_back({"tde_lqr", "R", {c.R}, "1 on the commanded acceleration, the reference of the weights"});
  rules.push_back({"tde_lqr", "M_const", values(c.M_const), "0.7 kg times mu = " + num(s.mu) +
                                                             " at T = 2 ms (TDE-LQR scales it with T by its own rule)"});
}

void design_shaped_pd(ShapedPdConfig& c, const CraneParams& p, const Scales& s, std::vector<DesignRule>& rules) {
  const double wc = kLabLoopBandwidth * s.rho;
  for (int i = 0; i < 2; ++i) {
    const double m = moving_mass(p, i);
    c.Kp[i] = m * (wc * wc);
    c.Kd[i] = 2.0 * kLoopDamping * wc * m;
    c.Ki[i] = kLabIntegralRate * s.rho * c.Kp[i];
  }
  rules.push_back({"shaped_pd", "Kp", values(c.Kp), "m_a wc^2 with wc = 5 rad/s times rho = " + num(wc) + " rad/s, m_a the axis' moving mass"});
  rules.push_back({"shaped_pd", "Kd", values(c.Kd), "2 0.9 wc m_a: damping 0.9 of the loop m_a s^2 + Kd s + Kp"});
  rules.push_back({"shaped_pd", "Ki", values(c.Ki), "0.8 rho Kp: an integral time of 1.25 s / rho"});
}

bool any_finite(const Vec2& v) { return std::isfinite(v[0]) || std::isfinite(v[1]); }

// Every controller's limit is `limit`, with a rule for each of its fields that is not the ideal
// drive's default.
void set_limits(ControllerDesign& d, const ActuatorLimit& limit) {
  d.asmc_tde.limit = d.smc_sac.limit = d.tde_lqr.limit = d.shaped_pd.limit = limit;
  for (const char* f : {"asmc_tde", "smc_sac", "tde_lqr", "shaped_pd"}) {
    if (any_finite(limit.max_force))
      d.rules.push_back({f, "max_force", values(limit.max_force), "the drive's force limit (ActuatorConfig.max_force)"});
    if (any_finite(limit.rate_limit))
      d.rules.push_back({f, "rate_limit", values(limit.rate_limit),
                         "the drive's rate limit (ActuatorConfig.rate_limit): the model of the drive the force applied is predicted from"});
    if (limit.lag[0] > 0.0 || limit.lag[1] > 0.0)
      d.rules.push_back({f, "lag", values(limit.lag),
                         "the drive's lag (ActuatorConfig.lag): the model of the drive the force applied is predicted from"});
  }
}

void append_rule(std::vector<DesignRule>& rules, const char* family, const char* field, const Vec2& value,
                 const std::string& text) {
  for (DesignRule& r : rules)
    if (r.family == family && r.field == field) {
      r.value = values(value);
      r.rule += text;
    }
}

// The TDE of eq. 12, F_k = F_{k-1} + M (u - qdd_a), corrects the fraction gamma = M / m of its
// error per period: an inner loop of bandwidth g = M / (m T). The surface's loop s' = -k s
// (surface_rate: its rate inside the layer the drive gives the switching) acts through it behind
// the drive's lag tau: tau s^3 + s^2 + g s + k g = 0. An inner loop only as fast as the outer
// (g = k) leaves that loop poorly damped (0.38 at the lag rule's k = 1 / (4 tau)), and the
// drive's rate limit, whose phase lag grows with the force amplitude, turns a disturbance large
// enough into a growing swing. g = 2 k is the loop's most damped: at k = 1 / (4 tau) its three
// roots all lie at |s| = 1 / (2 tau), the pair with damping 0.5 (the cubic factors as
// (s + 1 / (2 tau)) (s^2 + s / (2 tau) + 1 / (4 tau^2))); without a lag, s^2 + g s + k g has
// damping 1 / sqrt(2). So on an axis with a drive model M = max(M, 2 m T k), at most m (gamma =
// 1, a whole period's error corrected in one step: the fastest a one-period estimate goes).
constexpr double kTdeOverSurfaceRate = 2.0;

void design_tde_on_drive(SlidingModeConfig& c, const char* family, std::vector<DesignRule>& rules) {
  const Vec2 k = surface_rate(c, SurfaceLoop::kThroughTde);
  bool raised = false;
  for (int i = 0; i < 2; ++i) {
    const bool drive = c.limit.lag[i] > 0.0 || std::isfinite(c.limit.rate_limit[i]);
    if (!drive || !std::isfinite(k[i])) continue;
    const double m = moving_mass(c.nominal, i), needed = std::min(m, kTdeOverSurfaceRate * m * c.T * k[i]);
    if (needed > c.M_const[i]) {
      c.M_const[i] = needed;
      raised = true;
    }
  }
  if (!raised) return;
  append_rule(rules, family, "M_const", c.M_const,
              "; on the drive at least 2 m T k (k = " + num(k[0]) + ", " + num(k[1]) +
                  " 1/s, the surface's rate in its layer, at most m): the TDE's loop M / (m T) twice the surface's, "
                  "the loop behind the drive's lag at its most damped");
}

// The surface loop of a TDE law runs at most as fast as its drive lets it (drive_surface_limit:
// the drive's lag critically damped, its rate limit slewing the switching force). The layer gives
// the rest of the loop's rate to the switching; where K alone is faster than the drive lets the
// loop run, the sliding design is slowed as a whole: K to the limit and Gamma by the same factor,
// so that the error loop e' = -Gamma e + s keeps Table 1's ratio to the surface loop it acts
// through (the same design in a slower time).
void design_surface_on_drive(SlidingModeConfig& c, const char* family, std::vector<DesignRule>& rules) {
  const Vec2 limit = drive_surface_limit(c);
  bool slowed = false;
  for (int i = 0; i < 2; ++i) {
    if (!(c.K[i] > limit[i])) continue;
    c.Gamma[i] *= limit[i] / c.K[i];
    c.K[i] = limit[i];
    slowed = true;
  }
  if (!slowed) return;
  const std::string why = "; on the drive at most its surface limit (" + num(limit[0]) + ", " + num(limit[1]) +
                          " 1/s: min(1 / (4 lag), rate_limit / (m Lambda)))";
  append_rule(rules, family, "K", c.K, why);
  append_rule(rules, family, "Gamma", c.Gamma, "; slowed with K by the same factor where K exceeded the drive's surface limit");
}

void check_inputs(const CraneParams& nominal, double T, const Vec2& max_force) {
  throw_if(nominal.validate());
  if (!(T > 0.0) || !std::isfinite(T)) throw_if(ConfigStatus::violation("ControllerDesign", "T", T, "> 0 and finite"));
  for (int i = 0; i < 2; ++i)
    if (!(max_force[i] > 0.0))
      throw_if(ConfigStatus::violation("ControllerDesign", std::string("max_force[") + "xy"[i] + "]", max_force[i],
                                       "> 0 (inf: no limit)"));
}

ControllerDesign design_for(const CraneParams& nominal, double T, const ActuatorLimit& limit);

}  // namespace

double slow_swing_frequency(const CraneParams& nominal) {
  CraneParams undamped = nominal;
  undamped.d_1 = undamped.d_2 = undamped.d_3 = undamped.d_4 = 0.0;
  return swing_modes(undamped, 0)[0].omega;
}

ActuatorLimit drive_limit(const ActuatorConfig& actuator) noexcept {
  ActuatorLimit limit;
  limit.max_force = actuator.max_force;
  limit.rate_limit = actuator.rate_limit;
  limit.lag = actuator.lag;
  return limit;
}

ControllerDesign design_controllers(const CraneParams& nominal, double T, const Vec2& max_force) {
  ActuatorLimit limit;
  limit.max_force = max_force;
  return design_for(nominal, T, limit);
}

ControllerDesign design_controllers(const CraneParams& nominal, double T, const ActuatorConfig& actuator) {
  throw_if(actuator.validate());
  return design_for(nominal, T, drive_limit(actuator));
}

namespace {

ControllerDesign design_for(const CraneParams& nominal, double T, const ActuatorLimit& limit) {
  check_inputs(nominal, T, limit.max_force);
  ControllerDesign d;
  d.slow_frequency = slow_swing_frequency(nominal);
  // rho and mu are exactly 1 on the lab crane: the same computation on the same numbers.
  d.frequency_ratio = d.slow_frequency / slow_swing_frequency(CraneParams{});
  d.mass_ratio = std::min(moving_mass(nominal, 0), moving_mass(nominal, 1)) / kLabLightMass;
  const Scales s{d.frequency_ratio, d.mass_ratio};

  d.asmc_tde = asmc_tde_defaults();
  d.smc_sac = smc_sac_defaults();
  design_sliding(d.asmc_tde, s, "asmc_tde", d.rules);
  design_sliding(d.smc_sac, s, "smc_sac", d.rules);
  design_tde_lqr(d.tde_lqr, s, d.rules);
  design_shaped_pd(d.shaped_pd, nominal, s, d.rules);

  d.acceleration_noise = 0.01 / std::sqrt(s.rho);
  d.angular_noise = 0.02 * s.rho * std::sqrt(s.rho);
  d.force_noise = 10.0 * s.mu * std::sqrt(s.rho);
  d.rules.push_back({"estimator", "acceleration_noise", {d.acceleration_noise}, "0.01 m/s^2/sqrt(Hz) / sqrt(rho): an acceleration density, acceleration sqrt(time)"});
  d.rules.push_back({"estimator", "angular_noise", {d.angular_noise}, "0.02 rad/s^2/sqrt(Hz) rho^1.5: angular acceleration w^2 times sqrt(time)"});
  d.rules.push_back({"estimator", "force_noise", {d.force_noise}, "10 N/s/sqrt(Hz) mu sqrt(rho): force rate mu w times sqrt(time)"});

  set_limits(d, limit);

  d.asmc_tde.T = d.smc_sac.T = d.tde_lqr.T = d.shaped_pd.T = T;
  d.asmc_tde.nominal = d.smc_sac.nominal = d.tde_lqr.nominal = d.shaped_pd.nominal = nominal;
  design_surface_on_drive(d.asmc_tde, "asmc_tde", d.rules);
  design_tde_on_drive(d.asmc_tde, "asmc_tde", d.rules);
  d.asmc_tde.throw_if_invalid();
  d.smc_sac.throw_if_invalid();
  d.shaped_pd.throw_if_invalid();
  d.tde_lqr.throw_if_invalid();
  return d;
}

}  // namespace

EstimatorConfig with_designed_noise(EstimatorConfig config) {
  const ControllerDesign d = design_controllers(config.nominal, kTdeLqrReferencePeriod);
  config.acceleration_noise = d.acceleration_noise;
  config.angular_noise = d.angular_noise;
  config.force_noise = d.force_noise;
  return config;
}

}  // namespace antisway
