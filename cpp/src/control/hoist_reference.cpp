#include "antisway/control/hoist_reference.hpp"

#include <algorithm>
#include <cmath>

namespace antisway {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMinJogDuration = 1e-3;  // s: the floor of a speed change, as of a derived move

// The largest |a(tau)| over [0, 1] of the jog's speed change, a(tau) = a0 + b tau + c tau^2
// with b = k - 4 a0, c = 3 a0 - k, k = 6 dv / T: at tau = 0 (|a0|), tau = 1 (zero) or the vertex.
double jog_peak_acceleration(double a0, double dv, double T) noexcept {
  const double k = 6.0 * dv / T, b = k - 4.0 * a0, c = 3.0 * a0 - k;
  double peak = std::abs(a0);
  if (c != 0.0) {
    const double u = -b / (2.0 * c);
    if (u > 0.0 && u < 1.0) peak = std::max(peak, std::abs(a0 + u * (b + u * c)));
  }
  return peak;
}

// The root of f on [lo, hi] where f is monotone and changes sign (bisection to rounding).
template <class F>
double monotone_root(const F& f, double lo, double hi) noexcept {
  const bool lo_negative = f(lo) < 0.0;
  for (int it = 0; it < 64; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) < 0.0) == lo_negative ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Splits [0, 1] at the roots of f, given the n `edges` (sorted, 0 to 1) between which f is
// monotone: out = {0, the roots, 1}; returns its count (at most n + 1).
template <class F>
int split_at_roots(const F& f, const double* edges, int n, double* out) noexcept {
  int m = 0;
  out[m++] = 0.0;
  for (int k = 0; k + 1 < n; ++k)
    if ((f(edges[k]) < 0.0) != (f(edges[k + 1]) < 0.0)) out[m++] = monotone_root(f, edges[k], edges[k + 1]);
  out[m++] = 1.0;
  return m;
}

// out = {0, the roots in (0, 1) of a + b u + c u^2 in increasing order, 1}; returns its count.
int quadratic_edges(double a, double b, double c, double out[4]) noexcept {
  int n = 0;
  out[n++] = 0.0;
  if (c == 0.0) {
    if (b != 0.0 && -a / b > 0.0 && -a / b < 1.0) out[n++] = -a / b;
  } else if (const double disc = b * b - 4.0 * a * c; disc >= 0.0) {
    const double r = std::sqrt(disc), u1 = (-b - r) / (2.0 * c), u2 = (-b + r) / (2.0 * c);
    const double lo = std::min(u1, u2), hi = std::max(u1, u2);
    if (lo > 0.0 && lo < 1.0) out[n++] = lo;
    if (hi > 0.0 && hi < 1.0 && hi != lo) out[n++] = hi;
  }
  out[n++] = 1.0;
  return n;
}

}  // namespace

const char* to_string(HoistReferenceResult r) noexcept {
  switch (r) {
    case HoistReferenceResult::kOk: return "ok";
    case HoistReferenceResult::kLimited: return "limited (a limit could not be met)";
    case HoistReferenceResult::kNonFinite: return "refused: non-finite rope length, speed or time";
    case HoistReferenceResult::kBadDuration: return "refused: duration must be > 0 and finite (or NaN to derive it)";
    case HoistReferenceResult::kNoLimits: return "refused: needs finite limits (max_hoist_velocity or "
                                                 "max_hoist_acceleration for a move, max_hoist_acceleration for a jog)";
    case HoistReferenceResult::kOutOfRange: return "refused: rope length outside [min_rope_length, max_rope_length] "
                                                   "or hoist speed beyond 100 m/s";
    case HoistReferenceResult::kLeavesRange: return "refused: from the current motion the plan would pass a rope-length "
                                                    "limit";
  }
  return "unknown";
}

template <>
const FieldTable<HoistLimits>& fields<HoistLimits>() {
  using L = HoistLimits;
  static const FieldTable<HoistLimits> table{
      "HoistLimits",
      "Limits of the rope-length reference (+inf: unlimited).",
      {
          real_field<&L::max_hoist_velocity>("max_hoist_velocity", "m/s", Range::positive_or_inf(),
                                             "rope speed limit of derived hoist moves and of a hoist jog"),
          real_field<&L::max_hoist_acceleration>("max_hoist_acceleration", "m/s^2", Range::positive_or_inf(),
                                                 "rope acceleration limit of derived hoist moves and of a hoist jog"),
      }};
  return table;
}

ConfigStatus HoistLimits::validate() const { return check_fields(*this); }

double hoist_jog_duration(double v0, double a0, double target, double amax) noexcept {
  const double dv = target - v0;
  if (dv == 0.0 && a0 == 0.0) return 0.0;
  const double bound = std::max(amax, std::abs(a0));  // an a0 above the limit cannot do better
  auto feasible = [&](double s) noexcept { return jog_peak_acceleration(a0, dv, 1.0 / s) <= bound; };
  double lo = 0.0, hi = 1.0 / kMinJogDuration;
  if (feasible(hi)) return kMinJogDuration;
  for (int it = 0; it < 80 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (feasible(mid) ? lo : hi) = mid;
  }
  return 1.0 / lo;
}

HoistReference::HoistReference(const HoistParams& hoist, const HoistLimits& limits)
    : limits_(limits), min_length_(hoist.min_rope_length), max_length_(hoist.max_rope_length) {
  throw_if(hoist.validate());
  throw_if(limits_.validate());
  hold_ = 0.5 * (min_length_ + max_length_);
}

HoistReferenceResult HoistReference::reset(double length, double t) noexcept {
  if (!std::isfinite(length) || !std::isfinite(t)) return HoistReferenceResult::kNonFinite;
  if (!in_range(length)) return HoistReferenceResult::kOutOfRange;
  mode_ = ReferenceMode::kHold;
  hold_ = length;
  t_last_ = t;
  return HoistReferenceResult::kOk;
}

double HoistReference::move_end() const noexcept {
  if (mode_ == ReferenceMode::kJog) return kInf;
  if (mode_ == ReferenceMode::kMove) return move_.t0 + move_.T;
  return -kInf;
}

void HoistReference::plan_move(double t, double goal, double duration, const HoistSample& from) noexcept {
  if (from.rate == 0.0 && from.acc == 0.0 && goal == from.length) {
    mode_ = ReferenceMode::kHold;
    hold_ = goal;
    return;
  }
  Move& m = move_;
  mode_ = ReferenceMode::kMove;
  m.t0 = t;
  m.T = duration;
  m.p0 = from.length;
  m.goal = goal;
  m.V = from.rate * duration;
  m.A = from.acc * duration * duration;
  // The end conditions p(1) = goal, p'(1) = p''(1) = 0 solved for c3, c4, c5.
  const double D = goal - m.p0 - m.V - 0.5 * m.A, E = -m.V - m.A, F = -m.A;
  m.c3 = 10.0 * D - 4.0 * E + 0.5 * F;
  m.c4 = -15.0 * D + 7.0 * E - F;
  m.c5 = 6.0 * D - 3.0 * E + 0.5 * F;
}

// A jog toward a rope limit brakes to rest at it: from the held speed v, a decelerating cubic in
// speed of duration 1.5 |v| / a_max (peak deceleration a_max) that covers v T / 2. When even
// the speed change ends beyond the braking point, the jog is replaced by a derived move to the
// limit (false).
bool HoistReference::plan_jog(double t, double target, const HoistSample& from) noexcept {
  Jog& j = jog_;
  const double amax = limits_.max_hoist_acceleration;
  j = Jog{t, hoist_jog_duration(from.rate, from.acc, target, amax), from.length, from.rate, from.acc,
          target - from.rate};
  mode_ = ReferenceMode::kJog;
  if (target == 0.0) return true;
  j.limit = target > 0.0 ? max_length_ : min_length_;
  j.T_brake = 1.5 * std::abs(target) / amax;
  j.p_brake = j.limit - 0.5 * target * j.T_brake;
  HoistSample end;
  evaluate_jog(t + j.T, end);
  const double to_brake = (j.p_brake - end.length) / target;  // time at the held speed
  j.t_brake = t + j.T + to_brake;
  return to_brake >= 0.0;
}

void HoistReference::evaluate_jog(double t, HoistSample& out) noexcept {
  const Jog& j = jog_;
  const double elapsed = std::max(0.0, t - j.t0);
  if (elapsed < j.T) {
    // v(u) = v0 + dv (3u^2 - 2u^3) + a0 T u (1 - u)^2 and its integral, u = elapsed / T.
    const double u = elapsed / j.T, T = j.T, w = 1.0 - u;
    out.rate = j.v0 + j.dv * u * u * (3.0 - 2.0 * u) + j.a0 * T * u * w * w;
    out.acc = j.a0 * w * (1.0 - 3.0 * u) + 6.0 * j.dv / T * u * w;
    out.length = j.p0 + T * (j.v0 * u + j.dv * u * u * u * (1.0 - 0.5 * u) +
                             j.a0 * T * u * u * (0.5 - u * (2.0 / 3.0 - 0.25 * u)));
    return;
  }
  const double v = j.v0 + j.dv, held = elapsed - j.T;
  out.length = j.p0 + j.T * (j.v0 + 0.5 * j.dv + j.a0 * j.T / 12.0) + v * held;
  out.rate = v;
  out.acc = 0.0;
}

void HoistReference::evaluate(double t, HoistSample& out) noexcept {
  if (mode_ == ReferenceMode::kJog && t >= jog_.t_brake) {
    const HoistSample from{jog_.p_brake, jog_.v0 + jog_.dv, 0.0};
    plan_move(jog_.t_brake, jog_.limit, jog_.T_brake, from);
  }
  if (mode_ == ReferenceMode::kJog) return evaluate_jog(t, out);
  if (mode_ == ReferenceMode::kMove && t - move_.t0 >= move_.T) {
    mode_ = ReferenceMode::kHold;
    hold_ = move_.goal;
  }
  if (mode_ == ReferenceMode::kHold) {
    out = HoistSample{hold_, 0.0, 0.0};
    return;
  }
  const Move& m = move_;
  const double u = std::max(0.0, t - m.t0) / m.T;
  out.length = m.p0 + u * (m.V + u * (0.5 * m.A + u * (m.c3 + u * (m.c4 + u * m.c5))));
  out.rate = (m.V + u * (m.A + u * (3.0 * m.c3 + u * (4.0 * m.c4 + u * 5.0 * m.c5)))) / m.T;
  out.acc = (m.A + u * (6.0 * m.c3 + u * (12.0 * m.c4 + u * 20.0 * m.c5))) / (m.T * m.T);
}

// Whether the planned move's length stays in the rope range: its extremes lie at the roots of
// p' (a quartic), monotone between the roots of p'' (a cubic), itself monotone between the
// roots of the quadratic p'''.
bool HoistReference::move_in_range() const noexcept {
  const Move& m = move_;
  auto d1 = [&](double u) noexcept { return m.V + u * (m.A + u * (3.0 * m.c3 + u * (4.0 * m.c4 + u * 5.0 * m.c5))); };
  auto d2 = [&](double u) noexcept { return m.A + u * (6.0 * m.c3 + u * (12.0 * m.c4 + u * 20.0 * m.c5)); };
  double e3[4], e2[5], e1[6];
  const int n3 = quadratic_edges(6.0 * m.c3, 24.0 * m.c4, 60.0 * m.c5, e3);
  const int n2 = split_at_roots(d2, e3, n3, e2);
  const int n1 = split_at_roots(d1, e2, n2, e1);
  for (int k = 1; k + 1 < n1; ++k) {
    const double u = e1[k];
    if (!in_range(m.p0 + u * (m.V + u * (0.5 * m.A + u * (m.c3 + u * (m.c4 + u * m.c5)))))) return false;
  }
  return true;
}

// The same for the jog's speed change: the speed is a cubic in u, monotone between the roots of
// its quadratic acceleration; the length at each root of the speed and at the end must be in range.
bool HoistReference::jog_in_range() noexcept {
  const Jog& j = jog_;
  if (j.T == 0.0) return true;
  const double k = 6.0 * j.dv / j.T;
  auto rate = [&](double u) noexcept {
    return j.v0 + j.dv * u * u * (3.0 - 2.0 * u) + j.a0 * j.T * u * (1.0 - u) * (1.0 - u);
  };
  double ea[4], ev[5];
  const int na = quadratic_edges(j.a0, k - 4.0 * j.a0, 3.0 * j.a0 - k, ea);
  const int nv = split_at_roots(rate, ea, na, ev);
  HoistSample r;
  for (int i = 1; i < nv; ++i) {  // the roots, then the end (u = 1)
    evaluate_jog(j.t0 + ev[i] * j.T, r);
    if (!in_range(r.length)) return false;
  }
  return true;
}

HoistReferenceResult HoistReference::set_goal(double goal, double t, double duration) noexcept {
  if (!std::isfinite(goal) || !std::isfinite(t)) return HoistReferenceResult::kNonFinite;
  if (!in_range(goal)) return HoistReferenceResult::kOutOfRange;
  const double vmax = limits_.max_hoist_velocity, amax = limits_.max_hoist_acceleration;
  if (std::isnan(duration)) {
    if (std::isinf(vmax) && std::isinf(amax)) return HoistReferenceResult::kNoLimits;
  } else if (!(duration > 0.0) || std::isinf(duration)) {
    return HoistReferenceResult::kBadDuration;
  }
  const double when = std::max(t, t_last_);
  HoistSample from;
  evaluate(when, from);
  bool met = true;
  double T = duration;
  if (std::isnan(T)) {
    T = quintic_duration(from.length, from.rate, from.acc, goal, vmax, amax, met);
  } else {
    double vp = 0.0, ap = 0.0;
    quintic_peaks(from.length, from.rate, from.acc, goal, T, vp, ap);
    met = vp <= vmax * (1.0 + 1e-9) && ap <= amax * (1.0 + 1e-9);
  }
  const Plan kept = plan();
  plan_move(when, goal, T, from);
  t_last_ = when;
  if (mode_ == ReferenceMode::kMove && !move_in_range()) {
    restore(kept);
    return HoistReferenceResult::kLeavesRange;
  }
  return met ? HoistReferenceResult::kOk : HoistReferenceResult::kLimited;
}

HoistReferenceResult HoistReference::set_velocity(double rate, double t) noexcept {
  if (!std::isfinite(rate) || !std::isfinite(t)) return HoistReferenceResult::kNonFinite;
  if (!(std::abs(rate) <= kMaxAbsRate)) return HoistReferenceResult::kOutOfRange;
  if (std::isinf(limits_.max_hoist_acceleration)) return HoistReferenceResult::kNoLimits;
  const double when = std::max(t, t_last_);
  HoistSample from;
  evaluate(when, from);
  HoistReferenceResult result = HoistReferenceResult::kOk;
  double target = rate;
  if (std::abs(target) > limits_.max_hoist_velocity) {
    target = std::copysign(limits_.max_hoist_velocity, target);
    result = HoistReferenceResult::kLimited;
  }
  t_last_ = when;
  const Plan kept = plan();
  bool stays = true;
  if (plan_jog(when, target, from)) {
    stays = jog_in_range();
  } else {  // no room to reach the speed before the limit: a derived move to the limit instead
    bool met = true;
    const double T = quintic_duration(from.length, from.rate, from.acc, jog_.limit, limits_.max_hoist_velocity,
                                      limits_.max_hoist_acceleration, met);
    plan_move(when, jog_.limit, T, from);
    stays = mode_ != ReferenceMode::kMove || move_in_range();
    result = HoistReferenceResult::kLimited;
  }
  if (stays) return result;
  restore(kept);
  return HoistReferenceResult::kLeavesRange;
}

HoistSample HoistReference::sample(double t) noexcept {
  const double when = std::isnan(t) ? t_last_ : std::max(t, t_last_);
  HoistSample r;
  evaluate(when, r);
  t_last_ = when;
  return r;
}

}  // namespace antisway
