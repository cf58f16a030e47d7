// Quintic rest-to-rest reference per trolley axis (paper eq. 23-24).
#pragma once

#include "antisway/params.hpp"
#include "antisway/types.hpp"

namespace antisway {

// Reference position, velocity and acceleration of the two trolley axes at one instant.
struct ReferenceSample {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  Vec2 acc = Vec2::Zero();
};

// x_r(t) = x0 + (xd - x0) (10 tau^3 - 15 tau^4 + 6 tau^5), tau = t / T_x, held at the ends:
// zero velocity and acceleration at t = 0 and t = T_x, constant start before, goal after.
struct QuinticReference {
  Vec2 start = Vec2::Zero();
  Vec2 goal = Vec2(3.0, 3.0);
  Vec2 duration = Vec2(30.0, 20.0);  // T_x, T_y [s]

  ConfigStatus validate() const;
  ReferenceSample sample(double t) const noexcept;
};

}  // namespace antisway
