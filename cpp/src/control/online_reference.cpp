#include "antisway/control/online_reference.hpp"

#include <algorithm>
#include <cmath>

namespace antisway {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Coefficients c3, c4, c5 of the quintic in tau that starts at (p0, V, A) (tau-derivatives) and
// ends at rest at `goal`: the inverse of [[1,1,1],[3,4,5],[6,12,20]] applied to the end
// conditions p(1) = goal, p'(1) = 0, p''(1) = 0.
void quintic_coefficients(double p0, double V, double A, double goal, double& c3, double& c4, double& c5) noexcept {
  const double D = goal - p0 - V - 0.5 * A, E = -V - A, F = -A;
  c3 = 10.0 * D - 4.0 * E + 0.5 * F;
  c4 = -15.0 * D + 7.0 * E - F;
  c5 = 6.0 * D - 3.0 * E + 0.5 * F;
}

struct Poly {
  double V, A, c3, c4, c5;
  // tau-derivatives of p.
  double d1(double u) const noexcept { return V + u * (A + u * (3.0 * c3 + u * (4.0 * c4 + u * 5.0 * c5))); }
  double d2(double u) const noexcept { return A + u * (6.0 * c3 + u * (12.0 * c4 + u * 20.0 * c5)); }
  double d3(double u) const noexcept { return 6.0 * c3 + u * (24.0 * c4 + u * 60.0 * c5); }
};

// The roots of the quadratic a u^2 + b u + c inside (0, 1), in increasing order; the count.
int roots_in_unit(double a, double b, double c, double out[2]) noexcept {
  int n = 0;
  auto keep = [&](double u) noexcept {
    if (u > 0.0 && u < 1.0) out[n++] = u;
  };
  if (a == 0.0) {
    if (b != 0.0) keep(-c / b);
    return n;
  }
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return 0;
  const double r = std::sqrt(disc);
  // The stable pair of formulas (no cancellation between -b and r).
  const double q = -0.5 * (b + std::copysign(r, b));
  double u1 = q / a, u2 = q != 0.0 ? c / q : u1;
  if (u1 > u2) std::swap(u1, u2);
  keep(u1);
  if (u2 != u1) keep(u2);
  return n;
}

// The largest |p'(tau)| and |p''(tau)| over [0, 1], exactly up to rounding. |p''| peaks at the
// ends or at a root of the quadratic p'''. |p'| peaks at the ends or at a root of p'', which is
// monotone between the roots of p''': each such piece holds at most one root, found by Newton
// steps kept inside the piece's bracket (bisection when a step would leave it).
void peaks(const Poly& p, double& vpeak, double& apeak) noexcept {
  double crit[2];
  const int nc = roots_in_unit(60.0 * p.c5, 24.0 * p.c4, 6.0 * p.c3, crit);
  apeak = std::max(std::abs(p.d2(0.0)), std::abs(p.d2(1.0)));
  vpeak = std::max(std::abs(p.d1(0.0)), std::abs(p.d1(1.0)));
  double edges[4] = {0.0, 0.0, 0.0, 1.0};
  int ne = 1;
  for (int i = 0; i < nc; ++i) {
    apeak = std::max(apeak, std::abs(p.d2(crit[i])));
    edges[ne++] = crit[i];
  }
  edges[ne++] = 1.0;
  for (int k = 0; k + 1 < ne; ++k) {
    double lo = edges[k], hi = edges[k + 1], f_lo = p.d2(lo);
    if ((f_lo < 0.0) == (p.d2(hi) < 0.0)) continue;  // no root on this monotone piece
    double u = 0.5 * (lo + hi);
    for (int it = 0; it < 60; ++it) {
      const double f = p.d2(u);
      if ((f < 0.0) == (f_lo < 0.0)) {
        lo = u;
        f_lo = f;
      } else {
        hi = u;
      }
      const double d = p.d3(u);
      double next = d != 0.0 ? u - f / d : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool done = std::abs(next - u) <= 1e-15;
      u = next;
      if (done) break;
    }
    vpeak = std::max(vpeak, std::abs(p.d1(u)));
  }
}

}  // namespace

static_assert(kMaxAbsPosition == 1e3 && kMaxAbsRate == 1e2, "to_string(kOutOfRange) states these caps");

const char* to_string(ReferenceResult r) noexcept {
  switch (r) {
    case ReferenceResult::kOk: return "ok";
    case ReferenceResult::kLimited: return "limited (a limit could not be met)";
    case ReferenceResult::kNonFinite: return "refused: non-finite goal, velocity or time";
    case ReferenceResult::kBadDuration: return "refused: duration must be > 0 and finite (or NaN to derive it)";
    case ReferenceResult::kNoLimits: return "refused: needs finite limits (velocity/acceleration for a move, "
                                            "acceleration and jerk for a jog)";
    case ReferenceResult::kOutOfRange: return "refused: goal or position beyond +-1000 m, or jog speed beyond 100 m/s";
  }
  return "unknown";
}

template <>
const FieldTable<ReferenceLimits>& fields<ReferenceLimits>() {
  using L = ReferenceLimits;
  static const FieldTable<ReferenceLimits> table{
      "ReferenceLimits",
      "Limits of the online reference generator per trolley axis and of the hoist's rope length (+inf: unlimited).",
      {
          real_field<&L::max_velocity>("max_velocity", "m/s", Range::positive_or_inf(),
                                       "speed limit of derived moves and of a jog"),
          real_field<&L::max_acceleration>("max_acceleration", "m/s^2", Range::positive_or_inf(),
                                           "acceleration limit of derived moves and of a jog"),
          real_field<&L::max_jerk>("max_jerk", "m/s^3", Range::positive_or_inf(), "jerk limit of a jog"),
          real_field<&L::max_hoist_velocity>("max_hoist_velocity", "m/s", Range::positive_or_inf(),
                                             "rope speed limit of derived hoist moves and of a hoist jog"),
          real_field<&L::max_hoist_acceleration>("max_hoist_acceleration", "m/s^2", Range::positive_or_inf(),
                                                 "rope acceleration limit of derived hoist moves and of a hoist jog"),
      }};
  return table;
}

ConfigStatus ReferenceLimits::validate() const { return check_fields(*this); }

void quintic_peaks(double p0, double v0, double a0, double goal, double duration, double& peak_velocity,
                   double& peak_acceleration) noexcept {
  Poly p{v0 * duration, a0 * duration * duration, 0.0, 0.0, 0.0};
  quintic_coefficients(p0, p.V, p.A, goal, p.c3, p.c4, p.c5);
  peaks(p, peak_velocity, peak_acceleration);
  peak_velocity /= duration;
  peak_acceleration /= duration * duration;
}

double quintic_duration(double p0, double v0, double a0, double goal, double vmax, double amax, bool& met) noexcept {
  met = true;
  const double d = std::abs(goal - p0);
  // From rest the peaks of eq. 23 are 15/8 d/T and 10/sqrt(3) d/T^2.
  const double t_rest = std::max(std::isinf(vmax) ? 0.0 : 1.875 * d / vmax,
                                 std::isinf(amax) ? 0.0 : std::sqrt(5.773502691896258 * d / amax));
  if (v0 == 0.0 && a0 == 0.0) return t_rest;
  // In motion: the first duration on a geometric grid (ratio 1.25) from well below the rest
  // duration (a move already under way toward its goal may finish sooner) that meets both
  // limits, walked down instead when its start already does, then bisection between it and the
  // grid point before it to 1e-6 relative (20 us of a 20 s move). Bounded: 60 candidates span
  // a factor of 6.5e5 either way, at most 32 bisections;
  // benchmarks/bench_core.cpp, BM_OnlineReferenceReplanDerived, measures a re-plan.
  const double t_stop = std::max(std::isinf(amax) ? 0.0 : std::abs(v0) / amax + std::abs(a0) / amax,
                                 std::isinf(vmax) ? 0.0 : 2.0 * std::abs(v0) / vmax);
  // Whether the plan of duration T meets both limits; on the way, the shortest duration whose
  // plan exceeds them least (the largest ratio of a peak to its limit), for a start from which
  // no duration meets them.
  double least_T = 0.0, least_excess = kInf;
  auto feasible = [&](double T) noexcept {
    double vp = 0.0, ap = 0.0;
    quintic_peaks(p0, v0, a0, goal, T, vp, ap);
    const double excess = std::max(vp / vmax, ap / amax);
    if (excess < least_excess * (1.0 - 1e-9)) {  // a longer duration must do clearly better
      least_excess = excess;
      least_T = T;
    }
    constexpr double kSlack = 1.0 + 1e-9;  // rounding of the peak search
    return vp <= vmax * kSlack && ap <= amax * kSlack;
  };
  double lo = std::max({0.25 * t_rest, 0.25 * t_stop, 1e-3}), hi = lo;
  if (feasible(lo)) {
    // The grid's start already meets both limits (a move under way that can end sooner than
    // even that): walk the grid down to its first point that does not, or to the 1 ms floor.
    bool lo_feasible = true;
    for (int k = 0; k < 60 && lo_feasible && lo > 1e-3; ++k) {
      hi = lo;
      lo = std::max(1e-3, lo / 1.25);
      lo_feasible = feasible(lo);
    }
    if (lo_feasible) return lo;
  } else {
    for (int k = 0; k < 60; ++k) {
      hi = lo * 1.25;
      if (feasible(hi)) break;
      lo = hi;
    }
    if (!feasible(hi)) {
      // No duration on the grid meets the limits (a start above one of them): the longest would
      // run the move out at v0 for days; the plan that breaks them least brakes from the start.
      met = false;
      return least_T;
    }
  }
  for (int it = 0; it < 32 && hi - lo > 1e-6 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (feasible(mid) ? hi : lo) = mid;
  }
  return hi;
}

OnlineReference::OnlineReference(const ReferenceLimits& limits) : limits_(limits) {
  throw_if(limits_.validate());
}

ReferenceResult OnlineReference::reset(const Vec2& position, double t) noexcept {
  if (!position.allFinite() || !std::isfinite(t)) return ReferenceResult::kNonFinite;
  if (!(position.cwiseAbs().maxCoeff() <= kMaxAbsPosition)) return ReferenceResult::kOutOfRange;
  for (int i = 0; i < 2; ++i) {
    axes_[i] = Axis{};
    axes_[i].hold = position[i];
  }
  t_last_ = t;
  return ReferenceResult::kOk;
}

double OnlineReference::move_end(int axis) const noexcept {
  const Axis& a = axes_[axis];
  if (a.mode == ReferenceMode::kJog) return kInf;
  if (a.mode == ReferenceMode::kMove) return a.t0 + a.T;
  return -kInf;
}

void OnlineReference::plan_jog(int i, double t, double target, double p0, double v0, double a0) noexcept {
  Axis& s = axes_[i];
  s.mode = ReferenceMode::kJog;
  s.t_jog = t;
  s.p = p0;
  s.v = v0;
  s.a = a0;
  s.v_target = target;
  const double A = limits_.max_acceleration[i], J = limits_.max_jerk[i];
  // Direction: up if the target lies above the speed reached by ramping the acceleration to
  // zero at once. Solved for "up"; "down" is its mirror image (negate speeds and accelerations).
  // At an exact tie (the target is the speed that ramp reaches) the plan is that ramp: taken in
  // the direction of a0, so that a0 is its peak. Taken against it, the peak would come out of
  // sqrt(rounding), a bump of ~1e-8 m/s^2 past zero and a ramp ~1e-8 s too long.
  const double v_stop = v0 + a0 * std::abs(a0) / (2.0 * J);
  const double sgn = target > v_stop ? 1.0 : target < v_stop ? -1.0 : a0 >= 0.0 ? 1.0 : -1.0;
  const double dv = sgn * (target - v0), a_0 = sgn * a0;  // dv >= a_0 |a_0| / 2J
  // Peak acceleration ap: without a plateau, (ap^2 - a_0^2) / 2J + ap^2 / 2J = dv (a_0 <= ap);
  // capped at A, with a plateau at A making up the rest. An a_0 above A first ramps down to A.
  double ap = std::sqrt(std::max(0.0, J * dv + 0.5 * a_0 * a_0));
  double plateau = 0.0;
  if (ap > A) ap = A;
  const double j1 = ap >= a_0 ? J : -J;
  if (ap == A) plateau = std::max(0.0, (dv - (ap * ap - a_0 * a_0) / (2.0 * j1) - ap * ap / (2.0 * J)) / A);
  s.jerk[0] = sgn * j1;
  s.phase[0] = std::abs(ap - a_0) / J;
  s.jerk[1] = 0.0;
  s.phase[1] = plateau;
  s.jerk[2] = -sgn * J;
  s.phase[2] = ap / J;
}

void OnlineReference::evaluate(int i, double t, double& pos, double& vel, double& acc) noexcept {
  Axis& s = axes_[i];
  switch (s.mode) {
    case ReferenceMode::kHold:
      pos = s.hold;
      vel = acc = 0.0;
      return;
    case ReferenceMode::kJog: {
      // Walk the three constant-jerk phases, each in closed form, then the held speed.
      double left = t - s.t_jog > 0.0 ? t - s.t_jog : 0.0;
      double p = s.p, v = s.v, a = s.a;
      for (int k = 0; k < 3; ++k) {
        const double d = left < s.phase[k] ? left : s.phase[k], j = s.jerk[k];
        p += d * (v + d * (0.5 * a + d * j / 6.0));
        v += d * (a + 0.5 * d * j);
        a += d * j;
        left -= d;
      }
      if (left > 0.0) {  // the target speed is held; the phases reach it up to rounding
        v = s.v_target;
        a = 0.0;
        p += v * left;
      }
      pos = p;
      vel = v;
      acc = left > 0.0 ? 0.0 : a;
      return;
    }
    case ReferenceMode::kMove: {
      const double elapsed = t - s.t0;
      if (elapsed >= s.T) {  // arrived: hold the goal from now on
        s.mode = ReferenceMode::kHold;
        s.hold = s.goal;
        pos = s.goal;
        vel = acc = 0.0;
        return;
      }
      if (s.from_rest) {  // the paper's eq. 23-24, written once
        quintic_rest_to_rest(s.p0, s.goal, s.T, elapsed, pos, vel, acc);
        return;
      }
      const double u = elapsed > 0.0 ? elapsed / s.T : 0.0;
      const Poly p{s.V, s.A, s.c3, s.c4, s.c5};
      pos = s.p0 + u * (s.V + u * (0.5 * s.A + u * (s.c3 + u * (s.c4 + u * s.c5))));
      vel = p.d1(u) / s.T;
      acc = p.d2(u) / (s.T * s.T);
      return;
    }
  }
}

void OnlineReference::plan_move(int i, double t, double goal, double duration, double p0, double v0,
                                double a0) noexcept {
  Axis& s = axes_[i];
  if (v0 == 0.0 && a0 == 0.0 && (goal == p0 || duration <= 0.0)) {
    s.mode = ReferenceMode::kHold;
    s.hold = goal == p0 ? p0 : goal;
    return;
  }
  s.mode = ReferenceMode::kMove;
  s.t0 = t;
  s.T = duration;
  s.p0 = p0;
  s.goal = goal;
  s.from_rest = v0 == 0.0 && a0 == 0.0;
  s.V = v0 * duration;
  s.A = a0 * duration * duration;
  quintic_coefficients(p0, s.V, s.A, goal, s.c3, s.c4, s.c5);
}

ReferenceResult OnlineReference::set_goal(const Vec2& goal, double t, const Vec2& duration) noexcept {
  if (!goal.allFinite() || !std::isfinite(t)) return ReferenceResult::kNonFinite;
  if (!(goal.cwiseAbs().maxCoeff() <= kMaxAbsPosition)) return ReferenceResult::kOutOfRange;
  for (int i = 0; i < 2; ++i) {
    if (std::isnan(duration[i])) {
      if (std::isinf(limits_.max_velocity[i]) && std::isinf(limits_.max_acceleration[i]))
        return ReferenceResult::kNoLimits;
    } else if (!(duration[i] > 0.0) || std::isinf(duration[i])) {
      return ReferenceResult::kBadDuration;
    }
  }
  const double when = std::max(t, t_last_);
  ReferenceResult result = ReferenceResult::kOk;
  for (int i = 0; i < 2; ++i) {
    double p = 0.0, v = 0.0, a = 0.0;
    evaluate(i, when, p, v, a);
    double T = duration[i];
    if (std::isnan(T)) {
      bool met = true;
      T = quintic_duration(p, v, a, goal[i], limits_.max_velocity[i], limits_.max_acceleration[i], met);
      if (!met) result = ReferenceResult::kLimited;
    }
    plan_move(i, when, goal[i], T, p, v, a);
  }
  t_last_ = when;
  return result;
}

ReferenceResult OnlineReference::set_goal(const Vec2& goal, double t) noexcept {
  return set_goal(goal, t, Vec2::Constant(std::numeric_limits<double>::quiet_NaN()));
}

ReferenceResult OnlineReference::set_velocity(const Vec2& velocity, double t) noexcept {
  if (!velocity.allFinite() || !std::isfinite(t)) return ReferenceResult::kNonFinite;
  if (!(velocity.cwiseAbs().maxCoeff() <= kMaxAbsRate)) return ReferenceResult::kOutOfRange;
  for (int i = 0; i < 2; ++i)
    if (std::isinf(limits_.max_acceleration[i]) || std::isinf(limits_.max_jerk[i])) return ReferenceResult::kNoLimits;
  const double when = std::max(t, t_last_);
  ReferenceResult result = ReferenceResult::kOk;
  for (int i = 0; i < 2; ++i) {
    double p = 0.0, v = 0.0, a = 0.0;
    evaluate(i, when, p, v, a);
    const double vmax = limits_.max_velocity[i];
    double target = velocity[i];
    if (std::abs(target) > vmax) {
      target = std::copysign(vmax, target);
      result = ReferenceResult::kLimited;
    }
    plan_jog(i, when, target, p, v, a);
  }
  t_last_ = when;
  return result;
}

ReferenceResult OnlineReference::rebase(const ReferenceSample& state, double t) noexcept {
  if (!state.all_finite() || !std::isfinite(t)) return ReferenceResult::kNonFinite;
  if (!(state.pos.cwiseAbs().maxCoeff() <= kMaxAbsPosition) || !(state.vel.cwiseAbs().maxCoeff() <= kMaxAbsRate))
    return ReferenceResult::kOutOfRange;
  for (int i = 0; i < 2; ++i)
    if (std::isinf(limits_.max_acceleration[i]) || std::isinf(limits_.max_jerk[i])) return ReferenceResult::kNoLimits;
  const double when = std::max(t, t_last_);
  for (int i = 0; i < 2; ++i) {
    const double v = state.vel[i], a = state.acc[i];
    plan_jog(i, when, v + a * std::abs(a) / (2.0 * limits_.max_jerk[i]), state.pos[i], v, a);
  }
  t_last_ = when;
  return ReferenceResult::kOk;
}

ReferenceResult OnlineReference::apply(const ReferenceCommand& c, double t) noexcept {
  const Vec2 value(c.value[0], c.value[1]);
  if (c.kind == ReferenceCommand::Kind::kVelocity) return set_velocity(value, t);
  return set_goal(value, t, Vec2(c.duration[0], c.duration[1]));
}

ReferenceSample OnlineReference::sample(double t) noexcept {
  const double when = std::isnan(t) ? t_last_ : std::max(t, t_last_);
  ReferenceSample r;
  for (int i = 0; i < 2; ++i) evaluate(i, when, r.pos[i], r.vel[i], r.acc[i]);
  t_last_ = when;
  return r;
}

}  // namespace antisway
