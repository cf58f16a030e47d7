// The baseline: sliding mode control with swing-angle constraint (eq. 25),
//   F = f_a + M_const (qdd_ac - Lambda_s sw(s) - K_s s).
// The paper does not say where f_a comes from; both defensible readings are offered:
//   kModel: f_a from the nominal model (eq. 5-6): F = M_a(q) u + h_a(q, qd), where the angular
//           accelerations inside qdd_ac are the ones the model predicts for that F, so F solves
//           a 2x2 linear system each sample (exactly, without allocation).
//   kPlain: no model compensation, f_a = 0: F = M_const u, with qdd_lu from the TDE buffer.
// On a drive with a rate limit R the reaching term K s is held to |s| <= R / (a K k) per axis (a
// the law's force per acceleration, k the surface's rate in its layer): the rate limiter's
// describing function (docs/controllers.md, "SMC-SAC on a slow drive"); the paper's K s without one.
#pragma once

#include "antisway/export.h"

#include "antisway/control/controller.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/control/speed_command.hpp"
#include "antisway/control/tde.hpp"

namespace antisway {

enum class SmcSacReading : int { kModel = 0, kPlain = 1 };

/// SMC-SAC baseline (eq. 25) in one of its two readings.
///
/// F = f_a + M_const (qdd_ac - Lambda_s sw(s) - K_s s); the paper does not say where f_a comes
/// from (docs/controllers.md).
class ANTISWAY_API SmcSac final : public Controller {
 public:
  explicit SmcSac(SmcSacReading reading = SmcSacReading::kModel, const SlidingModeConfig& config = smc_sac_defaults());

  ControlStatus update(const Measurement& m, const ReferenceSample& reference, double time,
                       ControlOutput& out) noexcept override;
  void reset() noexcept override;
  double period() const noexcept override { return config_.T; }
  const char* name() const noexcept override {
    return reading_ == SmcSacReading::kModel ? "smc_sac_model" : "smc_sac_plain";
  }
  // The speed command integrates the law's desired trolley acceleration (SpeedCommand): the
  // model's qdd_a for the force it solved for (model), u = w + qdd_lu (plain).
  bool commands_speed() const noexcept override { return true; }
  SmcSacReading reading() const noexcept { return reading_; }
  const SlidingModeConfig& config() const noexcept { return config_; }
  // No sample since construction or reset(): the configuration is then the whole state.
  bool pristine() const noexcept { return guard_.untouched(); }

 private:
  bool model_force(const Measurement& m, const Vec2& w, Vec2& force, Vec2& qdd_a) const noexcept;

  SmcSacReading reading_;
  SlidingModeConfig config_;
  SwitchingLaw switching_;  // drive_switching(config_)
  Vec2 reach_;              // |s| up to which K s is linear on the drive (linear_reach, smc_sac.cpp)
  SpeedCommand speed_;
  TdeBuffer tde_;
  SampleGuard guard_;
};

}  // namespace antisway
