// The hoist drive: force and speed command, lag, rate and force limits, dead time, the PI speed
// loop that holds the load, the brake (closing when idle, holding, releasing without a drop,
// slipping beyond its force), the field table and the presets.
#include <gtest/gtest.h>

#include <cmath>

#include "antisway/model/hoist_drive.hpp"
#include "antisway/model/hoist_dynamics.hpp"

namespace antisway {
namespace {

using hoist::Vec3;
using hoist::Vec7;

constexpr double kT = 0.002;
constexpr int kSubsteps = 4;

// The lab crane hanging at rest from a 1 m rope, driven by a HoistDrive, integrated by RK4 with
// the drive's force held over each step.
struct Rig {
  CraneParams p;
  HoistParams h;
  Vec7 q = Vec7::Zero(), qd = Vec7::Zero();
  HoistDrive drive;

  explicit Rig(const HoistDriveConfig& c) : drive(c, kT, kSubsteps) { q[hoist::kL1] = 1.0; }

  double weight() const { return (p.m1 + p.m2) * p.g; }

  void rk4(double Fh) {
    const double dt = kT / kSubsteps;
    const Vec3 F(0.0, 0.0, Fh);
    auto acc = [&](const Vec7& a, const Vec7& b) {
      Vec7 out;
      EXPECT_EQ(hoist::forward_dynamics(p, h, a, b, F, Vec7::Zero(), out), DynamicsStatus::kOk);
      return out;
    };
    const Vec7 a1 = acc(q, qd), v2 = qd + dt / 2 * a1;
    const Vec7 a2 = acc(q + dt / 2 * qd, v2), v3 = qd + dt / 2 * a2;
    const Vec7 a3 = acc(q + dt / 2 * v2, v3), v4 = qd + dt * a3;
    const Vec7 a4 = acc(q + dt * v3, v4);
    q += dt / 6.0 * (qd + 2.0 * v2 + 2.0 * v3 + v4);
    qd += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  }

  // `seconds` of control periods with the same command.
  void run(double seconds, double force, double speed) {
    const int periods = static_cast<int>(std::lround(seconds / kT));
    for (int k = 0; k < periods; ++k) {
      drive.command(force, speed);
      for (int s = 0; s < kSubsteps; ++s) rk4(drive.step(q[hoist::kL1], qd[hoist::kL1]));
    }
  }
  double length() const { return q[hoist::kL1]; }
  double speed() const { return qd[hoist::kL1]; }
};

TEST(HoistDrive, IdealPassesTheCommandUnchanged) {
  const HoistDriveConfig c = hoist_drive_preset("ideal");
  EXPECT_TRUE(c.ideal());
  HoistDrive d(c, kT, kSubsteps);
  d.command(-123.5, 0.0);
  EXPECT_EQ(d.step(1.0, 0.0), -123.5);
  EXPECT_EQ(d.step(1.0, 0.3), -123.5);
  EXPECT_EQ(d.brake_state(), BrakeState::kOpen);
  EXPECT_EQ(d.limited_steps(), 0);
}

TEST(HoistDrive, ForceModeLagRateAndForceLimits) {
  HoistDriveConfig c;
  c.lag = 0.02;
  c.rate_limit = 1000.0;
  c.max_force = 150.0;
  EXPECT_FALSE(c.ideal());
  HoistDrive d(c, kT, kSubsteps);
  const double h = kT / kSubsteps;
  d.command(-100.0, 0.0);
  // The first step: the lag wants (1 - exp(-h / lag)) of 100 N = 2.47 N, the rate limit allows 0.5 N.
  EXPECT_DOUBLE_EQ(d.step(1.0, 0.0), -1000.0 * h);
  EXPECT_EQ(d.limited_steps(), 1);
  for (int i = 0; i < 4000; ++i) d.step(1.0, 0.0);
  EXPECT_NEAR(d.force(), -100.0, 1e-6);
  d.command(-500.0, 0.0);  // beyond max_force
  for (int i = 0; i < 4000; ++i) d.step(1.0, 0.0);
  EXPECT_NEAR(d.force(), -150.0, 1e-6);
}

TEST(HoistDrive, DeadTimeDelaysTheCommandByWholePeriods) {
  HoistDriveConfig c;
  c.dead_time = 3 * kT;
  HoistDrive d(c, kT, kSubsteps);
  for (int k = 0; k < 3; ++k) {
    d.command(-50.0, 0.0);
    EXPECT_EQ(d.step(1.0, 0.0), 0.0) << k;
  }
  d.command(-50.0, 0.0);
  EXPECT_EQ(d.step(1.0, 0.0), -50.0);
  c.dead_time = 1.5 * kT;
  EXPECT_THROW(HoistDrive(c, kT, kSubsteps), ConfigError);
}

// The PI speed loop lowers the load at the commanded speed and holds it at speed 0 (no brake).
TEST(HoistDrive, SpeedLoopTracksAndHoldsTheLoad) {
  HoistDriveConfig c = hoist_drive_preset("industrial_speed");
  c.brake_force = 0.0;
  Rig r(c);
  r.run(1.0, 0.0, 0.0);  // picks the load up: the integral builds the drum's pull
  EXPECT_NEAR(r.drive.force(), -r.weight(), 0.02 * r.weight());
  const double start = r.length();
  r.run(2.0, 0.0, 0.1);  // lowering at 0.1 m/s
  EXPECT_NEAR(r.speed(), 0.1, 1e-3);
  r.run(2.0, 0.0, 0.0);
  EXPECT_NEAR(r.speed(), 0.0, 1e-4);
  EXPECT_NEAR(r.length() - start, 0.2, 0.02);
  c.max_speed = 0.05;  // the reference limit acts and is counted
  Rig s(c);
  s.run(2.0, 0.0, -0.1);
  EXPECT_NEAR(s.speed(), -0.05, 1e-3);
  EXPECT_GT(s.drive.limited_steps(), 0);
}

// Idle for brake_delay: the brake closes, takes the load from the motor, and holds the rope.
// A command to move: the motor takes the load back over release_time, then the brake opens; the
// rope neither drops nor jumps on either change.
TEST(HoistDrive, BrakeHoldsWhenIdleAndReleasesWithoutADrop) {
  const HoistDriveConfig c = hoist_drive_preset("industrial_speed");
  ASSERT_GT(c.brake_force, 0.0);
  Rig r(c);
  r.drive.reset(r.length(), true);  // parked: the brake holds the load at the start
  EXPECT_EQ(r.drive.brake_state(), BrakeState::kHolding);
  const double parked = r.length();
  r.run(1.0, 0.0, 0.0);
  EXPECT_NEAR(r.drive.brake_force(), -r.weight(), 1e-3 * r.weight());
  EXPECT_NEAR(r.drive.motor_force(), 0.0, 1e-9);
  EXPECT_NEAR(r.length() - parked, r.weight() / c.brake_stiffness, 1e-4);  // the brake's stretch, 1.6 mm
  const double held = r.length();
  r.run(0.05, 0.0, 0.1);  // releasing: the motor builds the holding force, the brake still closed
  EXPECT_EQ(r.drive.brake_state(), BrakeState::kReleasing);
  EXPECT_LT(std::abs(r.length() - held), 2e-3);
  r.run(c.release_time - 0.052, 0.0, 0.1);  // just before the brake opens: the motor carries the load
  EXPECT_EQ(r.drive.brake_state(), BrakeState::kReleasing);
  EXPECT_NEAR(r.drive.motor_force(), -r.weight(), 0.08 * r.weight());
  EXPECT_NEAR(r.drive.force(), -r.weight(), 0.05 * r.weight());  // with the brake, to its 10 Hz transient
  EXPECT_LT(std::abs(r.length() - held), 2e-3);
  r.run(0.01, 0.0, 0.1);
  EXPECT_EQ(r.drive.brake_state(), BrakeState::kOpen);
  r.run(2.0, 0.0, 0.1);
  EXPECT_NEAR(r.speed(), 0.1, 1e-3);
  // Stop: the speed loop brings the rope to rest, then after brake_delay the brake holds it.
  r.run(c.brake_delay * 0.5, 0.0, 0.0);
  EXPECT_EQ(r.drive.brake_state(), BrakeState::kOpen);
  r.run(1.0, 0.0, 0.0);
  EXPECT_EQ(r.drive.brake_state(), BrakeState::kHolding);
  const double stopped = r.length();
  r.run(5.0, 0.0, 0.0);
  EXPECT_NEAR(r.length(), stopped, 3e-3);
  EXPECT_NEAR(r.drive.motor_force(), 0.0, 1e-6);
  EXPECT_EQ(r.drive.slip_steps(), 0);
}

// Force mode: the command's intended speed decides idleness; the brake holds whatever the
// commanded force while idle.
TEST(HoistDrive, ForceModeBrakeFollowsTheIntendedSpeed) {
  const HoistDriveConfig c = hoist_drive_preset("industrial");
  Rig r(c);
  r.drive.reset(r.length(), true);
  r.run(1.0, -0.5 * r.weight(), 0.0);  // idle: the brake holds, the command is not applied
  EXPECT_EQ(r.drive.brake_state(), BrakeState::kHolding);
  EXPECT_NEAR(r.drive.motor_force(), 0.0, 1e-9);
  r.run(1.0, -r.weight(), 0.05);  // to move: the commanded force is built, then the brake opens
  EXPECT_EQ(r.drive.brake_state(), BrakeState::kOpen);
  EXPECT_NEAR(r.drive.force(), -r.weight(), 1e-6 * r.weight());
}

// A load beyond the brake's holding force: the brake slips (counted) and the rope runs out.
TEST(HoistDrive, BrakeSlipsBeyondItsHoldingForce) {
  HoistDriveConfig c = hoist_drive_preset("industrial");
  c.brake_force = 0.5 * (CraneParams{}.m1 + CraneParams{}.m2) * CraneParams{}.g;
  Rig r(c);
  r.drive.reset(r.length(), true);
  const double start = r.length();
  r.run(1.0, 0.0, 0.0);
  EXPECT_GT(r.drive.slip_steps(), 0);
  EXPECT_NEAR(r.drive.brake_force(), -c.brake_force, 1e-9);
  EXPECT_GT(r.length() - start, 0.5);  // half the weight unbraked: about g / 3 for 1 s
}

TEST(HoistDrive, ConfigIsCheckedAgainstItsFieldTable) {
  EXPECT_TRUE(HoistDriveConfig{}.validate().ok());
  HoistDriveConfig c;
  c.brake_force = -1.0;
  ConfigStatus s = c.validate();
  EXPECT_EQ(s.owner, "HoistDriveConfig");
  EXPECT_EQ(s.field, "brake_force");
  c = HoistDriveConfig{};
  c.idle_speed = 0.0;
  EXPECT_EQ(c.validate().field, "idle_speed");
  c = HoistDriveConfig{};
  c.lag = 2.0;
  EXPECT_THROW(HoistDrive(c, kT, kSubsteps), ConfigError);
  EXPECT_THROW(HoistDrive(HoistDriveConfig{}, kT, 0), ConfigError);
  const auto& t = fields<HoistDriveConfig>();
  EXPECT_NE(t.find("brake_force"), nullptr);
  EXPECT_NE(t.find("speed_integral_time"), nullptr);
}

TEST(HoistDrive, PresetsAreSizedForTheCrane) {
  EXPECT_EQ(hoist_drive_preset_names().size(), 3u);
  try {
    hoist_drive_preset("strong");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'ideal', 'industrial', 'industrial_speed'"), std::string::npos) << e.what();
  }
  const HoistDriveConfig ideal = hoist_drive_preset("ideal"), lab = hoist_drive_preset("industrial");
  EXPECT_EQ(ideal.speed_gain, HoistDriveConfig{}.speed_gain);
  EXPECT_EQ(ideal.brake_stiffness, HoistDriveConfig{}.brake_stiffness);
  EXPECT_EQ(ideal.brake_damping, HoistDriveConfig{}.brake_damping);
  const CraneParams p;
  EXPECT_DOUBLE_EQ(lab.brake_force, 1.6 * (p.m1 + p.m2) * p.g);
  EXPECT_DOUBLE_EQ(lab.max_force, 2.0 * (p.m1 + p.m2) * p.g);
  CraneParams big = p;
  big.m1 *= 100.0;
  big.m2 *= 100.0;
  HoistParams hb;
  hb.drum_inertia *= 100.0;
  const HoistDriveConfig b = crane_hoist_drive_preset("industrial", big, hb);
  EXPECT_DOUBLE_EQ(b.brake_force, 100.0 * lab.brake_force);
  EXPECT_DOUBLE_EQ(b.max_force, 100.0 * lab.max_force);
  EXPECT_DOUBLE_EQ(b.rate_limit, 100.0 * lab.rate_limit);
  EXPECT_DOUBLE_EQ(b.speed_gain, 100.0 * lab.speed_gain);
  EXPECT_DOUBLE_EQ(b.brake_stiffness, 100.0 * lab.brake_stiffness);
  EXPECT_EQ(b.lag, lab.lag);
  EXPECT_EQ(b.brake_delay, lab.brake_delay);
  hb.min_rope_length = 5.0;
  EXPECT_THROW(crane_hoist_drive_preset("industrial", big, hb), ConfigError);
}

}  // namespace
}  // namespace antisway
