// The paper's controller: adaptive sliding mode control with time-delay estimation (eq. 7-12).
//
//   F_a = f_hat + M_const (qdd_ac - Lambda sw(s) - K s),   f_hat = F_a(t-T) - M_const qdd_a(t-T)
//   qdd_ac = qdd_r + qdd_lu - Gamma ed
//
// The accelerations qdd_a(t-T) and qdd_lu come from the TDE buffer (docs/controllers.md).
#pragma once

#include "antisway/export.h"

#include "antisway/control/controller.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/control/speed_command.hpp"
#include "antisway/control/tde.hpp"

namespace antisway {

/// ASMC-TDE controller of the paper (eq. 7-12).
///
/// F = f_hat + M_const (qdd_ac - Lambda sw(s) - K s), f_hat = F(t - T) - M_const qdd_a(t - T).
class ANTISWAY_API AsmcTde final : public Controller {
 public:
  // Throws ConfigError naming the field if the configuration is invalid.
  explicit AsmcTde(const SlidingModeConfig& config = asmc_tde_defaults());

  ControlStatus update(const Measurement& m, const ReferenceSample& reference, double time,
                       ControlOutput& out) noexcept override;
  void reset() noexcept override;
  double period() const noexcept override { return config_.T; }
  const char* name() const noexcept override { return "asmc_tde"; }
  // The speed command integrates the law's desired trolley acceleration
  // u = qdd_ac - Lambda sw(s) - K s (the bracket of eq. 10) from the first accepted sample's
  // trolley speed (SpeedCommand).
  bool commands_speed() const noexcept override { return true; }
  const SlidingModeConfig& config() const noexcept { return config_; }
  // No sample since construction or reset(): the configuration is then the whole state.
  bool pristine() const noexcept { return guard_.untouched(); }

 private:
  SlidingModeConfig config_;
  SwitchingLaw switching_;  // drive_switching(config_)
  SpeedCommand speed_;
  TdeBuffer tde_;
  SampleGuard guard_;
};

}  // namespace antisway
