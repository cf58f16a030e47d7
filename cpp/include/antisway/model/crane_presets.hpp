// Named cranes: the paper's laboratory rig and two industrial cranes, each with the move it is
// measured on and the limits of its reference (docs/cranes.md gives every number's source or
// rule of thumb).
//
//   "lab"           Table 1 of the paper (the default CraneParams), the Table 1 move
//   "overhead_10t"  an industrial double-girder bridge crane of 10 t rated load
//   "gantry_40t"    a rubber-tyred container gantry (RTG) of 40 t under the spreader
#pragma once

#include "antisway/export.h"

#include <limits>
#include <string>
#include <vector>

#include "antisway/core/types.hpp"
#include "antisway/model/params.hpp"

namespace antisway {

/// A named crane with its standard move and reference limits.
///
/// Attributes
/// ----------
/// name, description : str
/// params : CraneParams
///     The crane (plant and, by default, nominal).
/// start, goal : numpy.ndarray
///     The standard move [m], from rest at q0 at t = 0.
/// travel_time : numpy.ndarray
///     Its durations T_x, T_y [s]; NaN: derived from the limits.
/// q0 : numpy.ndarray
///     Initial coordinates of the standard experiment.
/// duration : float
///     Simulated time of the standard experiment [s].
/// max_velocity, max_acceleration, max_jerk : numpy.ndarray
///     Reference limits per axis [m/s, m/s^2, m/s^3].
/// rated_load : float
///     [kg].
/// rated_force : numpy.ndarray
///     The drive's rated force per axis, 1.5 (moving mass x max_acceleration + Coulomb friction) [N].
struct ANTISWAY_API CranePreset {
  std::string name;
  std::string description;
  CraneParams params;
  // The standard move: from `start` to `goal` at t = 0, from the initial coordinates q0 at rest;
  // its durations come from the limits below unless `travel_time` is finite (the lab's Table 1).
  Vec2 start = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  Vec2 travel_time = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  Vec6 q0 = Vec6::Zero();
  double duration = 0.0;  // simulated time of the standard experiment [s]
  // Reference limits per axis (x: trolley, y: bridge or gantry).
  Vec2 max_velocity = Vec2::Zero();      // [m/s]
  Vec2 max_acceleration = Vec2::Zero();  // [m/s^2]
  Vec2 max_jerk = Vec2::Zero();          // [m/s^3]
  double rated_load = 0.0;               // [kg] below the hook (hook or spreader included for the gantry)
  // The drive's rated force per axis: 1.5 (moving mass x max_acceleration + Coulomb friction) [N].
  Vec2 rated_force = Vec2::Zero();
};

/// Return a named crane (docs/cranes.md).
///
/// Parameters
/// ----------
/// name : str
///     'lab' (Table 1), 'overhead_10t' or 'gantry_40t'.
///
/// Returns
/// -------
/// CranePreset
///
/// Raises
/// ------
/// ConfigError
///     If the name is not a preset (the message lists the known ones).
ANTISWAY_API CranePreset crane_preset(const std::string& name);
/// Return the names of the crane presets.
///
/// Returns
/// -------
/// list of str
ANTISWAY_API const std::vector<std::string>& crane_preset_names();

/// Return a crane with the losses of an industrial one, from its masses and lengths.
///
/// Coulomb friction a fraction of each axis' moving weight (eps kept), the quadratic friction at
/// Table 1's value per kg of moving mass, the air damping of each stage at Table 1's ratio
/// d / (I sqrt(g / l)) (I the stage's inertia, l its length): the lab's damping ratios
/// (docs/cranes.md).
///
/// Parameters
/// ----------
/// params : CraneParams
/// friction_fraction_x, friction_fraction_y : float
///     Coulomb friction over the moving weight per axis (0.01: steel wheels on rails).
///
/// Returns
/// -------
/// CraneParams
///
/// Raises
/// ------
/// ConfigError
///     If the resulting crane is invalid (a fraction that is negative or not finite, say).
ANTISWAY_API CraneParams with_scaled_losses(CraneParams p, double friction_fraction_x, double friction_fraction_y);

}  // namespace antisway
