// The closed loop: a controller sampled every T (its own period(): the one time base), the
// reference generator fed the scenario's moves, the plant integrated by RK4 with `substeps`
// steps per period, the force held (zero-order hold) over each period and the disturbance
// evaluated at plant time. Every control sample is written into a caller-owned log.
#pragma once

#include "antisway/export.h"

#include <cstdint>
#include <limits>
#include <vector>

#include "antisway/control/controller.hpp"
#include "antisway/control/envelope.hpp"
#include "antisway/control/estimator.hpp"
#include "antisway/control/hoist_loop.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/core/types.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/disturbance.hpp"
#include "antisway/model/hoist_drive.hpp"
#include "antisway/model/integrator.hpp"
#include "antisway/model/params.hpp"
#include "antisway/model/sensors.hpp"
#include "antisway/sim/log_signals.hpp"
#include "antisway/sim/operator_commands.hpp"

namespace antisway {

// The caps every layer shares (Python reads them from the binding).
inline constexpr std::int64_t kMaxSamples = 10'000'000;  // control samples of one run (the log's rows)
inline constexpr int kMaxMoves = 10'000;                  // moves of one scenario
// Bytes of one logged sample: the signals every run logs, and those a run with a sensing chain
// adds (the table of sim/log_signals.hpp).
inline constexpr std::int64_t kLogBytesPerSample = log_bytes_per_sample(LogGroup::kAlways);
inline constexpr std::int64_t kSensingLogBytesPerSample = log_bytes_per_sample(LogGroup::kSensing);
inline constexpr std::int64_t kHoistLogBytesPerSample = log_bytes_per_sample(LogGroup::kHoist);
// The memory budget of the logs held at once (one run here; a Python caller holding several
// runs checks their sum against the same budget): 1 GiB.
inline constexpr std::int64_t kMaxLogBytes = std::int64_t{1} << 30;
// RK4 steps of one run ((samples - 1) x substeps): about 8 minutes at 0.5 us a step.
inline constexpr double kMaxPlantSteps = 1e9;
// Largest |goal|, |reference.start| and initial |x|, |y| [m]: kMaxAbsPosition (core/types.hpp);
// the largest initial |rate|:
inline constexpr double kMaxAbsInitialRate = kMaxAbsRate;  // [m/s, rad/s]
// Samples between two calls of the interrupt poll.
inline constexpr std::int64_t kInterruptPollSamples = 2048;

// A new goal for the reference generator: given at the first control sample t_k >= at, from
// the reference's state then (continuous position, velocity, acceleration).
struct ANTISWAY_API Move {
  double at = 0.0;  // [s]
  Vec2 goal = Vec2::Zero();  // [m]
  // Per axis [s]; NaN derives the shortest duration within ReferenceConfig::limits.
  Vec2 duration = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  // The hook rope length at the end of the hoist's move [m]; NaN: no hoist goal. Its duration
  // is the shortest within reference.limits.max_hoist_velocity / max_hoist_acceleration.
  double rope_length = std::numeric_limits<double>::quiet_NaN();
};
template <>
ANTISWAY_API const FieldTable<Move>& fields<Move>();

// What the reference generator is given: where it starts, the moves and the limits that derive
// the durations not given.
struct ANTISWAY_API ReferenceConfig {
  Vec2 start = Vec2::Zero();  // the reference holds here until the first move [m]
  std::vector<Move> moves;    // in order of `at`
  ReferenceLimits limits;     // for derived move durations
};
// start (the moves and the limits are children: antisway/config_tree.hpp).
template <>
ANTISWAY_API const FieldTable<ReferenceConfig>& fields<ReferenceConfig>();

// The hoist of a run (docs/hoisting.md): its parameters, drive and position loop. A run hoists
// (the 7-DOF plant, q[6] = l1 from plant.l1 at rest) when `enabled` is set or any move carries a
// rope_length; otherwise the rope keeps plant.l1 and none of this is read.
/// A run hoists when enabled or when a move carries a rope_length; the rope starts
/// at rest at plant.l1 (docs/hoisting.md).
struct ANTISWAY_API SimulationHoist {
  bool enabled = false;
  HoistParams params;
  HoistDriveConfig drive;
  HoistLoopConfig loop;
  ConfigStatus validate() const;
};
template <>
ANTISWAY_API const FieldTable<SimulationHoist>& fields<SimulationHoist>();

struct ANTISWAY_API SimulationConfig {
  CraneParams plant;             // the true plant (may differ from the controller's nominal one)
  State initial;
  double duration = 50.0;        // [s]
  int substeps = 4;              // RK4 steps per control period: plant step = T / substeps
  Disturbance disturbance;
  double divergence_angle = 1.5707963267948966;  // |th_i| beyond this stops the run [rad]
  ReferenceConfig reference;     // start, moves and limits of the reference generator
  // Between the plant and the controller (docs/sensing.md). The defaults are the ideal chain:
  // the controller is given the exact state and its force reaches the plant unchanged.
  SensorConfig sensors;
  EstimatorConfig estimator;
  ActuatorConfig actuator;
  SimulationHoist hoist;
  // The operator's commands and the fault reaction (the TOML table [operator]).
  OperatorConfig operator_input;
  // Travel limits, rope range and no-go zones; the default is not in use (sim/envelope_run.hpp).
  EnvelopeConfig envelope;

  // Everything that does not depend on the controller; check_simulation() adds the rest.
  ConfigStatus validate() const;
  // Control samples t_k = k T, k = 0 .. round(duration / T).
  std::int64_t num_samples(double T) const noexcept;
  // The controller is given something else than the exact state (estimator kind not truth).
  bool estimated() const noexcept { return estimator.kind != EstimatorKind::kTruth; }
  // The run has a hoist: hoist.enabled, a move with a rope_length or an operator's hoist jog.
  bool hoists() const noexcept;
};
// duration, substeps, divergence_angle (the vectors and the moves are checked by validate()).
template <>
ANTISWAY_API const FieldTable<SimulationConfig>& fields<SimulationConfig>();

// Row-major views into preallocated arrays, `capacity` rows each, one pointer per signal of
// ANTISWAY_LOG_SIGNALS (sim/log_signals.hpp) with its width per row; any pointer may be null to
// skip that signal. Row k is control sample k.
struct ANTISWAY_API LogView {
  std::int64_t capacity = 0;
#define ANTISWAY_LOG_VIEW_MEMBER(name, type, ...) type* name = nullptr;
  ANTISWAY_LOG_SIGNALS(ANTISWAY_LOG_VIEW_MEMBER)
#undef ANTISWAY_LOG_VIEW_MEMBER
};

// A log that owns its storage (C++ users), every signal of the table; Python passes numpy
// arrays instead.
class ANTISWAY_API SimulationLog {
 public:
  explicit SimulationLog(std::int64_t rows);
  LogView view() noexcept;
  std::int64_t rows() const noexcept { return rows_; }
#define ANTISWAY_LOG_STORAGE(name, type, ...) std::vector<type> name;
  ANTISWAY_LOG_SIGNALS(ANTISWAY_LOG_STORAGE)
#undef ANTISWAY_LOG_STORAGE

 private:
  std::int64_t rows_;
};

enum class SimulationStatus : int {
  kCompleted = 0,
  kDiverged = 1,      // non-finite state or |angle| > divergence_angle, or did not arrive: the trolley
                      // ended beyond the pendulum length l1 + l2 from the reference
  kPlantFailure = 2,  // the dynamics could not be solved (singular mass matrix)
  kInterrupted = 3,   // the interrupt poll asked to stop (e.g. Ctrl-C in Python)
  // The whole duration was simulated, but the controller's fault latched (ControlStatus kFault:
  // zero force from then on); a fault is never a success.
  kFaulted = 4,
  // The whole duration was simulated with some samples holding the last valid force
  // (ControlStatus kHoldingForce), none latched.
  kCompletedWithFaults = 5,
};
ANTISWAY_API const char* to_string(SimulationStatus s) noexcept;
// The kDiverged rule, checked after every plant step: a non-finite coordinate or speed, or a swing
// angle |th_i| beyond divergence_angle (one exactly at it is not).
ANTISWAY_API bool diverged(const State& s, double divergence_angle) noexcept;

struct ANTISWAY_API SimulationSummary {
  SimulationStatus status = SimulationStatus::kCompleted;
  std::int64_t samples = 0;   // rows written
  double t_end = 0.0;         // time of the last row
  std::int64_t faulty_samples = 0;     // rows with a non-ok controller status other than kSaturated
  std::int64_t saturated_samples = 0;
  std::int64_t moves_applied = 0;      // moves given to the reference generator
  std::int64_t moves_limited = 0;      // of those, derived durations that could not meet a limit
  std::int64_t dropped_readings = 0;   // sensor samples that read NaN (all channels)
  std::int64_t estimator_coasting = 0; // rows with EstimatorStatus kCoasting
  std::int64_t estimator_faults = 0;   // rows with EstimatorStatus kFault
  std::int64_t actuator_limited = 0;   // RK4 steps in which a drive limit acted
  std::int64_t holding_samples = 0;    // of the faulty rows, those with ControlStatus kHoldingForce
  std::int64_t fault_latched_samples = 0;  // of the faulty rows, those with ControlStatus kFault
  double fault_latched_at = std::numeric_limits<double>::quiet_NaN();  // first kFault row's time
  // A run with a hoist: rope-length goals the hoist reference refused (HoistReferenceResult
  // beyond kLimited: the goal would leave the rope range on its way), RK4 steps in which a
  // hoist drive limit acted, and steps in which its brake slipped.
  std::int64_t hoist_moves_refused = 0;
  std::int64_t hoist_limited = 0;
  std::int64_t brake_slips = 0;
  // The operator: commands applied, moves and commands ignored (after an emergency stop or a
  // fault reaction's stop, or refused by the envelope's planner in the run), and the times a
  // latched controller was re-armed during that stop.
  std::int64_t operator_commands_applied = 0;
  std::int64_t commands_ignored = 0;
  std::int64_t controller_rearms = 0;
  // The first stop of the run (operator, emergency or fault reaction) and its time [s].
  StopKind stop_kind = StopKind::kNone;
  double stop_at = std::numeric_limits<double>::quiet_NaN();
  char reason[192] = {};      // empty when completed
};

// Called every kInterruptPollSamples samples when set; returning true stops the run
// (kInterrupted, the log kept up to there). Python's binding checks for Ctrl-C with it.
struct ANTISWAY_API InterruptPoll {
  bool (*poll)(void* context) = nullptr;
  void* context = nullptr;
};

// Runs the closed loop into `log` at the controller's period. Throws ConfigError (before
// anything runs) when the configuration is invalid for that period or the log is too small;
// the loop itself allocates nothing. The controller is reset first.
ANTISWAY_API SimulationSummary simulate(const SimulationConfig& config, Controller& controller, const LogView& log,
                           InterruptPoll interrupt = {});

// The sensing chain at control period T: sensor latencies and periods, the drive's dead time as
// whole periods, and (build_estimator) the estimator's construction, whose Riccati design is the
// costly part (about 50 ms for the industrial sensors). config.validate() is assumed.
ANTISWAY_API ConfigStatus check_sensing(const SimulationConfig& config, double T, bool build_estimator = true);

// What a scenario needs of its control period T: T > 0, duration >= T, at most kMaxSamples - 1
// periods, the envelope's moves (check_envelope_run) and the sensing chain (check_sensing).
// config.validate() is assumed; check_simulation()
// adds the budgets of one run into one log.
ANTISWAY_API ConfigStatus check_timing(const SimulationConfig& config, double T, bool build_estimator = true);

// Checks simulate()'s preconditions without running; empty message when fine. With
// build_estimator false the estimator's own checks are left to its construction in simulate().
ANTISWAY_API ConfigStatus check_simulation(const SimulationConfig& config, const Controller& controller, const LogView& log,
                                           bool build_estimator = true);

}  // namespace antisway
