#include "antisway/model/integrator.hpp"

#include <cmath>
#include <stdexcept>

namespace antisway {

Plant::Plant(const CraneParams& params, const State& initial) : params_(params), state_(initial) {
  params_.throw_if_invalid();
  if (!initial.q.allFinite()) throw std::invalid_argument("Plant: q0 must be finite");
  if (!initial.qd.allFinite()) throw std::invalid_argument("Plant: qd0 must be finite");
}

DynamicsStatus Plant::step(const Vec2& force, const Vec6& disturbance, double dt) noexcept {
  if (!(dt > 0.0) || !std::isfinite(dt)) return DynamicsStatus::kInvalidStep;
  State next = state_;
  const DynamicsStatus st = rk4_step(params_, next, dt, force, disturbance);
  if (st != DynamicsStatus::kOk) return st;
  if (!next.q.allFinite() || !next.qd.allFinite()) return DynamicsStatus::kNonFinite;
  state_ = next;
  t_ += dt;
  return DynamicsStatus::kOk;
}

}  // namespace antisway
