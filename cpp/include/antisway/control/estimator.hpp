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
#include <vector>

#include <Eigen/Core>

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

class ANTISWAY_API StateEstimator {
 public:
  // Throws ConfigError: a field out of range, kind truth, a sensor schedule that does not fit T,
  // an axis without its trolley channel or without any angle channel (kalman), a channel not
  // measured (difference), or a Riccati iteration that does not converge.
  StateEstimator(const EstimatorConfig& config, const SensorConfig& sensors, double T);

  // The input over the last period (EstimatorInput::kForce; ignored for kNone): per axis the
  // drive's report reading.force where it is finite, else `force`, the force commanded.
  EstimatorStatus update(const SensorReading& reading, const Vec2& force, Estimate& out) noexcept;
  void reset() noexcept;

  double period() const noexcept { return T_; }
  const EstimatorConfig& config() const noexcept { return config_; }
  // kalman: the periodic steady-state error covariance of the physical states of an axis after
  // the update at schedule phase `phase` (0 .. schedule_length() - 1), 7 x 7.
  Eigen::MatrixXd covariance(int axis, int phase) const;
  int schedule_length() const noexcept { return cycle_; }
  // Number of augmented states of an axis (7 plus the registers of the channels' latencies).
  int state_size(int axis) const noexcept { return axes_[axis].n; }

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
    std::vector<double> cov;       // [phase] n x n posteriors (for covariance())
    Eigen::Matrix<double, 7, 1> s;
    std::vector<double> reg;       // registers, ring per channel
    std::array<int, 3> head = {0, 0, 0};
  };

  void design_axis(Axis& a, int axis);
  double& reg_at(Axis& a, int c, int j) noexcept;  // register j (1 .. latency) of channel c
  EstimatorStatus update_difference(const SensorReading& r, Estimate& out) noexcept;
  EstimatorStatus update_kalman(const SensorReading& r, const Vec2& force, Estimate& out) noexcept;

  EstimatorConfig config_;
  SensorConfig sensors_;
  double T_;
  int cycle_ = 1;
  int coast_limit_[6] = {};  // control periods
  Axis axes_[2];
  std::int64_t k_ = 0;
  int since_[6] = {};        // control periods since the last valid sample of each channel
  int elapsed_[6] = {};      // difference: periods since the sample in last_
  Vec6 last_ = Vec6::Zero(), rate_ = Vec6::Zero();  // difference
  bool started_ = false;
};

}  // namespace antisway
