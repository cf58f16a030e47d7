#include "antisway/model/crane_presets.hpp"

#include <cmath>
#include <limits>

#include "antisway/core/config.hpp"

namespace antisway {
namespace {

// Table 1's moving masses (x: M1 + m1 + m2, y: M2 + m1 + m2) and pendulum inertias, the units
// in which its assumed losses are restated per kg and per kg m^2.
constexpr double kLabMassX = 25.0, kLabMassY = 45.0;
constexpr double kLabHookInertia = 10.0, kLabPayloadInertia = 0.2;
// Drive sizing margin over what the standard move needs (a rule of thumb: docs/cranes.md).
constexpr double kDriveMargin = 1.5;

void set_rated_force(CranePreset& c) {
  const CraneParams& p = c.params;
  const double mass[2] = {p.M1 + p.m1 + p.m2, p.M2 + p.m1 + p.m2}, friction[2] = {p.f_rx, p.f_ry};
  for (int i = 0; i < 2; ++i) c.rated_force[i] = kDriveMargin * (mass[i] * c.max_acceleration[i] + friction[i]);
}

CranePreset lab() {
  CranePreset c;
  c.name = "lab";
  c.description = "The paper's laboratory crane (Table 1): 15/35 kg trolley/bridge, 5 kg hook, 5 kg payload, "
                  "l1 = 1 m, l2 = 0.2 m; the Table 1 move (3, 3) m in 30/20 s.";
  c.goal = Vec2(3.0, 3.0);
  c.travel_time = Vec2(30.0, 20.0);
  c.q0 << 0.0, 0.0, 0.052, 0.052, 0.052, 0.052;
  c.duration = 50.0;
  // The smallest round values above the peaks of the Table 1 quintic (0.28 m/s, 0.043 m/s^2,
  // 0.023 m/s^3 on y).
  c.max_velocity = Vec2::Constant(0.3);
  c.max_acceleration = Vec2::Constant(0.05);
  c.max_jerk = Vec2::Constant(0.025);
  c.rated_load = 10.0;
  set_rated_force(c);
  return c;
}

CranePreset overhead_10t() {
  CranePreset c;
  c.name = "overhead_10t";
  c.description = "Industrial double-girder bridge crane, 10 t rated load, at half load: 2 t trolley, 8 t bridge, "
                  "0.2 t hook, 5 t payload, l1 = 8 m, l2 = 1 m; a 10 m x 5 m move at 1 m/s, 0.3 m/s^2.";
  CraneParams p;
  p.M1 = 2000.0;
  p.M2 = 8000.0;
  p.m1 = 200.0;
  p.m2 = 5000.0;
  p.l1 = 8.0;
  p.l2 = 1.0;
  c.params = with_scaled_losses(p, 0.01, 0.01);  // steel wheels on rails, both axes
  c.goal = Vec2(10.0, 5.0);
  c.duration = 60.0;
  c.max_velocity = Vec2::Constant(1.0);
  c.max_acceleration = Vec2::Constant(0.3);
  c.max_jerk = Vec2::Constant(0.5);
  c.rated_load = 10000.0;
  set_rated_force(c);
  return c;
}

CranePreset gantry_40t() {
  CranePreset c;
  c.name = "gantry_40t";
  c.description = "Rubber-tyred container gantry (RTG), 40 t under the spreader: 25 t trolley, 150 t gantry, "
                  "9.5 t spreader, a 30.48 t 40' container, l1 = 12 m, l2 = 1.3 m; a 20 m x 12 m move at "
                  "1.17/0.42 m/s.";
  CraneParams p;
  p.M1 = 25000.0;
  p.M2 = 150000.0;
  p.m1 = 9500.0;
  p.m2 = 30480.0;
  p.l1 = 12.0;
  p.l2 = 1.3;
  c.params = with_scaled_losses(p, 0.01, 0.015);  // trolley on rails, gantry on rubber tyres
  c.goal = Vec2(20.0, 12.0);
  c.duration = 80.0;
  // Trolley 70 m/min, gantry 25 m/min at full load; acceleration time v / a = 3.33 s and
  // acceleration ramp a / j = 0.6 s as on the bridge crane.
  c.max_velocity = Vec2(70.0 / 60.0, 25.0 / 60.0);
  c.max_acceleration = c.max_velocity / (10.0 / 3.0);
  c.max_jerk = c.max_acceleration / 0.6;
  c.rated_load = 40000.0;
  set_rated_force(c);
  return c;
}

}  // namespace

CraneParams with_scaled_losses(CraneParams p, double friction_fraction_x, double friction_fraction_y) {
  const CraneParams lab;
  const double mx = p.M1 + p.m1 + p.m2, my = p.M2 + p.m1 + p.m2;
  const double hook = (p.m1 + p.m2) * p.l1 * p.l1, payload = p.m2 * p.l2 * p.l2;
  p.f_rx = friction_fraction_x * mx * p.g;
  p.f_ry = friction_fraction_y * my * p.g;
  p.k_rx = lab.k_rx * mx / kLabMassX;
  p.k_ry = lab.k_ry * my / kLabMassY;
  // Each stage keeps the lab's damping ratio d / (I w): d scales with its inertia I and its
  // pendulum frequency w = sqrt(g / l).
  const double hook_rate = std::sqrt(lab.l1 / p.l1), payload_rate = std::sqrt(lab.l2 / p.l2);
  p.d_1 = lab.d_1 * hook / kLabHookInertia * hook_rate;
  p.d_2 = lab.d_2 * hook / kLabHookInertia * hook_rate;
  p.d_3 = lab.d_3 * payload / kLabPayloadInertia * payload_rate;
  p.d_4 = lab.d_4 * payload / kLabPayloadInertia * payload_rate;
  p.throw_if_invalid();  // a fraction below 0, NaN or so large that the friction is not finite
  return p;
}

const std::vector<std::string>& crane_preset_names() {
  static const std::vector<std::string> names{"lab", "overhead_10t", "gantry_40t"};
  return names;
}

CranePreset crane_preset(const std::string& name) {
  if (name == "lab") return lab();
  if (name == "overhead_10t") return overhead_10t();
  if (name == "gantry_40t") return gantry_40t();
  std::string all;
  for (const auto& n : crane_preset_names()) all += (all.empty() ? "'" : ", '") + n + "'";
  throw ConfigError(ConfigStatus::sentence("CraneParams", "preset", "must be one of " + all + " (got '" + name + "')"));
}

}  // namespace antisway
