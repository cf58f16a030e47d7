// Fixed-step RK4 over (q, qd) and a stateful Plant built on it.
#pragma once

#include "antisway/export.h"

#include <utility>

#include "antisway/model/dynamics.hpp"
#include "antisway/model/params.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

// Largest plant (RK4) step [s]: beyond it RK4 misses the swing (the default is 0.5 ms). Plant
// refuses a longer step; the simulator a T / substeps above it.
inline constexpr double kMaxPlantStep = 0.01;

// One classical RK4 step of length dt from time t. The force is held over the step; the
// disturbance is sampled at the stage times through disturbance_at(t) -> Vec6 (or const Vec6&),
// so a time-varying disturbance is integrated as accurately as the plant. disturbance_at must be
// a function of time only: it is called at t, t + dt/2 (once, for both middle stages, which sit
// at the same time) and t + dt. On failure the state is left unchanged and the status says why.
// The rest of the step when the first stage k1 = qdd(t, q, qd) is already known (the simulator
// logs it): the same arithmetic, so the result is bit-identical to rk4_step's.
template <class DisturbanceAt>
DynamicsStatus rk4_step_from(const CraneParams& p, State& s, double t, double dt, const Vec2& force,
                             const Vec6& k1, DisturbanceAt&& disturbance_at) noexcept {
  const double h = 0.5 * dt;
  Vec6 k2, k3, k4;
  DynamicsStatus st;
  const Vec6& d_mid = disturbance_at(t + h);  // binds a returned value or a reference alike
  const Vec6 qd2 = s.qd + h * k1;
  st = forward_dynamics(p, s.q + h * s.qd, qd2, force, d_mid, k2);
  if (st != DynamicsStatus::kOk) return st;
  const Vec6 qd3 = s.qd + h * k2;
  st = forward_dynamics(p, s.q + h * qd2, qd3, force, d_mid, k3);
  if (st != DynamicsStatus::kOk) return st;
  const Vec6 qd4 = s.qd + dt * k3;
  st = forward_dynamics(p, s.q + dt * qd3, qd4, force, disturbance_at(t + dt), k4);
  if (st != DynamicsStatus::kOk) return st;
  const double w = dt / 6.0;
  s.q += w * (s.qd + 2.0 * (qd2 + qd3) + qd4);
  s.qd += w * (k1 + 2.0 * (k2 + k3) + k4);
  return DynamicsStatus::kOk;
}

template <class DisturbanceAt>
DynamicsStatus rk4_step(const CraneParams& p, State& s, double t, double dt, const Vec2& force,
                        DisturbanceAt&& disturbance_at) noexcept {
  Vec6 k1;
  const DynamicsStatus st = forward_dynamics(p, s.q, s.qd, force, disturbance_at(t), k1);
  if (st != DynamicsStatus::kOk) return st;
  return rk4_step_from(p, s, t, dt, force, k1, disturbance_at);
}

// RK4 with the disturbance held constant over the step.
inline DynamicsStatus rk4_step(const CraneParams& p, State& s, double dt, const Vec2& force,
                               const Vec6& disturbance) noexcept {
  return rk4_step(p, s, 0.0, dt, force, [&disturbance](double) -> const Vec6& { return disturbance; });
}

// The initial state the doors into a Plant accept (the Python binding, the C ABI, the crane
// FMU), a scenario's range: q0[i] in initial_coordinate_range(i) (|x|, |y| <= kMaxAbsPosition;
// a swing angle below pi/2 in magnitude, where the angle chart is singular) and every qd0[i] in
// initial_rate_range() (|rate| <= kMaxAbsRate). check_initial_state() names the first entry
// outside ("Plant.q0[2] must be ..."). Plant itself checks only what it needs to run.
ANTISWAY_API Range initial_coordinate_range(int i) noexcept;
ANTISWAY_API Range initial_rate_range() noexcept;
ANTISWAY_API ConfigStatus check_initial_state(const State& s);

/// The simulated crane: parameters, state and time, advanced by fixed-step RK4.
///
/// The time starts at 0 and advances with each step().
///
/// Parameters
/// ----------
/// params : CraneParams
///     The crane.
/// q0 : array_like, shape (6,)
///     Initial coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite; x, y in
///     [-1000, 1000], the swing angles below pi/2 in magnitude (a scenario's ranges).
/// qd0 : array_like, shape (6,)
///     Initial rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite, each in [-100, 100].
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams, or q0 or qd0 has the wrong shape or a non-finite entry, or
///     a swing angle of q0 is not below pi/2 in magnitude; the message names the argument.
/// ConfigError
///     If x, y or a rate is out of its range (e.g. "Plant.qd0[4] must be in [-100, 100]").
///
/// Notes
/// -----
/// A Plant pickles and copies with its parameters, state and time.
class ANTISWAY_API Plant {
 public:
  // Throws ConfigError if params are invalid, the initial state is non-finite, a swing angle
  // is not below pi/2 in magnitude (the chart is singular there), or time is not finite.
  Plant(const CraneParams& params, const State& initial, double time = 0.0);

  /// Advance the state and time by one RK4 step with force and disturbance held.
  ///
  /// A dt outside (0, kMaxPlantStep] returns kInvalidStep; on any failure the state and time are
  /// unchanged.
  ///
  /// Parameters
  /// ----------
  /// force : array_like, shape (2,)
  ///     Trolley forces [Fx, Fy] [N], finite.
  /// disturbance : array_like, shape (6,), optional
  ///     D [N, N, N m, N m, N m, N m], finite; None (the default) means zero.
  /// dt : float, optional
  ///     Step [s], in (0, 0.01] (default 1e-4; longer steps miss the swing).
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     If an argument is invalid (the message names it) or the step fails (singular mass matrix,
  ///     non-finite result); the state and time are then unchanged.
  DynamicsStatus step(const Vec2& force, const Vec6& disturbance, double dt) noexcept;

  const CraneParams& params() const noexcept { return params_; }
  const State& state() const noexcept { return state_; }
  double time() const noexcept { return t_; }
  /// Return the total mechanical energy of the current state.
  ///
  /// Returns
  /// -------
  /// float
  ///     E = T + V [J] (see total_energy).
  double energy() const noexcept { return total_energy(params_, state_.q, state_.qd); }

 private:
  CraneParams params_;
  State state_;
  double t_ = 0.0;
};

}  // namespace antisway
