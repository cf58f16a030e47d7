// Closed loop on the hoisting plant: each trolley law while the rope is lowered during the move,
// scheduled on the measured rope length (the controllers of this library with a rope range),
// against (a) the same law designed for the start length with no length measurement, (b) the
// law rebuilt at the measured length every 0.5 m of rope (its history and shaper buffer lost),
// and (c) the same move on a rope held at the end length (no hoisting).
//
// The plant is the 7-DOF hoisting crane (hoist::forward_dynamics, RK4, 4 substeps per control
// period); the hoist follows a HoistReference through a position loop of this harness (PD with
// gravity and friction feed-forward), not a library component. Sensing is exact (no estimator).
//
//   antisway_rope_schedule            prints one line per case, law and variant
//   benchmarks/rope_schedule.sh       builds and runs it
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/design.hpp"
#include "antisway/control/hoist_reference.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/model/crane_presets.hpp"
#include "antisway/model/disturbance.hpp"
#include "antisway/model/hoist_dynamics.hpp"

namespace {

using namespace antisway;
using hoist::Vec3;
using hoist::Vec7;

constexpr double kT = 0.002;
constexpr int kSubsteps = 4;
constexpr double kWindow = 5.0;  // the residual window of the project's metrics [s]
constexpr double kRebuildStep = 0.5;  // [m] of rope between rebuilds, variant (b)

struct Case {
  std::string name;
  CraneParams plant;
  HoistParams hoist;
  HoistLimits hoist_limits;
  ReferenceLimits limits;
  Vec2 goal, travel_time;
  Vec6 q0 = Vec6::Zero();
  double l_start = 0.0, l_end = 0.0, duration = 0.0;
  bool harmonic = false;
};

enum class Law { kTdeLqr, kZvdPd, kAsmcTde };
enum class Variant { kScheduled, kFixed, kRebuild, kStatic };
const char* name(Law l) { return l == Law::kTdeLqr ? "tde_lqr" : l == Law::kZvdPd ? "zvd_pd" : "asmc_tde"; }
const char* name(Variant v) {
  switch (v) {
    case Variant::kScheduled: return "scheduled";
    case Variant::kFixed: return "fixed_nominal";
    case Variant::kRebuild: return "rebuild_0.5m";
    case Variant::kStatic: return "static_end";
  }
  return "";
}

// The paper's crane, Scenario 1 (Table 1's move, 0.052 rad initial angles, the harmonic
// disturbance), the rope lowered 0.6 -> 1.4 m at 0.08 m/s, 0.1 m/s^2.
Case paper_case() {
  Case c;
  c.name = "lab_scenario1";
  c.plant.l1 = 0.6;
  c.hoist.min_rope_length = 0.2;
  c.hoist.max_rope_length = 2.0;
  c.hoist_limits.max_hoist_velocity = 0.08;
  c.hoist_limits.max_hoist_acceleration = 0.1;
  c.goal = Vec2(3.0, 3.0);
  c.travel_time = Vec2(30.0, 20.0);
  c.q0 << 0.0, 0.0, 0.052, 0.052, 0.052, 0.052;
  c.l_start = 0.6;
  c.l_end = 1.4;
  c.duration = 50.0;
  c.harmonic = true;
  return c;
}

// overhead_10t's standard move (10 m x 5 m within its limits), lowered 2 -> 6 m at 0.2 m/s,
// 0.2 m/s^2; a hoist of rope range 1 .. 12 m, drum inertia a fifth of the hoisted mass.
Case overhead_case() {
  const CranePreset preset = crane_preset("overhead_10t");
  Case c;
  c.name = "overhead_10t";
  c.plant = preset.params;
  c.plant.l1 = 2.0;
  const double hoisted = c.plant.m1 + c.plant.m2;
  c.hoist.drum_inertia = 0.2 * hoisted;
  c.hoist.f_rh = 0.01 * hoisted * c.plant.g;
  c.hoist.eps_h = 0.01;
  c.hoist.d_h = 0.0;
  c.hoist.min_rope_length = 1.0;
  c.hoist.max_rope_length = 12.0;
  c.hoist_limits.max_hoist_velocity = 0.2;
  c.hoist_limits.max_hoist_acceleration = 0.2;
  c.limits.max_velocity = preset.max_velocity;
  c.limits.max_acceleration = preset.max_acceleration;
  c.limits.max_jerk = preset.max_jerk;
  c.goal = preset.goal;
  c.travel_time = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  c.l_start = 2.0;
  c.l_end = 6.0;
  c.duration = preset.duration;
  return c;
}

// The law designed (design_controllers) for the crane with hook rope l_design; with a range,
// scheduled over the hoist's rope range.
std::unique_ptr<Controller> make_law(Law law, const Case& c, const ControllerDesign& d, double l_design, bool ranged) {
  const Vec2 range = ranged ? Vec2(c.hoist.min_rope_length, c.hoist.max_rope_length) : Vec2::Zero();
  CraneParams nominal = c.plant;
  nominal.l1 = l_design;
  switch (law) {
    case Law::kTdeLqr: {
      TdeLqrConfig k = d.tde_lqr;
      k.nominal = nominal;
      k.rope_range = range;
      return std::make_unique<TdeLqr>(k);
    }
    case Law::kZvdPd: {
      ShapedPdConfig k = d.shaped_pd;
      k.nominal = nominal;
      k.shaper.kind = ShaperKind::kZvd;
      k.shaper.rope_range = range;
      return std::make_unique<ShapedPd>(k);
    }
    case Law::kAsmcTde: {
      SlidingModeConfig k = d.asmc_tde;
      k.nominal = nominal;
      return std::make_unique<AsmcTde>(k);
    }
  }
  return nullptr;
}

// The hoist's position loop (this harness's): PD at 10 rad/s, critically damped, on the rope
// length, with the hoisted weight, the hoist friction and the reference acceleration fed forward.
double hoist_force(const Case& c, const HoistSample& h, const Vec7& q, const Vec7& qd) {
  constexpr double w = 10.0;
  const double m = c.plant.m1 + c.plant.m2 + c.hoist.drum_inertia;
  const double fb = h.acc + 2.0 * w * (h.rate - qd[6]) + w * w * (h.length - q[6]);
  const double friction = c.hoist.f_rh * std::tanh(qd[6] / c.hoist.eps_h) + c.hoist.d_h * qd[6];
  return m * fb + hoist::gravity(c.plant, q)[6] + friction;
}

struct Result {
  double residual_swing = 0.0, payload_error = 0.0, rope_error = 0.0;
  Vec2 max_step = Vec2::Zero();
  int rebuilds = 0;
  bool ok = true;
};

Vec2 payload_xy(const CraneParams& p, const Vec7& q) {
  const double l1 = q[6];
  return Vec2(q[0] + l1 * std::sin(q[2]) * std::cos(q[3]) + p.l2 * std::sin(q[4]) * std::cos(q[5]),
              q[1] + l1 * std::sin(q[3]) + p.l2 * std::sin(q[5]));
}

void rk4(const Case& c, const Disturbance& dist, std::int64_t k, double t0, const Vec3& F, Vec7& q, Vec7& qd,
         bool& ok) {
  const double h = kT / kSubsteps;
  auto f = [&](double t, const Vec7& x, const Vec7& v, Vec7& a) {
    Vec7 D = Vec7::Zero();
    if (c.harmonic) D.head<6>() = dist.at(t, k);
    if (hoist::forward_dynamics(c.plant, c.hoist, x, v, F, D, a) != DynamicsStatus::kOk) ok = false;
  };
  for (int s = 0; s < kSubsteps && ok; ++s) {
    const double t = t0 + s * h;
    Vec7 a1, a2, a3, a4;
    f(t, q, qd, a1);
    f(t + h / 2, q + h / 2 * qd, qd + h / 2 * a1, a2);
    f(t + h / 2, q + h / 2 * (qd + h / 2 * a1), qd + h / 2 * a2, a3);
    f(t + h, q + h * (qd + h / 2 * a2), qd + h * a3, a4);
    q += h * qd + h * h / 6 * (a1 + a2 + a3);
    qd += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
}

Result simulate(const Case& c, Law law, Variant v) {
  const bool hoisting = v != Variant::kStatic;
  const double l0 = hoisting ? c.l_start : c.l_end;
  CraneParams design_crane = c.plant;
  design_crane.l1 = c.l_start;  // every variant's gains from the start length's design rule
  const ControllerDesign d = design_controllers(design_crane, kT);
  double l_design = l0;
  std::unique_ptr<Controller> ctrl = make_law(law, c, d, l_design, v == Variant::kScheduled);
  OnlineReference ref(c.limits);
  ref.reset(Vec2::Zero(), 0.0);
  if (std::isfinite(c.travel_time[0])) ref.set_goal(c.goal, 0.0, c.travel_time);
  else ref.set_goal(c.goal, 0.0);
  HoistReference href(c.hoist, c.hoist_limits);
  href.reset(l0, 0.0);
  if (hoisting) href.set_goal(c.l_end, 0.0);
  const Disturbance dist = c.harmonic ? Disturbance::paper_harmonic() : Disturbance{};
  Vec7 q = Vec7::Zero(), qd = Vec7::Zero();
  q.head<6>() = c.q0;
  q[6] = l0;
  Result res;
  Vec2 prev = Vec2::Zero();
  ControlOutput out;
  const std::int64_t n = static_cast<std::int64_t>(std::llround(c.duration / kT));
  for (std::int64_t k = 0; k <= n && res.ok; ++k) {
    const double t = k * kT;
    if (v == Variant::kRebuild && std::abs(q[6] - l_design) >= kRebuildStep) {
      l_design = q[6];
      ctrl = make_law(law, c, d, l_design, false);
      ++res.rebuilds;
    }
    Measurement m;
    m.q = q.head<6>();
    m.qd = qd.head<6>();
    if (v == Variant::kScheduled) {
      m.rope_length = q[6];
      m.rope_rate = qd[6];
    }
    ctrl->update(m, ref.sample(t), t, out);
    if (k > 0) res.max_step = res.max_step.cwiseMax((out.force - prev).cwiseAbs());
    prev = out.force;
    if (t >= c.duration - kWindow) {
      res.residual_swing = std::max({res.residual_swing, std::abs(q[4]), std::abs(q[5])});
      res.payload_error = std::max(res.payload_error, (payload_xy(c.plant, q) - c.goal).norm());
    }
    if (k == n) break;
    const Vec3 F(out.force[0], out.force[1], hoist_force(c, href.sample(t), q, qd));
    rk4(c, dist, k, t, F, q, qd, res.ok);
  }
  res.rope_error = std::abs(q[6] - c.l_end);
  return res;
}

}  // namespace

int main() {
  std::printf("%-14s %-9s %-14s %12s %12s %10s %12s %12s %8s\n", "case", "law", "variant", "residual_rad",
              "payload_m", "rope_m", "step_x_N", "step_y_N", "rebuilds");
  for (const Case& c : {paper_case(), overhead_case()})
    for (Law law : {Law::kTdeLqr, Law::kZvdPd, Law::kAsmcTde})
      for (Variant v : {Variant::kScheduled, Variant::kFixed, Variant::kRebuild, Variant::kStatic}) {
        const Result r = simulate(c, law, v);
        std::printf("%-14s %-9s %-14s %12.3e %12.3e %10.2e %12.4g %12.4g %8d%s\n", c.name.c_str(), name(law), name(v),
                    r.residual_swing, r.payload_error, r.rope_error, r.max_step[0], r.max_step[1], r.rebuilds,
                    r.ok ? "" : "  (plant failed)");
      }
  return 0;
}
