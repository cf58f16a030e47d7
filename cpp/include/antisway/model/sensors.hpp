// The measurement chain of the simulated crane: what its sensors report of the true plant
// state. Per channel (x, y, th1 .. th4): bias, Gaussian noise and quantisation, its own sample
// period (the reading is held between samples), a latency of whole control periods, and dropouts
// (the channel reads NaN). Velocities are never measured. The drives' report of the force they
// applied is a channel per axis of its own (noise, quantisation, latency; sample_force()), and
// so is the hoist encoder's rope length (quantisation, latency, dropouts; sample_rope()), read on
// a crane with a hoist.
// Deterministic: noise and dropouts come from the portable counter-based generator (noise.hpp),
// one stream per channel and seed.
//
//   SensorChain chain(config, T);        // configuration time: checks and allocates
//   chain.reset(q0);                     // the sensors have watched the crane at rest at q0
//   chain.sample(k, q_true, reading);    // every control sample k = 0, 1, 2, ...
//   chain.sample_force(k, applied, reading);  // the drives' report, the mean over the last period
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

// Longest latency and sample period of a channel [s]: a crane sensor slower than this is broken.
inline constexpr double kMaxSensorDelay = 1.0;

/// Per channel [x, y, th1, th2, th3, th4]; velocities are never measured. The defaults
/// are the ideal sensors (docs/sensing.md).
struct ANTISWAY_API SensorConfig {
  Vec6 measured = Vec6::Ones();           // 1: the channel exists; 0: not measured
  Vec6 resolution = Vec6::Zero();         // quantisation step [m, rad]; 0: none
  Vec6 noise_std = Vec6::Zero();          // Gaussian noise, standard deviation [m, rad]
  Vec6 bias = Vec6::Zero();               // constant offset [m, rad]
  Vec6 latency = Vec6::Zero();            // [s], whole control periods
  Vec6 period = Vec6::Zero();             // sample period [s]; 0: every control period
  Vec6 dropout_fraction = Vec6::Zero();   // expected fraction of the channel's samples that read NaN
  int dropout_length = 1;                 // sensor samples per dropout burst
  std::int64_t seed = 1;                  // noise and dropout streams
  // The drives' report of the force they applied, per axis [x, y] (a VFD's torque estimate):
  // the mean force over the last control period, read every period (no dropouts).
  Vec2 force_measured = Vec2::Ones();     // 1: the drive reports it; 0: not (NaN in the reading)
  Vec2 force_resolution = Vec2::Zero();   // quantisation step [N]; 0: none
  Vec2 force_noise_std = Vec2::Zero();    // Gaussian noise, standard deviation [N]
  Vec2 force_latency = Vec2::Zero();      // [s], whole control periods
  // The hoist encoder: the hook rope length l1 from the drum's angle, read every period.
  double rope_resolution = 0.0;           // quantisation step [m]; 0: none
  double rope_latency = 0.0;              // [s], whole control periods
  double rope_dropout_fraction = 0.0;     // expected fraction of its samples that read NaN (bursts of dropout_length)

  // Field ranges and measured in {0, 1}.
  ConfigStatus validate() const;
  // validate() plus what depends on the control period: latency and period whole multiples of T.
  ConfigStatus check_period(double T) const;
  // Every field at its default, force_measured aside (the drive's report exact or absent): the
  // controller may be fed the exact state.
  bool ideal() const noexcept;
  bool is_measured(int channel) const noexcept { return measured[channel] == 1.0; }
  bool force_is_measured(int axis) const noexcept { return force_measured[axis] == 1.0; }
};
template <>
ANTISWAY_API const FieldTable<SensorConfig>& fields<SensorConfig>();

/// Return a named set of sensors.
///
/// Parameters
/// ----------
/// name : str
///     'ideal', 'lab' or 'industrial' (docs/sensing.md gives each number's reason).
///
/// Returns
/// -------
/// SensorConfig
///
/// Raises
/// ------
/// ConfigError
///     If the name is not a preset.
ANTISWAY_API SensorConfig sensor_preset(const std::string& name);
/// Return the names of the sensor presets.
///
/// Returns
/// -------
/// list of str
ANTISWAY_API const std::vector<std::string>& sensor_preset_names();
/// Return a sensor preset for another crane.
///
/// The applied-force report's resolution and noise are the preset's per kg of Table 1's moving
/// mass of each axis (25 kg x, 45 kg y) times the crane's (a drive's torque estimate resolves and
/// errs by a fraction of its rating, and the drive is sized with the moving mass); the other
/// channels are lengths, angles and times and stay. On the lab crane
/// it is sensor_preset(name) exactly (docs/sensing.md).
///
/// Parameters
/// ----------
/// name : str
///     'ideal', 'lab' or 'industrial'.
/// crane : CraneParams
///     The crane.
///
/// Returns
/// -------
/// SensorConfig
///
/// Raises
/// ------
/// ConfigError
///     An unknown preset name, or a crane outside its ranges.
ANTISWAY_API SensorConfig crane_sensor_preset(const std::string& name, const CraneParams& crane);

// One control sample of the sensors, as a controller's host receives it.
struct ANTISWAY_API SensorReading {
  Vec6 value = Vec6::Zero();  // held readings; NaN: dropped, not measured, or nothing yet
  std::uint8_t fresh = 0;     // bit i: channel i delivers a new sample at this control sample
  // The drives' report of the mean force applied over the last period [N]; NaN: not reported.
  Vec2 force = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  // The hoist encoder's rope length [m]; NaN: dropped, or no hoist.
  double rope_length = std::numeric_limits<double>::quiet_NaN();
};

// Control periods of a duration that must be whole ones (latency, sample period); -1 if it is not.
ANTISWAY_API int whole_periods(double duration, double T) noexcept;

class ANTISWAY_API SensorChain {
 public:
  // Throws ConfigError (config.check_period(T)); allocates the delay lines.
  SensorChain(const SensorConfig& config, double T);

  // Fills the delay lines with readings of the crane at rest at q0 before t = 0.
  void reset(const Vec6& q0) noexcept;
  // The reading at control sample k (called for k = 0, 1, 2, ... in order) of the true q.
  void sample(std::int64_t k, const Vec6& q_true, SensorReading& out) noexcept;
  // The drives' force report at sample k (after sample(k, ...)): `applied` is the true mean
  // force over [t_{k-1}, t_k]; out.force gets the report delayed by force_latency.
  void sample_force(std::int64_t k, const Vec2& applied, SensorReading& out) noexcept;
  int force_latency_samples(int axis) const noexcept { return force_latency_[axis]; }
  // The hoist encoder at sample k (called for k = 0, 1, 2, ... in order; reset_rope() first):
  // out.rope_length gets the reading of `rope_length` delayed by rope_latency.
  void reset_rope(double rope_length) noexcept;
  void sample_rope(std::int64_t k, double rope_length, SensorReading& out) noexcept;
  int rope_latency_samples() const noexcept { return rope_latency_; }
  std::int64_t rope_dropped() const noexcept { return rope_dropped_; }

  const SensorConfig& config() const noexcept { return config_; }
  int latency_samples(int channel) const noexcept { return latency_[channel]; }
  int period_samples(int channel) const noexcept { return period_[channel]; }
  // Sensor samples dropped since reset() (per channel).
  std::int64_t dropped(int channel) const noexcept { return dropped_[channel]; }
  // ... and on all channels together.
  std::int64_t dropped_total() const noexcept {
    std::int64_t n = 0;
    for (const std::int64_t d : dropped_) n += d;
    return n + rope_dropped_;
  }

 private:
  double read(int channel, std::int64_t sensor_sample, double q) noexcept;
  double read_force(int axis, std::int64_t k, double f) const noexcept;
  double read_rope(std::int64_t k, double l) noexcept;

  SensorConfig config_;
  int latency_[6] = {}, period_[6] = {};
  double burst_start_[6] = {};            // probability that a burst starts at a good sample
  std::vector<double> line_[6];           // held readings of the last latency + 1 control samples
  double held_[6] = {};
  int burst_left_[6] = {};
  std::int64_t dropped_[6] = {};
  int force_latency_[2] = {};
  std::vector<double> force_line_[2];     // force reports of the last force_latency + 1 samples
  int rope_latency_ = 0;
  double rope_burst_start_ = 0.0;
  int rope_burst_left_ = 0;
  std::int64_t rope_dropped_ = 0;
  std::vector<double> rope_line_;         // rope readings of the last rope_latency + 1 samples
};

}  // namespace antisway
