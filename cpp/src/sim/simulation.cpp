#include "antisway/sim/simulation.hpp"

#include <type_traits>

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "antisway/core/fp_mode.hpp"
#include "antisway/sim/closed_loop.hpp"
#include "antisway/model/integrator.hpp"

namespace antisway {
namespace {

// Row `row` of a log signal of width N; a null pointer skips the signal.
template <int N, class T>
void put(T* dst, std::int64_t row, T v) noexcept {
  static_assert(N == 1, "a scalar value fills a signal of width 1");
  if (dst) dst[row] = v;
}

template <int N, class T>
void put(double* dst, std::int64_t row, const Eigen::Matrix<double, N, 1>& v) noexcept {
  static_assert(std::is_same_v<T, double>, "a vector value fills a signal of doubles");
  if (!dst) return;
  for (int i = 0; i < N; ++i) dst[row * N + i] = v[i];
}

// D at the RK4 stage times of period k. D is a function of time, and the end of one RK4 step is
// usually the start of the next (and t_k itself the first stage), so each distinct stage time is
// evaluated once (the same call on the same double, hence bit-identical values). Two slots:
// rk4_step keeps a reference to the midpoint value while it asks for the end value.
class StageDisturbance {
 public:
  StageDisturbance(DisturbanceEvaluator& d, std::int64_t k, double t, const Vec6& d_now, bool held) noexcept
      : d_(d), k_(k), held_(held), d_now_(d_now), tau_{t, std::numeric_limits<double>::quiet_NaN()},
        value_{d_now, d_now} {}

  const Vec6& operator()(double tau) noexcept {
    if (held_) return d_now_;
    for (int i = 0; i < 2; ++i)
      if (tau_[i] == tau) return value_[i];
    slot_ ^= 1;
    tau_[slot_] = tau;
    value_[slot_] = d_.at(tau, k_);
    return value_[slot_];
  }

 private:
  DisturbanceEvaluator& d_;
  std::int64_t k_;
  bool held_;
  const Vec6& d_now_;
  double tau_[2];
  Vec6 value_[2];
  int slot_ = 0;
};

// The summary's controller-status counters for one logged row at time t.
void count_control_status(SimulationSummary& s, ControlStatus status, double t) noexcept {
  if (status == ControlStatus::kSaturated) ++s.saturated_samples;
  if (status == ControlStatus::kOk || status == ControlStatus::kSaturated) return;
  ++s.faulty_samples;
  if (status == ControlStatus::kHoldingForce) ++s.holding_samples;
  if (status != ControlStatus::kFault) return;
  if (s.fault_latched_samples++ == 0) s.fault_latched_at = t;
}

// A run that simulated its whole duration is kFaulted when the controller's fault latched and
// kCompletedWithFaults when some samples held the last valid force; a run that stopped early
// keeps the status that stopped it.
void classify_faults(SimulationSummary& s) noexcept {
  if (s.status != SimulationStatus::kCompleted) return;
  const long long faulty = s.faulty_samples, rows = s.samples;
  if (s.fault_latched_samples > 0) {
    s.status = SimulationStatus::kFaulted;
    std::snprintf(s.reason, sizeof s.reason, "controller fault latched at t = %.6f s; %lld of %lld samples faulty",
                  s.fault_latched_at, faulty, rows);
  } else if (s.holding_samples > 0) {
    s.status = SimulationStatus::kCompletedWithFaults;
    std::snprintf(s.reason, sizeof s.reason, "completed with %lld of %lld samples holding the last valid force",
                  faulty, rows);
  }
}

// A run that simulated its whole duration and ends with the trolley farther from the
// reference's final position than the pendulum's length `reach` (l1 + l2) did not arrive: the
// payload swings within that distance of the trolley, so no swing explains the gap; the run
// ran away (kDiverged, docs/controllers.md, "The closed-loop simulator").
void classify_arrival(SimulationSummary& s, const State& end, const Vec2& goal, double reach) noexcept {
  if (s.status != SimulationStatus::kCompleted || !goal.allFinite()) return;
  const Vec2 gap = end.q.head<2>() - goal;
  if (!(gap.norm() > reach)) return;
  s.status = SimulationStatus::kDiverged;
  std::snprintf(s.reason, sizeof s.reason,
                "did not arrive: the trolley ended %.3f m from the reference's position, beyond the pendulum's %.3f m",
                gap.norm(), reach);
}

}  // namespace

bool diverged(const State& s, double divergence_angle) noexcept {
  if (!s.q.allFinite() || !s.qd.allFinite()) return true;
  for (int i = kTh1; i <= kTh4; ++i)
    if (std::abs(s.q[i]) > divergence_angle) return true;
  return false;
}

const char* to_string(SimulationStatus s) noexcept {
  switch (s) {
    case SimulationStatus::kCompleted: return "completed";
    case SimulationStatus::kDiverged: return "diverged";
    case SimulationStatus::kPlantFailure: return "plant failure";
    case SimulationStatus::kInterrupted: return "interrupted";
    case SimulationStatus::kFaulted: return "faulted";
    case SimulationStatus::kCompletedWithFaults: return "completed with faults";
  }
  return "unknown";
}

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

SimulationLog::SimulationLog(std::int64_t rows) : rows_(rows) {
  const auto n = static_cast<std::size_t>(rows);
#define ANTISWAY_LOG_RESIZE(name, type, width, ...) name.resize(width * n);
  ANTISWAY_LOG_SIGNALS(ANTISWAY_LOG_RESIZE)
#undef ANTISWAY_LOG_RESIZE
}

LogView SimulationLog::view() noexcept {
  LogView v;
  v.capacity = rows_;
#define ANTISWAY_LOG_WIRE(name, ...) v.name = name.data();
  ANTISWAY_LOG_SIGNALS(ANTISWAY_LOG_WIRE)
#undef ANTISWAY_LOG_WIRE
  return v;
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

ClosedLoop::ClosedLoop(const SimulationConfig& config, Controller& controller)
    : config_(config),
      controller_(controller),
      T_(controller.period()),
      h_(T_ / config.substeps),
      samples_(config.num_samples(T_)),
      estimated_(config.estimated()),
      driven_(!config.actuator.ideal()),
      held_disturbance_(config.disturbance.kind == DisturbanceKind::kWhiteNoise ||
                        config.disturbance.kind == DisturbanceKind::kNone),
      reference_(config.reference.limits),
      disturbance_(config.disturbance, T_, config.substeps),
      hoisting_(config.hoists()),
      envelope_(config, T_),
      state_(config.initial),
      stops_on_fault_(stops_on_fault(config)) {
  envelope_.bind(controller);
  if (estimated_) {
    sensors_.emplace(config.sensors, T_);
    estimator_.emplace(config.estimator, config.sensors, T_);
  }
  if (driven_) drive_.emplace(config.actuator, T_, config.substeps);
  if (!hoisting_) return;
  const SimulationHoist& h = config.hoist;
  hoist_reference_.emplace(h.params, HoistLimits{config.reference.limits.max_hoist_velocity,
                                                 config.reference.limits.max_hoist_acceleration});
  hoist_drive_.emplace(h.drive, T_, config.substeps);
  // The loop weighs the load as the hoist drive's load measurement does: the true masses.
  hoist_loop_.emplace(h.loop, config.plant, h.params, h.drive.mode, T_);
}

void ClosedLoop::reset() noexcept {
  controller_.reset();
  reference_.reset(config_.reference.start, 0.0);
  summary_ = SimulationSummary{};
  state_ = config_.initial;
  next_move_ = next_command_ = 0;
  last_move_ = nullptr;
  operator_speed_ = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  micro_speed_ = 1.0;
  halted_ = braking_ = rearm_ = false;
  last_command_ = Vec2::Zero();
  if (sensors_) sensors_->reset(state_.q);
  if (estimator_) estimator_->reset();
  if (drive_) drive_->reset(state_.qd.head<2>());
  if (hoisting_) reset_hoist();
  envelope_.reset();
}

// The rope at rest at plant.l1, the reference there, the drive parked on its brake (if any).
void ClosedLoop::reset_hoist() noexcept {
  const double l1 = config_.plant.l1;
  hoist_state_.q << state_.q, l1;
  hoist_state_.qd << state_.qd, 0.0;
  hoist_qdd_.setZero();
  hoist_reference_->reset(l1, 0.0);
  hoist_drive_->reset(l1, true);
  hoist_loop_->reset();
  if (sensors_) sensors_->reset_rope(l1);
  hoist_row_ = HoistLogRow{};
  hoist_row_.rope_length = hoist_row_.rope_length_ref = l1;
  given_.rope_length = l1;
  given_.rope_rate = 0.0;
  rope_last_reading_ = l1;
  rope_last_k_ = -1;
  rope_rate_filtered_ = 0.0;
}

void ClosedLoop::apply_hoist_goal(const Move& mv, double t) noexcept {
  if (!hoisting_ || std::isnan(mv.rope_length)) return;
  const HoistReferenceResult r = hoist_reference_->set_goal(mv.rope_length, t);
  if (r == HoistReferenceResult::kLimited) ++summary_.moves_limited;
  else if (r != HoistReferenceResult::kOk) ++summary_.hoist_moves_refused;
}

// The mean force the drive applied over the last period [t_{k-1}, t_k]: the command itself
// without a drive model (zero before the first one), the drive's mean over its RK4 steps.
Vec2 ClosedLoop::applied_over_last_period() const noexcept { return drive_ ? drive_->mean_force() : last_command_; }

// Without an estimator the controller is given the exact state, and the exact applied force
// where the sensors say the drive reports it.
const Measurement& ClosedLoop::measure(std::int64_t k) noexcept {
  const Vec2 applied = applied_over_last_period();
  if (!estimated_) {
    given_.q = state_.q;
    given_.qd = state_.qd;
    for (int i = 0; i < 2; ++i)
      given_.applied_force[i] = config_.sensors.force_is_measured(i) ? applied[i] : std::numeric_limits<double>::quiet_NaN();
    estimator_status_ = 0;
    if (hoisting_) measure_rope(k);
    return given_;
  }
  sensors_->sample(k, state_.q, reading_);
  sensors_->sample_force(k, applied, reading_);
  // The estimator takes the drive's report where there is one (reading_.force), else the command,
  // and on a hoisting run the hoist encoder's length (with a rope range, its model and gain are
  // scheduled on it).
  if (hoisting_) measure_rope(k);
  const double rope = hoisting_ ? given_.rope_length : std::numeric_limits<double>::quiet_NaN();
  const EstimatorStatus es = estimator_->update(reading_, last_command_, rope, estimate_);
  if (es == EstimatorStatus::kCoasting) ++summary_.estimator_coasting;
  else if (es == EstimatorStatus::kFault) ++summary_.estimator_faults;
  given_.q = estimate_.q;
  given_.qd = estimate_.qd;
  given_.applied_force = reading_.force;
  estimator_status_ = static_cast<std::uint8_t>(es);
  return given_;
}

// Time constant of the rope rate's low-pass [s]: the encoder's difference quotient is its
// resolution / T of noise (0.02 m/s at 0.1 mm and 5 ms); 20 ms, the drives' current loop, keeps
// the rate's lag below the hoist loop's 100 ms.
constexpr double kRopeRateFilter = 0.02;

// Without an estimator the exact rope length and rate; with a sensing chain the hoist encoder's
// reading (the last valid one through a dropout) and the low-passed difference quotient of the
// valid readings.
void ClosedLoop::measure_rope(std::int64_t k) noexcept {
  if (!estimated_) {
    given_.rope_length = hoist_state_.q[hoist::kL1];
    given_.rope_rate = hoist_state_.qd[hoist::kL1];
    return;
  }
  sensors_->sample_rope(k, hoist_state_.q[hoist::kL1], reading_);
  const double r = reading_.rope_length;
  if (!std::isfinite(r)) return;  // a dropout: the last valid length and rate stay
  if (rope_last_k_ >= 0) {
    const double dt = static_cast<double>(k - rope_last_k_) * T_;
    const double raw = (r - rope_last_reading_) / dt;
    rope_rate_filtered_ += (raw - rope_rate_filtered_) * (dt / (kRopeRateFilter + dt));
  }
  rope_last_reading_ = r;
  rope_last_k_ = k;
  given_.rope_length = r;
  given_.rope_rate = rope_rate_filtered_;
}

// The force over the first RK4 step: the command itself, or the drive's response to it.
const Vec2& ClosedLoop::control(double t) noexcept {
  reference_sample_ = envelope_.active() ? envelope_.sample(t) : reference_.sample(t);
  reference_sample_.operator_speed = operator_speed_;
  rearm_if_valid();
  controller_.update(given_, reference_sample_, t, out_);
  react_to_fault(t);
  last_command_ = out_.force;
  applied_ = out_.force;
  if (braking_) {
    applied_ = brake_force();
  } else if (drive_) {
    drive_->command(out_.force, out_.speed);
    applied_ = drive_->step(state_.qd.head<2>());
  }
  if (hoisting_) control_hoist(t);
  return applied_;
}

// The hoist loop's command into the hoist drive, and the drive's force over the first RK4 step.
void ClosedLoop::control_hoist(double t) noexcept {
  const HoistSample r = envelope_.active() ? envelope_.hoist() : hoist_reference_->sample(t);
  HoistDrive& drive = *hoist_drive_;
  const HoistCommand c =
      hoist_loop_->update(r, given_.rope_length, given_.rope_rate, drive.brake_state() == BrakeState::kOpen);
  if (hoist_loop_->mode() == DriveMode::kSpeed) drive.command(0.0, c.value);
  else drive.command(c.value, c.intended_speed);
  HoistLogRow& row = hoist_row_;
  row.rope_length = hoist_state_.q[hoist::kL1];
  row.rope_rate = hoist_state_.qd[hoist::kL1];
  row.rope_length_ref = r.length;
  row.rope_rate_ref = r.rate;
  row.hoist_command = c.value;
  row.hoist_force = drive.step(row.rope_length, row.rope_rate);
  row.brake_state = static_cast<std::uint8_t>(drive.brake_state());
}

// The true acceleration lets analyses compute the TDE error sigma = f_hat - f_a (eq. 11); it is
// also the first RK4 stage of the period (same state, force and D(t)), so advance_plant reuses it.
void ClosedLoop::evaluate_plant(std::int64_t k, double t, bool need_qdd) noexcept {
  d_now_ = disturbance_.at(t, k);
  qdd_ = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());
  if (hoisting_) {
    const hoist::Vec3 F(applied_[0], applied_[1], hoist_row_.hoist_force);
    have_qdd_ = need_qdd && hoist::forward_dynamics(config_.plant, config_.hoist.params, hoist_state_.q, hoist_state_.qd,
                                                    F, hoist::widened(d_now_), hoist_qdd_) == DynamicsStatus::kOk;
    if (have_qdd_) qdd_ = hoist_qdd_.head<6>();
    return;
  }
  have_qdd_ = need_qdd && forward_dynamics(config_.plant, state_.q, state_.qd, applied_, d_now_, qdd_) ==
                              DynamicsStatus::kOk;
}

void ClosedLoop::log(const LogView& view, std::int64_t k, double t) noexcept {
  const LogRow row{t,       state_,  reference_sample_, out_, d_now_, qdd_, reading(), given_,
                   applied_, estimator_status_, hoist_row_};
#define ANTISWAY_LOG_WRITE(name, type, width, group, unit, columns, doc, value) \
  put<width, type>(view.name, k, value);
  ANTISWAY_LOG_SIGNALS(ANTISWAY_LOG_WRITE)
#undef ANTISWAY_LOG_WRITE
  count_control_status(summary_, out_.status, t);
  summary_.samples = k + 1;
  summary_.t_end = t;
}

// After one RK4 step from tj: false (and the summary says why) when the step failed or the
// state diverged.
bool ClosedLoop::plant_step_ok(DynamicsStatus ds, double tj) noexcept {
  if (ds != DynamicsStatus::kOk) {
    summary_.status = SimulationStatus::kPlantFailure;
    std::snprintf(summary_.reason, sizeof summary_.reason, "plant step failed at t = %.6f s: %s", tj, to_string(ds));
    return false;
  }
  if (diverged(state_, config_.divergence_angle)) {
    summary_.status = SimulationStatus::kDiverged;
    std::snprintf(summary_.reason, sizeof summary_.reason,
                  "diverged at t = %.6f s: non-finite state or a swing angle beyond %.4f rad", tj + h_,
                  config_.divergence_angle);
    return false;
  }
  return true;
}

bool ClosedLoop::advance_plant(std::int64_t k, double t) noexcept {
  if (hoisting_) return advance_hoisting(k, t);
  StageDisturbance d(disturbance_, k, t, d_now_, held_disturbance_);
  Vec2 applied = applied_;
  for (int j = 0; j < config_.substeps; ++j) {
    const double tj = t + j * h_;
    if (j > 0 && braking_) applied = brake_force();
    else if (drive_ && j > 0) applied = drive_->step(state_.qd.head<2>());
    const DynamicsStatus ds = j == 0 && have_qdd_ ? rk4_step_from(config_.plant, state_, tj, h_, applied, qdd_, d)
                                                  : rk4_step(config_.plant, state_, tj, h_, applied, d);
    if (!plant_step_ok(ds, tj)) return false;
  }
  return true;
}

// The 7-DOF plant over one period: both drives step once per RK4 step; state_ follows the
// first six coordinates.
bool ClosedLoop::advance_hoisting(std::int64_t k, double t) noexcept {
  StageDisturbance d(disturbance_, k, t, d_now_, held_disturbance_);
  const HoistParams& hp = config_.hoist.params;
  hoist::HoistState& s = hoist_state_;
  hoist::Vec3 F(applied_[0], applied_[1], hoist_row_.hoist_force);
  for (int j = 0; j < config_.substeps; ++j) {
    const double tj = t + j * h_;
    if (j > 0) {
      if (braking_) F.head<2>() = brake_force();
      else if (drive_) F.head<2>() = drive_->step(state_.qd.head<2>());
      F[2] = hoist_drive_->step(s.q[hoist::kL1], s.qd[hoist::kL1]);
    }
    const DynamicsStatus ds = j == 0 && have_qdd_ ? hoist::rk4_step_from(config_.plant, hp, s, tj, h_, F, hoist_qdd_, d)
                                                  : hoist::rk4_step(config_.plant, hp, s, tj, h_, F, d);
    if (ds == DynamicsStatus::kOk) {
      state_.q = s.q.head<6>();
      state_.qd = s.qd.head<6>();
    }
    if (!plant_step_ok(ds, tj)) return false;
  }
  return true;
}

bool ClosedLoop::interrupted(const InterruptPoll& interrupt, std::int64_t k, double t) noexcept {
  if (!interrupt.poll || k == 0 || k % kInterruptPollSamples != 0 || !interrupt.poll(interrupt.context)) return false;
  summary_.status = SimulationStatus::kInterrupted;
  std::snprintf(summary_.reason, sizeof summary_.reason, "interrupted at t = %.6f s", t);
  return true;
}

SimulationSummary ClosedLoop::finish() noexcept {
  if (sensors_) summary_.dropped_readings = sensors_->dropped_total();
  if (drive_) summary_.actuator_limited = drive_->limited_steps();
  if (hoist_drive_) {
    summary_.hoist_limited = hoist_drive_->limited_steps();
    summary_.brake_slips = hoist_drive_->slip_steps();
  }
  classify_faults(summary_);
  const double rope = hoisting_ ? hoist_state_.q[hoist::kL1] : config_.plant.l1;
  classify_arrival(summary_, state_, reference_sample_.pos, rope + config_.plant.l2);
  return summary_;
}

SimulationSummary ClosedLoop::run(const LogView& view, InterruptPoll interrupt) noexcept {
  const ScopedFlushToZero ftz;
  reset();
  for (std::int64_t k = 0; k < samples_; ++k) {
    const double t = static_cast<double>(k) * T_;  // no accumulated rounding
    if (interrupted(interrupt, k, t)) break;
    apply_due_moves(t);
    measure(k);
    control(t);
    evaluate_plant(k, t, view.qdd != nullptr);
    log(view, k, t);
    if (k + 1 == samples_ || !advance_plant(k, t)) break;
  }
  return finish();
}

SimulationSummary simulate(const SimulationConfig& config, Controller& controller, const LogView& log,
                           InterruptPoll interrupt) {
  // The estimator is not built twice: the ClosedLoop's construction runs its own checks (ConfigError).
  throw_if(check_simulation(config, controller, log, false));
  ClosedLoop loop(config, controller);  // allocates; from here on: no allocation, no exceptions
  return loop.run(log, interrupt);
}

}  // namespace antisway
