// A closed loop of the sway filter on the fixed-length crane plant behind a speed drive: the
// operator's speed commands (a jog profile) go through the filter, its speed reference through
// the drive (model/actuator.hpp, speed mode) into the 6-DOF plant (RK4). Shared by
// test_sway_filter.cpp and benchmarks/sway_filter_jog.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "antisway/control/sway_filter.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/model/integrator.hpp"

namespace antisway::jog {

struct Command {
  double at;   // [s]
  Vec2 speed;  // [m/s]
};

// The issue's jog: +1 m/s x and +0.5 m/s y from 4 s, stop at 12 s, -0.5 m/s x from 20 s to 26 s.
inline std::vector<Command> issue_profile() {
  return {{4.0, Vec2(1.0, 0.5)}, {12.0, Vec2(0.0, 0.0)}, {20.0, Vec2(-0.5, 0.0)}, {26.0, Vec2(0.0, 0.0)}};
}

struct Trace {
  std::vector<double> time, swing, trolley_speed_x;
  int filter_faults = 0;  // cycles whose status was worse than kSpeedLimited
  bool plant_ok = true;
};

// The largest angle of the four swing angles (hook and payload, both planes) [rad].
inline double largest_angle(const Vec6& q) { return q.segment<4>(2).cwiseAbs().maxCoeff(); }

// The largest swing over [from, to] of a trace.
inline double largest_swing(const Trace& tr, double from, double to) {
  double m = 0.0;
  for (std::size_t k = 0; k < tr.time.size(); ++k)
    if (tr.time[k] >= from && tr.time[k] <= to) m = std::max(m, tr.swing[k]);
  return m;
}

// Runs the loop for `duration` seconds at the filter's period, `substeps` RK4 steps a period.
// `angle_noise`: the amplitude of a deterministic pseudo-random error on the measured angles.
inline Trace run(const CraneParams& crane, const ActuatorConfig& drive_config, const SwayFilterConfig& fc,
                 const std::vector<Command>& commands, double duration, int substeps = 2, double angle_noise = 0.0) {
  SwayFilter filter(fc, crane);
  Actuator drive(drive_config, fc.period, substeps);
  State s;
  s.q.setZero();
  s.qd.setZero();
  Trace tr;
  Vec2 joystick = Vec2::Zero();
  std::size_t next = 0;
  unsigned seed = 12345u;
  const double h = fc.period / substeps;
  const long long n = static_cast<long long>(std::llround(duration / fc.period));
  for (long long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * fc.period;
    while (next < commands.size() && commands[next].at <= t + 1e-12) joystick = commands[next++].speed;
    SwayFilterInput in;
    in.speed = joystick;
    in.rope_length = crane.l1;
    in.angles = s.q.segment<4>(2);
    for (int i = 0; i < 4 && angle_noise > 0.0; ++i) {
      seed = seed * 1664525u + 1013904223u;
      in.angles[i] += angle_noise * (2.0 * (seed >> 8) / 16777216.0 - 1.0);
    }
    SwayFilterOutput out;
    if (filter.update(in, t, out) > SwayFilterStatus::kSpeedLimited) ++tr.filter_faults;
    tr.time.push_back(t);
    tr.swing.push_back(largest_angle(s.q));
    tr.trolley_speed_x.push_back(s.qd[0]);
    drive.command(Vec2::Zero(), out.speed);
    for (int j = 0; j < substeps; ++j) {
      const Vec2 force = drive.step(s.qd.head<2>());
      if (rk4_step(crane, s, h, force, Vec6::Zero()) != DynamicsStatus::kOk) {
        tr.plant_ok = false;
        return tr;
      }
    }
  }
  return tr;
}

}  // namespace antisway::jog
