// A stop that brakes at the limits and then moves back to cancel the slow swing the braking
// leaves, as one motion a law can follow on its own (the sway filter's speed output, a law that
// shapes its own reference): the braking is the reference generator's time-optimal stop from a
// given state (controlled_stop), the move back is plan_stop_back's rest-to-rest quintic per
// axis, applied at its start time.
//
//   StopBackMotion stop(limits);
//   stop.begin(state, t, w);           // state: position, velocity, acceleration at t
//   ReferenceSample r = stop.sample(t); // once per period, t increasing
//
// begin() and sample() are noexcept, allocate nothing and run in bounded time.
#pragma once

#include "antisway/export.h"

#include "antisway/control/controlled_stop.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

class ANTISWAY_API StopBackMotion {
 public:
  explicit StopBackMotion(const ReferenceLimits& limits = ReferenceLimits{});

  // Brakes from `state` at t at the limits and plans the move back for the slow swing frequency
  // w [rad/s] (none without a usable w: the braking alone).
  void begin(const ReferenceSample& state, double t, double w) noexcept;
  // The motion at t (non-decreasing), each axis's move back started at its time.
  ReferenceSample sample(double t) noexcept;
  const StopBackPlan& plan() const noexcept { return plan_; }

 private:
  void start_moves_back(double t) noexcept;

  OnlineReference ref_;
  StopBackPlan plan_;
  Vec2 goal_back_ = Vec2::Zero();
};

}  // namespace antisway
