// The simulator with a hoist (sim/closed_loop.hpp, SimulationConfig::hoist): the 7-DOF path is
// taken only when the run hoists, a move's rope_length is reached through the rope-length
// reference, the hoist loop and the hoist drive, the logs carry the hoist's signals, the
// configuration checks name the hoist's fields, and the loop allocates nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/model/hoist_drive.hpp"
#include "antisway/sim/closed_loop.hpp"
#include "antisway/sim/simulation.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {
using namespace antisway::test;

// Scenario 1's move on the lab crane with the rope lowered from 0.6 m to 1.4 m at 0.08 m/s and
// 0.1 m/s^2 (the hoisting issue's target), no disturbance.
SimulationConfig lowering_run() {
  SimulationConfig cfg;
  cfg.plant.l1 = 0.6;
  Move mv = paper_move();
  mv.rope_length = 1.4;
  cfg.reference.moves = {mv};
  cfg.reference.limits.max_hoist_velocity = 0.08;
  cfg.reference.limits.max_hoist_acceleration = 0.1;
  cfg.disturbance = Disturbance::none();
  cfg.duration = 40.0;
  return cfg;
}

TEST(HoistSimulation, OnlyAHoistingRunTakesTheSevenDofPath) {
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  EXPECT_FALSE(cfg.hoists());
  cfg.hoist.enabled = true;
  EXPECT_TRUE(cfg.hoists());
  cfg.hoist.enabled = false;
  cfg.reference.moves[0].rope_length = 1.2;
  EXPECT_TRUE(cfg.hoists());
}

TEST(HoistSimulation, LoweringDuringTheMoveReachesTheRopeLength) {
  const SimulationConfig cfg = lowering_run();
  SimulationLog log(cfg.num_samples(kPeriod));
  TdeLqr ctl;
  const SimulationSummary sum = simulate(cfg, ctl, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
  const std::size_t n = static_cast<std::size_t>(sum.samples);
  // The reference: the shortest quintic within the limits, 18.75 s (docs/hoisting.md), then held.
  EXPECT_NEAR(log.rope_length_ref[n - 1], 1.4, 1e-12);
  double vmax = 0.0, err = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    vmax = std::max(vmax, log.rope_rate_ref[k]);
    err = std::max(err, std::abs(log.rope_length[k] - log.rope_length_ref[k]));
  }
  std::printf("[ hoist ] lowering: max |l1 - l1_ref| %.2e m, final l1 - 1.4 %.2e m, final l1d %.2e m/s\n", err,
              log.rope_length[n - 1] - 1.4, log.rope_rate[n - 1]);
  EXPECT_LE(vmax, 0.08 + 1e-12);
  EXPECT_GT(vmax, 0.079);
  // The hoist loop keeps the rope on its reference while it moves (measured 2.7e-4 m) and
  // brings it to rest at the goal (measured within 2e-15 m, 2.2e-13 m/s).
  EXPECT_LT(err, 1e-3);
  EXPECT_NEAR(log.rope_length[n - 1], 1.4, 1e-4);
  EXPECT_NEAR(log.rope_rate[n - 1], 0.0, 1e-4);
  // At rest the hoist carries the load's weight (the drum's pull is negative).
  const double weight = (cfg.plant.m1 + cfg.plant.m2) * cfg.plant.g;
  EXPECT_NEAR(log.hoist_force[n - 1], -weight, 0.01 * weight);
  // The controller was given the rope length (the exact one: no sensing chain).
  EXPECT_EQ(log.rope_length_meas[n - 1], log.rope_length[n - 1]);
  // The trolley reached its goal and the swing stayed small.
  EXPECT_NEAR(log.q[(n - 1) * 6 + 0], 3.0, 0.01);
  EXPECT_NEAR(log.q[(n - 1) * 6 + 1], 3.0, 0.01);
}

// With the hoist simulated but no rope goal, the rope holds its length and the crane moves as
// the fixed-length plant does (the 7-DOF path reduces to the 6-DOF one).
TEST(HoistSimulation, AHeldRopeMovesAsTheFixedLengthPlant) {
  SimulationConfig fixed;
  fixed.reference.moves = {paper_move()};
  fixed.disturbance = Disturbance::none();
  fixed.duration = 25.0;
  SimulationConfig held = fixed;
  held.hoist.enabled = true;
  SimulationLog a(fixed.num_samples(kPeriod)), b(held.num_samples(kPeriod));
  TdeLqr c1, c2;
  ASSERT_EQ(simulate(fixed, c1, a.view()).status, SimulationStatus::kCompleted);
  ASSERT_EQ(simulate(held, c2, b.view()).status, SimulationStatus::kCompleted);
  double dq = 0.0, dl = 0.0;
  for (std::size_t k = 0; k < a.q.size(); ++k) dq = std::max(dq, std::abs(a.q[k] - b.q[k]));
  for (std::size_t k = 0; k < b.rope_length.size(); ++k) dl = std::max(dl, std::abs(b.rope_length[k] - fixed.plant.l1));
  std::printf("[ hoist ] held rope: max |l1 - l1_0| %.2e m, max |q - q_fixed| %.2e\n", dl, dq);
  // The rope moves by the loop's response to the swing's pull on it: measured 1.1e-7 m, and the
  // coordinates then differ by 1.4e-10 (m, rad).
  EXPECT_LT(dl, 1e-6);
  EXPECT_LT(dq, 1e-8);
  EXPECT_GT(dl, 0.0);  // the rope is a coordinate here, not a constant
}

TEST(HoistSimulation, TheHoistDriveWithItsBrakeLowersAndParks) {
  SimulationConfig cfg = lowering_run();
  cfg.hoist.drive = crane_hoist_drive_preset("industrial", cfg.plant, cfg.hoist.params);
  SimulationLog log(cfg.num_samples(kPeriod));
  TdeLqr ctl;
  const SimulationSummary sum = simulate(cfg, ctl, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
  const std::size_t n = static_cast<std::size_t>(sum.samples);
  // Parked at the start, released for the move, closed again at its end.
  EXPECT_EQ(log.brake_state[0], static_cast<std::uint8_t>(BrakeState::kHolding));
  EXPECT_EQ(log.brake_state[n / 4], static_cast<std::uint8_t>(BrakeState::kOpen));
  EXPECT_EQ(log.brake_state[n - 1], static_cast<std::uint8_t>(BrakeState::kHolding));
  EXPECT_EQ(sum.brake_slips, 0);
  std::printf("[ hoist ] brake: final l1 - 1.4 = %.2e m\n", log.rope_length[n - 1] - 1.4);
  // The closed brake holds the rope within its stretch, (m1 + m2) g / brake_stiffness = 1.6 mm
  // (measured 0.63 mm).
  const double stretch = (cfg.plant.m1 + cfg.plant.m2) * cfg.plant.g / cfg.hoist.drive.brake_stiffness;
  EXPECT_NEAR(log.rope_length[n - 1], 1.4, stretch + 1e-3);
}

// A speed-commanded hoist parks on its brake and stays parked: the brake's stretch under the
// load is not an error the loop corrects (that would release the brake and close it again).
TEST(HoistSimulation, TheSpeedDriveParksOnItsBrakeWithoutCycling) {
  SimulationConfig cfg = lowering_run();
  cfg.hoist.drive = crane_hoist_drive_preset("industrial_speed", cfg.plant, cfg.hoist.params);
  SimulationLog log(cfg.num_samples(kPeriod));
  TdeLqr ctl;
  const SimulationSummary sum = simulate(cfg, ctl, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
  const std::size_t n = static_cast<std::size_t>(sum.samples);
  int not_holding = 0;
  for (std::size_t k = n - 2500; k < n; ++k)  // the last 5 s
    not_holding += log.brake_state[k] != static_cast<std::uint8_t>(BrakeState::kHolding);
  EXPECT_EQ(not_holding, 0);
  const double stretch = (cfg.plant.m1 + cfg.plant.m2) * cfg.plant.g / cfg.hoist.drive.brake_stiffness;
  EXPECT_NEAR(log.rope_length[n - 1], 1.4, stretch + 1e-3);
}

TEST(HoistSimulation, ChecksNameTheHoistsFields) {
  SimulationConfig cfg = lowering_run();
  cfg.reference.moves[0].rope_length = 2.5;  // beyond max_rope_length 2 m
  ConfigStatus st = cfg.validate();
  EXPECT_EQ(st.field, "reference.moves[0].rope_length");
  EXPECT_NE(st.rule.find("rope range"), std::string::npos) << st.rule;
  cfg = lowering_run();
  cfg.plant.l1 = 0.1;  // below min_rope_length 0.2 m
  EXPECT_EQ(cfg.validate().field, "plant.l1");
  cfg = lowering_run();
  cfg.reference.limits.max_hoist_velocity = std::numeric_limits<double>::infinity();
  cfg.reference.limits.max_hoist_acceleration = std::numeric_limits<double>::infinity();
  st = cfg.validate();
  EXPECT_EQ(st.field, "reference.moves[0].rope_length");
  EXPECT_NE(st.rule.find("max_hoist_velocity"), std::string::npos) << st.rule;
  cfg = lowering_run();
  cfg.hoist.params.min_rope_length = 3.0;  // above max_rope_length
  EXPECT_FALSE(cfg.validate().ok());
  // A fixed-length run does not read the hoist's records.
  SimulationConfig fixed;
  fixed.plant.l1 = 0.1;
  EXPECT_TRUE(fixed.validate().ok()) << fixed.validate().message;
}

TEST(HoistSimulation, TheLoopAllocatesNothing) {
  SimulationConfig cfg = lowering_run();
  cfg.sensors = sensor_preset("industrial");
  cfg.estimator.kind = EstimatorKind::kDifference;
  cfg.hoist.drive = crane_hoist_drive_preset("industrial", cfg.plant, cfg.hoist.params);
  cfg.duration = 2.0;
  SimulationLog log(cfg.num_samples(kPeriod));
  TdeLqr ctl;
  throw_if(check_simulation(cfg, ctl, log.view()));
  ClosedLoop loop(cfg, ctl);
  test_support::AllocationCounter count;
  const SimulationSummary sum = loop.run(log.view(), {});
  EXPECT_EQ(count.count(), 0u);
  EXPECT_EQ(sum.samples, cfg.num_samples(kPeriod));
}

}  // namespace
}  // namespace antisway
