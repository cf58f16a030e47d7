// Scheduling a law on the hook rope length l1 (docs/controllers.md, "A changing rope length").
//
// A law designed over a range of rope lengths [min, max] keeps one design per node of a grid and
// interpolates linearly between the two nodes around the measured length, so that what it uses is
// continuous in the length. The nodes are geometric, l_k = min r^k: the slow swing frequency of
// the double pendulum is close to sqrt(g / (l1 + l2)), so a ratio r = (1 + kRopeFrequencyStep)^2
// between neighbours changes sqrt(g / l1), and sqrt(g / (l1 + l2)) by less, by at most
// kRopeFrequencyStep from one node to the next.
//
// RopeLength turns the measured length into the one a law uses: the measurement where it is
// finite and positive, else the last such measurement, else (no hoist, or no reading yet) the
// nominal l1, so that a crane without a hoist runs exactly as with a fixed-length design.
#pragma once

#include "antisway/export.h"

#include <cmath>
#include <limits>
#include <vector>

#include "antisway/control/controller.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/core/config.hpp"

namespace antisway {

// The largest relative change of the pendulum frequency between neighbouring grid nodes.
inline constexpr double kRopeFrequencyStep = 0.02;
// At most this many nodes (r^255 with r = 1.0404 spans a length ratio of 2.4e4).
inline constexpr int kMaxRopeNodes = 256;

// A configuration's rope_range [min, max] [m]: [0, 0] is no range (the single design at the
// nominal l1, a fixed rope); any other value a range 0 < min < max.
inline bool has_rope_range(const Vec2& range) noexcept { return !(range[0] == 0.0 && range[1] == 0.0); }
// kOk for [0, 0] or 0 < min < max (finite, at most kMaxRopeNodes grid nodes); otherwise the
// violation, naming the owner's field rope_range and the allowed range.
ANTISWAY_API ConfigStatus check_rope_range(const char* owner, const Vec2& range);

// The grid of [min, max]: geometric nodes from min to max, neighbours at most a length ratio
// (1 + kRopeFrequencyStep)^2 apart, at least two nodes (configuration time: allocates).
ANTISWAY_API std::vector<double> rope_grid(double min_length, double max_length);

// Where a length falls on a grid: the value there is (1 - weight) v[index] + weight v[index + 1].
// A length outside the grid takes the end node (weight 0 or 1).
struct ANTISWAY_API RopeGridPoint {
  int index = 0;
  double weight = 0.0;
};
ANTISWAY_API RopeGridPoint locate_rope_length(const std::vector<double>& nodes, double length) noexcept;

class ANTISWAY_API RopeLength {
 public:
  // The length to use this cycle (see above), and the rope rate: the measurement where finite,
  // else 0 (a held length is taken at rest).
  double length(double measured, double nominal) noexcept {
    if (std::isfinite(measured) && measured > 0.0) last_ = measured;
    return last_ == last_ ? last_ : nominal;
  }
  double length(const Measurement& m, double nominal) noexcept { return length(m.rope_length, nominal); }
  static double rate(const Measurement& m) noexcept { return std::isfinite(m.rope_rate) ? m.rope_rate : 0.0; }
  // Whether a length was ever measured since construction or reset().
  bool measured() const noexcept { return last_ == last_; }
  void reset() noexcept { last_ = std::numeric_limits<double>::quiet_NaN(); }

 private:
  double last_ = std::numeric_limits<double>::quiet_NaN();
};

// The measured rope length where it is finite and positive, else `nominal`; its rate where both
// are finite, else 0 (no hoist: the fixed-length law, bit for bit).
inline double rope_length_or(const Measurement& m, double nominal) noexcept {
  return std::isfinite(m.rope_length) && m.rope_length > 0.0 ? m.rope_length : nominal;
}
inline double rope_rate_or_zero(const Measurement& m) noexcept {
  return std::isfinite(m.rope_length) && m.rope_length > 0.0 && std::isfinite(m.rope_rate) ? m.rope_rate : 0.0;
}

// The sliding surface of eq. 7-9 on a rope of length l1 changing at l1_rate: the lumped swing
// q_lu = l1 th_hook + l2 th_payload then has the rate l1 thd_hook + l1_rate th_hook + l2 thd_payload
// (sliding_surface() itself when the rate is 0).
inline SurfaceTerms hoisting_surface(const Measurement& m, const ReferenceSample& r, const Vec2& Gamma, double l1,
                                     double l2, double l1_rate) noexcept {
  SurfaceTerms t = sliding_surface(m, r, Gamma, l1, l2);
  if (l1_rate == 0.0) return t;
  t.ed -= l1_rate * Vec2(m.q[kTh1], m.q[kTh2]);
  t.s = t.ed + Gamma.cwiseProduct(t.e);
  return t;
}
// The second derivative of q_lu on that rope: l1 thdd_hook + l2 thdd_payload + 2 l1_rate thd_hook
// (the hoist's acceleration times th_hook is left out: it is not measured, and at the hoist's
// acceleration limit times a swing angle it is a small fraction of the other terms).
inline Vec2 hoisting_lumped_acceleration(const Measurement& m, const Vec6& qdd, double l1, double l2,
                                         double l1_rate) noexcept {
  const Vec2 qdd_lu = lumped_swing(qdd, l1, l2);
  if (l1_rate == 0.0) return qdd_lu;
  return qdd_lu + 2.0 * l1_rate * Vec2(m.qd[kTh1], m.qd[kTh2]);
}

}  // namespace antisway
