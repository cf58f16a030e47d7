#include "antisway/model/actuator.hpp"

#include <algorithm>
#include <cmath>

#include "antisway/model/sensors.hpp"  // whole_periods

namespace antisway {

template <>
const FieldTable<ActuatorConfig>& fields<ActuatorConfig>() {
  using C = ActuatorConfig;
  static const FieldTable<ActuatorConfig> table{
      "ActuatorConfig",
      "The drives per axis [x, y]: dead time, force or speed command, force limit, lag and rate limit.",
      {
          choice_field<&C::mode>("mode", {"force", "speed"},
                                 "what the controller commands: a force, or a trolley speed for the drive's speed loop"),
          real_field<&C::max_force>("max_force", "N", Range::positive_or_inf(), "the drive's force limit"),
          real_field<&C::rate_limit>("rate_limit", "N/s", Range::positive_or_inf(), "largest rate of change of the force"),
          real_field<&C::lag>("lag", "s", Range::closed(0.0, 1.0), "time constant of the force response (0: none)"),
          real_field<&C::dead_time>("dead_time", "s", Range::closed(0.0, kMaxSensorDelay),
                                    "delay of the command, whole control periods"),
          real_field<&C::speed_gain>("speed_gain", "N s/m", Range::positive(),
                                     "speed mode: gain of the drive's proportional speed loop"),
          real_field<&C::max_speed>("max_speed", "m/s", Range::positive_or_inf(), "speed mode: speed reference limit"),
      }};
  return table;
}

ConfigStatus ActuatorConfig::validate() const { return check_fields(*this); }

ConfigStatus ActuatorConfig::check_period(double T) const {
  if (auto c = validate(); !c.ok()) return c;
  if (whole_periods(dead_time, T) < 0)
    return ConfigStatus::violation("ActuatorConfig", "dead_time", dead_time,
                                   "a whole number of control periods (T = " + format_value(T) + " s)");
  return {};
}

bool ActuatorConfig::ideal() const noexcept {
  return mode == DriveMode::kForce && max_force.array().isInf().all() && rate_limit.array().isInf().all() &&
         (lag.array() == 0.0).all() && dead_time == 0.0;
}

const std::vector<std::string>& actuator_preset_names() {
  static const std::vector<std::string> names{"ideal", "industrial", "industrial_speed"};
  return names;
}

ActuatorConfig actuator_preset(const std::string& name) {
  ActuatorConfig a;
  if (name == "ideal") return a;
  if (name == "industrial" || name == "industrial_speed") {  // a VFD with a 20 ms current loop
    a.lag = Vec2::Constant(0.02);
    a.rate_limit = Vec2::Constant(2000.0);
    if (name == "industrial_speed") a.mode = DriveMode::kSpeed;
    return a;
  }
  std::string all;
  for (const auto& n : actuator_preset_names()) all += (all.empty() ? "'" : ", '") + n + "'";
  throw ConfigError(ConfigStatus::sentence("ActuatorConfig", "preset", "must be one of " + all + " (got '" + name + "')"));
}

ActuatorConfig crane_actuator_preset(const std::string& name, const CraneParams& crane) {
  throw_if(crane.validate());
  ActuatorConfig a = actuator_preset(name);
  const CraneParams lab;
  const double mass[2] = {crane.M1 + crane.m1 + crane.m2, crane.M2 + crane.m1 + crane.m2};
  const double lab_mass[2] = {lab.M1 + lab.m1 + lab.m2, lab.M2 + lab.m1 + lab.m2};
  for (int i = 0; i < 2; ++i) {
    if (std::isfinite(a.rate_limit[i])) a.rate_limit[i] *= mass[i] / lab_mass[i];
    a.speed_gain[i] *= mass[i] / lab_mass[i];  // moving mass / 20 ms on every crane
  }
  return a;
}

Actuator::Actuator(const ActuatorConfig& config, double T, int substeps) : config_(config) {
  throw_if(config_.check_period(T));
  if (substeps < 1) throw_if(ConfigStatus::violation("Actuator", "substeps", substeps, ">= 1"));
  h_ = T / substeps;
  for (int i = 0; i < 2; ++i) alpha_[i] = config_.lag[i] > 0.0 ? -std::expm1(-h_ / config_.lag[i]) : 1.0;
  line_.assign(static_cast<std::size_t>(whole_periods(config_.dead_time, T)) + 1, Vec2::Zero());
  reset();
}

void Actuator::reset(const Vec2& speed) noexcept {
  const Vec2 idle = config_.mode == DriveMode::kSpeed ? speed : Vec2::Zero();
  std::fill(line_.begin(), line_.end(), idle);
  count_ = 0;
  target_ = idle;
  force_.setZero();
  first_.setZero();
  deviation_.setZero();
  steps_ = 0;
  limited_ = 0;
}

Vec2 Actuator::mean_force() const noexcept { return steps_ > 0 ? Vec2(first_ + deviation_ / steps_) : Vec2::Zero(); }

void Actuator::command(const Vec2& force, const Vec2& speed) noexcept {
  const std::size_t n = line_.size();
  const Vec2& c = config_.mode == DriveMode::kSpeed ? speed : force;
  // Slot (count + delay) gets this command; slot count is the one due now.
  line_[static_cast<std::size_t>((count_ + static_cast<std::int64_t>(n) - 1) % static_cast<std::int64_t>(n))] = c;
  target_ = line_[static_cast<std::size_t>(count_ % static_cast<std::int64_t>(n))];
  ++count_;
  steps_ = 0;
  deviation_.setZero();
}

Vec2 Actuator::step(const Vec2& trolley_speed) noexcept {
  bool limited = false;
  for (int i = 0; i < 2; ++i) {
    double goal = target_[i];
    if (config_.mode == DriveMode::kSpeed) {
      const double v_ref = std::clamp(goal, -config_.max_speed[i], config_.max_speed[i]);
      limited |= v_ref != goal;
      goal = config_.speed_gain[i] * (v_ref - trolley_speed[i]);
    }
    const double wanted = std::clamp(goal, -config_.max_force[i], config_.max_force[i]);
    limited |= wanted != goal;
    const double change = alpha_[i] * (wanted - force_[i]), step = config_.rate_limit[i] * h_;
    const double applied = std::clamp(change, -step, step);
    limited |= applied != change;
    force_[i] += applied;
  }
  if (limited) ++limited_;
  if (steps_ == 0) first_ = force_;
  else deviation_ += force_ - first_;
  ++steps_;
  return force_;
}

}  // namespace antisway
