// The guard that applies the fault policy and the actuator limit around every control law, and
// the update skeleton of the TDE-based controllers built on it.
#pragma once

#include "antisway/export.h"

#include <limits>

#include "antisway/control/controller.hpp"
#include "antisway/control/reference.hpp"
#include "antisway/control/tde.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

// Applies FaultPolicy and ActuatorLimit around a control law:
//   if (!guard.admit(m, r, t, out)) return out.status;   // invalid sample: force held or zero
//   ... law computes F ...
//   guard.accept(F, out);                             // clip, record, set status
class ANTISWAY_API SampleGuard {
 public:
  // `period`: the controller's T, the unit of FaultPolicy::max_time_step.
  SampleGuard(const FaultPolicy& policy, const ActuatorLimit& limit, double period) noexcept
      : policy_(policy), limit_(limit), period_(period) {}
  void reset() noexcept;
  bool admit(const Measurement& m, const ReferenceSample& reference, double time, ControlOutput& out) noexcept;
  // Returns false (and holds) when F is not finite; otherwise out.force is set.
  bool accept(const Vec2& law_force, ControlOutput& out) noexcept;
  // The law itself refused the sample (e.g. a singular model): hold like an invalid sample.
  void reject(MeasurementFault why, ControlOutput& out) noexcept;
  bool latched() const noexcept { return latched_; }
  // No sample seen since construction or reset() (every update() passes admit()).
  bool untouched() const noexcept { return !latched_ && held_ == 0 && last_time_ == -std::numeric_limits<double>::infinity(); }

 private:
  FaultPolicy policy_;
  ActuatorLimit limit_;
  double period_;
  double last_time_ = -std::numeric_limits<double>::infinity();
  int held_ = 0;
  bool latched_ = false;
  Vec2 last_force_ = Vec2::Zero();
};

// The update skeleton every TDE-based controller shares: record the reference, apply the fault
// policy, run the control law, clip, and keep the TDE history in step with the force that was
// actually applied (a rejected sample only ages it). The law is
//   MeasurementFault law(const ReferenceSample& r, const Vec6& qdd_est, Vec2& force)
// returning kNone with the force set, or the reason it refuses the sample.
template <class Law>
ControlStatus guarded_update(SampleGuard& guard, TdeBuffer& tde, const Measurement& m, const ReferenceSample& reference,
                             double time, ControlOutput& out, Law&& law) noexcept {
  out.reference = reference;
  if (guard.admit(m, reference, time, out)) {
    tde.observe_time(time);  // samples the host never delivered still count as elapsed periods
    out.qdd_est = tde.estimate(m);
    Vec2 force = Vec2::Zero();
    const MeasurementFault why = law(out.reference, out.qdd_est, force);
    if (why != MeasurementFault::kNone) {
      guard.reject(why, out);
    } else if (const Vec2 followed = tde.admissible(m, force); guard.accept(followed, out)) {
      // A command beyond what the modelled drive follows is limited like one beyond its force
      // limit: reported as saturated, the law's value in unclipped.
      if (!(followed == force)) {
        out.unclipped = force;
        out.status = ControlStatus::kSaturated;
      }
      tde.commit(m, out.force, time);
      return out.status;
    }
  }
  // Nothing of this sample was computed (or it was refused): say so instead of leaving the
  // previous sample's terms in place; the commanded force is the held or zero one.
  constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();
  out.unclipped = out.force;
  out.s = out.e = out.e_a = out.f_hat = Vec2::Constant(kNotComputed);
  out.qdd_est = Vec6::Constant(kNotComputed);
  tde.skip();
  return out.status;
}

}  // namespace antisway
