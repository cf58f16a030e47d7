// TDE-LQR under the operator's commands on the industrial chain (sensors, drive, the Kalman
// estimator, the gains designed from the crane): the shaped jog tracked with the swing its own
// motion imposes (JogShaper's swing reference), and the operator stop that follows it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "antisway/control/controlled_stop.hpp"
#include "antisway/control/design.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/crane_presets.hpp"
#include "antisway/model/sensors.hpp"
#include "antisway/sim/simulation.hpp"
#include "stop_outcome.hpp"

namespace antisway {
namespace {

struct Crane {
  CraneParams params;
  ReferenceLimits limits;
};

Crane preset(const char* name) {
  const CranePreset p = crane_preset(name);
  Crane c{p.params, {}};
  c.limits.max_velocity = p.max_velocity;
  c.limits.max_acceleration = p.max_acceleration;
  c.limits.max_jerk = p.max_jerk;
  return c;
}

// A 20 t crane no preset names (benchmarks/operator_targets.py's crane_20t): a 14 m hook rope,
// a 12 t payload 1.5 m under the hook, 0.8 m/s, 0.25 m/s^2, 0.6 m/s^3.
Crane crane_20t() {
  CraneParams p;
  p.M1 = 5000.0;
  p.M2 = 15000.0;
  p.m1 = 600.0;
  p.m2 = 12000.0;
  p.l1 = 14.0;
  p.l2 = 1.5;
  Crane c{with_scaled_losses(p, 0.01, 0.01), {}};
  c.limits.max_velocity = Vec2::Constant(0.8);
  c.limits.max_acceleration = Vec2::Constant(0.25);
  c.limits.max_jerk = Vec2::Constant(0.6);
  return c;
}

SimulationConfig industrial_run(const Crane& crane, double duration) {
  return test_support::industrial_run(crane.params, crane.limits, duration);
}

OperatorCommand jog(double at, Vec2 v) {
  OperatorCommand c;
  c.at = at;
  c.velocity = v;
  return c;
}

struct LoggedRun {
  SimulationLog log;
  SimulationSummary summary;
  double T;
  double q(std::int64_t k, int i) const { return log.q[static_cast<std::size_t>(6 * k + i)]; }
  double q_ref(std::int64_t k, int i) const { return log.q_ref[static_cast<std::size_t>(2 * k + i)]; }
  // The largest payload angle (th3, th4) over [from, to).
  double payload_swing(double from, double to) const {
    double m = 0.0;
    for (std::int64_t k = std::llround(from / T); k < std::min<std::int64_t>(summary.samples, std::llround(to / T)); ++k)
      m = std::max({m, std::abs(q(k, 4)), std::abs(q(k, 5))});
    return m;
  }
  // The largest distance of the trolley from the reference over [from, to).
  double tracking_error(double from, double to) const {
    double m = 0.0;
    for (std::int64_t k = std::llround(from / T); k < std::min<std::int64_t>(summary.samples, std::llround(to / T)); ++k)
      for (int i = 0; i < 2; ++i) m = std::max(m, std::abs(q(k, i) - q_ref(k, i)));
    return m;
  }
};

LoggedRun run_tde_lqr(const Crane& crane, const SimulationConfig& c) {
  TdeLqr ctl(design_controllers(crane.params, 0.002, c.actuator).tde_lqr);
  LoggedRun r{SimulationLog(c.num_samples(ctl.period())), {}, ctl.period()};
  r.summary = simulate(c, ctl, r.log.view());
  EXPECT_EQ(r.summary.samples, c.num_samples(ctl.period())) << r.summary.reason;
  return r;
}

TEST(TdeLqrOperator, TheShapedJogIsTrackedWithTheSwingItImposes) {
  // The jog on overhead_10t (+1 m/s x and +0.5 m/s y from 4 s, zero at 12 s, -0.5 m/s x
  // from 20 s to 26 s). The shaped jog, followed exactly by the pendulum, swings the payload
  // 0.018 rad between 12 and 20 s; regulating the swing to zero, the law left that path by up to
  // 0.20 m (with ideal sensors and drive too) and swung 0.0219 rad. Following the swing reference
  // it stays on the path, and the target is 0.02 rad.
  const Crane crane = preset("overhead_10t");
  SimulationConfig c = industrial_run(crane, 42.0);
  c.operator_input.commands = {jog(4.0, Vec2(1.0, 0.5)), jog(12.0, Vec2::Zero()), jog(20.0, Vec2(-0.5, 0.0)),
                               jog(26.0, Vec2::Zero())};
  const LoggedRun r = run_tde_lqr(crane, c);
  const double swing = r.payload_swing(12.0, 20.0), error = r.tracking_error(4.0, 40.0);
  std::printf("overhead_10t, TDE-LQR, the issue's jog: swing 12-20 s %.4f rad, residual %.2e rad, tracking %.3f m\n",
              swing, r.payload_swing(40.0, 42.0), error);
  EXPECT_LE(swing, 0.02);
  EXPECT_LE(r.payload_swing(40.0, 42.0), 1e-3);
  EXPECT_LE(error, 0.05);
}

TEST(TdeLqrOperator, AStopAfterTheShapedJogStaysWithinTheBrakingDistanceOnACraneNoPresetNames) {
  // crane_20t at 0.6 v_max, stopped at 14 s: the trolley, 0.047 m behind the shaped jog when the
  // stop came (the law had left the path to fight the jog's swing), caught up during the braking
  // and travelled 1.107x the braking distance. On the path, the travel is the reference's.
  const Crane crane = crane_20t();
  SimulationConfig c = industrial_run(crane, 40.0);
  OperatorCommand stop;
  stop.at = 14.0;
  stop.stop = true;
  c.operator_input.commands = {jog(1.0, 0.6 * crane.limits.max_velocity), stop};
  const LoggedRun r = run_tde_lqr(crane, c);
  const std::int64_t k_stop = std::llround(r.summary.stop_at / r.T);
  double ratio = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double d = braking_distance(0.6 * crane.limits.max_velocity[i], crane.limits.max_acceleration[i],
                                      crane.limits.max_jerk[i]);
    double travel = 0.0;
    for (std::int64_t k = k_stop; k < r.summary.samples; ++k) travel = std::max(travel, r.q(k, i) - r.q(k_stop, i));
    ratio = std::max(ratio, travel / d);
  }
  const double swing = r.payload_swing(r.summary.stop_at + 10.0, 40.0);
  std::printf("crane_20t, TDE-LQR, stop at 0.6 v_max: travel %.3f x the braking distance, swing from 10 s after %.2e rad\n",
              ratio, swing);
  EXPECT_LE(ratio, 1.1);
  EXPECT_LT(swing, 5e-3);
}

}  // namespace
}  // namespace antisway
