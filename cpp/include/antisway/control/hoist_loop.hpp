// The hoist position loop: the rope-length reference (HoistReference) fed forward and the
// measured length fed back, into the command of the hoist drive (model/hoist_drive.hpp).
//
//   force mode: Fh = m (a_ref + 2 zeta w (v_ref - v) + w^2 (l_ref - l) + w^3 / 3 integral(l_ref - l))
//                    - (m1 + m2) g
//   speed mode: v_cmd = v_ref + w (l_ref - l)      (the drive's own PI loop tracks the speed)
//
// with m = m1 + m2 + drum_inertia the hoisted mass and w the loop's bandwidth. In force mode the
// load's weight is fed forward (the drum's pull that holds it), the reference acceleration
// times the hoisted mass accelerates it, and the PID (poles near -w) corrects the rest: the
// friction of the hoist, the swing's pull on the rope (c_l1, G7 with inclined ropes) and a
// mis-weighed load. The integral runs only while the brake is open, so a closed brake that
// carries the load does not wind it up. With the brake closed and the reference at rest the
// speed mode commands zero: the brake holds the rope where it is (its stretch under the load is
// not an error to correct; correcting it would release the brake and close it again, a cycle).
// Real time: update() is noexcept and allocates nothing.
#pragma once

#include <cstdint>

#include "antisway/export.h"

#include "antisway/control/hoist_reference.hpp"
#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/hoist_dynamics.hpp"
#include "antisway/model/params.hpp"

namespace antisway {

/// Force mode: a PID on the rope length with the load's weight and the reference
/// acceleration fed forward; speed mode: the reference rate plus a proportional
/// correction (docs/hoisting.md).
struct ANTISWAY_API HoistLoopConfig {
  double bandwidth = 10.0;  // w [rad/s]: the loop's poles; well below the hoist drive's 50 rad/s speed loop
  double damping = 1.0;     // zeta of the force mode's PD part
  ConfigStatus validate() const;
};
template <>
ANTISWAY_API const FieldTable<HoistLoopConfig>& fields<HoistLoopConfig>();

// What one HoistLoop update did with the encoder's rope length.
enum class HoistLoopStatus : std::uint8_t {
  kOk = 0,
  // The length NaN, infinite or outside (0, 1000] m (an encoder dropout): the last command is held.
  kLengthDropout = 1,
};

// One control period's command of the hoist drive: a force [N] (force mode) or a rope speed
// [m/s] (speed mode), the rope speed it intends (the reference's; the drive's brake reads it to
// tell an idle hoist), and whether the rope reading was used or the last command held.
struct ANTISWAY_API HoistCommand {
  double value = 0.0;
  double intended_speed = 0.0;
  HoistLoopStatus status = HoistLoopStatus::kOk;
};

class ANTISWAY_API HoistLoop {
 public:
  // Throws ConfigError on a bad config or crane (the hoisted mass and weight come from them).
  HoistLoop(const HoistLoopConfig& config, const CraneParams& crane, const HoistParams& hoist, DriveMode mode,
            double T);
  // Back to the state after construction: no integral, no command to hold, no dropouts counted.
  void reset() noexcept {
    integral_ = 0.0;
    last_ = HoistCommand{};
    dropouts_ = 0;
  }
  // `length`, `rate`: the hoist encoder's rope length and rate; a NaN length or one outside
  // (0, 1000] m holds the last command (a dropout: status kLengthDropout, counted), a NaN or
  // |rate| > 100 m/s is the reference's. brake_open: the hoist's brake is open (no brake: always).
  HoistCommand update(const HoistSample& reference, double length, double rate, bool brake_open) noexcept;
  DriveMode mode() const noexcept { return mode_; }
  // The updates since construction or reset() whose length was a dropout (kLengthDropout).
  std::uint64_t dropouts() const noexcept { return dropouts_; }

 private:
  HoistLoopConfig config_;
  DriveMode mode_;
  double T_, mass_, weight_;
  double integral_ = 0.0;
  HoistCommand last_;
  std::uint64_t dropouts_ = 0;
};

}  // namespace antisway
