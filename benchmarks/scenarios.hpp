// The two closed-loop scenarios of the paper's section 4, as the benchmarks run them.
//
//   Scenario 1: nominal plant, all four swing angles 0.052 rad at t = 0, the harmonic
//               disturbance of Table 1 evaluated at every RK4 stage.
//   Scenario 2: payload mass 6 kg and hook cable 1.2 m in the plant (the controller keeps the
//               nominal model), white noise held per control period.
//
// Both: 50 s, T = 2 ms, 4 RK4 substeps (plant step T/4 = 0.5 ms), ASMC-TDE with Table 1's
// gains. These mirror python/antisway/scenarios.py (scenario1(), scenario2(): noise standard
// deviations [8, 8, 0.4, 0.4, 0.4, 0.4], seed 2026), which is the reference for results; they
// exist so that the C++ benchmarks need no Python.
#pragma once

#include "antisway/model/disturbance.hpp"
#include "antisway/sim/simulation.hpp"

namespace antisway::bench {

inline constexpr double kPeriod = 0.002;  // T of both scenarios [s]

// Table 1's move: (0, 0) -> (3, 3) m in T_x = 30 s, T_y = 20 s.
inline Move paper_move() {
  Move m;
  m.goal = Vec2(3.0, 3.0);
  m.duration = Vec2(30.0, 20.0);
  return m;
}

inline SimulationConfig scenario1(int substeps = 4, double duration = 50.0) {
  SimulationConfig c;
  c.reference.moves = {paper_move()};
  c.initial.q << 0.0, 0.0, 0.052, 0.052, 0.052, 0.052;
  c.duration = duration;
  c.substeps = substeps;
  c.disturbance = Disturbance::paper_harmonic();
  return c;
}

inline SimulationConfig scenario2(int substeps = 4, double duration = 50.0) {
  SimulationConfig c = scenario1(substeps, duration);
  c.plant.m2 = 6.0;
  c.plant.l1 = 1.2;
  Vec6 sd;
  sd << 8.0, 8.0, 0.4, 0.4, 0.4, 0.4;
  c.disturbance = Disturbance::white_noise(sd, 2026);
  return c;
}

}  // namespace antisway::bench
