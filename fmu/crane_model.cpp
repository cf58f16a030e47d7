// antisway_crane.fmu: the plant of eq. 1-2. Each doStep of size h takes `substeps` RK4 steps of
// h / substeps with the force input held, as the library's simulator does, or more when that
// step would exceed the library's largest plant step kMaxPlantStep (then the fewest steps within
// it, ceil(h / kMaxPlantStep), up to the substeps cap: a longer doStep is an error); the
// disturbance is
// the harmonic D(t) of the parameters (evaluated at the RK4 stage times, as in the simulator)
// plus the disturbance input (held over the step).
//
// With hoist.enabled the hook rope length is the seventh coordinate (model/hoist_dynamics.hpp):
// the rope starts at rest at plant.l1, which must lie in the hoist's rope range; the hoist force
// input Fh (positive lengthens the rope; -(m1 + m2) g holds the load) is held over the step as
// the trolley force is, and a step after which the rope is outside [min_rope_length,
// max_rope_length] (past a limit switch) is an error. Without it the fixed-length plant runs,
// as before, and the rope outputs are plant.l1 and 0.
#include <cmath>
#include <cstdint>
#include <optional>

#include "antisway/model/disturbance.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/model/hoist_integrator.hpp"
#include "antisway/model/integrator.hpp"
#include "model.hpp"

namespace antisway::fmu {
namespace {

using detail::AnyConfig;
using detail::ConfigKind;
using hoist::Vec3;

Model build() {
  Model m{"antisway_crane", "antisway crane: 3D overhead crane with a double-pendulum payload (eq. 1-2), RK4",
          {}, {}, 0.002, nullptr};
  add_config_parameters(m, ConfigKind::kCrane, "plant");
  const std::size_t first = m.variables.size();
  add_vector(m, "q0", 6, Causality::kParameter, "", "initial coordinates [x, y (m), th1..th4 (rad)]");
  add_vector(m, "qd0", 6, Causality::kParameter, "", "initial rates [m/s, rad/s]");
  add_vector(m, "disturbance_amplitude", 6, Causality::kParameter, "", "harmonic D_i amplitude [N or N m]");
  add_vector(m, "disturbance_omega", 6, Causality::kParameter, "rad/s", "harmonic D_i angular frequency");
  add_vector(m, "disturbance_phase", 6, Causality::kParameter, "rad", "harmonic D_i phase");
  // The initial state in the ranges Plant accepts (a scenario's); the disturbance finite.
  for (std::size_t i = first; i < m.variables.size(); ++i) {
    const int k = static_cast<int>(i - first);
    m.variables[i].range = k < 6 ? initial_coordinate_range(k) : k < 12 ? initial_rate_range() : Range::finite();
    m.variables[i].rule = m.variables[i].range.describe();
  }
  Variable sub;
  sub.name = "substeps";
  sub.type = VarType::kInteger;
  sub.start = 4.0;
  sub.description = "RK4 steps per doStep (plant step = communicationStepSize / substeps), or more: "
                    "the fewest within the largest plant step, 0.01 s";
  sub.range = Range::closed(1.0, 10000.0);
  sub.rule = "an integer in [1, 10000]";
  m.variables.push_back(sub);
  add_vector(m, "force", 2, Causality::kInput, "N", "trolley force [Fx, Fy], held over the step");
  add_vector(m, "disturbance", 6, Causality::kInput, "", "added to D(t), held over the step");
  add_vector(m, "q", 6, Causality::kOutput, "", "coordinates [x, y (m), th1..th4 (rad)]");
  add_vector(m, "qd", 6, Causality::kOutput, "", "rates [m/s, rad/s]");
  add_vector(m, "hook", 3, Causality::kOutput, "m", "hook position (z up, 0 at the trolley)");
  add_vector(m, "payload", 3, Causality::kOutput, "m", "payload position (z up, 0 at the trolley)");
  add_hoist_parameters(m, "the hook rope length is a coordinate (7-DOF plant, hoist_force input); false: a fixed "
                          "rope of plant.l1");
  add_scalar(m, "hoist_force", VarType::kReal, Causality::kInput, "N",
             "hoist force Fh along the rope, positive lengthens it (-(m1 + m2) g holds the load), held over the step");
  add_scalar(m, "rope_length", VarType::kReal, Causality::kOutput, "m", "hook rope length l1");
  add_scalar(m, "rope_rate", VarType::kReal, Causality::kOutput, "m/s", "its rate, positive lowers");
  return m;
}

// The slot of the HoistParams among the model's configurations (after the crane's).
constexpr std::size_t kHoistSlot = 1;

class CraneInstance final : public Instance {
 public:
  std::string initialize(std::vector<double>& v, double start_time) override {
    const Model& m = crane_model();
    AnyConfig cfg(ConfigKind::kCrane);
    if (std::string e = load_config(m, 0, v, cfg); !e.empty()) return e;
    params_ = cfg.as<CraneParams>();
    const std::size_t q0 = vr_of(m, "q0[0]"), qd0 = vr_of(m, "qd0[0]");
    const std::size_t amp = vr_of(m, "disturbance_amplitude[0]"), om = vr_of(m, "disturbance_omega[0]"),
                      ph = vr_of(m, "disturbance_phase[0]");
    Vec6 a, w, p;
    for (int i = 0; i < 6; ++i) {
      state_.q[i] = v[q0 + i];
      state_.qd[i] = v[qd0 + i];
      a[i] = v[amp + i];
      w[i] = v[om + i];
      p[i] = v[ph + i];
    }
    if (const ConfigStatus s = check_initial_state(state_); !s.ok()) return s.message;  // also checked on a set
    harmonic_ = Disturbance::harmonic(a, w, p);
    evaluator_.reset();
    if (ConfigStatus s = harmonic_.validate(); !s.ok()) return s.message;
    substeps_ = static_cast<int>(v[vr_of(m, "substeps")]);
    max_substeps_ = static_cast<int>(m.variables[vr_of(m, "substeps")].range.hi);
    vr_force_ = vr_of(m, "force[0]");
    vr_dist_ = vr_of(m, "disturbance[0]");
    vr_q_ = vr_of(m, "q[0]");
    vr_qd_ = vr_of(m, "qd[0]");
    vr_hook_ = vr_of(m, "hook[0]");
    vr_payload_ = vr_of(m, "payload[0]");
    vr_hoist_force_ = vr_of(m, "hoist_force");
    vr_rope_ = vr_of(m, "rope_length");
    vr_rope_rate_ = vr_of(m, "rope_rate");
    if (std::string e = initialize_hoist(v); !e.empty()) return e;
    (void)start_time;
    publish(v);
    return {};
  }

  // With the hoist: its parameters, and the rope at rest at plant.l1, within the rope range.
  std::string initialize_hoist(const std::vector<double>& v) {
    const Model& m = crane_model();
    hoisting_ = v[vr_of(m, "hoist.enabled")] != 0.0;
    if (!hoisting_) return {};
    AnyConfig cfg(ConfigKind::kHoist);
    if (std::string e = load_config(m, kHoistSlot, v, cfg); !e.empty()) return e;
    hoist_ = cfg.as<HoistParams>();
    if (!(params_.l1 >= hoist_.min_rope_length && params_.l1 <= hoist_.max_rope_length))
      return "plant.l1 must be within the hoist's rope range [" + format_value(hoist_.min_rope_length) + ", " +
             format_value(hoist_.max_rope_length) + "] m (got " + format_value(params_.l1) + ")";
    state7_.q << state_.q, params_.l1;
    state7_.qd << state_.qd, 0.0;
    return {};
  }

  // The outputs at the current state (after initialisation and after every step).
  void publish(std::vector<double>& v) {
    if (hoisting_) {  // the six fixed-length coordinates, and the body positions with the current rope
      state_.q = state7_.q.head<6>();
      state_.qd = state7_.qd.head<6>();
      params_.l1 = state7_.q[hoist::kL1];
    }
    v[vr_rope_] = params_.l1;
    v[vr_rope_rate_] = hoisting_ ? state7_.qd[hoist::kL1] : 0.0;
    const BodyPositions b = body_positions(params_, state_.q);
    for (int i = 0; i < 6; ++i) {
      v[vr_q_ + i] = state_.q[i];
      v[vr_qd_ + i] = state_.qd[i];
    }
    for (int i = 0; i < 3; ++i) {
      v[vr_hook_ + i] = b.hook[i];
      v[vr_payload_ + i] = b.payload[i];
    }
  }

  std::string do_step(std::vector<double>& v, double t, double h, std::string&) override {
    const Vec2 force(v[vr_force_], v[vr_force_ + 1]);
    Vec6 extra;
    for (int i = 0; i < 6; ++i) extra[i] = v[vr_dist_ + i];
    const int steps = steps_for(h);
    if (steps < 0)
      return "communicationStepSize " + format_value(h) + " s needs more than " + std::to_string(max_substeps_) +
             " RK4 steps of at most " + format_value(kMaxPlantStep) + " s (the largest plant step): use a step of "
             "at most " + format_value(max_substeps_ * kMaxPlantStep) + " s";
    const double dt = h / steps;
    // The harmonic at the stage times as the native simulator evaluates it (DisturbanceEvaluator
    // for period h, communication point t = k h), so a co-simulation reproduces its logs.
    if (!evaluator_ || evaluator_h_ != h) {
      evaluator_.emplace(harmonic_, h, steps);
      evaluator_h_ = h;
    }
    const std::int64_t k = std::llround(t / h);
    const Vec3 f3(force[0], force[1], v[vr_hoist_force_]);
    for (int j = 0; j < steps; ++j) {
      const double tj = t + j * dt;
      auto disturbance_at = [&](double tau) -> Vec6 { return evaluator_->at(tau, k) + extra; };
      const DynamicsStatus s = hoisting_ ? hoist::rk4_step(params_, hoist_, state7_, tj, dt, f3, disturbance_at)
                                         : rk4_step(params_, state_, tj, dt, force, disturbance_at);
      if (s != DynamicsStatus::kOk)
        return "plant step failed at t = " + format_value(tj) + " s: " + to_string(s);
      if (hoisting_) {
        if (std::string e = rope_error(tj + dt); !e.empty()) return e;
      }
    }
    publish(v);
    return {};
  }

 private:
  // RK4 steps for a doStep of h: substeps, or the fewest whose step is within kMaxPlantStep; -1
  // beyond the substeps cap.
  int steps_for(double h) const noexcept {
    if (h / substeps_ <= kMaxPlantStep) return substeps_;
    const double fewest = std::ceil(h / kMaxPlantStep);
    if (!(fewest <= max_substeps_)) return -1;
    int n = static_cast<int>(fewest);
    while (h / n > kMaxPlantStep && n < max_substeps_) ++n;  // the rounding of h / kMaxPlantStep
    return h / n <= kMaxPlantStep ? n : -1;
  }

  // A rope past a limit switch of the hoist (or not finite) is an error; "" otherwise.
  std::string rope_error(double t) const {
    const double l = state7_.q[hoist::kL1];
    if (l >= hoist_.min_rope_length && l <= hoist_.max_rope_length) return {};
    return "the rope length " + format_value(l) + " m left the hoist's rope range [" +
           format_value(hoist_.min_rope_length) + ", " + format_value(hoist_.max_rope_length) + "] m at t = " +
           format_value(t) + " s";
  }

  CraneParams params_;
  State state_;
  bool hoisting_ = false;
  HoistParams hoist_;
  hoist::HoistState state7_;
  std::size_t vr_hoist_force_ = 0, vr_rope_ = 0, vr_rope_rate_ = 0;
  Disturbance harmonic_;
  std::optional<DisturbanceEvaluator> evaluator_;  // made at the first step, for its step size
  double evaluator_h_ = 0.0;
  int substeps_ = 4, max_substeps_ = 4;
  std::size_t vr_force_ = 0, vr_dist_ = 0, vr_q_ = 0, vr_qd_ = 0, vr_hook_ = 0, vr_payload_ = 0;
};

}  // namespace

const Model& crane_model() {
  static const Model m = [] {
    Model b = build();
    assign_value_references(b);
    b.make = []() -> std::unique_ptr<Instance> { return std::make_unique<CraneInstance>(); };
    return b;
  }();
  return m;
}

}  // namespace antisway::fmu
