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

// The force a drive with a first-order lag `lag` [s] and a rate limit `rate` [N/s] applies over
// one period T when it starts at `start` and is commanded `command` (held over the period): its
// mean over the period and its value at the end. The lag's rate (command - force) / lag is
// limited to `rate`; lag 0 is a pure rate limit, and lag 0 with rate inf an ideal drive (mean
// and end are the command exactly).
struct ANTISWAY_API DriveResponse {
  double mean, end;
};
ANTISWAY_API DriveResponse drive_response(double start, double command, double lag, double rate, double T) noexcept;

// How far a command may lie from the drive's force for the drive to follow it without its rate
// limit acting beyond one period: rate (lag + T) (the ramp of one period, then the lag's own
// gap rate x lag); inf for a drive without a rate limit.
ANTISWAY_API double drive_band(double lag, double rate, double T) noexcept;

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
    drive_end_ = drive_mean_ = Vec2::Zero();  // the drive idle before the first command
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
  // The force the lumped-term estimate starts from: per axis, where the drive's report
  // m.applied_force (the mean force it applied over the last period) is given,
  // F_{k-1} + (report - predicted), the command corrected by
  // what the drive applied beyond or short of what the model of the drive predicted from the
  // commands. A drive that behaves as modelled gives F_{k-1} (the paper's F_{k-1}: the force in
  // flight through the lag is delivered later, so the TDE integrates through it); a shortfall
  // the model does not know (a limit, a weaker drive) is taken off at once. Without a drive
  // model (set_drive not called) the drive is taken as ideal: the report itself. F_{k-1} where
  // the report is NaN (docs/controllers.md, "TDE on the applied force").
  Vec2 acting_force(const Measurement& m) const noexcept {
    Vec2 f;
    for (int i = 0; i < 2; ++i) {
      const double report = m.applied_force[i];
      if (!(report == report)) f[i] = force_prev_[i];
      else if (drive_set_) f[i] = force_prev_[i] + (report - drive_mean_[i]);
      else f[i] = report;
    }
    return f;
  }

  // The drive the law commands (rate limit and lag per axis; the force limit is the guard's):
  // from now on the buffer predicts the force the drive applies from the committed commands,
  // corrects the prediction with the drive's report, and admissible() keeps a command within
  // drive_band() of the drive's force.
  void set_drive(const Vec2& rate_limit, const Vec2& lag) noexcept {
    drive_rate_ = rate_limit;
    drive_lag_ = lag;
    drive_set_ = true;
  }
  // The drive's force at the sample m as the model predicts it, corrected by m's report.
  Vec2 drive_force(const Measurement& m) const noexcept;
  // `force` clamped per axis to drive_force(m) +- drive_band (unchanged without a drive model
  // or a rate limit).
  Vec2 admissible(const Measurement& m, const Vec2& force) const noexcept;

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
    advance_drive(force_prev_);  // the drive is given the held force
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
  void advance_drive(const Vec2& command) noexcept;
  bool drive_set_ = false;
  Vec2 drive_rate_ = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 drive_lag_ = Vec2::Zero();
  // The model's drive force at the last committed sample's end of period, and its mean over
  // that period (the prediction of the next report).
  Vec2 drive_end_ = Vec2::Zero(), drive_mean_ = Vec2::Zero();
  double t_prev_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace antisway
