// The hoist position loop's report of a rope reading it cannot use: a length no rope has (NaN,
// +-inf, <= 0, beyond 1000 m) holds the last command, and the command says so (status) and the
// loop counts it, in the C++ class and through the C ABI. Before, the held command looked like
// one computed from the reading, and nothing counted the dropouts.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "antisway/antisway.h"
#include "antisway/control/hoist_loop.hpp"

namespace {

using antisway::DriveMode;
using antisway::HoistCommand;
using antisway::HoistLoop;
using antisway::HoistLoopStatus;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kBadLengths[] = {kNaN, kInf, -kInf, 0.0, -5.0, 1000.5, 1e300};

HoistLoop make_loop(DriveMode mode) {
  return HoistLoop(antisway::HoistLoopConfig{}, antisway::CraneParams{}, antisway::HoistParams{}, mode, 0.002);
}

TEST(HoistLoop, ARopeDropoutHoldsTheCommandAndSaysSoAndIsCounted) {
  for (const DriveMode mode : {DriveMode::kForce, DriveMode::kSpeed}) {
    HoistLoop loop = make_loop(mode);
    const antisway::HoistSample r{1.0, 0.05, 0.0};
    const HoistCommand good = loop.update(r, 0.99, 0.05, true);
    EXPECT_EQ(good.status, HoistLoopStatus::kOk);
    EXPECT_EQ(loop.dropouts(), 0u);
    std::uint64_t n = 0;
    for (const double length : kBadLengths) {
      const HoistCommand held = loop.update(r, length, 0.05, true);
      EXPECT_EQ(held.status, HoistLoopStatus::kLengthDropout) << length;
      EXPECT_EQ(held.value, good.value) << length;
      EXPECT_EQ(held.intended_speed, good.intended_speed) << length;
      EXPECT_EQ(loop.dropouts(), ++n) << length;
    }
    // the last length of the range is a reading; a good one after the dropouts is used again
    EXPECT_EQ(loop.update(r, 1000.0, 0.05, true).status, HoistLoopStatus::kOk);
    EXPECT_EQ(loop.update(r, 0.99, 0.05, true).status, HoistLoopStatus::kOk);
    EXPECT_EQ(loop.dropouts(), n);
  }
}

// reset() is the state after construction: a dropout right after it holds what a new loop holds
// (nothing), not the previous run's last command, so a run again after reset() is the same run.
TEST(HoistLoop, ResetForgetsTheHeldCommandAndTheCount) {
  for (const DriveMode mode : {DriveMode::kForce, DriveMode::kSpeed}) {
    HoistLoop fresh = make_loop(mode), reused = make_loop(mode);
    const antisway::HoistSample r{1.0, 0.05, 0.2};
    reused.update(r, 0.9, 0.0, true);
    reused.update(r, kNaN, 0.0, true);
    reused.reset();
    EXPECT_EQ(reused.dropouts(), 0u);
    const HoistCommand a = fresh.update(r, kNaN, 0.0, true), b = reused.update(r, kNaN, 0.0, true);
    EXPECT_EQ(a.value, b.value);
    EXPECT_EQ(a.intended_speed, b.intended_speed);
    for (int k = 0; k < 50; ++k) {
      const double length = 0.9 + 0.001 * k;
      EXPECT_EQ(fresh.update(r, length, 0.01, true).value, reused.update(r, length, 0.01, true).value) << k;
    }
  }
}

TEST(HoistLoop, TheCApiCountsTheDropoutsTheLoopHeldTheCommandFor) {
  char msg[256];
  as_hoist_loop* loop = nullptr;
  ASSERT_EQ(as_hoist_loop_create(nullptr, nullptr, nullptr, AS_HOIST_FORCE, 0.002, &loop, msg, sizeof msg), AS_OK) << msg;
  EXPECT_GE(as_abi_minor_version(), 5);
  const as_hoist_sample r{1.0, 0.0, 0.0};
  as_hoist_command out{};
  std::uint64_t count = 99;
  ASSERT_EQ(as_hoist_loop_dropouts(loop, &count), AS_OK);
  EXPECT_EQ(count, 0u);
  ASSERT_EQ(as_hoist_loop_update(loop, &r, 1.0, 0.0, 1, &out), AS_OK);
  std::uint64_t n = 0;
  for (const double length : kBadLengths) {
    ASSERT_EQ(as_hoist_loop_update(loop, &r, length, 0.0, 1, &out), AS_OK);
    ASSERT_EQ(as_hoist_loop_dropouts(loop, &count), AS_OK);
    EXPECT_EQ(count, ++n) << length;
  }
  ASSERT_EQ(as_hoist_loop_update(loop, &r, 1.0, 0.0, 1, &out), AS_OK);
  ASSERT_EQ(as_hoist_loop_dropouts(loop, &count), AS_OK);
  EXPECT_EQ(count, n);
  ASSERT_EQ(as_hoist_loop_reset(loop), AS_OK);
  ASSERT_EQ(as_hoist_loop_dropouts(loop, &count), AS_OK);
  EXPECT_EQ(count, 0u);
  EXPECT_EQ(as_hoist_loop_dropouts(nullptr, &count), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_hoist_loop_dropouts(loop, nullptr), AS_NULL_ARGUMENT);
  as_hoist_loop_destroy(loop);
}

}  // namespace
