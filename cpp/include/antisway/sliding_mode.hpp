// Pieces shared by the sliding-mode controllers: their configuration, the sliding surface of
// eq. 7-9, the switching function, and the guard that applies the fault policy and the
// actuator limit around every control law.
#pragma once

#include <limits>

#include "antisway/controller.hpp"
#include "antisway/params.hpp"
#include "antisway/tde.hpp"
#include "antisway/trajectory.hpp"
#include "antisway/types.hpp"

namespace antisway {

enum class Switching : int {
  kSign = 0,        // sign(s), as in the paper
  kSaturation = 1,  // sat(s / phi): a boundary layer of width phi against chattering
};

// Configuration of ASMC-TDE (eq. 10) and SMC-SAC (eq. 25). Defaults are Table 1's ASMC-TDE
// gains; smc_sac_defaults() returns the baseline's.
struct SlidingModeConfig {
  Vec2 Gamma = Vec2(12.0, 15.0);    // sliding surface matrix
  Vec2 M_const = Vec2(0.7, 0.7);    // nominal mass matrix of the actuated subsystem
  Vec2 Lambda = Vec2(1.5, 2.5);     // switching gain
  Vec2 K = Vec2(5.0, 10.0);         // linear gain
  double T = 0.002;                 // sampling period [s]
  Switching switching = Switching::kSign;
  Vec2 boundary_layer = Vec2(0.05, 0.05);  // phi of sat(s / phi), used with kSaturation
  AccelerationEstimate acceleration = AccelerationEstimate::kVelocityDifference;
  ActuatorLimit limit;
  FaultPolicy faults;
  QuinticReference reference;
  // Nominal plant: l1, l2 enter q_lu; SMC-SAC's model reading uses all of it (D unknown).
  CraneParams nominal;

  ConfigStatus validate() const;
  void throw_if_invalid() const;
};
SlidingModeConfig asmc_tde_defaults();
SlidingModeConfig smc_sac_defaults();  // Lambda_s = diag(10, 13), K_s = diag(5, 10)

// Errors of eq. 7-9 at one sample.
struct SurfaceTerms {
  Vec2 e_a;     // q_a - q_r
  Vec2 e;       // q_a - q_r - q_lu
  Vec2 ed;      // its rate
  Vec2 s;       // ed + Gamma e
};
// q_lu = [l1 th1 + l2 th3, l1 th2 + l2 th4].
inline Vec2 lumped_swing(const Vec6& q, double l1, double l2) noexcept {
  return Vec2(l1 * q[kTh1] + l2 * q[kTh3], l1 * q[kTh2] + l2 * q[kTh4]);
}
SurfaceTerms sliding_surface(const Measurement& m, const ReferenceSample& r, const Vec2& Gamma,
                             double l1, double l2) noexcept;
Vec2 switching_term(const Vec2& s, Switching kind, const Vec2& boundary_layer) noexcept;

// Applies FaultPolicy and ActuatorLimit around a control law:
//   if (!guard.admit(m, t, out)) return out.status;   // invalid sample: force held or zero
//   ... law computes F ...
//   guard.accept(F, out);                             // clip, record, set status
class SampleGuard {
 public:
  SampleGuard(const FaultPolicy& policy, const ActuatorLimit& limit) noexcept : policy_(policy), limit_(limit) {}
  void reset() noexcept;
  bool admit(const Measurement& m, double time, ControlOutput& out) noexcept;
  // Returns false (and holds) when F is not finite; otherwise out.force is set.
  bool accept(const Vec2& law_force, ControlOutput& out) noexcept;
  // The law itself refused the sample (e.g. a singular model): hold like an invalid sample.
  void reject(MeasurementFault why, ControlOutput& out) noexcept;
  bool latched() const noexcept { return latched_; }

 private:
  FaultPolicy policy_;
  ActuatorLimit limit_;
  double last_time_ = -std::numeric_limits<double>::infinity();
  int held_ = 0;
  bool latched_ = false;
  Vec2 last_force_ = Vec2::Zero();
};

// The update skeleton every TDE-based controller shares: sample the reference, apply the fault
// policy, run the control law, clip, and keep the TDE history in step with the force that was
// actually applied (a rejected sample only ages it). The law is
//   MeasurementFault law(const ReferenceSample& r, const Vec6& qdd_est, Vec2& force)
// returning kNone with the force set, or the reason it refuses the sample.
template <class Law>
ControlStatus guarded_update(const QuinticReference& reference, SampleGuard& guard, TdeBuffer& tde,
                             const Measurement& m, double time, ControlOutput& out, Law&& law) noexcept {
  out.reference = reference.sample(time);
  if (guard.admit(m, time, out)) {
    tde.observe_time(time);  // samples the host never delivered still count as elapsed periods
    out.qdd_est = tde.estimate(m);
    Vec2 force = Vec2::Zero();
    const MeasurementFault why = law(out.reference, out.qdd_est, force);
    if (why != MeasurementFault::kNone) {
      guard.reject(why, out);
    } else if (guard.accept(force, out)) {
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
