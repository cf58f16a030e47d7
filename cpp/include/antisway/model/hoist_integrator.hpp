// Fixed-step RK4 of the crane with a hoist (hoist_dynamics.hpp): the 7-DOF counterpart of
// rk4_step_from (integrator.hpp), with the same stage arithmetic. The trolley and hoist forces
// are held over the step; the six-entry disturbance D(t) of the fixed-length plant is sampled at
// the stage times (the rope row gets none).
#pragma once

#include "antisway/export.h"

#include "antisway/model/hoist_dynamics.hpp"

namespace antisway::hoist {

struct ANTISWAY_API HoistState {
  Vec7 q = Vec7::Zero();
  Vec7 qd = Vec7::Zero();
};

inline Vec7 widened(const Vec6& d) noexcept {
  Vec7 w;
  w << d, 0.0;
  return w;
}

// The rest of the step from the first stage k1 = qdd(t, q, qd); on failure the state is unchanged.
template <class DisturbanceAt>
DynamicsStatus rk4_step_from(const CraneParams& p, const HoistParams& hp, HoistState& s, double t, double dt,
                             const Vec3& force, const Vec7& k1, DisturbanceAt&& disturbance_at) noexcept {
  const double h = 0.5 * dt;
  Vec7 k2, k3, k4;
  DynamicsStatus st;
  const Vec7 d_mid = widened(disturbance_at(t + h));
  const Vec7 qd2 = s.qd + h * k1;
  st = forward_dynamics(p, hp, s.q + h * s.qd, qd2, force, d_mid, k2);
  if (st != DynamicsStatus::kOk) return st;
  const Vec7 qd3 = s.qd + h * k2;
  st = forward_dynamics(p, hp, s.q + h * qd2, qd3, force, d_mid, k3);
  if (st != DynamicsStatus::kOk) return st;
  const Vec7 qd4 = s.qd + dt * k3;
  st = forward_dynamics(p, hp, s.q + dt * qd3, qd4, force, widened(disturbance_at(t + dt)), k4);
  if (st != DynamicsStatus::kOk) return st;
  const double w = dt / 6.0;
  s.q += w * (s.qd + 2.0 * (qd2 + qd3) + qd4);
  s.qd += w * (k1 + 2.0 * (k2 + k3) + k4);
  return DynamicsStatus::kOk;
}

template <class DisturbanceAt>
DynamicsStatus rk4_step(const CraneParams& p, const HoistParams& hp, HoistState& s, double t, double dt,
                        const Vec3& force, DisturbanceAt&& disturbance_at) noexcept {
  Vec7 k1;
  const DynamicsStatus st = forward_dynamics(p, hp, s.q, s.qd, force, widened(disturbance_at(t)), k1);
  if (st != DynamicsStatus::kOk) return st;
  return rk4_step_from(p, hp, s, t, dt, force, k1, disturbance_at);
}

}  // namespace antisway::hoist
