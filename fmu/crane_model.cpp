// antisway_crane.fmu: the plant of eq. 1-2. Each doStep of size h takes `substeps` RK4 steps of
// h / substeps with the force input held, as the library's simulator does; the disturbance is
// the harmonic D(t) of the parameters (evaluated at the RK4 stage times, as in the simulator)
// plus the disturbance input (held over the step).
#include <cmath>
#include <cstdint>
#include <optional>

#include "antisway/model/disturbance.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/model/integrator.hpp"
#include "model.hpp"

namespace antisway::fmu {
namespace {

using detail::AnyConfig;
using detail::ConfigKind;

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
  for (std::size_t i = first; i < m.variables.size(); ++i) {
    m.variables[i].range = Range::finite();
    m.variables[i].rule = m.variables[i].range.describe();
  }
  Variable sub;
  sub.name = "substeps";
  sub.type = VarType::kInteger;
  sub.start = 4.0;
  sub.description = "RK4 steps per doStep (plant step = communicationStepSize / substeps)";
  sub.range = Range::closed(1.0, 10000.0);
  sub.rule = "an integer in [1, 10000]";
  m.variables.push_back(sub);
  add_vector(m, "force", 2, Causality::kInput, "N", "trolley force [Fx, Fy], held over the step");
  add_vector(m, "disturbance", 6, Causality::kInput, "", "added to D(t), held over the step");
  add_vector(m, "q", 6, Causality::kOutput, "", "coordinates [x, y (m), th1..th4 (rad)]");
  add_vector(m, "qd", 6, Causality::kOutput, "", "rates [m/s, rad/s]");
  add_vector(m, "hook", 3, Causality::kOutput, "m", "hook position (z up, 0 at the trolley)");
  add_vector(m, "payload", 3, Causality::kOutput, "m", "payload position (z up, 0 at the trolley)");
  return m;
}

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
    harmonic_ = Disturbance::harmonic(a, w, p);
    evaluator_.reset();
    if (ConfigStatus s = harmonic_.validate(); !s.ok()) return s.message;
    substeps_ = static_cast<int>(v[vr_of(m, "substeps")]);
    vr_force_ = vr_of(m, "force[0]");
    vr_dist_ = vr_of(m, "disturbance[0]");
    vr_q_ = vr_of(m, "q[0]");
    vr_qd_ = vr_of(m, "qd[0]");
    vr_hook_ = vr_of(m, "hook[0]");
    vr_payload_ = vr_of(m, "payload[0]");
    (void)start_time;
    publish(v);
    return {};
  }

  // The outputs at the current state (after initialisation and after every step).
  void publish(std::vector<double>& v) const {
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

  std::string do_step(std::vector<double>& v, double t, double h) override {
    const Vec2 force(v[vr_force_], v[vr_force_ + 1]);
    Vec6 extra;
    for (int i = 0; i < 6; ++i) extra[i] = v[vr_dist_ + i];
    const double dt = h / substeps_;
    // The harmonic at the stage times as the native simulator evaluates it (DisturbanceEvaluator
    // for period h, communication point t = k h), so a co-simulation reproduces its logs.
    if (!evaluator_ || evaluator_h_ != h) {
      evaluator_.emplace(harmonic_, h, substeps_);
      evaluator_h_ = h;
    }
    const std::int64_t k = std::llround(t / h);
    for (int j = 0; j < substeps_; ++j) {
      const double tj = t + j * dt;
      const DynamicsStatus s = rk4_step(params_, state_, tj, dt, force, [&](double tau) -> Vec6 {
        return evaluator_->at(tau, k) + extra;
      });
      if (s != DynamicsStatus::kOk)
        return "plant step failed at t = " + format_value(tj) + " s: " + to_string(s);
    }
    publish(v);
    return {};
  }

 private:
  CraneParams params_;
  State state_;
  Disturbance harmonic_;
  std::optional<DisturbanceEvaluator> evaluator_;  // made at the first step, for its step size
  double evaluator_h_ = 0.0;
  int substeps_ = 4;
  std::size_t vr_force_ = 0, vr_dist_ = 0, vr_q_ = 0, vr_qd_ = 0, vr_hook_ = 0, vr_payload_ = 0;
};

}  // namespace

const Model& crane_model() {
  static const Model m = [] {
    Model b = build();
    b.make = []() -> std::unique_ptr<Instance> { return std::make_unique<CraneInstance>(); };
    return b;
  }();
  return m;
}

}  // namespace antisway::fmu
