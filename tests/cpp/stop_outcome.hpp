// The operator tests' industrial set-up (industrial_run) and the operator targets' stop from a
// jog, measured in the simulator for any law: overhead_10t (or another preset) on the industrial
// sensors with the Kalman estimator, a jog at `fraction` of v_max on both axes from 1 s, an
// operator stop at 14 s. The trolley's largest travel past the stop point per axis over the
// braking distance at the limits (target <= 1.1), and the largest angle from 10 s after the stop
// on (target < 5e-3 rad).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "antisway/control/controlled_stop.hpp"
#include "antisway/control/estimator.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/crane_presets.hpp"
#include "antisway/model/sensors.hpp"
#include "antisway/sim/simulation.hpp"

namespace antisway::test_support {

struct StopOutcome {
  double travel_ratio = 0.0, swing_after = 0.0;
  bool completed = false;
};

// A crane on the industrial chain (sensors, the drive `actuator`, the Kalman estimator with its
// designed noise densities), no disturbance, within `limits`: the operator targets' set-up.
inline SimulationConfig industrial_run(const CraneParams& plant, const ReferenceLimits& limits, double duration,
                                       const char* actuator = "industrial") {
  SimulationConfig c;
  c.plant = plant;
  c.disturbance = Disturbance::none();
  c.duration = duration;
  c.substeps = 2;
  c.sensors = crane_sensor_preset("industrial", plant);
  c.actuator = crane_actuator_preset(actuator, plant);
  EstimatorConfig e;
  e.kind = EstimatorKind::kKalman;
  e.input = c.sensors.force_measured == Vec2::Ones() ? EstimatorInput::kForce : EstimatorInput::kNone;
  e.nominal = plant;
  c.estimator = with_designed_noise(e);
  c.reference.limits = limits;
  return c;
}

inline ReferenceLimits preset_limits(const CranePreset& p) {
  ReferenceLimits l;
  l.max_velocity = p.max_velocity;
  l.max_acceleration = p.max_acceleration;
  l.max_jerk = p.max_jerk;
  return l;
}

inline SimulationConfig industrial_stop_run(const CranePreset& p, const char* actuator, double fraction) {
  SimulationConfig c = industrial_run(p.params, preset_limits(p), 30.0, actuator);
  OperatorCommand jog, stop;
  jog.at = 1.0;
  jog.velocity = fraction * p.max_velocity;
  stop.at = 14.0;
  stop.stop = true;
  c.operator_input.commands = {jog, stop};
  return c;
}

inline StopOutcome operator_stop(const CranePreset& p, const SimulationConfig& c, Controller& ctl, double fraction) {
  SimulationLog log(c.num_samples(ctl.period()));
  const SimulationSummary s = simulate(c, ctl, log.view());
  StopOutcome o;
  o.completed = s.samples == c.num_samples(ctl.period());
  const std::int64_t k_stop = std::llround(s.stop_at / ctl.period());
  for (int i = 0; i < 2; ++i) {
    const double d = braking_distance(fraction * p.max_velocity[i], p.max_acceleration[i], p.max_jerk[i]);
    const double x0 = log.q[static_cast<std::size_t>(6 * k_stop + i)];
    double travel = 0.0;
    for (std::int64_t k = k_stop; k < s.samples; ++k)
      travel = std::max(travel, log.q[static_cast<std::size_t>(6 * k + i)] - x0);
    o.travel_ratio = std::max(o.travel_ratio, travel / d);
  }
  for (std::int64_t k = std::llround((s.stop_at + 10.0) / ctl.period()); k < s.samples; ++k)
    for (int i = 2; i < 6; ++i) o.swing_after = std::max(o.swing_after, std::abs(log.q[static_cast<std::size_t>(6 * k + i)]));
  std::printf("%s, %s, stop at %.1f v_max: largest travel %.3f x the braking distance, swing from 10 s after %.2e rad\n",
              p.name.c_str(), ctl.name(), fraction, o.travel_ratio, o.swing_after);
  return o;
}

}  // namespace antisway::test_support
