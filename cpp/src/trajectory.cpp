#include "antisway/trajectory.hpp"

#include <cmath>

namespace antisway {

ConfigStatus QuinticReference::validate() const {
  const char* axes[2] = {"duration[0] (T_x)", "duration[1] (T_y)"};
  for (int i = 0; i < 2; ++i) {
    if (!satisfies(duration[i], ParamRule::kPositive))
      return {describe_violation("QuinticReference", axes[i], duration[i], ParamRule::kPositive)};
    if (!std::isfinite(start[i])) return {"QuinticReference.start must be finite"};
    if (!std::isfinite(goal[i])) return {"QuinticReference.goal must be finite"};
  }
  return {};
}

ReferenceSample QuinticReference::sample(double t) const noexcept {
  ReferenceSample r;
  for (int i = 0; i < 2; ++i) {
    const double span = goal[i] - start[i], T = duration[i];
    if (!(t > 0.0)) {  // also catches NaN: hold the start
      r.pos[i] = start[i];
      continue;
    }
    if (t >= T) {
      r.pos[i] = goal[i];
      continue;
    }
    const double tau = t / T, tau2 = tau * tau, tau3 = tau2 * tau;
    r.pos[i] = start[i] + span * tau3 * (10.0 + tau * (-15.0 + 6.0 * tau));
    r.vel[i] = span / T * tau2 * (30.0 + tau * (-60.0 + 30.0 * tau));
    r.acc[i] = span / (T * T) * tau * (60.0 + tau * (-180.0 + 120.0 * tau));
  }
  return r;
}

}  // namespace antisway
