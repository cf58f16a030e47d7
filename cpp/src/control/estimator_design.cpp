// Configuration time of the state estimator: field table, checks, the axis model and the
// periodic steady-state Kalman gains. Allocates and may throw; the real-time part is
// estimator.cpp.
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <numeric>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "antisway/control/estimator.hpp"

namespace antisway {
namespace {

constexpr const char* kChannel[6] = {"x", "y", "th1", "th2", "th3", "th4"};
// Longest sampling schedule (lcm of the channels' periods, in control periods) and the Riccati
// iteration's budget: the schedule of any sensible crane is far shorter.
constexpr int kMaxSchedule = 1000;
constexpr int kMaxRiccatiSteps = 200000;

}  // namespace

template <>
const FieldTable<EstimatorConfig>& fields<EstimatorConfig>() {
  using C = EstimatorConfig;
  static const FieldTable<EstimatorConfig> table{
      "EstimatorConfig",
      "The state estimator between the sensors and the controller: q and qd from what is measured.",
      {
          choice_field<&C::kind>("kind", {"truth", "difference", "kalman"},
                                 "truth: the exact state (ideal sensors only); difference: held readings and "
                                 "filtered differences; kalman: the steady-state Kalman filter per axis"),
          choice_field<&C::input>("input", {"force", "none"},
                                  "kalman: what drives the model: the applied force (the drive's report, else the "
                                  "command), or none (a speed drive that does not report its force)"),
          real_field<&C::filter_time_constant>("filter_time_constant", "s", Range::closed(0.0, 1.0),
                                               "difference: time constant of the low-pass on the differences"),
          real_field<&C::acceleration_noise>("acceleration_noise", "m/s^2/sqrt(Hz)", Range::positive(),
                                             "kalman: process noise density on the trolley acceleration"),
          real_field<&C::angular_noise>("angular_noise", "rad/s^2/sqrt(Hz)", Range::positive(),
                                        "kalman: process noise density on the angular accelerations"),
          real_field<&C::force_noise>("force_noise", "N/s/sqrt(Hz)", Range::positive(),
                                      "kalman: density of the rate of the unknown force (its random walk)"),
          real_field<&C::min_variance>("min_variance", "m^2, rad^2", Range::positive(),
                                       "kalman: floor of a channel's measurement variance"),
          real_field<&C::max_coast>("max_coast", "s", Range::closed(0.0, 10.0),
                                    "longest time a channel may go without a valid sample"),
      }};
  return table;
}

ConfigStatus EstimatorConfig::validate() const {
  if (auto c = check_fields(*this); !c.ok()) return c;
  return nominal.validate();
}

const char* to_string(EstimatorStatus s) noexcept {
  switch (s) {
    case EstimatorStatus::kOk: return "ok";
    case EstimatorStatus::kCoasting: return "coasting";
    case EstimatorStatus::kFault: return "fault";
  }
  return "unknown";
}

AxisModel estimator_axis_model(const EstimatorConfig& config, int axis, double T) {
  const CraneParams& p = config.nominal;
  const double mA = p.m1 + p.m2, m = (axis == 0 ? p.M1 : p.M2) + mA;
  Eigen::Matrix3d M, K = Eigen::Matrix3d::Zero(), D = Eigen::Matrix3d::Zero();
  M << m, mA * p.l1, p.m2 * p.l2,  //
      mA * p.l1, mA * p.l1 * p.l1, p.m2 * p.l1 * p.l2,  //
      p.m2 * p.l2, p.m2 * p.l1 * p.l2, p.m2 * p.l2 * p.l2;
  K(1, 1) = mA * p.g * p.l1;
  K(2, 2) = p.m2 * p.g * p.l2;
  // The trolley's Coulomb friction is not linearisable at rest (tanh of v / eps): the unknown
  // force takes it up, with the drive's lag and the disturbance.
  D.diagonal() << (axis == 0 ? p.d_x : p.d_y), (axis == 0 ? p.d_1 : p.d_2), (axis == 0 ? p.d_3 : p.d_4);
  const Eigen::Matrix3d Minv = M.inverse();
  AxisModel a;
  a.A.setZero();
  a.A.block<3, 3>(0, 3).setIdentity();
  a.A.block<3, 3>(3, 0) = -Minv * K;
  a.A.block<3, 3>(3, 3) = -Minv * D;
  a.A.block<3, 1>(3, 6) = Minv.col(0);
  a.B.setZero();
  if (config.input == EstimatorInput::kForce) a.B.segment<3>(3) = Minv.col(0);
  Eigen::Matrix<double, 7, 1> q = Eigen::Matrix<double, 7, 1>::Zero();
  q[3] = config.acceleration_noise * config.acceleration_noise;
  q[4] = q[5] = config.angular_noise * config.angular_noise;
  q[6] = config.force_noise * config.force_noise;
  // Van Loan: exp([[-A, Qc], [0, A']] T) = [[., Phi^-1 Qd], [0, Phi']].
  Eigen::Matrix<double, 14, 14> vl = Eigen::Matrix<double, 14, 14>::Zero();
  vl.topLeftCorner<7, 7>() = -a.A * T;
  vl.topRightCorner<7, 7>() = q.asDiagonal();
  vl.topRightCorner<7, 7>() *= T;
  vl.bottomRightCorner<7, 7>() = a.A.transpose() * T;
  const Eigen::Matrix<double, 14, 14> e = vl.exp();
  a.Phi = e.bottomRightCorner<7, 7>().transpose();
  a.Qd = a.Phi * e.topRightCorner<7, 7>();
  a.Qd = 0.5 * (a.Qd + a.Qd.transpose()).eval();
  // G = int_0^T exp(A s) ds B, from the same kind of block exponential.
  Eigen::Matrix<double, 8, 8> zb = Eigen::Matrix<double, 8, 8>::Zero();
  zb.topLeftCorner<7, 7>() = a.A * T;
  zb.topRightCorner<7, 1>() = a.B * T;
  a.G = zb.exp().topRightCorner<7, 1>();
  return a;
}

namespace {

// The Kalman measurement update of one schedule phase on the channels `read` then: P becomes the
// posterior (Joseph form: it stays symmetric and >= 0); the gain is n x 3, its columns zero for
// the channels not read.
Eigen::MatrixXd measurement_update(Eigen::MatrixXd& P, const Eigen::MatrixXd& H, const Eigen::Vector3d& R,
                                   const bool read[3], const Eigen::MatrixXd& I) {
  const Eigen::Index n = P.rows();
  int rows[3], m_rows = 0;
  for (int c = 0; c < 3; ++c)
    if (read[c]) rows[m_rows++] = c;
  Eigen::MatrixXd Kfull = Eigen::MatrixXd::Zero(n, 3);
  if (m_rows == 0) return Kfull;
  Eigen::MatrixXd Hm(m_rows, n), Rm = Eigen::MatrixXd::Zero(m_rows, m_rows);
  for (int r = 0; r < m_rows; ++r) {
    Hm.row(r) = H.row(rows[r]);
    Rm(r, r) = R[rows[r]];
  }
  const Eigen::MatrixXd S = Hm * P * Hm.transpose() + Rm;
  const Eigen::MatrixXd K = S.ldlt().solve(Hm * P).transpose();
  const Eigen::MatrixXd IKH = I - K * Hm;
  P = IKH * P * IKH.transpose() + K * Rm * K.transpose();
  for (int r = 0; r < m_rows; ++r) Kfull.col(rows[r]) = K.col(r);
  return Kfull;
}

}  // namespace

StateEstimator::StateEstimator(const EstimatorConfig& config, const SensorConfig& sensors, double T)
    : config_(config), sensors_(sensors), T_(T) {
  throw_if(config_.validate());
  if (!Range::positive().contains(T)) throw_if(ConfigStatus::violation("StateEstimator", "T", T, "> 0 and finite"));
  throw_if(sensors_.check_period(T));
  if (config_.kind == EstimatorKind::kTruth)
    throw_if(ConfigStatus::sentence("EstimatorConfig", "kind",
                                    "'truth' is the simulator's exact state, not an estimator: choose 'difference' or "
                                    "'kalman'"));
  int longest = 1;
  for (int i = 0; i < 6; ++i) {
    const int P = sensors_.period[i] == 0.0 ? 1 : whole_periods(sensors_.period[i], T);
    if (sensors_.is_measured(i)) {
      longest = std::max(longest, P);
      cycle_ = std::lcm(cycle_, P);
      if (cycle_ > kMaxSchedule)
        throw_if(ConfigStatus::sentence("SensorConfig", "period",
                                        "gives a sampling schedule longer than " + std::to_string(kMaxSchedule) +
                                            " control periods (the least common multiple of the channels' periods)"));
    } else if (config_.kind == EstimatorKind::kDifference) {
      throw_if(ConfigStatus::violation("SensorConfig", std::string("measured[") + kChannel[i] + "]", 0.0,
                                       "1 for the 'difference' estimator, which differentiates every channel (the "
                                       "'kalman' estimator can do without a payload angle)"));
    }
  }
  const int coast = static_cast<int>(std::floor(config_.max_coast / T + 1e-9));
  if (coast < longest)
    throw_if(ConfigStatus::violation("EstimatorConfig", "max_coast", config_.max_coast,
                                     ">= the longest sensor period (" + format_value(longest * T) + " s)"));
  for (int i = 0; i < 6; ++i) coast_limit_[i] = coast;
  for (int axis = 0; axis < 2; ++axis) {
    const int coords[3] = {axis, kTh1 + axis, kTh3 + axis};
    Axis& a = axes_[axis];
    for (int c = 0; c < 3; ++c) {
      Channel& ch = a.ch[c];
      ch.coord = coords[c];
      ch.row = c;
      ch.measured = sensors_.is_measured(ch.coord);
      ch.latency = whole_periods(sensors_.latency[ch.coord], T);
      ch.period = sensors_.period[ch.coord] == 0.0 ? 1 : whole_periods(sensors_.period[ch.coord], T);
    }
    if (config_.kind == EstimatorKind::kKalman) {
      if (!a.ch[0].measured)
        throw_if(ConfigStatus::violation("SensorConfig", std::string("measured[") + kChannel[axis] + "]", 0.0,
                                         "1: the 'kalman' estimator needs the trolley position of each axis"));
      if (!a.ch[1].measured && !a.ch[2].measured)
        throw_if(ConfigStatus::sentence("SensorConfig", std::string("measured[") + kChannel[kTh1 + axis] + ", " +
                                                            kChannel[kTh3 + axis] + "]",
                                        "must not both be 0: the 'kalman' estimator needs an angle of each axis"));
      design_axis(a, axis);
    }
    a.reg.assign(static_cast<std::size_t>(a.n - 7), 0.0);
  }
  reset();
}

void StateEstimator::design_axis(Axis& a, int axis) {
  const AxisModel m = estimator_axis_model(config_, axis, T_);
  a.Phi = m.Phi;
  a.G = m.G;
  a.n = 7;
  for (Channel& ch : a.ch) {
    ch.reg = a.n;
    if (ch.measured) a.n += ch.latency;
  }
  const int n = a.n;
  Eigen::MatrixXd Phi = Eigen::MatrixXd::Zero(n, n), Q = Eigen::MatrixXd::Zero(n, n), H = Eigen::MatrixXd::Zero(3, n);
  Phi.topLeftCorner(7, 7) = m.Phi;
  Q.topLeftCorner(7, 7) = m.Qd;
  Eigen::Vector3d R;
  for (int c = 0; c < 3; ++c) {
    const Channel& ch = a.ch[c];
    const double res = sensors_.resolution[ch.coord], sd = sensors_.noise_std[ch.coord];
    R[c] = std::max(sd * sd + res * res / 12.0, config_.min_variance);  // quantisation: uniform error
    if (!ch.measured) continue;
    if (ch.latency == 0) {
      H(c, ch.row) = 1.0;
      continue;
    }
    Phi(ch.reg, ch.row) = 1.0;  // register 1 takes the current reading of the state
    for (int j = 1; j < ch.latency; ++j) Phi(ch.reg + j, ch.reg + j - 1) = 1.0;
    H(c, ch.reg + ch.latency - 1) = 1.0;
  }
  auto fresh = [&](int c, int phase) {
    const Channel& ch = a.ch[c];
    return ch.measured && ((phase - ch.latency) % ch.period + ch.period) % ch.period == 0;
  };
  a.gain.assign(static_cast<std::size_t>(cycle_) * n * 3, 0.0);
  a.cov.assign(static_cast<std::size_t>(cycle_) * n * n, 0.0);
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(n, n) * 1e-2, previous = P;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  for (int step = 0; step < kMaxRiccatiSteps; ++step) {
    const int phase = step % cycle_;
    if (phase == 0 && step > 0) {
      const double change = (P - previous).cwiseAbs().maxCoeff(), size = P.cwiseAbs().maxCoeff();
      if (!std::isfinite(change)) break;
      if (change <= 1e-13 * size && step >= 2 * cycle_) {
        return;  // the gains and covariances of the last cycle are the periodic steady state
      }
      previous = P;
    }
    const bool read[3] = {fresh(0, phase), fresh(1, phase), fresh(2, phase)};
    const Eigen::MatrixXd Kfull = measurement_update(P, H, R, read, I);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) a.gain[(static_cast<std::size_t>(phase) * n + i) * 3 + c] = Kfull(i, c);
    Eigen::Map<Eigen::MatrixXd>(a.cov.data() + static_cast<std::size_t>(phase) * n * n, n, n) = P;
    P = Phi * P * Phi.transpose() + Q;
    P = 0.5 * (P + P.transpose()).eval();
  }
  throw_if(ConfigStatus::sentence(
      "EstimatorConfig", "acceleration_noise, angular_noise, force_noise",
      std::string("give a Kalman filter whose Riccati iteration does not converge for axis ") + (axis == 0 ? "x" : "y") +
          " with these sensors (is the axis observable from its measured channels?)"));
}

Eigen::MatrixXd StateEstimator::covariance(int axis, int phase) const {
  const Axis& a = axes_[axis];
  if (config_.kind != EstimatorKind::kKalman || phase < 0 || phase >= cycle_) return Eigen::MatrixXd();
  const Eigen::Map<const Eigen::MatrixXd> P(a.cov.data() + static_cast<std::size_t>(phase) * a.n * a.n, a.n, a.n);
  return P.topLeftCorner(7, 7);
}

}  // namespace antisway
