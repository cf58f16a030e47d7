// Helpers shared by the simulator's test files: a log filled with one value, a run of one paper move.
#pragma once

#include <algorithm>

#include "antisway/sim/simulation.hpp"
#include "test_support.hpp"

namespace antisway::test {

inline void fill(SimulationLog& log, double v) {
  for (auto* vec : {&log.t, &log.q, &log.qd, &log.q_ref, &log.qd_ref, &log.qdd_ref, &log.force, &log.s, &log.e,
                    &log.f_hat, &log.disturbance, &log.qdd})
    std::fill(vec->begin(), vec->end(), v);
}

inline SimulationConfig one_move(double duration) {
  SimulationConfig c;
  c.duration = duration;
  c.reference.moves = {paper_move()};
  return c;
}

}  // namespace antisway::test
