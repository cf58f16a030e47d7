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

/// The defaults are the ideal drive without a brake (docs/hoisting.md).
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

/// Return a named hoist drive for the lab crane (Table 1, default HoistParams; docs/hoisting.md).
///
/// Parameters
/// ----------
/// name : str
///     'ideal' (the command reaches the plant unchanged, no brake), 'industrial' (force command,
///     20 ms lag, 1,200 N/s, 196 N force limit, 157 N holding brake) or 'industrial_speed' (the same
///     drive commanded by rope speed).
///
/// Returns
/// -------
/// HoistDriveConfig
///
/// Raises
/// ------
/// ConfigError
///     If the name is not a preset.
ANTISWAY_API HoistDriveConfig hoist_drive_preset(const std::string& name);
/// Return a named hoist drive sized for a crane.
///
/// Forces (rate limit, brake force, force limit), the speed gain and the brake's stiffness and
/// damping scale with the hoisted mass m1 + m2 + drum_inertia against the lab crane's (15 kg;
/// force limit 2 and brake 1.6 times the load's weight), so the drive accelerates the load alike,
/// closes its speed loop at the same 20 ms and the brake holds it at the same frequency; times and
/// speeds stay. On the lab crane with the default HoistParams it is hoist_drive_preset(name)
/// exactly.
///
/// Parameters
/// ----------
/// name : str
///     As for hoist_drive_preset.
/// crane : CraneParams
///     The crane.
/// hoist : HoistParams, optional
///     The hoist; None (the default) means HoistParams().
///
/// Returns
/// -------
/// HoistDriveConfig
///
/// Raises
/// ------
/// ConfigError
///     If the name is not a preset, or crane or hoist is invalid.
ANTISWAY_API HoistDriveConfig crane_hoist_drive_preset(const std::string& name, const CraneParams& crane,
                                                       const HoistParams& hoist);
/// Return the names of the hoist drive presets.
///
/// Returns
/// -------
/// list of str
ANTISWAY_API const std::vector<std::string>& hoist_drive_preset_names();

enum class BrakeState : std::uint8_t {
  kOpen = 0,       // released: the motor alone moves the rope
  kHolding = 1,    // closed: the brake holds the rope, the motor's force goes to zero
  kReleasing = 2,  // closed while the motor takes the load over (release_time)
};
ANTISWAY_API const char* to_string(BrakeState s) noexcept;

/// The hoist drive: dead time, force or speed command, lag, rate and force limits, brake.
///
/// Parameters
/// ----------
/// config : HoistDriveConfig
///     The drive.
/// T : float
///     The control period [s].
/// substeps : int
///     RK4 steps of the plant per control period (step() is called once per RK4 step).
///
/// Raises
/// ------
/// ConfigError
///     A field out of range, a dead time that is not whole control periods, substeps < 1.
class ANTISWAY_API HoistDrive {
 public:
  // Throws ConfigError (config.check_period(T), substeps >= 1); allocates the dead-time line.
  HoistDrive(const HoistDriveConfig& config, double T, int substeps);

  /// Zero force, brake open, counters cleared; with hold and a brake, the brake closed at rope_length.
  ///
  /// The dead-time line is filled with zero commands.
  ///
  /// Parameters
  /// ----------
  /// rope_length : float, optional
  ///     [m] (default 0).
  /// hold : bool, optional
  ///     Start with the brake holding (default False).
  void reset(double rope_length = 0.0, bool hold = false) noexcept;
  /// Set this control period's command.
  ///
  /// Parameters
  /// ----------
  /// force : float
  ///     Force mode: the hoist force [N] (positive lengthens the rope).
  /// speed : float
  ///     Speed mode: the rope speed reference [m/s]; force mode: the intended rope speed (0: idle),
  ///     which only decides whether the hoist is idle.
  void command(double force, double speed) noexcept;
  /// Return the hoist force over the next RK4 step (of T / substeps).
  ///
  /// Parameters
  /// ----------
  /// rope_length : float
  ///     [m] at the step's start.
  /// rope_speed : float
  ///     [m/s] at the step's start.
  ///
  /// Returns
  /// -------
  /// float
  ///     Fh = motor + brake [N].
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
