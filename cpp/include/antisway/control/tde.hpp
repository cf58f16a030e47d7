// The time-delay-estimation buffer: the previous sample's force and state, from which the
// accelerations the controller cannot measure are estimated.
#pragma once

#include "antisway/export.h"

#include <limits>

#include "antisway/control/controller.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

enum class AccelerationEstimate : int {
  // (qd_k - qd_{k-1}) / dt: the mean acceleration over the interval on which F_{k-1} acted.
  kVelocityDifference = 0,
  // (q_k - 2 q_{k-1} + q_{k-2}) / dt^2: positions only (velocity sensors not trusted).
  kPositionSecondDifference = 1,
};

// How far the force a TDE law starts from moves from its own last command towards the drive's
// report, per period: w = min(1, kReportWeightPerLag gamma) per axis, gamma = M / m_axis the TDE
// inner loop's own fraction per period. The gap between command and report (the force the
// drive has not delivered yet) then decays three times as fast as the inner loop converges:
// slow enough that a drive's linear lag (its gap is delivered a few periods later) still
// finds its command integrated, fast enough that a rate or force limit (its gap is never
// delivered) cannot wind the command up. The factor is measured, not derived
// (docs/controllers.md, "TDE on the applied force").
inline constexpr double kReportWeightPerLag = 3.0;
ANTISWAY_API Vec2 report_weight(const Vec2& gamma) noexcept;

class ANTISWAY_API TdeBuffer {
 public:
  explicit TdeBuffer(double period, AccelerationEstimate method = AccelerationEstimate::kVelocityDifference) noexcept
      : period_(period), method_(method) {}

  // Forget the history; the next estimate() treats its sample as the first one.
  void reset() noexcept {
    primed_ = false;
    history_ = 0;
    gap_ = gap_prev_ = 1;
    force_prev_ = Vec2::Zero();  // F_{-1} = 0
    t_prev_ = std::numeric_limits<double>::quiet_NaN();
  }
  bool primed() const noexcept { return primed_; }

  // Acceleration estimate at the new sample m. The history spans `gap` periods when samples
  // were rejected in between (the held force acted over all of them). Zero on the first
  // sample, and for the position second difference also on the second (it needs two past
  // positions; guessing the one before the first would invent an acceleration v / T when the
  // history starts in motion, e.g. after reset()).
  Vec6 estimate(const Measurement& m) const noexcept;

  // Previous force F_{k-1} (zero before the first commit).
  const Vec2& previous_force() const noexcept { return force_prev_; }
  // The force the lumped-term estimate starts from: per axis the commanded F_{k-1} moved by
  // `report_weight` towards the drive's report m.applied_force (the mean force it applied over
  // the last period) where it is given, F_{k-1} where it is NaN (docs/controllers.md, "TDE on the
  // applied force").
  Vec2 acting_force(const Measurement& m) const noexcept {
    Vec2 f;
    for (int i = 0; i < 2; ++i) {
      const double report = m.applied_force[i];
      f[i] = report == report ? force_prev_[i] + report_weight_[i] * (report - force_prev_[i]) : force_prev_[i];
    }
    return f;
  }
  void set_report_weight(const Vec2& w) noexcept { report_weight_ = w; }
  const Vec2& report_weight() const noexcept { return report_weight_; }

  // Records the accepted sample m, taken at `time` (NaN if unknown), and the force applied
  // from it on.
  void commit(const Measurement& m, const Vec2& applied_force,
              double time = std::numeric_limits<double>::quiet_NaN()) noexcept;
  // The time of the sample about to be estimated: when more than one period has passed since
  // the last commit (samples never delivered, e.g. a missed deadline of the host loop), the
  // history spans round(elapsed / period) periods, whatever skip() counted.
  void observe_time(double time) noexcept;
  // A rejected sample: the held force keeps acting, the history ages by one period.
  void skip() noexcept {
    if (gap_ < kMaxGap) ++gap_;  // capped: a latched fault may skip forever without overflow
  }

  double period() const noexcept { return period_; }
  AccelerationEstimate method() const noexcept { return method_; }

 private:
  double period_;
  AccelerationEstimate method_;
  static constexpr int kMaxGap = 1 << 30;
  bool primed_ = false;
  int history_ = 0;         // committed samples since reset, capped at 2
  int gap_ = 1;             // periods between the last committed sample and the next one
  int gap_prev_ = 1;        // periods between the two last committed samples
  Vec6 q_prev_ = Vec6::Zero(), qd_prev_ = Vec6::Zero(), q_prev2_ = Vec6::Zero();
  Vec2 force_prev_ = Vec2::Zero();
  Vec2 report_weight_ = Vec2::Ones();
  double t_prev_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace antisway
