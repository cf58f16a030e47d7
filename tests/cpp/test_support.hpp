// What several test files share: the paper's reference move (Table 1: (0, 0) -> (3, 3) m in
// T_x = 30 s, T_y = 20 s) as a per-cycle reference sample and as a simulator move.
#pragma once

#include "antisway/control/reference.hpp"
#include "antisway/sim/simulation.hpp"

namespace antisway::test {

inline constexpr double kPeriod = 0.002;  // the paper's control period [s]

// The reference sample of the paper's move at time t (the closed form of eq. 23-24).
inline ReferenceSample paper_ref(double t) { return QuinticReference{}.sample(t); }

// The same move for the simulator's reference generator.
inline Move paper_move() {
  Move m;
  m.at = 0.0;
  m.goal = Vec2(3.0, 3.0);
  m.duration = Vec2(30.0, 20.0);
  return m;
}

}  // namespace antisway::test
