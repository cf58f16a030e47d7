#include "antisway/control/stop_back.hpp"

namespace antisway {

StopBackMotion::StopBackMotion(const ReferenceLimits& limits) : ref_(limits) {}

void StopBackMotion::begin(const ReferenceSample& state, double t, double w) noexcept {
  ref_.rebase(state, t);
  controlled_stop(ref_, t);
  plan_ = plan_stop_back(ref_, t, w);
  goal_back_ = plan_.rest;
}

// Each axis's move back at its time; the other axis keeps its plan (at rest, or its own move
// back re-planned to the same goal and end time from its state, the same quintic).
void StopBackMotion::start_moves_back(double t) noexcept {
  for (int i = 0; i < 2; ++i) {
    if (!plan_.axis[i] || t < plan_.at[i]) continue;
    const int j = 1 - i;
    Vec2 goal, duration;
    goal[i] = plan_.goal[i];
    duration[i] = plan_.duration[i];
    const double left = ref_.move_end(j) - t;
    const bool moving = ref_.mode(j) == ReferenceMode::kMove && left > 0.0;
    goal[j] = moving ? goal_back_[j] : ref_.sample(t).pos[j];
    duration[j] = moving ? left : 1.0;
    ref_.set_goal(goal, t, duration);
    goal_back_[i] = goal[i];
    plan_.axis[i] = false;
  }
}

ReferenceSample StopBackMotion::sample(double t) noexcept {
  start_moves_back(t);
  return ref_.sample(t);
}

}  // namespace antisway
