// SimulationConfig: its field tables, its validation and the checks a run makes before it starts.
#include "antisway/sim/simulation.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "antisway/sim/closed_loop.hpp"

namespace antisway {

template <>
const FieldTable<SimulationConfig>& fields<SimulationConfig>() {
  using C = SimulationConfig;
  static const FieldTable<SimulationConfig> table{
      "SimulationConfig",
      "The closed-loop run: duration, plant integration and when a run counts as diverged.",
      {
          real_field<&C::duration>("duration", "s", Range::positive(), "simulated time"),
          integer_field<&C::substeps>("substeps", "", Range::closed(1.0, 10000.0),
                                      "RK4 steps per control period (plant step = T / substeps)"),
          real_field<&C::divergence_angle>("divergence_angle", "rad", Range::open_closed(0.0, 1.5707963267948966),
                                           "a swing angle beyond this stops the run as diverged"),
      }};
  return table;
}

template <>
const FieldTable<Move>& fields<Move>() {
  static const FieldTable<Move> table{
      "Move",
      "A new goal for the reference generator, given at the first control sample t_k >= at.",
      {
          real_field<&Move::at>("at", "s", Range::non_negative(), "time the goal is given"),
          real_field<&Move::goal>("goal", "m", Range::closed(-kMaxAbsPosition, kMaxAbsPosition), "goal position [x, y]"),
          real_field<&Move::duration>("duration", "s", Range::positive_or_nan(),
                                      "duration of the move per axis; NaN derives the shortest one within "
                                      "SimulationConfig.reference.limits"),
          real_field<&Move::rope_length>("rope_length", "m", Range::positive_or_nan(),
                                         "hook rope length at the end of the hoist's move; NaN: no hoist goal"),
      }};
  return table;
}

template <>
const FieldTable<ReferenceConfig>& fields<ReferenceConfig>() {
  static const FieldTable<ReferenceConfig> table{
      "ReferenceConfig",
      "What the reference generator is given: its start, the moves and the limits of derived durations.",
      {
          real_field<&ReferenceConfig::start>("start", "m", Range::closed(-kMaxAbsPosition, kMaxAbsPosition),
                                              "the reference holds here until the first move"),
      }};
  return table;
}

template <>
const FieldTable<SimulationHoist>& fields<SimulationHoist>() {
  static const FieldTable<SimulationHoist> table{
      "SimulationHoist",
      "The hoist of a run: used when enabled or when a move carries a rope_length (the 7-DOF plant).",
      {
          flag_field<&SimulationHoist::enabled>("enabled", "simulate the hoist even without a move's rope_length"),
      }};
  return table;
}

ConfigStatus SimulationHoist::validate() const {
  if (auto c = check_fields(*this); !c.ok()) return c;
  for (auto c : {params.validate(), drive.validate(), loop.validate()})
    if (!c.ok()) return c;
  return {};
}

bool SimulationConfig::hoists() const noexcept {
  if (hoist.enabled) return true;
  for (const Move& mv : reference.moves)
    if (!std::isnan(mv.rope_length)) return true;
  return operator_hoists(operator_input);
}

namespace {

// A hoisting run's own checks: the rope's start (plant.l1) and every goal in the hoist's range,
// and the limits a derived hoist move needs.
ConfigStatus check_hoisting(const SimulationConfig& c) {
  if (auto st = c.hoist.validate(); !st.ok()) return st;
  const HoistParams& h = c.hoist.params;
  const std::string range = "within the hoist's rope range [" + format_value(h.min_rope_length) + ", " +
                            format_value(h.max_rope_length) + "] m (hoist.params)";
  if (!(c.plant.l1 >= h.min_rope_length && c.plant.l1 <= h.max_rope_length))
    return ConfigStatus::violation("SimulationConfig", "plant.l1", c.plant.l1, range + ": the rope's initial length");
  for (std::size_t k = 0; k < c.reference.moves.size(); ++k) {
    const double l = c.reference.moves[k].rope_length;
    if (std::isnan(l)) continue;
    const std::string at = "reference.moves[" + std::to_string(k) + "].rope_length";
    if (!(l >= h.min_rope_length && l <= h.max_rope_length)) return ConfigStatus::violation("SimulationConfig", at, l, range);
    if (std::isinf(c.reference.limits.max_hoist_velocity) && std::isinf(c.reference.limits.max_hoist_acceleration))
      return ConfigStatus::sentence("SimulationConfig", at,
                                    "is given, so reference.limits.max_hoist_velocity or max_hoist_acceleration must "
                                    "be finite to derive the hoist's move");
  }
  return {};
}

}  // namespace

ConfigStatus SimulationConfig::validate() const {
  if (auto c = check_fields(*this); !c.ok()) return c;
  if (auto c = plant.validate(); !c.ok()) return c;
  const char* names[6] = {"x", "y", "th1", "th2", "th3", "th4"};
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(initial.q[i]))
      return ConfigStatus::violation("SimulationConfig", std::string("initial.q[") + names[i] + "]", initial.q[i], "finite");
    if (!std::isfinite(initial.qd[i]))
      return ConfigStatus::violation("SimulationConfig", std::string("initial.qd[") + names[i] + "]", initial.qd[i], "finite");
    if (i < kTh1 && !(std::abs(initial.q[i]) <= kMaxAbsPosition))
      return ConfigStatus::violation("SimulationConfig", std::string("initial.q[") + names[i] + "]", initial.q[i],
                                     Range::closed(-kMaxAbsPosition, kMaxAbsPosition).describe());
    if (!(std::abs(initial.qd[i]) <= kMaxAbsInitialRate))
      return ConfigStatus::violation("SimulationConfig", std::string("initial.qd[") + names[i] + "]", initial.qd[i],
                                     Range::closed(-kMaxAbsInitialRate, kMaxAbsInitialRate).describe());
    if (i >= kTh1 && std::abs(initial.q[i]) >= divergence_angle)
      return ConfigStatus::violation("SimulationConfig", std::string("initial.q[") + names[i] + "]", initial.q[i],
                                     "below divergence_angle (" + format_value(divergence_angle) + ") in magnitude");
  }
  if (auto c = disturbance.validate(); !c.ok()) return c;
  if (ConfigStatus c = check_fields(reference); !c.ok())  // the ReferenceConfig table, as the tree names it
    return ConfigStatus::violation("SimulationConfig", "reference." + c.field, c.value, c.rule);
  if (auto c = reference.limits.validate(); !c.ok()) return c;
  if (hoists())
    if (auto c = check_hoisting(*this); !c.ok()) return c;
  if (auto c = envelope.validate(); !c.ok()) return c;
  for (auto c : {sensors.validate(), estimator.validate(), actuator.validate()})
    if (!c.ok()) return c;
  if (!estimated() && !sensors.ideal())
    return ConfigStatus::sentence("EstimatorConfig", "kind",
                                  "is 'truth' (the controller is given the exact state), which ignores the sensors: "
                                  "with sensors that are not ideal choose 'difference' or 'kalman'");
  if (actuator.mode == DriveMode::kSpeed && estimated() && estimator.kind == EstimatorKind::kKalman &&
      estimator.input == EstimatorInput::kForce && !(sensors.force_measured.array() == 1.0).all())
    return ConfigStatus::sentence("EstimatorConfig", "input",
                                  "must be 'none' with a speed-commanded drive (ActuatorConfig.mode 'speed') whose "
                                  "applied force is not reported (SensorConfig.force_measured 0): the "
                                  "controller's force is not what the drive applies");
  if (reference.moves.size() > static_cast<std::size_t>(kMaxMoves))
    return ConfigStatus::violation("SimulationConfig", "reference.moves", static_cast<double>(reference.moves.size()),
                                   "at most " + std::to_string(kMaxMoves) + " moves");
  for (std::size_t k = 0; k < reference.moves.size(); ++k) {
    const Move& mv = reference.moves[k];
    const std::string at = "reference.moves[" + std::to_string(k) + "]";
    if (ConfigStatus c = check_fields(mv); !c.ok())  // the Move table, reported as this move's field
      return ConfigStatus::violation("SimulationConfig", at + "." + c.field, c.value, c.rule);
    if (k > 0 && mv.at < reference.moves[k - 1].at)
      return ConfigStatus::violation("SimulationConfig", at + ".at", mv.at,
                                     ">= reference.moves[" + std::to_string(k - 1) + "].at (moves in order of time)");
    for (int i = 0; i < 2; ++i)
      if (std::isnan(mv.duration[i]) && std::isinf(reference.limits.max_velocity[i]) &&
          std::isinf(reference.limits.max_acceleration[i]))
        return ConfigStatus::sentence("SimulationConfig", at + ".duration[" + std::to_string(i) + "]",
                                      "is not given, so reference.limits.max_velocity or max_acceleration must be "
                                      "finite to derive it");
  }
  return check_operator(*this);
}

std::int64_t SimulationConfig::num_samples(double T) const noexcept {
  return static_cast<std::int64_t>(std::llround(duration / T)) + 1;
}

ConfigStatus check_sensing(const SimulationConfig& config, double T, bool build_estimator) {
  if (auto c = config.sensors.check_period(T); !c.ok()) return c;
  if (auto c = config.actuator.check_period(T); !c.ok()) return c;
  if (config.hoists())
    if (auto c = config.hoist.drive.check_period(T); !c.ok()) return c;
  if (config.estimated() && build_estimator) {
    try {  // the estimator's own checks (channels per axis, its Riccati iteration)
      const StateEstimator probe(config.estimator, config.sensors, T);
    } catch (const ConfigError& e) {
      return e.status();
    }
  }
  return {};
}

// T > 0, duration >= T and the sample cap.
static ConfigStatus check_periods(const SimulationConfig& config, double T) {
  if (!Range::positive().contains(T)) return ConfigStatus::violation("SimulationConfig", "T", T, Range::positive().describe());
  if (!(config.duration >= T))
    return ConfigStatus::violation("SimulationConfig", "duration", config.duration,
                                   ">= the control period T = " + format_value(T) + " s");
  if (config.duration / T > static_cast<double>(kMaxSamples - 1))
    return ConfigStatus::violation("SimulationConfig", "duration", config.duration,
                                   "<= " + std::to_string(kMaxSamples - 1) + " control periods of " + format_value(T) +
                                       " s (" + format_value(static_cast<double>(kMaxSamples - 1) * T) + " s)");
  return {};
}

ConfigStatus check_timing(const SimulationConfig& config, double T, bool build_estimator) {
  if (auto c = check_periods(config, T); !c.ok()) return c;
  if (auto c = check_envelope_run(config, T); !c.ok()) return c;
  return check_sensing(config, T, build_estimator);
}

// What one run into one log needs beyond check_timing(): the RK4 budget, the plant step and the
// log's memory budget.
static ConfigStatus check_run_budget(const SimulationConfig& config, double T) {
  const std::int64_t n = config.num_samples(T);
  if (const double steps = static_cast<double>(n - 1) * config.substeps; steps > kMaxPlantSteps)
    return ConfigStatus::violation("SimulationConfig", "duration", config.duration,
                                   "at most " + format_value(kMaxPlantSteps) + " RK4 steps in total (duration / T x "
                                   "substeps; this run needs " + format_value(steps) + ")");
  if (const double h = T / config.substeps; h > kMaxPlantStep)
    return ConfigStatus::violation("SimulationConfig", "substeps", config.substeps,
                                   "large enough for a plant step T / substeps <= " + format_value(kMaxPlantStep) +
                                       " s (here " + format_value(h) + " s)");
  // No log is exactly the budget (neither row size divides it), so `>` and `>=` refuse the same
  // runs.
  static_assert(kMaxLogBytes % kLogBytesPerSample != 0 &&
                kMaxLogBytes % (kLogBytesPerSample + kSensingLogBytesPerSample) != 0);
  const std::int64_t per_sample = kLogBytesPerSample +
                                  (config.estimated() || !config.actuator.ideal() ? kSensingLogBytesPerSample : 0) +
                                  (config.hoists() ? kHoistLogBytesPerSample : 0);
  if (const double bytes = static_cast<double>(n) * static_cast<double>(per_sample); bytes > static_cast<double>(kMaxLogBytes))
    return ConfigStatus::violation("SimulationConfig", "duration", config.duration,
                                   "short enough for the log's memory budget of " +
                                       format_value(static_cast<double>(kMaxLogBytes) / (1 << 20)) + " MiB (" +
                                       std::to_string(per_sample) + " bytes per sample; this run needs " +
                                       format_value(std::round(bytes / (1 << 20))) + " MiB)");
  return {};
}

ConfigStatus check_simulation(const SimulationConfig& config, const Controller& controller, const LogView& log,
                              bool build_estimator) {
  if (auto c = config.validate(); !c.ok()) return c;
  const double T = controller.period();
  if (!Range::positive().contains(T))
    return ConfigStatus::violation(controller.name(), "period()", T, Range::positive().describe());
  if (auto c = check_periods(config, T); !c.ok()) return c;
  if (auto c = check_run_budget(config, T); !c.ok()) return c;
  if (auto c = check_sensing(config, T, build_estimator); !c.ok()) return c;
  if (auto c = check_envelope_run(config, T); !c.ok()) return c;
  if (config.actuator.mode == DriveMode::kSpeed && !controller.commands_speed())
    return ConfigStatus::sentence("ActuatorConfig", "mode",
                                  std::string("is 'speed', but ") + controller.name() +
                                      " commands a force only (a speed-commanded drive needs a controller that "
                                      "commands speed, e.g. tde_lqr)");
  if (log.capacity < config.num_samples(T))
    return ConfigStatus::violation("LogView", "capacity", static_cast<double>(log.capacity),
                                   ">= the " + std::to_string(config.num_samples(T)) + " samples of the run");
  return {};
}

}  // namespace antisway
