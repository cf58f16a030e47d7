// The speed reference of a controller whose law computes a desired trolley acceleration u
// (ASMC-TDE's and SMC-SAC's qdd_a command, TDE-LQR's v): what a speed-commanded drive (a VFD's
// speed input, ActuatorConfig::mode speed) is given in place of the force.
//
//   v_ref = trolley speed at the first accepted sample + sum over accepted samples of T u_k
//
// held over a rejected sample (as the drive holds its last reference) and zero once the fault
// policy latches. The integrator starts from the measured speed so that a start in motion is not
// a step of the reference (docs/controllers.md, "Speed drives").
#pragma once

#include "antisway/export.h"

#include <limits>

#include "antisway/control/controller.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

class ANTISWAY_API SpeedCommand {
 public:
  void reset() noexcept { speed_.setConstant(std::numeric_limits<double>::quiet_NaN()); }
  // An accepted sample: the law's desired trolley acceleration u over the next period T.
  void advance(const Measurement& m, const Vec2& u, double T) noexcept {
    if (!speed_.allFinite()) speed_ = Vec2(m.qd[kX], m.qd[kY]);
    speed_ += T * u;
  }
  // What the drive is given after update() returned `status`: the held reference, zero once
  // latched (NaN before the first accepted sample: nothing to hold yet).
  Vec2 output(ControlStatus status) const noexcept { return status == ControlStatus::kFault ? Vec2::Zero() : speed_; }

 private:
  Vec2 speed_ = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
};

}  // namespace antisway
