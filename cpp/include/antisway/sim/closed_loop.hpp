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
// The phases are public so that each is tested on its own. None allocates or throws; run()
// is the loop simulate() uses.
#pragma once

#include "antisway/export.h"

#include <cstdint>
#include <optional>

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

 private:
  bool interrupted(const InterruptPoll& interrupt, std::int64_t k, double t) noexcept;
  Vec2 applied_over_last_period() const noexcept;
  SimulationSummary finish() noexcept;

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

  State state_;
  std::size_t next_move_ = 0;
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
