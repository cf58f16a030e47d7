// The actuation chain of the simulated crane: what the drives make of the controller's command.
// Per axis a dead time (whole control periods), then either
//   force mode: the command is a force, limited to max_force;
//   speed mode: the command is a trolley speed reference (a VFD's input), limited to max_speed
//               and tracked by the drive's proportional speed loop F = speed_gain (v_ref - v)
//               on the trolley's own speed, limited to max_force;
// then a first-order lag of time constant `lag` (the current loop) and a rate limit, both per
// RK4 step of the plant. Every limit that acts is counted: nothing is clipped silently.
//
//   Actuator drive(config, T, substeps);    // configuration time
//   drive.command(force, speed);            // once per control period
//   F = drive.step(trolley_speed);          // once per RK4 step: the force over that step
#pragma once

#include "antisway/export.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/core/types.hpp"
#include "antisway/model/params.hpp"

namespace antisway {

enum class DriveMode : std::uint8_t { kForce = 0, kSpeed = 1 };

/// The defaults are the ideal drive: the command reaches the plant unchanged
/// (docs/sensing.md).
struct ANTISWAY_API ActuatorConfig {
  DriveMode mode = DriveMode::kForce;
  Vec2 max_force = Vec2::Constant(std::numeric_limits<double>::infinity());   // [N]
  Vec2 rate_limit = Vec2::Constant(std::numeric_limits<double>::infinity());  // [N/s]
  Vec2 lag = Vec2::Zero();        // time constant of the force response [s]; 0: none
  double dead_time = 0.0;         // [s], whole control periods
  Vec2 speed_gain = Vec2(1250.0, 2250.0);  // speed mode: [N s/m] (moving mass / 20 ms by default)
  Vec2 max_speed = Vec2::Constant(std::numeric_limits<double>::infinity());   // speed mode [m/s]

  ConfigStatus validate() const;
  ConfigStatus check_period(double T) const;
  // The command reaches the plant unchanged (force mode, no limit, lag, rate limit or dead time).
  bool ideal() const noexcept;
};
template <>
ANTISWAY_API const FieldTable<ActuatorConfig>& fields<ActuatorConfig>();

/// Return a named drive.
///
/// Parameters
/// ----------
/// name : str
///     'ideal', 'industrial' (force command, 20 ms lag, 2,000 N/s) or 'industrial_speed' (the same
///     drive commanded by speed).
///
/// Returns
/// -------
/// ActuatorConfig
///
/// Raises
/// ------
/// ConfigError
///     If the name is not a preset.
ANTISWAY_API ActuatorConfig actuator_preset(const std::string& name);
/// Return a named drive sized for a crane (docs/cranes.md).
///
/// The same class of drive on another crane: the rate limit and the speed loop's gain of each axis
/// are the preset's per kg of Table 1's moving mass of that axis (25 kg x, 45 kg y) times the
/// crane's, so the drive builds the same acceleration per second and closes its speed loop at the
/// same 20 ms on every crane; lag and dead time are times and stay. On the lab crane it equals
/// actuator_preset(name) exactly.
///
/// Parameters
/// ----------
/// name : str
///     'ideal', 'industrial' or 'industrial_speed'.
/// crane : CraneParams
///     The crane the drive moves (the plant).
///
/// Returns
/// -------
/// ActuatorConfig
///
/// Raises
/// ------
/// ConfigError
///     If the name is not a preset.
ANTISWAY_API ActuatorConfig crane_actuator_preset(const std::string& name, const CraneParams& crane);
/// Return the names of the drive presets.
///
/// Returns
/// -------
/// list of str
ANTISWAY_API const std::vector<std::string>& actuator_preset_names();

class ANTISWAY_API Actuator {
 public:
  // Throws ConfigError (config.check_period(T), substeps >= 1); allocates the dead-time line.
  Actuator(const ActuatorConfig& config, double T, int substeps);

  // Zero force, the dead-time line filled with zero commands (speed mode: `speed`).
  void reset(const Vec2& speed = Vec2::Zero()) noexcept;
  // The controller's command of this control period: a force [N] in force mode, a speed [m/s]
  // in speed mode (the other argument is ignored).
  void command(const Vec2& force, const Vec2& speed) noexcept;
  // The force applied over the next RK4 step of T / substeps, given the trolley's true speed at
  // its start (the drive's own encoder).
  Vec2 step(const Vec2& trolley_speed) noexcept;

  const Vec2& force() const noexcept { return force_; }
  // The mean force applied over the RK4 steps since the last command() (zero before the
  // first step): after a whole period, what the drive reports it applied over that period.
  Vec2 mean_force() const noexcept;
  // RK4 steps in which a limit acted (force, rate or speed) since reset().
  std::int64_t limited_steps() const noexcept { return limited_; }
  const ActuatorConfig& config() const noexcept { return config_; }

 private:
  ActuatorConfig config_;
  double h_;
  Vec2 alpha_;                 // lag factor per RK4 step, 1 - exp(-h / lag)
  std::vector<Vec2> line_;     // commands of the last dead-time + 1 periods
  std::int64_t count_ = 0;
  Vec2 target_ = Vec2::Zero(), force_ = Vec2::Zero();
  // The period's first step's force and the sum of the later steps' deviations from it, so that
  // a force constant over the period has exactly that force as its mean.
  Vec2 first_ = Vec2::Zero(), deviation_ = Vec2::Zero();
  int steps_ = 0;
  std::int64_t limited_ = 0;
};

}  // namespace antisway
