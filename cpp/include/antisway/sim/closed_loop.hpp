// simulate() in its phases. A ClosedLoop holds one run: the reference generator, the
// disturbance tables, the sensing chain and the plant state, all built by the constructor. Each
// control sample k (t = k T) then runs, in order:
//
//   apply_due_moves(t)         the moves whose time has come go to the reference generator
//   measure(k)                 the sensors (the drive's force report among them) and the estimator:
//                              what the controller is given
//   control(t)                 the controller's update, then the drive: the force on the plant
//   evaluate_plant(k, t, ...)  D(t_k) and the plant's acceleration under that force
//   log(view, k, t)            row k of the log (every signal of sim/log_signals.hpp)
//   advance_plant(k, t)        RK4 from t_k to t_{k+1}, substeps steps, checking divergence
//
// A run that hoists (SimulationConfig::hoists()) integrates the 7-DOF plant with the hook rope
// length q[6] (model/hoist_integrator.hpp) instead: apply_due_moves gives a move's rope_length to
// the rope-length reference, measure reads the hoist encoder into Measurement.rope_length and
// rope_rate, control runs the hoist position loop into the hoist drive, and the plant gets the
// hoist force. A run without a hoist takes none of these branches: its path and numbers are
// the fixed-length plant's.
//
// The phases are public so that each is tested on its own. None allocates or throws; run()
// is the loop simulate() uses.
#pragma once

#include "antisway/export.h"

#include <cstdint>
#include <optional>

#include "antisway/control/controlled_stop.hpp"
#include "antisway/control/hoist_loop.hpp"
#include "antisway/control/hoist_reference.hpp"
#include "antisway/control/jog_shaper.hpp"
#include "antisway/model/hoist_drive.hpp"
#include "antisway/model/hoist_integrator.hpp"
#include "antisway/sim/envelope_run.hpp"
#include "antisway/sim/simulation.hpp"

namespace antisway {

class ANTISWAY_API ClosedLoop {
 public:
  // Builds the parts that allocate (disturbance tables, sensors, estimator, drive). The
  // configuration must pass check_simulation() for the controller; both must outlive the loop.
  // Throws ConfigError when the estimator cannot be built on the sensors.
  ClosedLoop(const SimulationConfig& config, Controller& controller);

  // Back to t = 0: the controller, the reference at reference_start, the sensing chain, the
  // initial state and an empty summary.
  void reset() noexcept;

  void apply_due_moves(double t) noexcept;
  const Measurement& measure(std::int64_t k) noexcept;
  const Vec2& control(double t) noexcept;
  // need_qdd: compute the acceleration (the log wants it); the RK4 step then starts from it.
  void evaluate_plant(std::int64_t k, double t, bool need_qdd) noexcept;
  void log(const LogView& view, std::int64_t k, double t) noexcept;
  // False when the run stops here (plant failure or divergence; summary() says why).
  bool advance_plant(std::int64_t k, double t) noexcept;

  // The loop: reset, then the phases for each sample until the end, a stop or the interrupt
  // poll. Subnormals are flushed while it runs (fp_mode.hpp).
  SimulationSummary run(const LogView& view, InterruptPoll interrupt) noexcept;

  std::int64_t samples() const noexcept { return samples_; }
  const State& state() const noexcept { return state_; }
  const SimulationSummary& summary() const noexcept { return summary_; }
  const ReferenceSample& reference() const noexcept { return reference_sample_; }
  const ControlOutput& output() const noexcept { return out_; }
  const Vec2& applied() const noexcept { return applied_; }
  const Vec6& disturbance_now() const noexcept { return d_now_; }
  const Vec6& qdd() const noexcept { return qdd_; }
  const Vec6& reading() const noexcept { return estimated_ ? reading_.value : state_.q; }
  // The hoist (zeros without one): the true rope length and rate, the reference, the force.
  bool hoisting() const noexcept { return hoisting_; }
  const HoistLogRow& hoist_row() const noexcept { return hoist_row_; }

 private:
  bool interrupted(const InterruptPoll& interrupt, std::int64_t k, double t) noexcept;
  Vec2 applied_over_last_period() const noexcept;
  SimulationSummary finish() noexcept;
  void reset_hoist() noexcept;
  void apply_hoist_goal(const Move& mv, double t) noexcept;
  void measure_rope(std::int64_t k) noexcept;
  void control_hoist(double t) noexcept;
  bool advance_hoisting(std::int64_t k, double t) noexcept;
  bool plant_step_ok(DynamicsStatus ds, double tj) noexcept;
  // The operator (sim/operator_commands.cpp).
  void apply_move(const Move& mv, double t) noexcept;
  void apply_operator_command(const OperatorCommand& c, double t) noexcept;
  void resume_automatic(double t) noexcept;
  void jog(const Vec2& velocity, double t) noexcept;
  void inch(const Vec2& step, double t) noexcept;
  void plan_in_envelope(const Move& mv, double t) noexcept;
  void begin_stop(StopKind kind, double t) noexcept;
  void plan_stop_back(double t) noexcept;
  void apply_stop_back(double t) noexcept;
  ReferenceSample law_reference(double t) noexcept;
  void leave_jog_shaping(double t) noexcept;
  void react_to_fault(double t) noexcept;
  void rearm_if_valid() noexcept;
  Vec2 brake_force() const noexcept;

  const SimulationConfig& config_;
  Controller& controller_;
  const double T_;
  const double h_;  // RK4 step T / substeps
  const std::int64_t samples_;
  const bool estimated_, driven_;
  // White noise and no disturbance are held over the period: one value serves every RK4 stage.
  const bool held_disturbance_;
  OnlineReference reference_;
  DisturbanceEvaluator disturbance_;
  std::optional<SensorChain> sensors_;
  std::optional<StateEstimator> estimator_;
  std::optional<Actuator> drive_;
  const bool hoisting_;
  EnvelopeRun envelope_;  // the reference through the envelope planner, when in use
  // The operator's jogs shaped on the swing modes for the law (sim/operator_commands.cpp).
  std::optional<JogShaper> jog_shaper_;
  std::optional<HoistReference> hoist_reference_;
  std::optional<HoistDrive> hoist_drive_;
  std::optional<HoistLoop> hoist_loop_;
  hoist::HoistState hoist_state_;  // the true 7-DOF state; state_ holds its first six coordinates
  hoist::Vec7 hoist_qdd_ = hoist::Vec7::Zero();
  HoistLogRow hoist_row_;
  double rope_last_reading_ = 0.0;  // the encoder's last valid reading and its sample
  std::int64_t rope_last_k_ = -1;
  double rope_rate_filtered_ = 0.0;

  State state_;
  std::size_t next_move_ = 0;
  std::size_t next_command_ = 0;
  const bool stops_on_fault_;
  const Move* last_move_ = nullptr;  // the goal 'automatic' resumes
  // The operator's speed per trolley axis after micro-speed (NaN in automatic mode).
  Vec2 operator_speed_ = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  bool operator_stop_ = false;  // ReferenceSample::operator_stop
  double micro_speed_ = 1.0;
  // The move back after an operator stop of a tracking law (control/controlled_stop.hpp); an axis
  // is cleared once its move starts, all by the next move or command.
  StopBackPlan stop_back_;
  Vec2 last_goal_back_ = Vec2::Zero();
  SlowSwingReference swing_reference_;
  bool halted_ = false;   // an emergency stop or the fault reaction: later commands are ignored
  bool braking_ = false;  // an emergency stop: drives off, trolley brakes on
  bool rearm_ = false;    // a latched controller to re-arm once its input is valid
  Vec2 last_command_ = Vec2::Zero();  // the force commanded over the last period (the estimator's input)
  SensorReading reading_;
  Estimate estimate_;
  std::uint8_t estimator_status_ = 0;
  Measurement given_;
  ReferenceSample reference_sample_;
  ControlOutput out_;
  Vec2 applied_ = Vec2::Zero();
  Vec6 d_now_ = Vec6::Zero();
  Vec6 qdd_ = Vec6::Zero();
  bool have_qdd_ = false;
  SimulationSummary summary_;
};

}  // namespace antisway
