// The signals a closed-loop run logs, written once. Everything about the log derives from
// ANTISWAY_LOG_SIGNALS: the members of LogView and SimulationLog, the row simulate() writes per
// control sample, the bytes a sample costs, the binding's numpy arrays and, through
// _core.log_signals(), the Python result file and the columns of SimulationResult.to_pandas().
// Adding a signal is one row here (plus a member of LogRow when its value is not there yet).
#pragma once

#include "antisway/export.h"

#include <cstdint>

#include "antisway/control/controller.hpp"
#include "antisway/control/reference.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

// kAlways: logged by every run. kSensing: logged when the run has a sensing chain (the
// estimator is not 'truth' or the actuator is not ideal); the binding then allocates them.
// kHoist: logged by a run with a hoist (SimulationConfig::hoists()).
enum class LogGroup : int { kAlways = 0, kSensing = 1, kHoist = 2 };

// The hoist's part of a row (all zero without a hoist).
struct ANTISWAY_API HoistLogRow {
  double rope_length = 0.0;      // true l1 [m]
  double rope_rate = 0.0;        // true l1d [m/s]
  double rope_length_ref = 0.0;  // the rope-length reference [m]
  double rope_rate_ref = 0.0;    // its rate [m/s]
  double hoist_command = 0.0;    // the loop's command: force [N] or rope speed [m/s] (the drive's mode)
  double hoist_force = 0.0;      // the hoist force Fh over the first RK4 step (motor and brake) [N]
  std::uint8_t brake_state = 0;  // BrakeState
};

// What one control sample t_k gives the log; the `value` column of the table reads `row`.
struct ANTISWAY_API LogRow {
  double t;                           // t_k = k T [s]
  const State& plant;                 // the true plant state at t_k
  const ReferenceSample& reference;   // the reference at t_k
  const ControlOutput& control;       // the controller's output at t_k
  const Vec6& disturbance;            // D(t_k)
  const Vec6& qdd;                    // the true plant acceleration under the applied force and D(t_k)
  const Vec6& reading;                // the sensors' readings (the exact q without an estimator)
  const Measurement& given;           // what the controller was given
  const Vec2& applied;                // the drive's force over the first RK4 step of the period
  std::uint8_t estimator_status;      // EstimatorStatus (0 without an estimator)
  const HoistLogRow& hoist;           // the hoist's signals
};

// X(name, type, width, group, unit, columns, doc, value), one row per signal in log order.
// type is double or std::uint8_t; a signal is `width` values per row (row-major, row k = sample
// k). columns names the to_pandas() columns: "{c}" is replaced by the coordinate (x, y, th1 ..
// th4 for width 6, x, y for width 2), "{i}" by the 1-based column index; "" keeps the signal
// out of the frame.
#define ANTISWAY_LOG_SIGNALS(X)                                                                                    \
  X(t, double, 1, kAlways, "s", "", "control-sample time t_k = k T", row.t)                                         \
  X(q, double, 6, kAlways, "m, rad", "{c}", "true plant coordinates at t_k", row.plant.q)                           \
  X(qd, double, 6, kAlways, "m/s, rad/s", "{c}d", "true plant rates at t_k", row.plant.qd)                          \
  X(q_ref, double, 2, kAlways, "m", "{c}_ref", "reference position", row.reference.pos)                             \
  X(qd_ref, double, 2, kAlways, "m/s", "", "reference velocity", row.reference.vel)                                 \
  X(qdd_ref, double, 2, kAlways, "m/s^2", "", "reference acceleration", row.reference.acc)                          \
  X(force, double, 2, kAlways, "N", "F_{c}", "commanded force F_k (held until t_{k+1})", row.control.force)          \
  X(s, double, 2, kAlways, "m/s", "s_{c}", "sliding surface s = ed + Gamma e", row.control.s)                       \
  X(e, double, 2, kAlways, "m", "", "combined error e = q_a - q_r - q_lu", row.control.e)                           \
  X(f_hat, double, 2, kAlways, "N", "f_hat_{c}", "lumped-term estimate", row.control.f_hat)                         \
  X(disturbance, double, 6, kAlways, "N, N m", "D{i}", "disturbance D(t_k)", row.disturbance)                       \
  X(qdd, double, 6, kAlways, "m/s^2, rad/s^2", "{c}dd", "true plant acceleration at t_k under the applied force "    \
    "and D(t_k) (NaN where the dynamics could not be solved)", row.qdd)                                             \
  X(status, std::uint8_t, 1, kAlways, "", "status", "ControlStatus code",                                            \
    static_cast<std::uint8_t>(row.control.status))                                                                  \
  X(fault, std::uint8_t, 1, kAlways, "", "", "MeasurementFault code", static_cast<std::uint8_t>(row.control.fault)) \
  X(reading, double, 6, kSensing, "m, rad", "{c}_meas", "the sensors' readings (NaN: dropped, not measured)",        \
    row.reading)                                                                                                    \
  X(q_est, double, 6, kSensing, "m, rad", "{c}_est", "the coordinates the controller was given", row.given.q)       \
  X(qd_est, double, 6, kSensing, "m/s, rad/s", "{c}d_est", "the rates the controller was given", row.given.qd)      \
  X(applied, double, 2, kSensing, "N", "F_{c}_applied", "the drive's force over the first RK4 step of period k",    \
    row.applied)                                                                                                    \
  X(estimator_status, std::uint8_t, 1, kSensing, "", "", "EstimatorStatus code", row.estimator_status)        \
  X(applied_report, double, 2, kSensing, "N", "F_{c}_report",                                                      \
    "the drive's report of its mean force over the last period, as the controller was given it (NaN: none)",       \
    row.given.applied_force)                                                                                        \
  X(rope_length, double, 1, kHoist, "m", "l1", "true hook rope length l1", row.hoist.rope_length)                     \
  X(rope_rate, double, 1, kHoist, "m/s", "l1d", "true rope rate (positive lowers)", row.hoist.rope_rate)              \
  X(rope_length_ref, double, 1, kHoist, "m", "l1_ref", "rope-length reference", row.hoist.rope_length_ref)           \
  X(rope_rate_ref, double, 1, kHoist, "m/s", "l1d_ref", "rope-rate reference", row.hoist.rope_rate_ref)               \
  X(rope_length_meas, double, 1, kHoist, "m", "l1_meas", "the rope length the controller was given (hoist encoder)",  \
    row.given.rope_length)                                                                                          \
  X(rope_rate_meas, double, 1, kHoist, "m/s", "l1d_meas", "the rope rate the controller was given", row.given.rope_rate) \
  X(hoist_command, double, 1, kHoist, "N, m/s", "hoist_command",                                                    \
    "the hoist loop's command: a force (force mode) or a rope speed (speed mode)", row.hoist.hoist_command)        \
  X(hoist_force, double, 1, kHoist, "N", "F_h", "the hoist force over the first RK4 step (motor and brake)",         \
    row.hoist.hoist_force)                                                                                          \
  X(brake_state, std::uint8_t, 1, kHoist, "", "brake_state", "BrakeState code of the hoist", row.hoist.brake_state)

// The table as data (for the binding and the byte count).
struct ANTISWAY_API LogSignal {
  const char* name;
  int width;
  LogGroup group;
  bool byte;  // std::uint8_t values; else double
  const char* unit;
  const char* columns;
  const char* doc;
};

#define ANTISWAY_LOG_SIGNAL_ENTRY(name, type, width, group, unit, columns, doc, value) \
  LogSignal{#name, width, LogGroup::group, sizeof(type) == 1, unit, columns, doc},
inline constexpr LogSignal kLogSignals[] = {ANTISWAY_LOG_SIGNALS(ANTISWAY_LOG_SIGNAL_ENTRY)};
#undef ANTISWAY_LOG_SIGNAL_ENTRY

// Bytes one logged sample costs in the signals of `group`.
constexpr std::int64_t log_bytes_per_sample(LogGroup group) noexcept {
  std::int64_t bytes = 0;
  for (const LogSignal& s : kLogSignals)
    if (s.group == group) bytes += s.width * (s.byte ? 1 : 8);
  return bytes;
}

}  // namespace antisway
