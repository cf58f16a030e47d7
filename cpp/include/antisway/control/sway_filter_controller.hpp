// The sway filter as a controller ("sway_filter"): the speed-reference path of an industrial
// anti-sway product, run by the simulator and the RT host like every other law.
//
//   speed in  = ReferenceSample::operator_speed per axis (manual mode), or the reference's
//               velocity where that is NaN (automatic mode: the planned move's speed)
//   speed out = SwayFilter(speed in, measured rope length, measured angles)  -> ControlOutput::speed
//   force out = m_a (v_out - v) / speed_loop_time + nominal friction at v_out  -> ControlOutput::force
//
// On a speed-commanded drive (ActuatorConfig::mode speed) the drive closes the speed loop on
// ControlOutput::speed; on a force drive the controller closes it itself, as a VFD's speed loop
// would (a proportional loop of time constant speed_loop_time on the moving mass m_a, plus the
// nominal friction of eq. 1 so that a constant speed needs no error). The filter runs closed loop
// when SwayFilterConfig::mode says so and the measured angles are finite, open loop otherwise.
//
// Inside an envelope (guard_with), the filter's output is guarded as the envelope planner guards
// its own reference: every period the span a stop of the output would sweep from the measured
// trolley position (SwayFilter::stop_span), with this period's speed and zero after, must be
// allowed by the planner (EnvelopePlanner::allows); if it is not, the filter is given zero speed
// this period, the stop that was found allowed a period ago. So a jog or a move toward a limit
// or a zone stops short of it, and a speed away from it is taken at once.
//
// The real-time contract of Controller: update() is noexcept, allocates nothing and applies the
// fault policy and the actuator limit through a SampleGuard; a rejected sample holds the last
// speed reference (the filter is not advanced), a latched fault commands zero speed.
#pragma once

#include "antisway/export.h"

#include <cstdint>
#include <tuple>

#include "antisway/control/controller.hpp"
#include "antisway/control/sample_guard.hpp"
#include "antisway/control/sway_filter.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/model/params.hpp"

namespace antisway {

class EnvelopePlanner;

/// The filter's period is the controller's; its rope range must hold the nominal crane's l1.
struct ANTISWAY_API SwayFilterControllerConfig {
  // The filter; its period is the controller's.
  SwayFilterConfig filter;
  // Time constant of the speed loop closed on a force drive [s]: 20 ms, the speed loop of the
  // industrial speed drive (crane_actuator_preset("industrial_speed", crane)).
  double speed_loop_time = 0.02;
  ActuatorLimit limit;
  FaultPolicy faults;
  CraneParams nominal;  // the swing modes (m1, m2, l2, g, d_1 .. d_4; l1 when none is measured) and m_a, friction

  ConfigStatus validate() const;
  void throw_if_invalid() const;
};
// speed_loop_time; filter, limit, faults and nominal have tables of their own.
template <>
ANTISWAY_API const FieldTable<SwayFilterControllerConfig>& fields<SwayFilterControllerConfig>();

template <>
struct Children<SwayFilterControllerConfig> {
  static auto list() {
    using C = SwayFilterControllerConfig;
    return std::make_tuple(
        Child<C, SwayFilterConfig>{"filter", "the sway filter: its period, mode, shaper, rope range and speed limits",
                                   &C::filter},
        Child<C, ActuatorLimit>{"limit", "actuator limit per axis", &C::limit},
        Child<C, FaultPolicy>{"faults", "plausibility bounds and the hold-then-latch policy", &C::faults},
        Child<C, CraneParams>{"nominal",
                              "the filter's crane: m1, m2, l2, g, d_1 .. d_4 set the swing modes, the masses and "
                              "friction the force-drive speed loop",
                              &C::nominal});
  }
};

/// The sway filter as a controller ("sway_filter"): a speed reference for the drives.
///
/// Each update() filters the reference's operator_speed per axis (manual mode), or its velocity
/// where that is NaN (automatic mode), with the measured rope length and, closed loop, the measured
/// angles; ControlOutput.speed is the filter's output. On a force drive the controller closes the
/// speed loop itself: force = m_a (speed - xd) / speed_loop_time plus the nominal friction at that
/// speed. A rejected sample holds the last speed, a latched fault commands zero speed.
///
/// Parameters
/// ----------
/// config : SwayFilterControllerConfig, optional
///     The sway filter as a controller: operator speed (or the reference's velocity) in, speed
///     reference out. Default: SwayFilterControllerConfig().
///
/// Raises
/// ------
/// ValueError
///     If config is not a SwayFilterControllerConfig.
/// ConfigError
///     If the configuration is invalid or the filter's rope range does not hold the crane's l1.
class ANTISWAY_API SwayFilterController final : public Controller {
 public:
  // Validates the configuration and builds the filter (throws ConfigError).
  explicit SwayFilterController(const SwayFilterControllerConfig& config = SwayFilterControllerConfig{});

  ControlStatus update(const Measurement& m, const ReferenceSample& reference, double time,
                       ControlOutput& out) noexcept override;
  void reset() noexcept override;
  double period() const noexcept override { return config_.filter.period; }
  const char* name() const noexcept override { return "sway_filter"; }
  bool commands_speed() const noexcept override { return true; }

  const SwayFilterControllerConfig& config() const noexcept { return config_; }
  const SwayFilter& filter() const noexcept { return filter_; }
  // The filter's output of the last accepted sample (its status says whether it ran closed loop).
  const SwayFilterOutput& filter_output() const noexcept { return filtered_; }
  // No sample seen since construction or reset().
  bool pristine() const noexcept { return guard_.untouched(); }
  // Guards the output with the planner's envelope from the next update() on (nullptr: unguarded).
  // The planner must outlive the binding; reset() keeps it.
  void guard_with(const EnvelopePlanner* planner) noexcept { envelope_ = planner; }
  // How often the envelope turned a speed into a stop (counted when a guarded period follows an
  // unguarded one), since construction (a reset() re-arming the controller keeps the count).
  std::int64_t guard_stops() const noexcept { return guard_stops_; }

 private:
  SwayFilterInput filter_input(const Measurement& m, const ReferenceSample& reference) const noexcept;
  Vec2 speed_loop_force(const Measurement& m, const Vec2& speed) const noexcept;
  void keep_in_envelope(const Measurement& m, double time, SwayFilterInput& in) noexcept;

  SwayFilterControllerConfig config_;
  SwayFilter filter_;
  SampleGuard guard_;
  SwayFilterOutput filtered_;
  Vec2 held_speed_ = Vec2::Zero();
  bool started_ = false;
  const EnvelopePlanner* envelope_ = nullptr;
  bool stopping_ = false;  // the envelope gave zero speed last period
  std::int64_t guard_stops_ = 0;
};

}  // namespace antisway
