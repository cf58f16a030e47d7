#include "antisway/model/hoist_drive.hpp"

#include <algorithm>
#include <cmath>

#include "antisway/model/sensors.hpp"  // whole_periods

namespace antisway {

template <>
const FieldTable<HoistDriveConfig>& fields<HoistDriveConfig>() {
  using C = HoistDriveConfig;
  const Range time = Range::closed(0.0, 10.0);
  static const FieldTable<HoistDriveConfig> table{
      "HoistDriveConfig",
      "The hoist drive: dead time, force or speed command, force limit, lag, rate limit and the holding brake.",
      {
          choice_field<&C::mode>("mode", {"force", "speed"},
                                 "what the controller commands: a hoist force, or a rope speed for the drive's speed loop"),
          real_field<&C::max_force>("max_force", "N", Range::positive_or_inf(), "the motor's force limit"),
          real_field<&C::rate_limit>("rate_limit", "N/s", Range::positive_or_inf(), "largest rate of change of the force"),
          real_field<&C::lag>("lag", "s", Range::closed(0.0, 1.0), "time constant of the force response (0: none)"),
          real_field<&C::dead_time>("dead_time", "s", Range::closed(0.0, kMaxSensorDelay),
                                    "delay of the command, whole control periods"),
          real_field<&C::speed_gain>("speed_gain", "N s/m", Range::positive(), "speed mode: gain of the PI speed loop"),
          real_field<&C::speed_integral_time>("speed_integral_time", "s", Range::open_closed(0.0, 10.0),
                                              "speed mode: integral time of the speed loop"),
          real_field<&C::max_speed>("max_speed", "m/s", Range::positive_or_inf(), "speed mode: rope speed reference limit"),
          real_field<&C::brake_force>("brake_force", "N", Range::closed(0.0, 1e9), "holding force of the brake (0: no brake)"),
          real_field<&C::idle_speed>("idle_speed", "m/s", Range::open_closed(0.0, 1.0),
                                     "commanded and rope speed within which the hoist is idle"),
          real_field<&C::brake_delay>("brake_delay", "s", time, "idle time before the brake holds"),
          real_field<&C::release_time>("release_time", "s", time, "the motor takes the load over before the brake opens"),
          real_field<&C::brake_stiffness>("brake_stiffness", "N/m", Range::positive(),
                                          "stiffness of the closed brake, referred to the rope"),
          real_field<&C::brake_damping>("brake_damping", "N s/m", Range::non_negative(), "damping of the closed brake"),
      }};
  return table;
}

ConfigStatus HoistDriveConfig::validate() const { return check_fields(*this); }

ConfigStatus HoistDriveConfig::check_period(double T) const {
  if (auto c = validate(); !c.ok()) return c;
  if (whole_periods(dead_time, T) < 0)
    return ConfigStatus::violation("HoistDriveConfig", "dead_time", dead_time,
                                   "a whole number of control periods (T = " + format_value(T) + " s)");
  return {};
}

bool HoistDriveConfig::ideal() const noexcept {
  return mode == DriveMode::kForce && std::isinf(max_force) && std::isinf(rate_limit) && lag == 0.0 &&
         dead_time == 0.0 && brake_force == 0.0;
}

const std::vector<std::string>& hoist_drive_preset_names() {
  static const std::vector<std::string> names{"ideal", "industrial", "industrial_speed"};
  return names;
}

HoistDriveConfig crane_hoist_drive_preset(const std::string& name, const CraneParams& crane, const HoistParams& hoist) {
  throw_if(crane.validate());
  throw_if(hoist.validate());
  const double mass = crane.m1 + crane.m2 + hoist.drum_inertia, weight = (crane.m1 + crane.m2) * crane.g;
  HoistDriveConfig a;
  a.speed_gain = mass / 0.02;       // closes the speed loop at 20 ms
  a.brake_stiffness = mass * 4e3;   // the load on the closed brake swings at 10 Hz
  a.brake_damping = mass * 120.0;   // damping ratio 0.95
  if (name == "ideal") return a;
  if (name == "industrial" || name == "industrial_speed") {  // a hoist VFD with a 20 ms current loop
    a.lag = 0.02;
    a.rate_limit = mass * 80.0;     // the trolley drive's 2,000 N/s per 25 kg
    a.max_force = 2.0 * weight;     // the motor lifts twice the rated load
    a.brake_force = 1.6 * weight;   // a holding brake of 1.6 times the rated load
    if (name == "industrial_speed") a.mode = DriveMode::kSpeed;
    return a;
  }
  std::string all;
  for (const auto& n : hoist_drive_preset_names()) all += (all.empty() ? "'" : ", '") + n + "'";
  throw ConfigError(ConfigStatus::sentence("HoistDriveConfig", "preset", "must be one of " + all + " (got '" + name + "')"));
}

HoistDriveConfig hoist_drive_preset(const std::string& name) {
  return crane_hoist_drive_preset(name, CraneParams{}, HoistParams{});
}

const char* to_string(BrakeState s) noexcept {
  switch (s) {
    case BrakeState::kOpen: return "open";
    case BrakeState::kHolding: return "holding";
    case BrakeState::kReleasing: return "releasing";
  }
  return "unknown";
}

HoistDrive::HoistDrive(const HoistDriveConfig& config, double T, int substeps) : config_(config) {
  throw_if(config_.check_period(T));
  if (substeps < 1) throw_if(ConfigStatus::violation("HoistDrive", "substeps", substeps, ">= 1"));
  h_ = T / substeps;
  alpha_ = config_.lag > 0.0 ? -std::expm1(-h_ / config_.lag) : 1.0;
  line_.assign(static_cast<std::size_t>(whole_periods(config_.dead_time, T)) + 1, Command{0.0, 0.0});
  reset();
}

void HoistDrive::reset(double rope_length, bool hold) noexcept {
  std::fill(line_.begin(), line_.end(), Command{0.0, 0.0});
  count_ = 0;
  target_ = Command{0.0, 0.0};
  motor_ = brake_ = integral_ = 0.0;
  state_ = hold && config_.brake_force > 0.0 ? BrakeState::kHolding : BrakeState::kOpen;
  timer_ = 0.0;
  anchor_ = rope_length;
  limited_ = slipped_ = 0;
}

void HoistDrive::command(double force, double speed) noexcept {
  const std::int64_t n = static_cast<std::int64_t>(line_.size());
  // Slot (count + delay) gets this command; slot count is the one due now.
  line_[static_cast<std::size_t>((count_ + n - 1) % n)] = Command{force, speed};
  target_ = line_[static_cast<std::size_t>(count_ % n)];
  ++count_;
}

// The brake's state machine (see the header), advanced by one RK4 step.
void HoistDrive::update_brake(double rope_length, double rope_speed) noexcept {
  if (!(config_.brake_force > 0.0)) return;
  const bool asked_to_move = std::abs(target_.speed) > config_.idle_speed;
  switch (state_) {
    case BrakeState::kOpen:
      timer_ = !asked_to_move && std::abs(rope_speed) <= config_.idle_speed ? timer_ + h_ : 0.0;
      if (timer_ >= config_.brake_delay) {
        state_ = BrakeState::kHolding;
        anchor_ = rope_length;
        timer_ = 0.0;
      }
      break;
    case BrakeState::kHolding:
      if (asked_to_move) {
        state_ = BrakeState::kReleasing;
        timer_ = 0.0;
      }
      break;
    case BrakeState::kReleasing:
      timer_ += h_;
      if (!asked_to_move) {
        state_ = BrakeState::kHolding;
      } else if (timer_ >= config_.release_time) {
        state_ = BrakeState::kOpen;
        integral_ = motor_ + brake_;  // the speed loop starts from the load the brake carried
        brake_ = 0.0;
        timer_ = 0.0;
      }
      break;
  }
}

// The force the motor is driven towards in this step, before the lag and rate limit.
double HoistDrive::motor_goal(double rope_speed, bool& limited) noexcept {
  if (state_ == BrakeState::kHolding) return 0.0;
  const bool speed_mode = config_.mode == DriveMode::kSpeed;
  if (state_ == BrakeState::kReleasing) return speed_mode ? motor_ + brake_ : target_.force;
  if (!speed_mode) return target_.force;
  const double v_ref = std::clamp(target_.speed, -config_.max_speed, config_.max_speed);
  limited |= v_ref != target_.speed;
  const double error = v_ref - rope_speed;
  const double goal = config_.speed_gain * error + integral_;
  // Anti-windup: no integration while the force limit holds the output and the error drives it further.
  const bool saturated = std::abs(goal) > config_.max_force && (goal > 0.0) == (error > 0.0);
  if (!saturated) integral_ += config_.speed_gain * error * h_ / config_.speed_integral_time;
  return goal;
}

double HoistDrive::step(double rope_length, double rope_speed) noexcept {
  update_brake(rope_length, rope_speed);
  bool limited = false;
  const double goal = motor_goal(rope_speed, limited);
  const double wanted = std::clamp(goal, -config_.max_force, config_.max_force);
  limited |= wanted != goal;
  const double change = alpha_ * (wanted - motor_), max_step = config_.rate_limit * h_;
  const double applied = std::clamp(change, -max_step, max_step);
  limited |= applied != change;
  motor_ += applied;
  if (limited) ++limited_;
  if (state_ == BrakeState::kOpen) {
    brake_ = 0.0;
    return motor_;
  }
  // The closed brake: a spring-damper to the anchor, at most brake_force; beyond, it slips and
  // the anchor moves so that the spring carries exactly brake_force.
  const double hold = -config_.brake_stiffness * (rope_length - anchor_) - config_.brake_damping * rope_speed;
  brake_ = std::clamp(hold, -config_.brake_force, config_.brake_force);
  if (brake_ != hold) {
    ++slipped_;
    anchor_ = rope_length + (brake_ + config_.brake_damping * rope_speed) / config_.brake_stiffness;
  }
  return motor_ + brake_;
}

}  // namespace antisway
