// With -DANTISWAY_EIGEN_NO_MALLOC=ON the whole library is built with EIGEN_RUNTIME_NO_MALLOC and
// assertions on: any heap allocation Eigen attempts while it is forbidden aborts the test.
// In the normal build these tests are skipped (the operator-new counter covers that build).
#include <gtest/gtest.h>

#include <cstdio>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/estimator.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/sensors.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/model/integrator.hpp"
#include "antisway/sim/simulation.hpp"
#include "antisway/control/smc_sac.hpp"
#include "eigen_malloc_guard.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {
using namespace antisway::test;

Measurement sample_at(int k) {
  Measurement m;
  const double t = 0.002 * k;
  m.q << 0.1 * t, 0.05 * t, 0.05 * std::sin(3 * t), 0.04 * std::cos(3 * t), 0.03 * std::sin(4 * t), 0.02 * std::cos(2 * t);
  m.qd << 0.1, 0.05, 0.15 * std::cos(3 * t), -0.12 * std::sin(3 * t), 0.12 * std::cos(4 * t), -0.04 * std::sin(2 * t);
  return m;
}

TEST(EigenNoMalloc, GuardIsLive) {
  if (!kGuardActive) GTEST_SKIP() << "build with -DANTISWAY_EIGEN_NO_MALLOC=ON to run";
  // A dynamic-size matrix under the guard must abort: proves the check is compiled in.
  EXPECT_DEATH(
      {
        ForbidEigenMalloc guard;
        Eigen::MatrixXd big(16, 16);
        big.setOnes();
        std::printf("%f\n", big.sum());
      },
      "");
}

TEST(EigenNoMalloc, ControllersAndDynamics) {
  if (!kGuardActive) GTEST_SKIP() << "build with -DANTISWAY_EIGEN_NO_MALLOC=ON to run";
  AsmcTde asmc;
  SmcSac model(SmcSacReading::kModel), plain(SmcSacReading::kPlain);
  const CraneParams p;
  ControlOutput out;
  State s;
  s.q[2] = 0.1;
  ForbidEigenMalloc guard;
  for (int k = 0; k < 2000; ++k) {
    const Measurement m = sample_at(k);
    asmc.update(m, paper_ref(0.002 * k), 0.002 * k, out);
    model.update(m, paper_ref(0.002 * k), 0.002 * k, out);
    plain.update(m, paper_ref(0.002 * k), 0.002 * k, out);
    rk4_step(p, s, 5e-4, out.force, Vec6::Zero());
  }
  EXPECT_TRUE(out.force.allFinite());
}

// The sensing chain's real-time calls: sensor sample, Kalman and difference updates, drive step.
TEST(EigenNoMalloc, SensingChain) {
  if (!kGuardActive) GTEST_SKIP() << "build with -DANTISWAY_EIGEN_NO_MALLOC=ON to run";
  const SensorConfig s = sensor_preset("industrial");
  SensorChain chain(s, kPeriod);
  EstimatorConfig kc, dc;
  kc.kind = EstimatorKind::kKalman;
  dc.kind = EstimatorKind::kDifference;
  StateEstimator kalman(kc, s, kPeriod), diff(dc, s, kPeriod);
  Actuator drive(actuator_preset("industrial"), kPeriod, 4);
  SensorReading r;
  Estimate e;
  ForbidEigenMalloc guard;
  for (int k = 0; k < 2000; ++k) {
    chain.sample(k, sample_at(k).q, r);
    kalman.update(r, Vec2(1.0, -1.0), e);
    diff.update(r, Vec2(1.0, -1.0), e);
    drive.command(Vec2(2.0, 1.0), Vec2::Zero());
    for (int j = 0; j < 4; ++j) drive.step(Vec2::Zero());
  }
  EXPECT_TRUE(e.q.allFinite());
}

TEST(EigenNoMalloc, SimulationLoop) {
  if (!kGuardActive) GTEST_SKIP() << "build with -DANTISWAY_EIGEN_NO_MALLOC=ON to run";
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.duration = 2.0;
  cfg.initial.q << 0, 0, 0.052, 0.052, 0.052, 0.052;
  cfg.disturbance = Disturbance::paper_harmonic();
  SimulationLog log(cfg.num_samples(kPeriod));
  AsmcTde asmc;
  ASSERT_TRUE(check_simulation(cfg, asmc, log.view()).ok());
  // simulate() validates (std::string) before its loop; Eigen never allocates in either part.
  ForbidEigenMalloc guard;
  const SimulationSummary sum = simulate(cfg, asmc, log.view());
  EXPECT_EQ(sum.status, SimulationStatus::kCompleted);
}

}  // namespace
}  // namespace antisway
