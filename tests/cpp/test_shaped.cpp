// The laws that shape their own reference (control/shaped.hpp): an operator stop is followed
// unshaped, braking at the limits and moving back.
#include <gtest/gtest.h>

#include "antisway/control/design.hpp"
#include "antisway/control/shaped.hpp"
#include "stop_outcome.hpp"

namespace antisway {
namespace {

TEST(ShapedPd, AnOperatorStopIsFollowedUnshapedWithTheMoveBack) {
  // ZVD-PD shaped the stop's braking like any reference and trailed it by the shaper's delay
  // (2.4x-3.1x the braking distance at the limits). Braking from the shaped motion it tracked,
  // then the move back that cancels the braking's slow swing, both unshaped, keep the travel
  // within 1.1x and the swing below 5e-3 rad from 10 s after the stop on.
  const CranePreset p = crane_preset("overhead_10t");
  for (double fraction : {1.0, 0.6}) {
    const SimulationConfig c = test_support::industrial_stop_run(p, "industrial", fraction);
    ShapedPdConfig cfg = design_controllers(p.params, 0.002, c.actuator).shaped_pd;
    cfg.shaper.kind = ShaperKind::kZvd;
    ShapedPd ctl(cfg);
    const test_support::StopOutcome o = test_support::operator_stop(p, c, ctl, fraction);
    ASSERT_TRUE(o.completed) << fraction;
    EXPECT_LE(o.travel_ratio, 1.1) << fraction;
    EXPECT_LT(o.swing_after, 5e-3) << fraction;
  }
}

}  // namespace
}  // namespace antisway
