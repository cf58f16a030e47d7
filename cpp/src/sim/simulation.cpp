#include "antisway/sim/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "antisway/core/fp_mode.hpp"
#include "antisway/model/integrator.hpp"

namespace antisway {
namespace {

template <int N>
void put(double* dst, std::int64_t row, const Eigen::Matrix<double, N, 1>& v) noexcept {
  if (!dst) return;
  for (int i = 0; i < N; ++i) dst[row * N + i] = v[i];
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
          real_field<&C::reference_start>("reference_start", "m", Range::closed(-kMaxAbsPosition, kMaxAbsPosition),
                                          "the reference holds here until the first move"),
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
                                      "SimulationConfig.reference_limits"),
      }};
  return table;
}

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
  if (auto c = reference_limits.validate(); !c.ok()) return c;
  for (auto c : {sensors.validate(), estimator.validate(), actuator.validate()})
    if (!c.ok()) return c;
  if (!estimated() && !sensors.ideal())
    return ConfigStatus::sentence("EstimatorConfig", "kind",
                                  "is 'truth' (the controller is given the exact state), which ignores the sensors: "
                                  "with sensors that are not ideal choose 'difference' or 'kalman'");
  if (actuator.mode == DriveMode::kSpeed && estimated() && estimator.kind == EstimatorKind::kKalman &&
      estimator.input == EstimatorInput::kForce)
    return ConfigStatus::sentence("EstimatorConfig", "input",
                                  "must be 'none' with a speed-commanded drive (ActuatorConfig.mode 'speed'): the "
                                  "controller's force is not what the drive applies");
  if (moves.size() > static_cast<std::size_t>(kMaxMoves))
    return ConfigStatus::violation("SimulationConfig", "moves", static_cast<double>(moves.size()),
                                   "at most " + std::to_string(kMaxMoves) + " moves");
  for (std::size_t k = 0; k < moves.size(); ++k) {
    const Move& mv = moves[k];
    const std::string at = "moves[" + std::to_string(k) + "]";
    if (ConfigStatus c = check_fields(mv); !c.ok())  // the Move table, reported as this move's field
      return ConfigStatus::violation("SimulationConfig", at + "." + c.field, c.value, c.rule);
    if (k > 0 && mv.at < moves[k - 1].at)
      return ConfigStatus::violation("SimulationConfig", at + ".at", mv.at,
                                     ">= moves[" + std::to_string(k - 1) + "].at (moves in order of time)");
    for (int i = 0; i < 2; ++i)
      if (std::isnan(mv.duration[i]) && std::isinf(reference_limits.max_velocity[i]) &&
          std::isinf(reference_limits.max_acceleration[i]))
        return ConfigStatus::sentence("SimulationConfig", at + ".duration[" + std::to_string(i) + "]",
                                      "is not given, so reference_limits.max_velocity or max_acceleration must be "
                                      "finite to derive it");
  }
  return {};
}

std::int64_t SimulationConfig::num_samples(double T) const noexcept {
  return static_cast<std::int64_t>(std::llround(duration / T)) + 1;
}

SimulationLog::SimulationLog(std::int64_t rows) : rows_(rows) {
  const auto n = static_cast<std::size_t>(rows);
  t.resize(n);
  for (auto* v : {&q, &qd, &disturbance, &qdd}) v->resize(6 * n);
  for (auto* v : {&q_ref, &qd_ref, &qdd_ref, &force, &s, &e, &f_hat}) v->resize(2 * n);
  status.resize(n);
  fault.resize(n);
  for (auto* v : {&reading, &q_est, &qd_est}) v->resize(6 * n);
  applied.resize(2 * n);
  estimator_status.resize(n);
}

LogView SimulationLog::view() noexcept {
  LogView v;
  v.capacity = rows_;
  v.t = t.data();
  v.q = q.data();
  v.qd = qd.data();
  v.q_ref = q_ref.data();
  v.qd_ref = qd_ref.data();
  v.qdd_ref = qdd_ref.data();
  v.force = force.data();
  v.s = s.data();
  v.e = e.data();
  v.f_hat = f_hat.data();
  v.disturbance = disturbance.data();
  v.qdd = qdd.data();
  v.status = status.data();
  v.fault = fault.data();
  v.reading = reading.data();
  v.q_est = q_est.data();
  v.qd_est = qd_est.data();
  v.applied = applied.data();
  v.estimator_status = estimator_status.data();
  return v;
}

ConfigStatus check_sensing(const SimulationConfig& config, double T, bool build_estimator) {
  if (auto c = config.sensors.check_period(T); !c.ok()) return c;
  if (auto c = config.actuator.check_period(T); !c.ok()) return c;
  if (config.estimated() && build_estimator) {
    try {  // the estimator's own checks (channels per axis, its Riccati iteration)
      const StateEstimator probe(config.estimator, config.sensors, T);
    } catch (const ConfigError& e) {
      return e.status();
    }
  }
  return {};
}

ConfigStatus check_simulation(const SimulationConfig& config, const Controller& controller, const LogView& log,
                              bool build_estimator) {
  if (auto c = config.validate(); !c.ok()) return c;
  const double T = controller.period();
  if (!Range::positive().contains(T))
    return ConfigStatus::violation(controller.name(), "period()", T, Range::positive().describe());
  if (config.duration / T > static_cast<double>(kMaxSamples - 1))
    return ConfigStatus::violation("SimulationConfig", "duration", config.duration,
                                   "<= " + std::to_string(kMaxSamples - 1) + " control periods of " + format_value(T) +
                                       " s (" + format_value(static_cast<double>(kMaxSamples - 1) * T) + " s)");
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
  // runs: docs/mutation_equivalent.toml counts on that.
  static_assert(kMaxLogBytes % kLogBytesPerSample != 0 &&
                kMaxLogBytes % (kLogBytesPerSample + kSensingLogBytesPerSample) != 0);
  const std::int64_t per_sample =
      kLogBytesPerSample + (config.estimated() || !config.actuator.ideal() ? kSensingLogBytesPerSample : 0);
  if (const double bytes = static_cast<double>(n) * static_cast<double>(per_sample); bytes > static_cast<double>(kMaxLogBytes))
    return ConfigStatus::violation("SimulationConfig", "duration", config.duration,
                                   "short enough for the log's memory budget of " +
                                       format_value(static_cast<double>(kMaxLogBytes) / (1 << 20)) + " MiB (" +
                                       std::to_string(per_sample) + " bytes per sample; this run needs " +
                                       format_value(std::round(bytes / (1 << 20))) + " MiB)");
  if (auto c = check_sensing(config, T, build_estimator); !c.ok()) return c;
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

SimulationSummary simulate(const SimulationConfig& config, Controller& controller, const LogView& log,
                           InterruptPoll interrupt) {
  // The estimator is not built twice: its construction below runs its own checks (ConfigError).
  throw_if(check_simulation(config, controller, log, false));
  OnlineReference reference(config.reference_limits);
  DisturbanceEvaluator disturbance(config.disturbance, controller.period(), config.substeps);  // allocates
  const double T = controller.period();
  // The chain between plant and controller, built before the loop (they allocate).
  const bool estimated = config.estimated(), driven = !config.actuator.ideal();
  std::optional<SensorChain> sensors;
  std::optional<StateEstimator> estimator;
  std::optional<Actuator> drive;
  if (estimated) {
    sensors.emplace(config.sensors, T);
    estimator.emplace(config.estimator, config.sensors, T);
  }
  if (driven) drive.emplace(config.actuator, T, config.substeps);

  // ---- from here on: no allocation, no exceptions; subnormals flushed (fp_mode.hpp) ----
  const ScopedFlushToZero ftz;
  controller.reset();
  reference.reset(config.reference_start, 0.0);
  SimulationSummary sum;
  State state = config.initial;
  if (sensors) sensors->reset(state.q);
  if (estimator) estimator->reset();
  if (drive) drive->reset(state.qd.head<2>());
  SensorReading reading;
  Estimate estimate;
  Vec2 last_command = Vec2::Zero();  // the force commanded over the last period (the estimator's input)
  auto done = [&]() -> SimulationSummary {
    if (sensors) sum.dropped_readings = sensors->dropped_total();
    if (drive) sum.actuator_limited = drive->limited_steps();
    return sum;
  };
  const std::int64_t n = config.num_samples(T);
  const double h = T / config.substeps;
  const std::size_t num_moves = config.moves.size();
  std::size_t next_move = 0;
  ControlOutput out;
  // Noise is held over the control period: one draw per period serves every RK4 stage.
  const bool held_disturbance = config.disturbance.kind == DisturbanceKind::kWhiteNoise ||
                                config.disturbance.kind == DisturbanceKind::kNone;
  for (std::int64_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * T;  // no accumulated rounding
    if (interrupt.poll && k > 0 && k % kInterruptPollSamples == 0 && interrupt.poll(interrupt.context)) {
      sum.status = SimulationStatus::kInterrupted;
      std::snprintf(sum.reason, sizeof sum.reason, "interrupted at t = %.6f s", t);
      return done();
    }
    // A move is given at the first sample at or after its time (within rounding of k T).
    while (next_move < num_moves && config.moves[next_move].at <= t + 1e-9 * T) {
      const Move& mv = config.moves[next_move++];
      if (reference.set_goal(mv.goal, t, mv.duration) == ReferenceResult::kLimited) ++sum.moves_limited;
      ++sum.moves_applied;
    }
    const ReferenceSample r = reference.sample(t);
    Measurement m;
    if (estimated) {
      sensors->sample(k, state.q, reading);
      const EstimatorStatus es = estimator->update(reading, last_command, estimate);
      if (es == EstimatorStatus::kCoasting) ++sum.estimator_coasting;
      else if (es == EstimatorStatus::kFault) ++sum.estimator_faults;
      m.q = estimate.q;
      m.qd = estimate.qd;
      put<6>(log.reading, k, reading.value);
      put<6>(log.q_est, k, m.q);
      put<6>(log.qd_est, k, m.qd);
      if (log.estimator_status) log.estimator_status[k] = static_cast<std::uint8_t>(es);
    } else {
      m.q = state.q;
      m.qd = state.qd;
      put<6>(log.reading, k, state.q);  // a run with a drive but exact sensing logs the exact state
      put<6>(log.q_est, k, m.q);
      put<6>(log.qd_est, k, m.qd);
      if (log.estimator_status) log.estimator_status[k] = 0;
    }
    controller.update(m, r, t, out);
    last_command = out.force;
    // The force over the first RK4 step: the drive's response to this period's command.
    Vec2 applied = out.force;
    if (drive) {
      drive->command(out.force, out.speed);
      applied = drive->step(state.qd.head<2>());
    }
    if (estimated || driven) put<2>(log.applied, k, applied);
    if (log.t) log.t[k] = t;
    put<6>(log.q, k, state.q);
    put<6>(log.qd, k, state.qd);
    put<2>(log.q_ref, k, r.pos);
    put<2>(log.qd_ref, k, r.vel);
    put<2>(log.qdd_ref, k, r.acc);
    put<2>(log.force, k, out.force);
    put<2>(log.s, k, out.s);
    put<2>(log.e, k, out.e);
    put<2>(log.f_hat, k, out.f_hat);
    const Vec6 d_now = disturbance.at(t, k);
    put<6>(log.disturbance, k, d_now);
    // The true acceleration lets analyses compute the TDE error sigma = f_hat - f_a (eq. 11); it
    // is also the first RK4 stage of the period (same state, force and D(t)), so it is reused.
    Vec6 qdd = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());
    const bool have_qdd =
        log.qdd && forward_dynamics(config.plant, state.q, state.qd, applied, d_now, qdd) == DynamicsStatus::kOk;
    if (log.qdd) put<6>(log.qdd, k, qdd);
    if (log.status) log.status[k] = static_cast<std::uint8_t>(out.status);
    if (log.fault) log.fault[k] = static_cast<std::uint8_t>(out.fault);
    if (out.status == ControlStatus::kSaturated) ++sum.saturated_samples;
    else if (out.status != ControlStatus::kOk) ++sum.faulty_samples;
    sum.samples = k + 1;
    sum.t_end = t;
    if (k + 1 == n) break;

    // Per-sample exact values: D is a function of time, and the end of one RK4 step is usually
    // the start of the next (and t itself the first stage), so each distinct stage time is
    // evaluated once (the same call on the same double, hence bit-identical values). Two slots:
    // rk4_step keeps a reference to the midpoint value while it asks for the end value.
    double cached_tau[2] = {t, std::numeric_limits<double>::quiet_NaN()};
    Vec6 cached[2] = {d_now, d_now};
    int slot = 0;
    auto disturbance_at = [&](double tau) -> const Vec6& {
      if (held_disturbance) return d_now;
      for (int i = 0; i < 2; ++i)
        if (cached_tau[i] == tau) return cached[i];
      slot ^= 1;
      cached_tau[slot] = tau;
      cached[slot] = disturbance.at(tau, k);
      return cached[slot];
    };
    for (int j = 0; j < config.substeps; ++j) {
      const double tj = t + j * h;
      if (drive && j > 0) applied = drive->step(state.qd.head<2>());
      const DynamicsStatus ds = j == 0 && have_qdd
                                    ? rk4_step_from(config.plant, state, tj, h, applied, qdd, disturbance_at)
                                    : rk4_step(config.plant, state, tj, h, applied, disturbance_at);
      if (ds != DynamicsStatus::kOk) {
        sum.status = SimulationStatus::kPlantFailure;
        std::snprintf(sum.reason, sizeof sum.reason, "plant step failed at t = %.6f s: %s", tj, to_string(ds));
        return done();
      }
      if (diverged(state, config.divergence_angle)) {
        sum.status = SimulationStatus::kDiverged;
        std::snprintf(sum.reason, sizeof sum.reason,
                      "diverged at t = %.6f s: non-finite state or a swing angle beyond %.4f rad", tj + h,
                      config.divergence_angle);
        return done();
      }
    }
  }
  return done();
}

}  // namespace antisway
