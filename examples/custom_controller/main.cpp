// custom_controller: your own control law in the simulator, beside a built-in one.
//
// A controller is any class derived from antisway::Controller: update() receives this cycle's
// measurement and reference sample and writes the force (noexcept, no allocation), reset()
// forgets the history, period() says the T it was designed for. Here: a PD trolley loop with
// reference feed-forward and no anti-sway action at all, so the comparison shows what the
// swing terms of TDE-LQR buy. Both run Scenario 1's move (0, 0) -> (3, 3) m, 50 s, with the
// paper's harmonic disturbance.
#include <antisway/antisway.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace antisway;

class TrolleyPd final : public Controller {
 public:
  TrolleyPd(double kp, double kd, double mass, double period) : kp_(kp), kd_(kd), mass_(mass), period_(period) {}

  ControlStatus update(const Measurement& m, const ReferenceSample& r, double, ControlOutput& out) noexcept override {
    out.reference = r;
    for (int axis = 0; axis < 2; ++axis) {
      const double e = m.q[axis] - r.pos[axis], ed = m.qd[axis] - r.vel[axis];
      out.e_a[axis] = e;
      out.force[axis] = mass_ * r.acc[axis] - kp_ * e - kd_ * ed;  // feed-forward + PD
    }
    out.unclipped = out.force;
    out.status = out.force.allFinite() ? ControlStatus::kOk : ControlStatus::kFault;
    if (!out.force.allFinite()) out.force.setZero();  // never command a non-finite force
    return out.status;
  }
  void reset() noexcept override {}
  double period() const noexcept override { return period_; }
  const char* name() const noexcept override { return "trolley_pd"; }

 private:
  double kp_, kd_, mass_, period_;
};

struct Summary {
  double end_error = 0.0, peak_swing = 0.0, residual_swing = 0.0, peak_force = 0.0;
};

Summary run(Controller& controller) {
  SimulationConfig cfg;
  cfg.initial.q << 0.0, 0.0, 0.052, 0.052, 0.052, 0.052;
  cfg.duration = 50.0;
  cfg.disturbance = Disturbance::paper_harmonic();
  Move move;
  move.goal = Vec2(3.0, 3.0);
  move.duration = Vec2(30.0, 20.0);
  cfg.reference.moves = {move};
  SimulationLog log(cfg.num_samples(controller.period()));
  const SimulationSummary sum = simulate(cfg, controller, log.view());
  Summary s;
  const std::int64_t n = sum.samples, last5 = n - static_cast<std::int64_t>(5.0 / controller.period());
  for (std::int64_t k = 0; k < n; ++k) {
    s.peak_force = std::max({s.peak_force, std::abs(log.force[2 * k]), std::abs(log.force[2 * k + 1])});
    s.peak_swing = std::max({s.peak_swing, std::abs(log.q[6 * k + kTh3]), std::abs(log.q[6 * k + kTh4])});
    if (k >= last5)
      s.residual_swing = std::max({s.residual_swing, std::abs(log.q[6 * k + kTh3]), std::abs(log.q[6 * k + kTh4])});
  }
  s.end_error = std::hypot(log.q[6 * (n - 1)] - 3.0, log.q[6 * (n - 1) + 1] - 3.0);
  return s;
}

}  // namespace

int main() {
  TdeLqr built_in;                                        // this project's controller, T = 2 ms
  TrolleyPd pd(/*kp=*/200.0, /*kd=*/120.0, /*mass=*/25.0, built_in.period());
  std::printf("%-12s %14s %18s %20s %13s\n", "controller", "end error [m]", "peak swing [rad]", "last 5 s swing [rad]",
              "peak |F| [N]");
  for (Controller* c : {static_cast<Controller*>(&pd), static_cast<Controller*>(&built_in)}) {
    const Summary s = run(*c);
    std::printf("%-12s %14.2e %18.4f %20.2e %13.1f\n", c->name(), s.end_error, s.peak_swing, s.residual_swing,
                s.peak_force);
  }
  return 0;
}
