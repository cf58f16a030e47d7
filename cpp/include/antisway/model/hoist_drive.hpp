// The hoist drive of the crane with a variable rope length (hoist_dynamics.hpp): what the motor
// and its holding brake make of the controller's hoist command. Like the trolley drives
// (actuator.hpp): a dead time (whole control periods), then
//   force mode: the command is the hoist force Fh (positive lengthens the rope), limited to
//               max_force;
//   speed mode: the command is a rope speed reference (positive lowers), limited to max_speed
//               and tracked by the drive's PI speed loop
//               F = speed_gain (v_ref - v + integral (v_ref - v) dt / speed_integral_time)
//               on the rope's own speed (the hoist encoder), limited to max_force;
// then a first-order lag of time constant `lag` and a rate limit, per RK4 step of the plant.
// The integral holds the load against gravity at v_ref = 0 (a hoist carries its load's weight;
// a proportional loop alone would let it sag); it stops integrating while a limit acts.
//
// The brake (brake_force > 0): the hoist is idle when the commanded rope speed and the rope's
// speed are both within idle_speed. After brake_delay of idle the brake closes and holds the
// rope where it is: a stiff spring-damper to that point (brake_stiffness, brake_damping) whose
// force is at most brake_force (beyond it the brake slips and the point slides with the rope).
// While it holds, the motor's force goes to zero through the lag and rate limit, so the brake
// takes the load over without a step. A command to move (|speed| > idle_speed) releases it: the
// motor first builds the force the brake carries (force mode: the commanded force) over
// release_time, then the brake opens; the speed loop's integral starts from that force.
// Every limit that acts is counted: nothing is clipped silently.
//
//   HoistDrive drive(config, T, substeps);            // configuration time
//   drive.command(force, speed);                      // once per control period
//   Fh = drive.step(rope_length, rope_speed);         // once per RK4 step: the force over it
#pragma once

#include "antisway/export.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/hoist_dynamics.hpp"
#include "antisway/model/params.hpp"

namespace antisway {

struct ANTISWAY_API HoistDriveConfig {
  DriveMode mode = DriveMode::kForce;
  double max_force = std::numeric_limits<double>::infinity();   // [N]
  double rate_limit = std::numeric_limits<double>::infinity();  // [N/s]
  double lag = 0.0;                  // time constant of the force response [s]; 0: none
  double dead_time = 0.0;            // [s], whole control periods
  double speed_gain = 750.0;         // speed mode [N s/m]: (m1 + m2 + drum_inertia) / 20 ms by default
  double speed_integral_time = 0.1;  // speed mode: integral time of the speed loop [s]
  double max_speed = std::numeric_limits<double>::infinity();   // speed mode [m/s]
  double brake_force = 0.0;          // holding force of the brake [N]; 0: no brake
  double idle_speed = 0.005;         // |commanded| and |rope| speed of an idle hoist [m/s]
  double brake_delay = 0.2;          // idle time before the brake holds [s]
  double release_time = 0.1;         // the motor takes the load over before the brake opens [s]
  double brake_stiffness = 6e4;      // of the closed brake, referred to the rope [N/m]
  double brake_damping = 1.8e3;      // of the closed brake [N s/m]

  ConfigStatus validate() const;
  ConfigStatus check_period(double T) const;
  // The command reaches the plant unchanged (force mode, no limit, lag, rate limit, dead time or brake).
  bool ideal() const noexcept;
};
template <>
ANTISWAY_API const FieldTable<HoistDriveConfig>& fields<HoistDriveConfig>();

// "ideal" (the default: no lag, limit or brake) and "industrial" (docs/hoisting.md), for the lab
// crane of Table 1 with the default HoistParams.
ANTISWAY_API HoistDriveConfig hoist_drive_preset(const std::string& name);
// The same class of drive on another crane: the forces (rate limit, brake force, force limit),
// the speed gain and the brake's stiffness and damping scale with the hoisted mass m1 + m2 +
// drum_inertia against the lab crane's (15 kg), so the drive accelerates the load alike, closes
// its speed loop at the same 20 ms and the brake holds it at the same frequency; times and speeds
// stay. On the lab crane with the default HoistParams it is hoist_drive_preset(name) exactly.
ANTISWAY_API HoistDriveConfig crane_hoist_drive_preset(const std::string& name, const CraneParams& crane,
                                                       const HoistParams& hoist);
ANTISWAY_API const std::vector<std::string>& hoist_drive_preset_names();

enum class BrakeState : std::uint8_t {
  kOpen = 0,       // released: the motor alone moves the rope
  kHolding = 1,    // closed: the brake holds the rope, the motor's force goes to zero
  kReleasing = 2,  // closed while the motor takes the load over (release_time)
};
ANTISWAY_API const char* to_string(BrakeState s) noexcept;

class ANTISWAY_API HoistDrive {
 public:
  // Throws ConfigError (config.check_period(T), substeps >= 1); allocates the dead-time line.
  HoistDrive(const HoistDriveConfig& config, double T, int substeps);

  // Zero force, brake open, the dead-time line filled with zero commands, counters cleared.
  // With a brake and hold = true the brake starts closed at rope_length (a parked hoist).
  void reset(double rope_length = 0.0, bool hold = false) noexcept;
  // The controller's command of this control period: a force [N] in force mode, a rope speed
  // [m/s] in speed mode. In force mode `speed` is the rope speed the command intends (0: stand
  // still); it only decides whether the hoist is idle.
  void command(double force, double speed) noexcept;
  // The hoist force Fh (motor and brake) over the next RK4 step of T / substeps, given the rope
  // length and speed at its start (the hoist encoder).
  double step(double rope_length, double rope_speed) noexcept;

  double force() const noexcept { return motor_ + brake_; }
  double motor_force() const noexcept { return motor_; }
  double brake_force() const noexcept { return brake_; }
  BrakeState brake_state() const noexcept { return state_; }
  // RK4 steps in which a limit acted (force, rate or speed) since reset().
  std::int64_t limited_steps() const noexcept { return limited_; }
  // RK4 steps in which the brake slipped (the load beyond brake_force) since reset().
  std::int64_t slip_steps() const noexcept { return slipped_; }
  const HoistDriveConfig& config() const noexcept { return config_; }

 private:
  struct Command {
    double force, speed;
  };
  double motor_goal(double rope_speed, bool& limited) noexcept;
  void update_brake(double rope_length, double rope_speed) noexcept;

  HoistDriveConfig config_;
  double h_, alpha_;
  std::vector<Command> line_;
  std::int64_t count_ = 0;
  Command target_{0.0, 0.0};
  double motor_ = 0.0, brake_ = 0.0, integral_ = 0.0;
  BrakeState state_ = BrakeState::kOpen;
  double timer_ = 0.0, anchor_ = 0.0;
  std::int64_t limited_ = 0, slipped_ = 0;
};

}  // namespace antisway
