#include "antisway/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "antisway/integrator.hpp"

namespace antisway {
namespace {

template <int N>
void put(double* dst, std::int64_t row, const Eigen::Matrix<double, N, 1>& v) noexcept {
  if (!dst) return;
  for (int i = 0; i < N; ++i) dst[row * N + i] = v[i];
}

bool diverged(const State& s, double limit) noexcept {
  if (!s.q.allFinite() || !s.qd.allFinite()) return true;
  for (int i = kTh1; i <= kTh4; ++i)
    if (std::abs(s.q[i]) > limit) return true;
  return false;
}

}  // namespace

const char* to_string(SimulationStatus s) noexcept {
  switch (s) {
    case SimulationStatus::kCompleted: return "completed";
    case SimulationStatus::kDiverged: return "diverged";
    case SimulationStatus::kPlantFailure: return "plant failure";
  }
  return "unknown";
}

ConfigStatus SimulationConfig::validate() const {
  if (auto c = plant.validate(); !c.ok()) return c;
  if (!initial.q.allFinite() || !initial.qd.allFinite()) return {"SimulationConfig.initial must be finite"};
  if (!satisfies(duration, ParamRule::kPositive))
    return {describe_violation("SimulationConfig", "duration", duration, ParamRule::kPositive)};
  if (!satisfies(T, ParamRule::kPositive)) return {describe_violation("SimulationConfig", "T", T, ParamRule::kPositive)};
  if (substeps < 1 || substeps > 100000)
    return {"SimulationConfig.substeps must be in [1, 100000], got " + std::to_string(substeps)};
  if (duration / T > 1e9) return {"SimulationConfig.duration / T must be <= 1e9 samples"};
  if (!(divergence_angle > 0.0) || divergence_angle > 1.5707963267948966)
    return {"SimulationConfig.divergence_angle must be in (0, pi/2], got " + format_value(divergence_angle)};
  for (int i = kTh1; i <= kTh4; ++i)
    if (std::abs(initial.q[i]) >= divergence_angle) return {"SimulationConfig.initial angles must be below divergence_angle"};
  if (auto c = disturbance.validate(); !c.ok()) return c;
  if (disturbance.kind == DisturbanceKind::kWhiteNoise && std::abs(disturbance.hold_period - T) > 1e-12 * T)
    return {"Disturbance.hold_period must equal SimulationConfig.T (noise is held per control period)"};
  return {};
}

std::int64_t SimulationConfig::num_samples() const noexcept {
  return static_cast<std::int64_t>(std::llround(duration / T)) + 1;
}

SimulationLog::SimulationLog(std::int64_t rows) : rows_(rows) {
  const auto n = static_cast<std::size_t>(rows);
  t.resize(n);
  for (auto* v : {&q, &qd, &disturbance, &qdd}) v->resize(6 * n);
  for (auto* v : {&q_ref, &qd_ref, &qdd_ref, &force, &s, &e, &f_hat}) v->resize(2 * n);
  status.resize(n);
  fault.resize(n);
}

LogView SimulationLog::view() noexcept {
  LogView v;
  v.capacity = rows_;
  v.t = t.data();
  v.q = q.data();
  v.qd = qd.data();
  v.q_ref = q_ref.data();
  v.qd_ref = qd_ref.data();
  v.qdd_ref = qdd_ref.data();
  v.force = force.data();
  v.s = s.data();
  v.e = e.data();
  v.f_hat = f_hat.data();
  v.disturbance = disturbance.data();
  v.qdd = qdd.data();
  v.status = status.data();
  v.fault = fault.data();
  return v;
}

ConfigStatus check_simulation(const SimulationConfig& config, const Controller& controller, const LogView& log) {
  if (auto c = config.validate(); !c.ok()) return c;
  if (std::abs(controller.period() - config.T) > 1e-12 * config.T)
    return {"SimulationConfig.T (" + format_value(config.T) + ") must equal the controller's period (" +
            format_value(controller.period()) + ")"};
  if (log.capacity < config.num_samples())
    return {"log capacity " + std::to_string(log.capacity) + " is below the " + std::to_string(config.num_samples()) +
            " samples of the run"};
  return {};
}

SimulationSummary simulate(const SimulationConfig& config, Controller& controller, const LogView& log) {
  if (auto c = check_simulation(config, controller, log); !c.ok()) throw std::invalid_argument(c.message);

  // ---- from here on: no allocation, no exceptions ----
  controller.reset();
  SimulationSummary sum;
  State state = config.initial;
  const std::int64_t n = config.num_samples();
  const double h = config.T / config.substeps;
  ControlOutput out;
  // Noise is held over the control period: one draw per period serves every RK4 stage.
  const bool held_disturbance = config.disturbance.kind == DisturbanceKind::kWhiteNoise ||
                                config.disturbance.kind == DisturbanceKind::kNone;
  for (std::int64_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * config.T;  // no accumulated rounding
    Measurement m;
    m.q = state.q;
    m.qd = state.qd;
    controller.update(m, t, out);
    if (log.t) log.t[k] = t;
    put<6>(log.q, k, state.q);
    put<6>(log.qd, k, state.qd);
    put<2>(log.q_ref, k, out.reference.pos);
    put<2>(log.qd_ref, k, out.reference.vel);
    put<2>(log.qdd_ref, k, out.reference.acc);
    put<2>(log.force, k, out.force);
    put<2>(log.s, k, out.s);
    put<2>(log.e, k, out.e);
    put<2>(log.f_hat, k, out.f_hat);
    const Vec6 d_now = config.disturbance.at(t, k);
    put<6>(log.disturbance, k, d_now);
    if (log.qdd) {
      // The true acceleration lets analyses compute the TDE error sigma = f_hat - f_a (eq. 11).
      Vec6 qdd = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());
      forward_dynamics(config.plant, state.q, state.qd, out.force, d_now, qdd);
      put<6>(log.qdd, k, qdd);
    }
    if (log.status) log.status[k] = static_cast<std::uint8_t>(out.status);
    if (log.fault) log.fault[k] = static_cast<std::uint8_t>(out.fault);
    if (out.status == ControlStatus::kSaturated) ++sum.saturated_samples;
    else if (out.status != ControlStatus::kOk) ++sum.faulty_samples;
    sum.samples = k + 1;
    sum.t_end = t;
    if (k + 1 == n) break;

    for (int j = 0; j < config.substeps; ++j) {
      const double tj = t + j * h;
      const DynamicsStatus ds = rk4_step(config.plant, state, tj, h, out.force, [&](double tau) {
        return held_disturbance ? d_now : config.disturbance.at(tau, k);
      });
      if (ds != DynamicsStatus::kOk) {
        sum.status = SimulationStatus::kPlantFailure;
        std::snprintf(sum.reason, sizeof sum.reason, "plant step failed at t = %.6f s: %s", tj, to_string(ds));
        return sum;
      }
      if (diverged(state, config.divergence_angle)) {
        sum.status = SimulationStatus::kDiverged;
        std::snprintf(sum.reason, sizeof sum.reason,
                      "diverged at t = %.6f s: non-finite state or a swing angle beyond %.4f rad", tj + h,
                      config.divergence_angle);
        return sum;
      }
    }
  }
  return sum;
}

}  // namespace antisway
