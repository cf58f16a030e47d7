// Google Benchmark programs for the hot paths: controller updates, one dynamics evaluation,
// one RK4 plant step and whole closed-loop scenarios. Run through `make bench`, or directly:
//
//   build/bench/benchmarks/antisway_bench --benchmark_repetitions=10
//       --benchmark_report_aggregates_only=true   (one command line)
//
// Every benchmark reports mean, median, stddev, cv (the aggregates of Google Benchmark) plus
// min and max over the repetitions.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <cstdint>
#include <vector>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/core/fp_mode.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/model/integrator.hpp"
#include "antisway/sim/simulation.hpp"
#include "recorded.hpp"
#include "scenarios.hpp"

namespace antisway::bench {
namespace {

double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

// Appended to every registration: min and max over the repetitions, next to the aggregates.
#define SPREAD ComputeStatistics("min", min_of)->ComputeStatistics("max", max_of)

// ---- controllers: one update() per iteration, the inputs of a recorded Scenario 1 run ----

template <class C>
void run_updates(benchmark::State& state, C& ctrl) {
  const Recorded& rec = recorded_scenario1();
  const std::int64_t n = rec.size();
  ControlOutput out;
  std::int64_t k = 0;
  for (auto _ : state) {
    if (k == n) {  // one run replayed: start over (time must increase)
      ctrl.reset();
      k = 0;
    }
    benchmark::DoNotOptimize(ctrl.update(rec.m[static_cast<std::size_t>(k)], rec.reference[static_cast<std::size_t>(k)], static_cast<double>(k) * rec.T, out));
    benchmark::DoNotOptimize(out.force.data());
    ++k;
  }
}

void BM_AsmcTdeUpdate(benchmark::State& state) {
  AsmcTde ctrl;
  run_updates(state, ctrl);
}
BENCHMARK(BM_AsmcTdeUpdate)->SPREAD;

void BM_SmcSacModelUpdate(benchmark::State& state) {
  SmcSac ctrl(SmcSacReading::kModel);
  run_updates(state, ctrl);
}
BENCHMARK(BM_SmcSacModelUpdate)->SPREAD;

void BM_SmcSacPlainUpdate(benchmark::State& state) {
  SmcSac ctrl(SmcSacReading::kPlain);
  run_updates(state, ctrl);
}
BENCHMARK(BM_SmcSacPlainUpdate)->SPREAD;

void BM_TdeLqrUpdate(benchmark::State& state) {
  TdeLqr ctrl;
  run_updates(state, ctrl);
}
BENCHMARK(BM_TdeLqrUpdate)->SPREAD;

// ---- subnormal states (a swing decayed to 1e-310 rad): with and without flush-to-zero ----
// The crane at rest at its goal, every angle and rate subnormal (or, for the "normal" pair,
// 1e-3 rad and rad/s); one update() or one RK4 step per iteration. ftz = 1 holds a
// ScopedFlushToZero, as simulate() and RealtimeLoop::run() do; ftz = 0 is IEEE gradual underflow.

Measurement resting_measurement(double angle) {
  Measurement m;
  m.q << 3.0, 3.0, angle, -angle, angle, -angle;
  m.qd << angle, -angle, -angle, angle, angle, -angle;
  return m;
}

constexpr double kSubnormal = 1e-310;

template <class C>
void run_resting_updates(benchmark::State& state, C& ctrl, double angle) {
  const bool ftz = state.range(0) != 0;
  std::unique_ptr<ScopedFlushToZero> guard;
  if (ftz) guard = std::make_unique<ScopedFlushToZero>();
  ReferenceSample r;
  r.pos = Vec2(3.0, 3.0);
  const Measurement m = resting_measurement(angle);
  ControlOutput out;
  std::int64_t k = 0;
  for (auto _ : state) {
    if (k == 100000) {
      ctrl.reset();
      k = 0;
    }
    benchmark::DoNotOptimize(ctrl.update(m, r, static_cast<double>(k) * ctrl.period(), out));
    benchmark::DoNotOptimize(out.force.data());
    ++k;
  }
}

void BM_TdeLqrUpdateResting(benchmark::State& state) {
  TdeLqr ctrl;
  run_resting_updates(state, ctrl, 1e-3);
}
BENCHMARK(BM_TdeLqrUpdateResting)->Arg(0)->Arg(1)->ArgName("ftz")->SPREAD;

void BM_TdeLqrUpdateSubnormal(benchmark::State& state) {
  TdeLqr ctrl;
  run_resting_updates(state, ctrl, kSubnormal);
}
BENCHMARK(BM_TdeLqrUpdateSubnormal)->Arg(0)->Arg(1)->ArgName("ftz")->SPREAD;

void BM_AsmcTdeUpdateResting(benchmark::State& state) {
  AsmcTde ctrl;
  run_resting_updates(state, ctrl, 1e-3);
}
BENCHMARK(BM_AsmcTdeUpdateResting)->Arg(0)->Arg(1)->ArgName("ftz")->SPREAD;

void BM_AsmcTdeUpdateSubnormal(benchmark::State& state) {
  AsmcTde ctrl;
  run_resting_updates(state, ctrl, kSubnormal);
}
BENCHMARK(BM_AsmcTdeUpdateSubnormal)->Arg(0)->Arg(1)->ArgName("ftz")->SPREAD;

void run_resting_steps(benchmark::State& state, double angle) {
  const bool ftz = state.range(0) != 0;
  std::unique_ptr<ScopedFlushToZero> guard;
  if (ftz) guard = std::make_unique<ScopedFlushToZero>();
  const CraneParams p;
  const Measurement m = resting_measurement(angle);
  const Vec6 d = Vec6::Zero();
  for (auto _ : state) {
    State s{m.q, m.qd};
    benchmark::DoNotOptimize(rk4_step(p, s, 0.0005, Vec2::Zero(), d));
    benchmark::DoNotOptimize(s.q.data());
    benchmark::DoNotOptimize(s.qd.data());
  }
}

void BM_Rk4StepResting(benchmark::State& state) { run_resting_steps(state, 1e-3); }
BENCHMARK(BM_Rk4StepResting)->Arg(0)->Arg(1)->ArgName("ftz")->SPREAD;

void BM_Rk4StepSubnormal(benchmark::State& state) { run_resting_steps(state, kSubnormal); }
BENCHMARK(BM_Rk4StepSubnormal)->Arg(0)->Arg(1)->ArgName("ftz")->SPREAD;

// ---- the reference generator: one sample per iteration, a new goal every 5,000 samples ----

void BM_OnlineReferenceSample(benchmark::State& state) {
  ReferenceLimits limits;
  limits.max_velocity = Vec2(0.5, 0.5);
  limits.max_acceleration = Vec2(0.2, 0.2);
  OnlineReference ref(limits);
  ref.reset(Vec2::Zero(), 0.0);
  std::int64_t k = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(k) * kPeriod;
    if (k % 5000 == 0) ref.set_goal(Vec2(k % 10000 == 0 ? 3.0 : 0.0, 1.0), t);  // mid-move re-plans included
    benchmark::DoNotOptimize(ref.sample(t).pos.data());
    ++k;
  }
}
BENCHMARK(BM_OnlineReferenceSample)->SPREAD;

void BM_OnlineReferenceReplanDerived(benchmark::State& state) {  // set_goal from motion, duration searched
  ReferenceLimits limits;
  limits.max_velocity = Vec2(0.5, 0.5);
  limits.max_acceleration = Vec2(0.2, 0.2);
  OnlineReference ref(limits);
  std::int64_t k = 0;
  for (auto _ : state) {
    ref.reset(Vec2::Zero(), 0.0);
    ref.set_goal(Vec2(3.0, 2.0), 0.0);
    ref.sample(4.0);
    benchmark::DoNotOptimize(ref.set_goal(Vec2(-1.0, 0.5 + 1e-9 * static_cast<double>(k++)), 4.0));
  }
}
BENCHMARK(BM_OnlineReferenceReplanDerived)->SPREAD;

// ---- the plant ----

// One forward-dynamics evaluation qdd = M^-1 (F - c - G - D - U_f) at recorded states.
void BM_ForwardDynamics(benchmark::State& state) {
  const Recorded& rec = recorded_scenario1();
  const CraneParams p;
  const std::size_t n = rec.m.size();
  std::size_t k = 0;
  Vec6 qdd = Vec6::Zero();
  for (auto _ : state) {
    if (k == n) k = 0;
    benchmark::DoNotOptimize(forward_dynamics(p, rec.m[k].q, rec.m[k].qd, rec.force[k], rec.disturbance[k], qdd));
    benchmark::DoNotOptimize(qdd.data());
    ++k;
  }
}
BENCHMARK(BM_ForwardDynamics)->SPREAD;

// M, c, G and U_f at recorded states (what SMC-SAC's model reading evaluates).
void BM_ComputeTerms(benchmark::State& state) {
  const Recorded& rec = recorded_scenario1();
  const CraneParams p;
  const std::size_t n = rec.m.size();
  std::size_t k = 0;
  DynamicsTerms t;
  for (auto _ : state) {
    if (k == n) k = 0;
    compute_terms(p, rec.m[k].q, rec.m[k].qd, t);
    benchmark::DoNotOptimize(t.M.data());
    benchmark::DoNotOptimize(t.c.data());
    ++k;
  }
}
BENCHMARK(BM_ComputeTerms)->SPREAD;

// One RK4 step of h = T/4 with force and disturbance held (what Plant.step does), from
// recorded states.
void BM_Rk4Step(benchmark::State& state) {
  const Recorded& rec = recorded_scenario1();
  const CraneParams p;
  const std::size_t n = rec.m.size();
  const double h = rec.T / 4.0;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == n) k = 0;
    State s{rec.m[k].q, rec.m[k].qd};
    benchmark::DoNotOptimize(rk4_step(p, s, h, rec.force[k], rec.disturbance[k]));
    benchmark::DoNotOptimize(s.q.data());
    benchmark::DoNotOptimize(s.qd.data());
    ++k;
  }
}
BENCHMARK(BM_Rk4Step)->SPREAD;

// The same step with the paper's harmonic disturbance evaluated at the stage times, as the
// Scenario 1 loop runs it.
void BM_Rk4StepHarmonic(benchmark::State& state) {
  const Recorded& rec = recorded_scenario1();
  const CraneParams p;
  const Disturbance d = Disturbance::paper_harmonic();
  const std::size_t n = rec.m.size();
  const double h = rec.T / 4.0;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == n) k = 0;
    State s{rec.m[k].q, rec.m[k].qd};
    const auto kk = static_cast<std::int64_t>(k);
    benchmark::DoNotOptimize(
        rk4_step(p, s, static_cast<double>(k) * rec.T, h, rec.force[k], [&](double tau) { return d.at(tau, kk); }));
    benchmark::DoNotOptimize(s.q.data());
    benchmark::DoNotOptimize(s.qd.data());
    ++k;
  }
}
BENCHMARK(BM_Rk4StepHarmonic)->SPREAD;

// One evaluation of the paper's harmonic disturbance (six sines).
void BM_DisturbanceHarmonic(benchmark::State& state) {
  const Disturbance d = Disturbance::paper_harmonic();
  double t = 0.0;
  for (auto _ : state) {
    Vec6 v = d.at(t, 0);
    benchmark::DoNotOptimize(v.data());
    t += 1.25e-4;
    if (t > 50.0) t = 0.0;
  }
}
BENCHMARK(BM_DisturbanceHarmonic)->SPREAD;

// One evaluation of the white noise of Scenario 2 (six Gaussians).
void BM_DisturbanceWhiteNoise(benchmark::State& state) {
  const Disturbance d = scenario2().disturbance;
  std::int64_t k = 0;
  for (auto _ : state) {
    Vec6 v = d.at(static_cast<double>(k) * 0.002, k);
    benchmark::DoNotOptimize(v.data());
    ++k;
  }
}
BENCHMARK(BM_DisturbanceWhiteNoise)->SPREAD;

// ---- whole closed loops (50 s, T = 2 ms, ASMC-TDE, every signal logged) ----

void run_scenario(benchmark::State& state, const SimulationConfig& cfg) {
  AsmcTde ctrl;
  SimulationLog log(cfg.num_samples(kPeriod));
  const LogView view = log.view();
  for (auto _ : state) {
    const SimulationSummary sum = simulate(cfg, ctrl, view);
    if (sum.status != SimulationStatus::kCompleted) state.SkipWithError(sum.reason);
    benchmark::DoNotOptimize(log.q.data());
  }
  state.counters["realtime_factor"] =
      benchmark::Counter(cfg.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Scenario1(benchmark::State& state) { run_scenario(state, scenario1(static_cast<int>(state.range(0)))); }
BENCHMARK(BM_Scenario1)->Arg(4)->Arg(20)->ArgName("substeps")->Unit(benchmark::kMillisecond)->SPREAD;

void BM_Scenario2(benchmark::State& state) { run_scenario(state, scenario2(static_cast<int>(state.range(0)))); }
BENCHMARK(BM_Scenario2)->Arg(4)->ArgName("substeps")->Unit(benchmark::kMillisecond)->SPREAD;

}  // namespace
}  // namespace antisway::bench

BENCHMARK_MAIN();
