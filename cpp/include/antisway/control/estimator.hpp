// The real-time state estimator: what the sensors report (SensorReading: held, delayed, noisy
// positions and angles, some channels missing, never a velocity) turned into the q, qd every
// controller takes. update() is noexcept, allocates nothing and takes no lock, like a
// controller's; it reports through EstimatorStatus, and a stale channel yields a NaN estimate,
// which the controller's fault policy then handles (never a NaN force).
//
//   kalman:     per axis a Kalman filter on the sampled linear model at rest (trolley and the two
//               pendulum stages driven by the commanded force, plus a random-walk force that
//               takes up friction, drive lag and disturbance), the state augmented with one
//               register per period of each channel's latency, so the filter predicts through
//               the delay; its gains are the periodic steady state of the sensors' sampling
//               schedule, computed at construction (docs/sensing.md).
//   difference: the plain alternative: held readings and low-pass filtered backward differences.
//
//   StateEstimator est(config, sensors, T);     // configuration time
//   est.update(reading, last_force, estimate);  // every control period
#pragma once

#include "antisway/export.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "antisway/control/rope_schedule.hpp"
#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/core/types.hpp"
#include "antisway/model/params.hpp"
#include "antisway/model/sensors.hpp"

namespace antisway {

enum class EstimatorKind : std::uint8_t {
  kTruth = 0,       // the simulator feeds the controller the exact state (ideal sensors only)
  kDifference = 1,
  kKalman = 2,
};
// What drives the Kalman filter's model: the force applied the period before (the drive's report,
// or the command where there is none), or nothing (the whole force is the random-walk state: a
// speed-commanded drive that does not report its force).
enum class EstimatorInput : std::uint8_t { kForce = 0, kNone = 1 };

/// kind 'truth' is the simulator's exact state; 'difference' and 'kalman' are StateEstimator
/// (docs/sensing.md).
struct ANTISWAY_API EstimatorConfig {
  EstimatorKind kind = EstimatorKind::kTruth;
  EstimatorInput input = EstimatorInput::kForce;
  // difference: time constant of the first-order low-pass on the differences [s]; 0: none.
  double filter_time_constant = 0.01;
  // kalman: process noise densities (continuous white noise) on the trolley acceleration
  // [m/s^2/sqrt(Hz)], the angular accelerations [rad/s^2/sqrt(Hz)] and the rate of the unknown
  // force [N/s/sqrt(Hz)]; and the floor of a channel's measurement variance [m^2, rad^2].
  double acceleration_noise = 0.01;
  double angular_noise = 0.02;
  double force_noise = 10.0;
  double min_variance = 1e-12;
  // Longest time a measured channel may go without a valid sample before the estimate is a
  // fault (NaN) [s].
  double max_coast = 0.1;
  CraneParams nominal;  // the model the filter is built on
  // kalman: the hook rope lengths the filter is designed over [m]: one model and periodic
  // steady-state gain per node of rope_grid(min, max), interpolated at the measured length every
  // cycle, the state carried over. [0, 0]: no range, the single design at nominal.l1.
  Vec2 rope_range = Vec2::Zero();

  ConfigStatus validate() const;
};
template <>
ANTISWAY_API const FieldTable<EstimatorConfig>& fields<EstimatorConfig>();

enum class EstimatorStatus : std::uint8_t {
  kOk = 0,
  kCoasting = 1,  // an expected sample was missing (dropped): predicted without it
  kFault = 2,     // a channel is stale beyond max_coast: the estimate is NaN until it returns
};
ANTISWAY_API const char* to_string(EstimatorStatus s) noexcept;

struct ANTISWAY_API Estimate {
  Vec6 q = Vec6::Zero();
  Vec6 qd = Vec6::Zero();
  Vec2 force = Vec2::Zero();  // kalman: the random-walk force per axis [N]; difference: NaN
  EstimatorStatus status = EstimatorStatus::kOk;
  std::uint8_t stale = 0;     // bit i: channel i is stale (no valid sample within max_coast)
};

// The sampled model of one axis at rest: s = [p, th_hook, th_payload, p', th_hook', th_payload', f]
// with f the unknown force: s_{k+1} = Phi s_k + G F_k (G = 0 for EstimatorInput::kNone), process
// noise covariance Qd per period (Van Loan). axis 0: x, th1, th3; 1: y, th2, th4. Allocates.
struct ANTISWAY_API AxisModel {
  Eigen::Matrix<double, 7, 7> A, Phi, Qd;
  Eigen::Matrix<double, 7, 1> B, G;
};
ANTISWAY_API AxisModel estimator_axis_model(const EstimatorConfig& config, int axis, double T);

/// The real-time state estimator (docs/sensing.md).
///
/// Parameters
/// ----------
/// config : EstimatorConfig
///     kind 'difference' or 'kalman'.
/// sensors : SensorConfig
///     What is measured, how often, how late and how noisy.
/// T : float
///     The control period [s].
///
/// Raises
/// ------
/// ConfigError
///     A field out of range, kind 'truth', a sensor schedule that does not fit T, an axis without
///     its trolley channel or any angle (kalman), a channel not measured (difference), or a
///     Riccati iteration that does not converge.
class ANTISWAY_API StateEstimator {
 public:
  StateEstimator(const EstimatorConfig& config, const SensorConfig& sensors, double T);

  /// Estimate the state from one control sample.
  ///
  /// Parameters
  /// ----------
  /// value : array_like, shape (6,)
  ///     The held readings [x, y, th1, th2, th3, th4]; NaN where dropped or not measured.
  /// fresh : int
  ///     Bit i set when channel i delivers a new sample now.
  /// force : array_like, shape (2,)
  ///     The force commanded over the last period [N]: the filter's input (input 'force'; ignored
  ///     for 'none') where the drive's report reading.force is not finite.
  ///
  /// Returns
  /// -------
  /// Estimate
  ///     q, qd, force (the Kalman filter's unknown force), status and stale (the bit mask of the
  ///     stale channels).
  EstimatorStatus update(const SensorReading& reading, const Vec2& force, Estimate& out) noexcept;
  // The same on a rope of measured length rope_length [m] (the hoist encoder's): with a rope range
  // the model and gain of that length (the last measured one while it is NaN); without one, or
  // before any length is measured, update(reading, force, out) bit for bit.
  EstimatorStatus update(const SensorReading& reading, const Vec2& force, double rope_length, Estimate& out) noexcept;
  void reset() noexcept;

  double period() const noexcept { return T_; }
  const EstimatorConfig& config() const noexcept { return config_; }
  /// Return the Kalman filter's steady-state error covariance after an update.
  ///
  /// The periodic steady state of the physical states of an axis after the update at schedule
  /// phase `phase` (kind 'kalman').
  ///
  /// Parameters
  /// ----------
  /// axis : int
  ///     0 (x, th1, th3) or 1 (y, th2, th4).
  /// phase : int
  ///     Phase in the sampling schedule, 0 .. schedule_length - 1.
  ///
  /// Returns
  /// -------
  /// numpy.ndarray
  ///     (7, 7) over [p, th_hook, th_payload, p', th_hook', th_payload', unknown force]; (0, 0)
  ///     for kind 'difference'.
  ///
  /// Raises
  /// ------
  /// ValueError
  ///     An axis other than 0 or 1, or a phase outside the schedule.
  Eigen::MatrixXd covariance(int axis, int phase) const;
  int schedule_length() const noexcept { return cycle_; }
  // Number of augmented states of an axis (7 plus the registers of the channels' latencies).
  int state_size(int axis) const noexcept { return axes_[axis].n; }
  // The grid nodes of the rope range (empty without one).
  const std::vector<double>& rope_nodes() const noexcept { return rope_nodes_; }

 private:
  struct Channel {
    int coord = 0;         // 0 .. 5
    int row = 0;           // which physical state it reads: 0 trolley, 1 hook, 2 payload
    bool measured = false;
    int latency = 0, period = 1;
    int reg = 0;           // first register's index in the augmented state
  };
  struct Axis {
    int n = 7;
    std::array<Channel, 3> ch;  // std::array: an index past the third aborts in the assertion builds
    Eigen::Matrix<double, 7, 7> Phi;
    Eigen::Matrix<double, 7, 1> G;
    std::vector<double> gain;      // [phase][state][channel], cycle_ x n x 3
    // With a rope range, per node: Phi (49, column-major), G (7) and the gain table as above;
    // gain_now the current phase's gain at the current length (n x 3).
    std::vector<double> rope_phi, rope_g, rope_gain, gain_now;
    Eigen::Matrix<double, 7, 7> Phi_now;  // Phi and G at the current length
    Eigen::Matrix<double, 7, 1> G_now;
    std::vector<double> cov;       // [phase] n x n posteriors (for covariance())
    Eigen::Matrix<double, 7, 1> s;
    std::vector<double> reg;       // registers, ring per channel
    std::array<int, 3> head = {0, 0, 0};
  };

  void design_axis(Axis& a, int axis, const EstimatorConfig& config);
  void design_rope_grid(Axis& a, int axis);
  // Sets Phi_now, G_now and gain_now of the axis to their values at the grid point.
  void schedule_axis(Axis& a, const RopeGridPoint& at, int phase) noexcept;
  double& reg_at(Axis& a, int c, int j) noexcept;  // register j (1 .. latency) of channel c
  EstimatorStatus update_difference(const SensorReading& r, Estimate& out) noexcept;
  void predict(Axis& a, double u, bool scheduled) noexcept;
  EstimatorStatus update_kalman(const SensorReading& r, const Vec2& force, Estimate& out,
                                const RopeGridPoint* rope = nullptr) noexcept;

  EstimatorConfig config_;
  SensorConfig sensors_;
  double T_;
  int cycle_ = 1;
  int coast_limit_[6] = {};  // control periods
  Axis axes_[2];
  std::vector<double> rope_nodes_;
  RopeLength rope_;
  std::int64_t k_ = 0;
  int since_[6] = {};        // control periods since the last valid sample of each channel
  int elapsed_[6] = {};      // difference: periods since the sample in last_
  Vec6 last_ = Vec6::Zero(), rate_ = Vec6::Zero();  // difference
  bool started_ = false;
};

}  // namespace antisway
