// Beyond the paper: a controller that removes the residual swing (docs/controllers.md,
// "TDE-LQR").
//
// Inner loop — the TDE of ASMC-TDE, unchanged: F = f_hat + M_const v with
// f_hat = F_{k-1} - M_const qdd_est_a. It makes each trolley axis behave as a double integrator
// qdd_a ~= v whatever the trolley mass, friction and disturbance.
// Outer loop — per axis, state x = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload, w]
// with w = qdd_est_a - qdd_r (the acceleration the inner loop delivered over the last period)
// and v = qdd_r - K x, the errors taken from the reference state that puts the payload on the
// path (PayloadReference: the trolley leads by the pendulum's lean). K is the discrete LQR gain
// (DARE) of the double pendulum linearised at rest, its position and speed weights on the
// payload's (tde_lqr_state_weights), driven by the trolley acceleration (eq. 16-17 with qdd_a as input), sampled with a
// zero-order hold at T, and augmented with the inner loop's one-sample lag
// a_k = (1 - gamma) a_{k-1} + gamma v_k, gamma = M / m_axis (M the TDE's nominal inertia, m_axis
// the nominal moving mass of the axis). M follows T by a rule: M = M_const (T / 2 ms) sqrt(s(T)),
// so the inner loop keeps at least its time constant T m_axis / M whatever the period; above 2 ms
// the swing weights stiffen by s(T) = (T / 2 ms)^0.75 and the inner loop by sqrt(s(T)), the
// factor by which the outer loop's gains (~ sqrt(Q / R)) grow
// (docs/controllers.md; docs/beyond.md, "Across control periods", for the search behind it).
#pragma once

#include "antisway/export.h"

#include <vector>

#include "antisway/control/controller.hpp"
#include "antisway/control/rope_schedule.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/control/speed_command.hpp"
#include "antisway/control/tde.hpp"

namespace antisway {

using Mat6x6 = Eigen::Matrix<double, 6, 6>;
using Mat7x7 = Eigen::Matrix<double, 7, 7>;
using Vec7 = Eigen::Matrix<double, 7, 1>;
using Row6 = Eigen::Matrix<double, 1, 6>;

// The period TDE-LQR is designed for must lie in [kTdeLqrMinPeriod, kTdeLqrMaxPeriod].
inline constexpr double kTdeLqrMinPeriod = 0.001, kTdeLqrMaxPeriod = 0.010;
// M_const and Q are given for this period; at T the TDE's nominal inertia is
// M_const (T / kTdeLqrReferencePeriod) sqrt(tde_lqr_period_scale(T)) and the swing weights (Q[2..5])
// are Q tde_lqr_period_scale(T).
inline constexpr double kTdeLqrReferencePeriod = 0.002;
// Exponent of the stiffening above the reference period: s(T) = max(1, T / 2 ms)^this. Stiff
// enough that Scenario 2's residual swing meets its target from 4 to 10 ms, soft enough that
// Scenario 1's peak force stays within 1.5x ASMC-TDE's (the measurements: docs/beyond.md,
// "Across control periods").
inline constexpr double kTdeLqrStiffeningExponent = 0.75;

/// The TDE inner loop of ASMC-TDE with an LQR outer loop on the tracking error and the swing
/// (docs/controllers.md, "TDE-LQR").
struct ANTISWAY_API TdeLqrConfig {
  double T = 0.002;
  Vec2 M_const = Vec2(0.7, 0.7);
  // LQR weights on the payload's position and speed errors, th_hook, th_payload, thd_hook,
  // thd_payload (tde_lqr_state_weights) and on v.
  Vec6 Q = (Vec6() << 400.0, 40.0, 200.0, 200.0, 20.0, 20.0).finished();
  double R = 1.0;
  AccelerationEstimate acceleration = AccelerationEstimate::kVelocityDifference;
  ActuatorLimit limit;
  FaultPolicy faults;
  CraneParams nominal;
  // The hook rope lengths the gain is designed over [m]: one DARE design per node of
  // rope_grid(min, max), interpolated at the measured length every cycle. [0, 0]: no range, the
  // single design at nominal.l1.
  Vec2 rope_range = Vec2::Zero();

  ConfigStatus validate() const;
  void throw_if_invalid() const;
};
// T, M_const, the weights, the choice and the rope range; limit, faults and nominal have tables of their own.
template <>
ANTISWAY_API const FieldTable<TdeLqrConfig>& fields<TdeLqrConfig>();

/// Linearised swing of one axis at rest, driven by the trolley acceleration.
///
/// zdot = A z + B a for z = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload] and the
/// trolley acceleration a: the design model of TDE-LQR. It uses the x-plane damping d_1, d_3 (at
/// rest the two axes, x with th1, th3 and y with th2, th4, have the same model).
///
/// Parameters
/// ----------
/// params : CraneParams
///     The (nominal) crane.
///
/// Returns
/// -------
/// tuple of numpy.ndarray
///     (A, B), shapes (6, 6) and (6,).
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams.
ANTISWAY_API void pendulum_axis_model(const CraneParams& p, Mat6x6& A, Vec6& B);

/// The discrete 7-state design model of one TDE-LQR axis.
///
/// x_{k+1} = Phi x_k + G v_k for x = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload, w]:
/// pendulum_axis_model sampled with a zero-order hold at T, augmented with the inner loop's lag
/// a_k = (1 - gamma) a_{k-1} + gamma v_k. It uses the x-plane damping d_1, d_3. Configuration
/// time: allocates.
///
/// Parameters
/// ----------
/// params : CraneParams
///     The (nominal) crane.
/// T : float
///     Sample period [s].
/// gamma : float
///     Lag gain of the TDE inner loop, M / m_axis.
///
/// Returns
/// -------
/// tuple of numpy.ndarray
///     (Phi, G), shapes (7, 7) and (7, 1).
///
/// Raises
/// ------
/// ValueError
///     If params is not a CraneParams or T is not positive.
ANTISWAY_API void tde_lqr_axis_model(const CraneParams& p, double T, double gamma, Mat7x7& Phi, Vec7& G);

// The design's stiffening at period T: 1 up to kTdeLqrReferencePeriod (exactly, so that designs at
// 1-2 ms are those of the weights as given), (T / kTdeLqrReferencePeriod)^kTdeLqrStiffeningExponent
// above it.
ANTISWAY_API double tde_lqr_period_scale(double T) noexcept;

// The weights of TDE-LQR's Riccati equation on z at rope lengths p.l1, p.l2: Q[0] and Q[1] on the
// payload's linearised position and speed errors, e_a + l1 th_hook + l2 th_payload and its rate (the
// settle target is the payload's), Q[2..5] on the four swing entries. Configuration time.
ANTISWAY_API Mat6x6 tde_lqr_state_weights(const Vec6& Q, const CraneParams& p);

// The reference state z_r = [x_r, xd_r, th_hook, th_payload, thd_hook, thd_payload] of one axis that
// puts the payload, not the trolley, on the planned path r: the quasi-static lean of a pendulum under
// the acceleration a, th = -a / g on both ropes, with the trolley (l1 + l2) a / g ahead of the payload
// and the rates from the jerk (the backward difference of r.acc over T). The trolley's acceleration
// keeps r.acc: its lean term (l1 + l2) / g times the jerk's derivative is impulses on a jerk-limited
// path. A reference that plans its own swing (a shaped jog, a stop's move back) is followed as planned.
class ANTISWAY_API PayloadReference {
 public:
  void reset() noexcept;
  // Once per accepted sample, before state(): the jerk from the last sample's acceleration.
  void advance(const ReferenceSample& r, double T) noexcept;
  Vec6 state(const ReferenceSample& r, int axis, double lean_length, double g) const noexcept;

 private:
  Vec2 last_acc_ = Vec2::Zero(), jerk_ = Vec2::Zero();
  bool primed_ = false;
};

// The nominal moving mass of an axis: M1 + m1 + m2 (x), M2 + m1 + m2 (y).
ANTISWAY_API double moving_mass(const CraneParams& p, int axis) noexcept;

/// TDE-LQR: the TDE inner loop of ASMC-TDE with an LQR outer loop on error and swing.
///
/// F = f_hat + M_const v, v = qdd_r - K z per axis, z = [e_a, ed_a, th_hook, th_payload,
/// thd_hook, thd_payload] (docs/controllers.md, "TDE-LQR").
class ANTISWAY_API TdeLqr final : public Controller {
 public:
  // Computes the gains (allocates, may throw ConfigError); update() does neither.
  explicit TdeLqr(const TdeLqrConfig& config = TdeLqrConfig{});

  ControlStatus update(const Measurement& m, const ReferenceSample& reference, double time,
                       ControlOutput& out) noexcept override;
  void reset() noexcept override;
  double period() const noexcept override { return config_.T; }
  const char* name() const noexcept override { return "tde_lqr"; }
  bool follows_swing_reference() const noexcept override { return true; }
  // The speed command integrates the outer loop's acceleration v from the first accepted
  // sample's trolley speed: a VFD's speed reference (docs/sensing.md).
  bool commands_speed() const noexcept override { return true; }
  const TdeLqrConfig& config() const noexcept { return config_; }
  // No sample since construction or reset(): the configuration is then the whole state.
  bool pristine() const noexcept { return guard_.untouched(); }
  // The state-feedback gain of each axis (rows: x, y; columns: the entries of x), at nominal.l1.
  const Eigen::Matrix<double, 2, 7>& gain() const noexcept { return K_; }
  // The gain used at rope length l1: interpolated between the designs of the two grid nodes
  // around it (the end node's outside the range); gain() without a rope range.
  Eigen::Matrix<double, 2, 7> gain_at(double l1) const noexcept;
  // The grid nodes of the rope range (empty without one).
  const std::vector<double>& rope_nodes() const noexcept { return rope_nodes_; }
  // The weights on z the DARE was solved with at T: Q with its swing entries times
  // tde_lqr_period_scale(T).
  const Vec6& design_weights() const noexcept { return Q_; }
  // The TDE's nominal inertia at T (M_const (T / 2 ms) sqrt(s(T))) and the lag gain gamma of the design.
  const Vec2& inertia() const noexcept { return M_; }
  const Vec2& lag_gain() const noexcept { return gamma_; }
  // The relative DARE residual of each axis' solve (checked at construction against 1e-9).
  const Vec2& riccati_residual() const noexcept { return residual_; }

 private:
  // The discrete LQR gain of one axis for the rope length in p.l1 (throws ConfigError).
  Eigen::Matrix<double, 1, 7> design_gain(const CraneParams& p, int axis);

  TdeLqrConfig config_;
  Eigen::Matrix<double, 2, 7> K_;
  std::vector<double> rope_nodes_;
  std::vector<double> rope_gains_;  // per node the 2 x 7 gain, column-major
  RopeLength rope_;
  PayloadReference payload_;
  Vec6 Q_;
  Vec2 M_, gamma_, residual_;
  SpeedCommand speed_;
  TdeBuffer tde_;
  SampleGuard guard_;
};

}  // namespace antisway
