// What several test files share: the paper's reference move (Table 1: (0, 0) -> (3, 3) m in
// T_x = 30 s, T_y = 20 s) as a per-cycle reference sample and as a simulator move, and a crane
// whose parameters tell each other apart.
#pragma once

#include "antisway/control/reference.hpp"
#include "antisway/model/params.hpp"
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

// A crane with every mass and length away from 1 and no two alike. The defaults have l1 = 1 and
// m1 = m2, so a test on them alone cannot tell l1 * x from x / l1, or m1 from m2.
inline CraneParams generic_crane() {
  CraneParams p;
  p.M1 = 12.0, p.M2 = 31.0, p.m1 = 3.0, p.m2 = 7.0, p.l1 = 2.5, p.l2 = 0.35;
  return p;
}

}  // namespace antisway::test
