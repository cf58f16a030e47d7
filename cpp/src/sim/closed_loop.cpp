// ClosedLoop: the simulator's loop in named phases (moves due, measure, control, plant, log, advance).
#include "antisway/sim/closed_loop.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

#include "antisway/core/fp_mode.hpp"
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
  if (shapes_jogs(config) && !controller.shapes_reference())
    jog_shaper_.emplace(config.plant, config.reference.limits, T_, jog_rope_range(config));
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
  operator_stop_ = false;
  micro_speed_ = 1.0;
  halted_ = braking_ = rearm_ = false;
  stop_back_ = StopBackPlan{};
  swing_reference_.end();
  last_command_ = Vec2::Zero();
  if (sensors_) sensors_->reset(state_.q);
  if (estimator_) estimator_->reset();
  if (drive_) drive_->reset(state_.qd.head<2>());
  if (hoisting_) reset_hoist();
  envelope_.reset();
  if (jog_shaper_) jog_shaper_->end();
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
  reference_sample_ = law_reference(t);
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

}  // namespace antisway
