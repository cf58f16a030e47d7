// The sensing chain's cost (docs/sensing.md): one sensor sample, one estimator update (Kalman
// with the industrial schedule and its latency registers, and the plain differentiator), one
// drive step, and Scenario 1 run with TDE-LQR on the ideal and on the industrial chain (the
// ratio of the two is the chain's share of a simulation, measured in one run).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "antisway/control/estimator.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/sensors.hpp"
#include "antisway/sim/simulation.hpp"
#include "scenarios.hpp"

namespace antisway::bench {
namespace {

double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
#define SPREAD ComputeStatistics("min", min_of)->ComputeStatistics("max", max_of)

Vec6 swing(std::int64_t k) {
  Vec6 q;
  for (int i = 0; i < 6; ++i) q[i] = 0.05 * std::sin(0.003 * static_cast<double>(k) * (i + 1));
  return q;
}

void BM_SensorChainSample(benchmark::State& state) {
  SensorChain chain(sensor_preset("industrial"), kPeriod);
  SensorReading r;
  std::int64_t k = 0;
  for (auto _ : state) {
    chain.sample(k, swing(k), r);
    ++k;
    benchmark::DoNotOptimize(r.value.data());
  }
}
BENCHMARK(BM_SensorChainSample)->SPREAD;

void run_estimator(benchmark::State& state, EstimatorKind kind) {
  const SensorConfig s = sensor_preset("industrial");
  SensorChain chain(s, kPeriod);
  EstimatorConfig c;
  c.kind = kind;
  StateEstimator est(c, s, kPeriod);
  // Readings prepared outside the timed loop: the estimator alone is measured.
  std::vector<SensorReading> readings(5000);
  for (std::size_t k = 0; k < readings.size(); ++k) chain.sample(static_cast<std::int64_t>(k), swing(k), readings[k]);
  Estimate e;
  std::size_t k = 0;
  for (auto _ : state) {
    est.update(readings[k], Vec2(1.0, -1.0), e);
    if (++k == readings.size()) k = 0;  // the phase of the schedule wraps with it (5000 = 1000 x 5)
    benchmark::DoNotOptimize(e.q.data());
  }
  state.counters["augmented_states"] = est.state_size(0);
}
void BM_KalmanUpdate(benchmark::State& state) { run_estimator(state, EstimatorKind::kKalman); }
BENCHMARK(BM_KalmanUpdate)->SPREAD;
void BM_DifferenceUpdate(benchmark::State& state) { run_estimator(state, EstimatorKind::kDifference); }
BENCHMARK(BM_DifferenceUpdate)->SPREAD;

void BM_ActuatorStep(benchmark::State& state) {
  Actuator drive(actuator_preset("industrial"), kPeriod, 4);
  double f = 0.0;
  for (auto _ : state) {
    drive.command(Vec2(f, -f), Vec2::Zero());
    benchmark::DoNotOptimize(drive.step(Vec2::Zero()).data());
    f = f > 100.0 ? 0.0 : f + 0.5;
  }
}
BENCHMARK(BM_ActuatorStep)->SPREAD;

void BM_Scenario1TdeLqr(benchmark::State& state) {
  SimulationConfig cfg = scenario1();
  if (state.range(0) == 1) {
    cfg.sensors = sensor_preset("industrial");
    cfg.actuator = actuator_preset("industrial");
    cfg.estimator.kind = EstimatorKind::kKalman;
  }
  TdeLqr ctrl;
  SimulationLog log(cfg.num_samples(kPeriod));
  const LogView view = log.view();
  for (auto _ : state) {
    const SimulationSummary sum = simulate(cfg, ctrl, view);
    if (sum.status != SimulationStatus::kCompleted) state.SkipWithError(sum.reason);
    benchmark::DoNotOptimize(log.q.data());
  }
}
BENCHMARK(BM_Scenario1TdeLqr)->Arg(0)->Arg(1)->ArgName("industrial")->Unit(benchmark::kMillisecond)->SPREAD;

}  // namespace
}  // namespace antisway::bench

BENCHMARK_MAIN();
