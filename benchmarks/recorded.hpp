// Realistic inputs for the micro-benchmarks: every control sample of one Scenario 1 run
// (measurements, applied forces, disturbances at the sample times), recorded once.
#pragma once

#include <cstdint>
#include <vector>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/sim/simulation.hpp"
#include "scenarios.hpp"

namespace antisway::bench {

struct Recorded {
  std::vector<Measurement> m;
  std::vector<Vec2> force;
  std::vector<Vec6> disturbance;
  std::vector<ReferenceSample> reference;  // what the simulator's reference generator gave
  double T = kPeriod;
  std::int64_t size() const noexcept { return static_cast<std::int64_t>(m.size()); }
};

inline const Recorded& recorded_scenario1() {
  static const Recorded rec = [] {
    const SimulationConfig cfg = scenario1();
    AsmcTde ctrl;
    SimulationLog log(cfg.num_samples(kPeriod));
    const SimulationSummary sum = simulate(cfg, ctrl, log.view());
    Recorded r;
    for (std::int64_t k = 0; k < sum.samples; ++k) {
      Measurement m;
      Vec2 f;
      Vec6 d;
      for (int i = 0; i < 6; ++i) {
        m.q[i] = log.q[6 * k + i];
        m.qd[i] = log.qd[6 * k + i];
        d[i] = log.disturbance[6 * k + i];
      }
      f << log.force[2 * k], log.force[2 * k + 1];
      ReferenceSample ref;
      ref.pos << log.q_ref[2 * k], log.q_ref[2 * k + 1];
      ref.vel << log.qd_ref[2 * k], log.qd_ref[2 * k + 1];
      ref.acc << log.qdd_ref[2 * k], log.qdd_ref[2 * k + 1];
      r.reference.push_back(ref);
      r.m.push_back(m);
      r.force.push_back(f);
      r.disturbance.push_back(d);
    }
    return r;
  }();
  return rec;
}

}  // namespace antisway::bench
