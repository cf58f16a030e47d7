// The input-shaping baselines (docs/input_shaping.md): the per-cycle reference goes through an
// InputShaper designed on the nominal double pendulum, and an ordinary loop tracks it.
//
//   ShapedPd       a PID trolley loop with friction and inertia feed-forward, per axis:
//                  F = m_a a_s + F_r(v_s) + Kp (x_s - x) + Kd (v_s - xd) + Ki int (x_s - x) dt
//                  with m_a = M + m1 + m2 (the whole crane moves with the trolley at rest swing)
//                  and F_r the nominal friction of eq. 1; the industrial baseline.
//   ShapedAsmcTde  the paper's ASMC-TDE fed the shaped reference instead of the raw one.
// In an operator stop (ReferenceSample::operator_stop) both follow the reference unshaped: its
// braking at the limits and its move back already cancel the swing, and the simulator starts
// that braking from the shaped motion the law tracked. ShapedPd then also feeds forward the force
// the stop's planned swing (ReferenceSample::swing_angle, swing_rate) exerts on the trolley, so
// that its trolley follows the planned motion whose swing the move back cancels.
// Both keep the real-time contract: update() is noexcept, allocates nothing, applies the fault
// policy and the actuator limit through a SampleGuard (the TDE variant through AsmcTde's).
#pragma once

#include "antisway/export.h"

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/controller.hpp"
#include "antisway/control/input_shaper.hpp"
#include "antisway/control/sample_guard.hpp"
#include "antisway/control/sliding_mode.hpp"

namespace antisway {

/// The industrial baseline: the shaped reference tracked by a PID trolley loop with friction and
/// inertia feed-forward (docs/input_shaping.md).
struct ANTISWAY_API ShapedPdConfig {
  double T = 0.002;
  // PID gains per axis: the loop of each axis is m_a s^2 + Kd s + Kp with m_a = 25 kg (x) and
  // 45 kg (y): 5 rad/s, damping 0.9; the integral Ki = 0.8 Kp (a 1.25 s time constant).
  Vec2 Kp = Vec2(625.0, 1125.0);
  Vec2 Kd = Vec2(225.0, 405.0);
  Vec2 Ki = Vec2(500.0, 900.0);
  bool friction_feedforward = true;
  bool inertia_feedforward = true;
  ShaperConfig shaper;
  ActuatorLimit limit;
  FaultPolicy faults;
  CraneParams nominal;  // the shaper's modes (l1, l2, m1, m2, d_1 .. d_4) and the feed-forward

  ConfigStatus validate() const;
  void throw_if_invalid() const;
};
// T, the gains and the two feed-forward switches; shaper, limit, faults and nominal have tables
// of their own.
template <>
ANTISWAY_API const FieldTable<ShapedPdConfig>& fields<ShapedPdConfig>();

/// Input-shaping baseline: the shaped reference tracked by a PID trolley loop.
///
/// F = m_a a_s + F_r(v_s) + Kp (x_s - x) + Kd (v_s - xd) + Ki int (x_s - x) dt per axis, where
/// (x_s, v_s, a_s) is the cycle's reference through a ZV, ZVD or EI shaper designed on the two
/// swing modes of the nominal double pendulum (docs/input_shaping.md).
class ANTISWAY_API ShapedPd final : public Controller {
 public:
  explicit ShapedPd(const ShapedPdConfig& config = ShapedPdConfig{});

  ControlStatus update(const Measurement& m, const ReferenceSample& reference, double time,
                       ControlOutput& out) noexcept override;
  void reset() noexcept override;
  double period() const noexcept override { return config_.T; }
  // "zv_pd", "zvd_pd", "ei_pd", or "pd" without shaping.
  const char* name() const noexcept override;
  const ShapedPdConfig& config() const noexcept { return config_; }
  const InputShaper& shaper() const noexcept { return shaper_; }
  bool shapes_reference() const noexcept override { return shaper_.config().kind != ShaperKind::kNone; }
  // No sample seen since construction or reset().
  bool pristine() const noexcept { return guard_.untouched(); }

 private:
  ShapedPdConfig config_;
  InputShaper shaper_;
  SampleGuard guard_;
  Vec2 swing_force(const ReferenceSample& r) noexcept;

  Vec2 integral_ = Vec2::Zero();
  Vec4 swing_rate_ = Vec4::Zero();  // the reference's swing rate of the last sample
  double t_prev_ = 0.0;
  bool started_ = false;
};

/// ASMC-TDE fed the shaped reference: input shaping into the paper's controller.
///
/// The cycle's reference goes through a ZV, ZVD or EI shaper designed on the two swing modes of
/// the nominal double pendulum (docs/input_shaping.md), then into AsmcTde unchanged.
class ANTISWAY_API ShapedAsmcTde final : public Controller {
 public:
  explicit ShapedAsmcTde(const SlidingModeConfig& config = asmc_tde_defaults(),
                         const ShaperConfig& shaper = ShaperConfig{});

  ControlStatus update(const Measurement& m, const ReferenceSample& reference, double time,
                       ControlOutput& out) noexcept override;
  void reset() noexcept override;
  double period() const noexcept override { return inner_.period(); }
  // "zv_asmc_tde", "zvd_asmc_tde", "ei_asmc_tde", or "unshaped_asmc_tde" (AsmcTde's law and numbers).
  const char* name() const noexcept override;
  // The inner ASMC-TDE's speed command, on the shaped reference.
  bool commands_speed() const noexcept override { return true; }
  const SlidingModeConfig& config() const noexcept { return inner_.config(); }
  const InputShaper& shaper() const noexcept { return shaper_; }
  bool shapes_reference() const noexcept override { return shaper_.config().kind != ShaperKind::kNone; }
  // No sample seen since construction or reset().
  bool pristine() const noexcept { return inner_.pristine(); }

 private:
  AsmcTde inner_;
  InputShaper shaper_;
};

}  // namespace antisway
