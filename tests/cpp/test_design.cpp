// The crane presets and the controller design from the nominal crane: the lab crane's design is
// Table 1 and this project's defaults to the last bit; on any other crane each rule is the
// similarity scaling it states (frequencies by rho, masses by mu); unknown presets are refused
// with the list of the known ones.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "antisway/control/design.hpp"
#include "antisway/control/input_shaper.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/crane_presets.hpp"

namespace antisway {
namespace {

TEST(Design, LabCraneIsTable1Exactly) {
  const ControllerDesign d = design_controllers(CraneParams{}, 0.002);
  EXPECT_EQ(d.frequency_ratio, 1.0);
  EXPECT_EQ(d.mass_ratio, 1.0);
  const SlidingModeConfig a = asmc_tde_defaults(), s = smc_sac_defaults();
  for (const auto& [got, want] : {std::pair{d.asmc_tde, a}, std::pair{d.smc_sac, s}}) {
    EXPECT_EQ(got.Gamma, want.Gamma);
    EXPECT_EQ(got.M_const, want.M_const);
    EXPECT_EQ(got.Lambda, want.Lambda);
    EXPECT_EQ(got.K, want.K);
    EXPECT_EQ(got.boundary_layer, want.boundary_layer);
    EXPECT_TRUE(got.limit.max_force.array().isInf().all());
  }
  const TdeLqrConfig l;
  EXPECT_EQ(d.tde_lqr.Q, l.Q);
  EXPECT_EQ(d.tde_lqr.R, l.R);
  EXPECT_EQ(d.tde_lqr.M_const, l.M_const);
  const ShapedPdConfig p;
  EXPECT_EQ(d.shaped_pd.Kp, p.Kp);
  EXPECT_EQ(d.shaped_pd.Kd, p.Kd);
  EXPECT_EQ(d.shaped_pd.Ki, p.Ki);
  const EstimatorConfig e;
  EXPECT_EQ(d.acceleration_noise, e.acceleration_noise);
  EXPECT_EQ(d.angular_noise, e.angular_noise);
  EXPECT_EQ(d.force_noise, e.force_noise);
}

// A crane no preset names: a 20 m hook cable, a 500 kg payload under a 2 t hoist.
CraneParams unnamed_crane() {
  CraneParams p;
  p.M1 = 2000.0;
  p.M2 = 6000.0;
  p.m1 = 150.0;
  p.m2 = 500.0;
  p.l1 = 20.0;
  p.l2 = 0.8;
  return with_scaled_losses(p, 0.01, 0.01);
}

TEST(Design, EachRuleIsItsSimilarityScaling) {
  const CraneParams p = unnamed_crane();
  const ControllerDesign d = design_controllers(p, 0.002);
  const double w = swing_modes(CraneParams{}, 0)[0].omega;  // damped lab mode, within 1e-5 of the undamped
  const double rho = d.frequency_ratio, mu = d.mass_ratio;
  EXPECT_NEAR(rho, d.slow_frequency / w, 1e-5 * rho);
  EXPECT_DOUBLE_EQ(mu, (p.M1 + p.m1 + p.m2) / 25.0);
  // a 20 m pendulum: the slow mode is near sqrt(g / (l1 + l2)) (payload light beside the cable)
  EXPECT_NEAR(d.slow_frequency, std::sqrt(p.g / (p.l1 + p.l2)), 0.05 * d.slow_frequency);
  EXPECT_DOUBLE_EQ(d.asmc_tde.Gamma[1], 15.0 * rho);
  EXPECT_DOUBLE_EQ(d.asmc_tde.K[0], 5.0 * rho);
  EXPECT_DOUBLE_EQ(d.smc_sac.Lambda[1], 13.0);
  EXPECT_DOUBLE_EQ(d.asmc_tde.boundary_layer[0], 0.05 / rho);
  EXPECT_DOUBLE_EQ(d.asmc_tde.M_const[1], 0.7 * mu);
  EXPECT_DOUBLE_EQ(d.tde_lqr.Q[0], 400.0 * std::pow(rho, 4));
  EXPECT_DOUBLE_EQ(d.tde_lqr.Q[5], 20.0 / (rho * rho));
  const double wc = 5.0 * rho, my = p.M2 + p.m1 + p.m2;
  EXPECT_DOUBLE_EQ(d.shaped_pd.Kp[1], my * wc * wc);
  EXPECT_DOUBLE_EQ(d.shaped_pd.Kd[1], 2.0 * 0.9 * wc * my);
  EXPECT_DOUBLE_EQ(d.shaped_pd.Ki[1], 0.8 * rho * d.shaped_pd.Kp[1]);
  // the TDE lag per sample on the lighter axis is Table 1's 0.7 / 25
  EXPECT_DOUBLE_EQ(d.tde_lqr.M_const[0] / moving_mass(p, 0), 0.7 / 25.0);
  // the designed TDE-LQR is built (its Riccati and stability checks pass)
  EXPECT_NO_THROW(TdeLqr{d.tde_lqr});
}

TEST(Design, TheDrivesForceLimitIsEveryControllersLimit) {
  const ControllerDesign d = design_controllers(unnamed_crane(), 0.002, Vec2(3000.0, 8000.0));
  EXPECT_EQ(d.tde_lqr.limit.max_force, Vec2(3000.0, 8000.0));
  EXPECT_EQ(d.shaped_pd.limit.max_force, Vec2(3000.0, 8000.0));
  EXPECT_EQ(d.asmc_tde.limit.max_force, Vec2(3000.0, 8000.0));
  EXPECT_THROW(design_controllers(unnamed_crane(), 0.002, Vec2(0.0, 1.0)), ConfigError);
  EXPECT_THROW(design_controllers(unnamed_crane(), -1.0), ConfigError);
}

TEST(Design, TheDriveIsEveryControllersModelOfItsDrive) {
  // an unnamed drive on an unnamed crane: its force limit, rate limit and lag reach every
  // controller's limit, each with its rule
  ActuatorConfig a;
  a.max_force = Vec2(3000.0, 8000.0);
  a.rate_limit = Vec2(9000.0, 21000.0);
  a.lag = Vec2(0.015, 0.025);
  const ControllerDesign d = design_controllers(unnamed_crane(), 0.002, a);
  for (const ActuatorLimit* l : {&d.asmc_tde.limit, &d.smc_sac.limit, &d.tde_lqr.limit, &d.shaped_pd.limit}) {
    EXPECT_EQ(l->max_force, a.max_force);
    EXPECT_EQ(l->rate_limit, a.rate_limit);
    EXPECT_EQ(l->lag, a.lag);
  }
  int rate_rules = 0, lag_rules = 0;
  for (const DesignRule& r : d.rules) {
    rate_rules += r.field == "rate_limit";
    lag_rules += r.field == "lag";
  }
  EXPECT_EQ(rate_rules, 4);
  EXPECT_EQ(lag_rules, 4);
  // an ideal drive leaves the ideal limit and adds no rule
  const ControllerDesign ideal = design_controllers(unnamed_crane(), 0.002, ActuatorConfig{});
  EXPECT_EQ(ideal.tde_lqr.limit.rate_limit, ActuatorLimit{}.rate_limit);
  EXPECT_EQ(ideal.tde_lqr.limit.lag, ActuatorLimit{}.lag);
  EXPECT_EQ(ideal.rules.size(), design_controllers(unnamed_crane(), 0.002).rules.size());
  a.lag[1] = -1.0;
  EXPECT_THROW(design_controllers(unnamed_crane(), 0.002, a), ConfigError);
}

TEST(Design, OnADriveTheTdeIsTwiceAsFastAsTheSurface) {
  // the industrial drive (20 ms, 2,000 N/s) on the lab crane: the layer makes the surface's rate
  // 1 / (4 lag) = 12.5 1/s on both axes; the TDE loop M / (m T) is raised to 2 k = 25 rad/s
  // (Table 1's is 14 rad/s on x, 7.8 on y): M = 2 m T k, 1.25 kg on x (25 kg), 2.25 kg on y (45 kg)
  ActuatorConfig industrial;
  industrial.lag = Vec2(0.02, 0.02);
  industrial.rate_limit = Vec2(2000.0, 2000.0);
  const ControllerDesign lab = design_controllers(CraneParams{}, 0.002, industrial);
  EXPECT_NEAR(lab.asmc_tde.M_const[0], 2.0 * 25.0 * 0.002 * 12.5, 1e-12);
  EXPECT_NEAR(lab.asmc_tde.M_const[1], 2.0 * 45.0 * 0.002 * 12.5, 1e-12);
  EXPECT_EQ(lab.smc_sac.M_const, Vec2(0.7, 0.7));  // no TDE loop in SMC-SAC
  // an unnamed drive on an unnamed crane: g >= 2 k on each axis, M at most the axis' moving mass
  ActuatorConfig a;
  a.rate_limit = Vec2(9000.0, 21000.0);
  a.lag = Vec2(0.015, 0.025);
  for (const ActuatorConfig& drive : {a, industrial}) {
    const ControllerDesign d = design_controllers(unnamed_crane(), 0.002, drive);
    const Vec2 k = surface_rate(d.asmc_tde);
    for (int i = 0; i < 2; ++i) {
      const double m = moving_mass(d.asmc_tde.nominal, i);
      EXPECT_GE(d.asmc_tde.M_const[i] / (m * 0.002), std::min(2.0 * k[i], 1.0 / 0.002) * (1.0 - 1e-12)) << i;
      EXPECT_LE(d.asmc_tde.M_const[i], m) << i;
    }
  }
  // the ideal drive keeps Table 1's
  EXPECT_EQ(design_controllers(CraneParams{}, 0.002, ActuatorConfig{}).asmc_tde.M_const, Vec2(0.7, 0.7));
}

TEST(Design, OnADriveTheSurfaceLoopIsNoFasterThanTheDriveLetsIt) {
  // per axis the surface loop of ASMC-TDE (K + Lambda / phi in its layer) is at most
  // min(1 / (4 lag), R / (m Lambda)); where K alone exceeds it, K is the limit and Gamma is
  // slowed by the same factor. Lab crane, 1,000 N/s and no lag: the limit is R / (m Lambda)
  // = 1000 / (25 x 1.5) = 26.7 1/s on x (K_x = 5 kept) and 1000 / (45 x 2.5) = 8.89 1/s on y
  ActuatorConfig weak;
  weak.rate_limit = Vec2(1000.0, 1000.0);
  const ControllerDesign lab = design_controllers(CraneParams{}, 0.002, weak);
  const Vec2 limit = drive_surface_limit(lab.asmc_tde);
  EXPECT_NEAR(limit[0], 1000.0 / (25.0 * 1.5), 1e-9);
  EXPECT_NEAR(limit[1], 1000.0 / (45.0 * 2.5), 1e-9);
  EXPECT_EQ(lab.asmc_tde.K[0], 5.0);
  EXPECT_EQ(lab.asmc_tde.Gamma[0], 12.0);
  EXPECT_EQ(lab.asmc_tde.K[1], limit[1]);
  EXPECT_NEAR(lab.asmc_tde.Gamma[1], 15.0 * limit[1] / 10.0, 1e-12);
  const Vec2 k = surface_rate(lab.asmc_tde, SurfaceLoop::kThroughTde);
  EXPECT_NEAR(k[0], limit[0], 1e-9);
  EXPECT_NEAR(k[1], limit[1], 1e-9);  // K alone: no switching term on y
  EXPECT_EQ(drive_switching(lab.asmc_tde, SurfaceLoop::kThroughTde).boundary_layer[1],
            std::numeric_limits<double>::infinity());
  // a 40 ms lag: 1 / (4 lag) = 6.25 1/s, below K_y = 10
  ActuatorConfig slow;
  slow.lag = Vec2(0.04, 0.04);
  const ControllerDesign lagged = design_controllers(CraneParams{}, 0.002, slow);
  EXPECT_EQ(lagged.asmc_tde.K, Vec2(5.0, 6.25));
  EXPECT_NEAR(lagged.asmc_tde.Gamma[1], 15.0 * 0.625, 1e-12);
  // the industrial drive (20 ms, 2,000 N/s) keeps Table 1's K and Gamma: its limit is 12.5 1/s
  ActuatorConfig industrial;
  industrial.lag = Vec2(0.02, 0.02);
  industrial.rate_limit = Vec2(2000.0, 2000.0);
  const ControllerDesign ind = design_controllers(CraneParams{}, 0.002, industrial);
  EXPECT_EQ(ind.asmc_tde.K, Vec2(5.0, 10.0));
  EXPECT_EQ(ind.asmc_tde.Gamma, Vec2(12.0, 15.0));
  // an unnamed crane and drive: the loop within the limit on both axes; SMC-SAC untouched
  ActuatorConfig a;
  a.rate_limit = Vec2(3000.0, 700.0);
  a.lag = Vec2(0.05, 0.01);
  const ControllerDesign d = design_controllers(unnamed_crane(), 0.002, a);
  const Vec2 kd = surface_rate(d.asmc_tde, SurfaceLoop::kThroughTde), ld = drive_surface_limit(d.asmc_tde);
  for (int i = 0; i < 2; ++i) EXPECT_LE(kd[i], ld[i] * (1.0 + 1e-12)) << i;
  EXPECT_EQ(d.smc_sac.K, design_controllers(unnamed_crane(), 0.002).smc_sac.K);
  // the ideal drive: no limit, Table 1 exactly
  EXPECT_TRUE(drive_surface_limit(design_controllers(CraneParams{}, 0.002).asmc_tde).array().isInf().all());
}

TEST(CranePresets, LabIsTable1AndUnknownNamesAreRefusedWithTheKnownOnes) {
  const CranePreset lab = crane_preset("lab");
  const CraneParams t1;
  EXPECT_EQ(lab.params.M1, t1.M1);
  EXPECT_EQ(lab.params.m2, t1.m2);
  EXPECT_EQ(lab.params.d_3, t1.d_3);
  EXPECT_EQ(lab.goal, Vec2(3.0, 3.0));
  EXPECT_EQ(lab.travel_time, Vec2(30.0, 20.0));
  EXPECT_EQ(crane_preset_names().size(), 3u);
  try {
    crane_preset("gantry_41t");
    FAIL() << "an unknown preset was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const auto& n : crane_preset_names()) EXPECT_NE(what.find("'" + n + "'"), std::string::npos) << what;
    EXPECT_NE(what.find("gantry_41t"), std::string::npos);
  }
}

TEST(CranePresets, IndustrialCranesFollowTheirRules) {
  for (const char* name : {"overhead_10t", "gantry_40t"}) {
    const CranePreset c = crane_preset(name);
    const CraneParams& p = c.params;
    EXPECT_TRUE(p.validate().ok()) << name;
    const double mx = p.M1 + p.m1 + p.m2;
    EXPECT_NEAR(p.f_rx, 0.01 * mx * p.g, 1e-9 * p.f_rx) << name;
    EXPECT_NEAR(c.rated_force[0], 1.5 * (mx * c.max_acceleration[0] + p.f_rx), 1e-9 * c.rated_force[0]);
    // the lab's damping ratio per stage: the slow mode stays lightly damped
    const auto modes = swing_modes(p, 0);
    EXPECT_LT(modes[0].zeta, 0.01) << name;
    EXPECT_GT(c.max_velocity.minCoeff(), 0.0);
    EXPECT_GT(c.duration, 0.0);
    EXPECT_GE(c.rated_load, p.m2) << name;
  }
}

TEST(CranePresets, TheIndustrialDriveIsSizedForTheCraneAndIsTheLabsOnTheLab) {
  for (const std::string& name : actuator_preset_names()) {
    const ActuatorConfig lab = crane_actuator_preset(name, CraneParams{}), plain = actuator_preset(name);
    EXPECT_EQ(lab.rate_limit, plain.rate_limit) << name;
    EXPECT_EQ(lab.speed_gain, plain.speed_gain) << name;
  }
  const CraneParams p = crane_preset("overhead_10t").params;
  const ActuatorConfig a = crane_actuator_preset("industrial_speed", p);
  const double my = p.M2 + p.m1 + p.m2;
  EXPECT_DOUBLE_EQ(a.rate_limit[1], 2000.0 * my / 45.0);
  EXPECT_DOUBLE_EQ(a.speed_gain[1], my / 0.02);  // moving mass / 20 ms, as on the lab
  EXPECT_EQ(a.lag, actuator_preset("industrial").lag);
  EXPECT_TRUE(crane_actuator_preset("ideal", p).ideal());
  EXPECT_THROW(crane_actuator_preset("industrial_torque", p), ConfigError);
}

}  // namespace
}  // namespace antisway
