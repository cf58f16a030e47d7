// The sway filter on the issue's jog (+1 m/s x, +0.5 m/s y from 4 s, stop at 12 s, -0.5 m/s x
// from 20 s to 26 s) in a closed loop with the crane plant and the industrial speed drive, on the
// named cranes and on cranes that are not named (docs/operator.md). Prints per crane and mode
// the largest swing angle between 12 and 20 s and the residual after 40 s.
//
//   antisway_sway_filter_jog [feedback_damping]   (the targets: <= 0.02 rad and <= 1e-3 rad)
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../tests/cpp/jog_loop.hpp"
#include "antisway/model/crane_presets.hpp"

using namespace antisway;

namespace {

struct Case {
  std::string name;
  CraneParams crane;
  Vec2 v, a, j;
};

Case preset_case(const std::string& name) {
  const CranePreset p = crane_preset(name);
  return {name, p.params, p.max_velocity, p.max_acceleration, p.max_jerk};
}

// A crane named nowhere: a 3 t workshop crane with a long rope and a light hook.
Case workshop_crane() {
  CraneParams p;
  p.M1 = 900.0;
  p.M2 = 3500.0;
  p.m1 = 60.0;
  p.m2 = 2500.0;
  p.l1 = 14.0;
  p.l2 = 0.6;
  return {"workshop_3t (l1 14 m)", with_scaled_losses(p, 0.01, 0.012), Vec2(1.0, 1.0), Vec2(0.3, 0.3), Vec2(0.5, 0.5)};
}

double feedback_damping = SwayFilterConfig{}.feedback_damping;

void run_case(const Case& c, SwayFilterMode mode, double noise) {
  SwayFilterConfig fc;
  fc.mode = mode;
  fc.feedback_damping = feedback_damping;
  fc.max_velocity = c.v;
  fc.max_acceleration = c.a;
  fc.max_jerk = c.j;
  const ActuatorConfig drive = crane_actuator_preset("industrial_speed", c.crane);
  const jog::Trace tr = jog::run(c.crane, drive, fc, jog::issue_profile(), 60.0, 2, noise);
  std::printf("%-24s %-11s noise %.0e rad: swing 12-20 s %.4f rad, residual 40-60 s %.2e rad%s\n", c.name.c_str(),
              mode == SwayFilterMode::kOpenLoop ? "open_loop" : "closed_loop", noise, jog::largest_swing(tr, 12.0, 20.0),
              jog::largest_swing(tr, 40.0, 60.0), tr.plant_ok ? "" : "  (plant failed)");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) feedback_damping = std::atof(argv[1]);
  const Case cases[] = {preset_case("overhead_10t"), preset_case("gantry_40t"), preset_case("lab"), workshop_crane()};
  for (const Case& c : cases) {
    run_case(c, SwayFilterMode::kOpenLoop, 0.0);
    run_case(c, SwayFilterMode::kClosedLoop, 0.0);
    run_case(c, SwayFilterMode::kClosedLoop, 2e-3);
  }
  return 0;
}
