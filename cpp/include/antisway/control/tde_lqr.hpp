// Beyond the paper: a controller that removes the residual swing (docs/controllers.md,
// "TDE-LQR").
//
// Inner loop — the TDE of ASMC-TDE, unchanged: F = f_hat + M_const v with
// f_hat = F_{k-1} - M_const qdd_est_a. It makes each trolley axis behave as a double integrator
// qdd_a ~= v whatever the trolley mass, friction and disturbance.
// Outer loop — per axis, state z = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload] and
// v = qdd_r - K z, with K the LQR gain of the double pendulum linearised at rest and driven by
// the trolley acceleration (the model of eq. 16-17 with qdd_a as input). The nominal model enters
// only through the pendulum lengths and masses; the trolley masses do not enter at all.
#pragma once

#include "antisway/export.h"

#include "antisway/control/controller.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/control/tde.hpp"

namespace antisway {

using Mat6x6 = Eigen::Matrix<double, 6, 6>;
using Row6 = Eigen::Matrix<double, 1, 6>;

struct ANTISWAY_API TdeLqrConfig {
  double T = 0.002;
  Vec2 M_const = Vec2(0.7, 0.7);
  // LQR weights on z = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload] and on v.
  Vec6 Q = (Vec6() << 400.0, 40.0, 200.0, 200.0, 20.0, 20.0).finished();
  double R = 1.0;
  AccelerationEstimate acceleration = AccelerationEstimate::kVelocityDifference;
  ActuatorLimit limit;
  FaultPolicy faults;
  CraneParams nominal;

  ConfigStatus validate() const;
  void throw_if_invalid() const;
};
// T, M_const, the weights and the choice; limit, faults and nominal have tables of their own.
template <>
ANTISWAY_API const FieldTable<TdeLqrConfig>& fields<TdeLqrConfig>();

// Linearised swing of one axis at rest with the trolley acceleration as input:
// zdot = A z + B a, z as above. axis 0 = x (th1, th3), axis 1 = y (th2, th4); at rest the two
// axes have the same model.
ANTISWAY_API void pendulum_axis_model(const CraneParams& p, Mat6x6& A, Vec6& B);

class ANTISWAY_API TdeLqr final : public Controller {
 public:
  // Computes the gains (allocates, may throw ConfigError); update() does neither.
  explicit TdeLqr(const TdeLqrConfig& config = TdeLqrConfig{});

  ControlStatus update(const Measurement& m, const ReferenceSample& reference, double time,
                       ControlOutput& out) noexcept override;
  void reset() noexcept override;
  double period() const noexcept override { return config_.T; }
  const char* name() const noexcept override { return "tde_lqr"; }
  const TdeLqrConfig& config() const noexcept { return config_; }
  // No sample since construction or reset(): the configuration is then the whole state.
  bool pristine() const noexcept { return guard_.untouched(); }
  // The state-feedback gain of each axis (rows: x, y).
  const Eigen::Matrix<double, 2, 6>& gain() const noexcept { return K_; }

 private:
  TdeLqrConfig config_;
  Eigen::Matrix<double, 2, 6> K_;
  TdeBuffer tde_;
  SampleGuard guard_;
};

}  // namespace antisway
