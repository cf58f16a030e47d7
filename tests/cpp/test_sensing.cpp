// The measurement and actuation chains and the state estimator (issue 12, docs/sensing.md).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "alloc_counter.hpp"
#include "antisway/control/estimator.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/model/sensors.hpp"
#include "antisway/sim/simulation.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {

constexpr double kT = 0.002;

Vec6 wave(std::int64_t k) {  // a smooth signal per channel
  Vec6 q;
  for (int i = 0; i < 6; ++i) q[i] = 0.1 * std::sin(0.01 * static_cast<double>(k) * (i + 1)) + 0.01 * i;
  return q;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// ---------------------------------------------------------------- sensors

TEST(Sensors, IdealChainReadsTheExactCoordinatesAtEverySample) {
  SensorChain chain(SensorConfig{}, kT);
  SensorReading r;
  for (std::int64_t k = 0; k < 100; ++k) {
    chain.sample(k, wave(k), r);
    EXPECT_EQ(r.value, wave(k));
    EXPECT_EQ(r.fresh, 0x3F);
  }
  // Bit for bit, the sign of a zero too: with the additive identity -0.0 as the bias (+0.0 would
  // turn -0.0 into +0.0), a channel without noise adds nothing, not 0 x a Gaussian draw.
  SensorConfig signed_zero;
  signed_zero.bias = Vec6::Constant(-0.0);
  SensorChain identity(signed_zero, kT);
  for (std::int64_t k = 0; k < 100; ++k) {
    identity.sample(k, Vec6::Constant(-0.0), r);
    for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::signbit(r.value[i])) << "sample " << k << " channel " << i;
  }
}

TEST(Sensors, LatencyPeriodAndQuantisationAreExact) {
  SensorConfig c;
  c.latency[kTh1] = 0.02;   // 10 periods
  c.period[kTh1] = 0.01;    // every 5 periods
  c.resolution[kX] = 1e-3;
  SensorChain chain(c, kT);
  const Vec6 q0 = wave(0);
  chain.reset(q0);
  SensorReading r;
  for (std::int64_t k = 0; k < 200; ++k) {
    chain.sample(k, wave(k), r);
    EXPECT_EQ(r.value[kX], 1e-3 * std::nearbyint(wave(k)[kX] / 1e-3)) << k;
    // The angle read at k is the sample taken at the last multiple of 5 at or before k - 10
    // (the crane at rest at q0 before t = 0).
    const std::int64_t taken = k - 10 >= 0 ? ((k - 10) / 5) * 5 : -1;
    EXPECT_EQ(r.value[kTh1], taken >= 0 ? wave(taken)[kTh1] : q0[kTh1]) << k;
    EXPECT_EQ(((r.fresh >> kTh1) & 1u) != 0, (k - 10) % 5 == 0 || (k < 10 && (k - 10) % 5 == 0)) << k;
  }
}

// Before t = 0 the delay line holds readings of sensor samples too: with a latency of 5 and a
// sample period of 2 control periods, control samples 0..4 read sensor samples -3, -2, -2, -1,
// -1 (floor((k - 5) / 2)), each with its own noise draw, and sample k >= 5 reads sensor sample
// (k - 5) / 2: the draws before the start are none of those after it.
TEST(Sensors, ReadingsBeforeTheStartAreTheSensorSamplesTheyHold) {
  SensorConfig c;
  c.latency[kTh3] = 5 * kT;
  c.period[kTh3] = 2 * kT;
  c.noise_std[kTh3] = 1e-3;
  c.seed = 3;
  SensorChain chain(c, kT);
  chain.reset(Vec6::Zero());
  SensorReading r;
  double v[25];
  for (int k = 0; k < 25; ++k) {
    chain.sample(k, Vec6::Zero(), r);
    v[k] = r.value[kTh3];
    ASSERT_TRUE(std::isfinite(v[k])) << k;
  }
  EXPECT_NE(v[0], v[1]);  // samples -3 and -2
  EXPECT_EQ(v[1], v[2]);
  EXPECT_NE(v[2], v[3]);  // -2 and -1
  EXPECT_EQ(v[3], v[4]);
  for (int k = 5; k < 25; ++k) {
    if (k % 2 == 0) EXPECT_EQ(v[k], v[k - 1]) << k;  // held for 2 periods
    for (int j = 0; j < 5; ++j) EXPECT_NE(v[j], v[k]) << j << " " << k;  // sample 0, 1, ... are other draws
  }
}

// ideal() is true for the default sensors only: any one field changed makes them real.
TEST(Sensors, IdealMeansEveryFieldAtItsDefault) {
  EXPECT_TRUE(SensorConfig{}.ideal());
  for (int field = 0; field < 7; ++field) {
    SensorConfig c;
    switch (field) {
      case 0: c.measured[kTh4] = 0.0; break;
      case 1: c.resolution[kX] = 1e-4; break;
      case 2: c.noise_std[kY] = 1e-3; break;
      case 3: c.bias[kTh1] = 1e-3; break;
      case 4: c.latency[kTh2] = kT; break;
      case 5: c.period[kTh3] = 2 * kT; break;
      default: c.dropout_fraction[kX] = 0.1; break;
    }
    EXPECT_FALSE(c.ideal()) << "field " << field;
  }
  for (int field = 0; field < 3; ++field) {  // the drive's force report other than exact
    SensorConfig c;
    switch (field) {
      case 0: c.force_resolution[1] = 0.1; break;
      case 1: c.force_noise_std[0] = 0.1; break;
      default: c.force_latency[1] = kT; break;
    }
    EXPECT_FALSE(c.ideal()) << "force field " << field;
  }
  SensorConfig unreported;  // exact or absent: the exact state may still be given
  unreported.force_measured = Vec2::Zero();
  EXPECT_TRUE(unreported.ideal());
}

// The long-run dropped fraction is the configured one with long bursts too (half the samples,
// in bursts of 10): a burst starts at a good sample with p = f / (L (1 - f) + f).
TEST(Sensors, DroppedFractionIsTheConfiguredOneWithLongBursts) {
  SensorConfig c;
  c.dropout_fraction[kTh2] = 0.5;
  c.dropout_length = 10;
  c.seed = 11;
  SensorChain chain(c, kT);
  chain.reset(Vec6::Zero());
  SensorReading r;
  const int n = 200000;
  int dropped = 0;
  for (int k = 0; k < n; ++k) {
    chain.sample(k, Vec6::Zero(), r);
    dropped += std::isnan(r.value[kTh2]);
  }
  const double fraction = static_cast<double>(dropped) / n;
  std::printf("[ dropouts ] f = 0.5 in bursts of 10: dropped %.4f of %d samples\n", fraction, n);
  EXPECT_NEAR(fraction, 0.5, 0.02);  // about 6 standard deviations of the burst process
}

// With no latency, reset() reads no sensor sample (nothing is in flight at t = 0), so no burst is
// carried in and every burst is dropout_length samples long, the one starting at sample 0 too:
// each run of NaN readings is a whole number of bursts. Over 20 seeds and 6 channels a burst
// starts at sample 0 with probability 1 - 0.8^120.
TEST(Sensors, WithoutLatencyEveryBurstIsWholeFromSampleZero) {
  constexpr int kLength = 4, kSamples = 400;
  int runs_from_zero = 0;
  for (std::int64_t seed = 1; seed <= 20; ++seed) {
    SensorConfig c;
    c.dropout_fraction = Vec6::Constant(0.5);
    c.dropout_length = kLength;
    c.seed = seed;
    SensorChain chain(c, kT);
    chain.reset(Vec6::Zero());
    SensorReading r;
    int run[6] = {}, first[6];
    for (int i = 0; i < 6; ++i) first[i] = -1;
    for (int k = 0; k < kSamples; ++k) {
      chain.sample(k, Vec6::Zero(), r);
      for (int i = 0; i < 6; ++i) {
        if (std::isnan(r.value[i])) {
          if (run[i]++ == 0) first[i] = k;
          continue;
        }
        if (run[i] > 0) {
          EXPECT_EQ(run[i] % kLength, 0) << "seed " << seed << " channel " << i << " run from " << first[i];
          runs_from_zero += first[i] == 0;
        }
        run[i] = 0;
      }
    }
  }
  EXPECT_GT(runs_from_zero, 0);  // the case this pins was seen
}

TEST(Sensors, NoiseBiasAndDropoutsMatchTheirConfiguration) {
  SensorConfig c;
  c.noise_std[kTh2] = 2e-3;
  c.bias[kTh2] = 1e-3;
  c.dropout_fraction[kTh2] = 0.05;
  c.dropout_length = 4;
  c.seed = 7;
  SensorChain chain(c, kT);
  chain.reset(Vec6::Zero());
  SensorReading r;
  const int n = 200000;
  double sum = 0, sum2 = 0;
  int good = 0, dropped = 0;
  for (int k = 0; k < n; ++k) {
    chain.sample(k, Vec6::Zero(), r);
    if (std::isnan(r.value[kTh2])) {
      ++dropped;
      continue;
    }
    ++good;
    sum += r.value[kTh2];
    sum2 += r.value[kTh2] * r.value[kTh2];
  }
  const double mean = sum / good, sd = std::sqrt(sum2 / good - mean * mean);
  EXPECT_NEAR(mean, 1e-3, 4 * 2e-3 / std::sqrt(good));
  EXPECT_NEAR(sd, 2e-3, 0.02 * 2e-3);
  // Bursts of 4: the count of bursts is ~ n f / 4, so the fraction's sd is about sqrt(4 f / n).
  EXPECT_NEAR(static_cast<double>(dropped) / n, 0.05, 4 * std::sqrt(4 * 0.05 / n));
  EXPECT_EQ(chain.dropped(kTh2), dropped);
  // Deterministic: the same seed gives the same readings, another seed others.
  SensorChain again(c, kT);
  SensorConfig c2 = c;
  c2.seed = 8;
  SensorChain third(c2, kT);
  again.reset(Vec6::Zero());
  third.reset(Vec6::Zero());
  chain.reset(Vec6::Zero());
  SensorReading a, b, d;
  int differ = 0;
  for (int k = 0; k < 1000; ++k) {
    chain.sample(k, Vec6::Zero(), a);
    again.sample(k, Vec6::Zero(), b);
    third.sample(k, Vec6::Zero(), d);
    EXPECT_TRUE(a.value[kTh2] == b.value[kTh2] || (std::isnan(a.value[kTh2]) && std::isnan(b.value[kTh2])));
    differ += a.value[kTh2] != d.value[kTh2];
  }
  EXPECT_GT(differ, 900);
}

TEST(Sensors, BadConfigurationNamesTheFieldAndTheRule) {
  SensorConfig c;
  c.latency[kTh3] = 0.003;
  EXPECT_NE(error_of([&] { SensorChain(c, kT); }).find("SensorConfig.latency[th3] must be a whole number of control periods"),
            std::string::npos);
  c = SensorConfig{};
  c.period[kY] = 0.005;
  EXPECT_NE(error_of([&] { SensorChain(c, kT); }).find("SensorConfig.period[y]"), std::string::npos);
  c = SensorConfig{};
  c.measured[kTh4] = 0.5;
  EXPECT_NE(error_of([&] { SensorChain(c, kT); }).find("0 (not measured) or 1 (measured)"), std::string::npos);
  c = SensorConfig{};
  c.noise_std[kX] = -1e-3;
  EXPECT_NE(error_of([&] { SensorChain(c, kT); }).find("SensorConfig.noise_std"), std::string::npos);
  c.noise_std[kX] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of([&] { SensorChain(c, kT); }).find("SensorConfig.noise_std"), std::string::npos);
  EXPECT_NE(error_of([] { sensor_preset("factory"); }).find("'ideal', 'lab', 'industrial'"), std::string::npos);
}

// ---------------------------------------------------------------- actuator

// A sensor period of exactly one control period is allowed (the bound is >= 1 whole period),
// half a period is not.
// The presets are the sensors docs/sensing.md describes ("Presets"), every field of them.
TEST(Sensors, PresetsAreTheDocumentedSensors) {
  const SensorConfig ideal, lab = sensor_preset("lab"), ind = sensor_preset("industrial");
  Vec6 trolley, angles;
  trolley << 1, 1, 0, 0, 0, 0;
  angles = Vec6::Ones() - trolley;
  EXPECT_TRUE(sensor_preset("ideal").ideal());
  EXPECT_EQ(lab.resolution, 1e-5 * trolley);
  EXPECT_EQ(lab.noise_std, 0.5e-3 * angles);
  EXPECT_EQ(ind.resolution, 1e-4 * trolley + 1e-3 * angles);
  EXPECT_EQ(ind.noise_std, 2e-3 * angles);
  EXPECT_EQ(ind.period, 0.01 * angles);
  EXPECT_EQ(ind.latency, 0.02 * angles);
  EXPECT_EQ(ind.dropout_fraction, 0.01 * angles);
  for (const SensorConfig* s : {&lab, &ind}) {  // everything else as in the ideal chain
    EXPECT_EQ(s->measured, ideal.measured);
    EXPECT_EQ(s->bias, ideal.bias);
    EXPECT_EQ(s->dropout_length, ideal.dropout_length);
    EXPECT_EQ(s->seed, ideal.seed);
  }
  EXPECT_EQ(lab.period, ideal.period);
  EXPECT_EQ(lab.latency, ideal.latency);
  EXPECT_EQ(lab.dropout_fraction, ideal.dropout_fraction);
  // The drive's force report, in fractions of 1 m/s^2 times Table 1's moving mass (25 N x, 45 N y).
  const Vec2 rating(25.0, 45.0);
  EXPECT_EQ(ideal.force_measured, Vec2::Ones());  // the ideal chain reports it exactly
  EXPECT_EQ(ideal.force_noise_std, Vec2::Zero());
  EXPECT_EQ(lab.force_noise_std, 0.002 * rating);
  EXPECT_EQ(lab.force_resolution, Vec2::Zero());
  EXPECT_EQ(ind.force_resolution, 0.001 * rating);
  EXPECT_EQ(ind.force_noise_std, 0.01 * rating);
  for (const SensorConfig* s : {&lab, &ind}) {
    EXPECT_EQ(s->force_measured, Vec2::Ones());
    EXPECT_EQ(s->force_latency, Vec2::Zero());
  }
}

// Sized for another crane: the force report's resolution and noise scale with the moving mass of
// each axis, nothing else changes; on the lab crane it is the preset itself.
TEST(Sensors, CranePresetScalesTheForceReportWithTheMovingMass) {
  const CraneParams lab;
  for (const std::string& name : sensor_preset_names()) {
    const SensorConfig a = sensor_preset(name), b = crane_sensor_preset(name, lab);
    EXPECT_EQ(a.force_noise_std, b.force_noise_std) << name;
    EXPECT_EQ(a.force_resolution, b.force_resolution) << name;
  }
  CraneParams big;
  big.M1 = 2000.0 - 10.0;  // x moving mass 2,000 kg (80 x the lab's)
  big.M2 = 4500.0 - 10.0;  // y moving mass 4,500 kg (100 x)
  const SensorConfig ind = sensor_preset("industrial"), s = crane_sensor_preset("industrial", big);
  EXPECT_NEAR(s.force_noise_std[0], 80.0 * ind.force_noise_std[0], 1e-9);
  EXPECT_NEAR(s.force_resolution[1], 100.0 * ind.force_resolution[1], 1e-9);
  EXPECT_EQ(s.noise_std, ind.noise_std);
  EXPECT_EQ(s.resolution, ind.resolution);
  EXPECT_EQ(s.latency, ind.latency);
}

// The force report: exact on the ideal chain, delayed by whole periods, quantised and noisy as
// configured, NaN where the drive does not report; before t = 0 the drives were idle.
TEST(Sensors, ForceReportFollowsItsLatencyNoiseAndQuantisation) {
  SensorConfig c;
  c.force_latency = Vec2(0.0, 3 * kT);
  SensorChain exact(c, kT);
  exact.reset(Vec6::Zero());
  SensorReading r;
  for (std::int64_t k = 0; k < 10; ++k) {
    exact.sample(k, Vec6::Zero(), r);
    exact.sample_force(k, Vec2(1.0 + k, -2.0 * k), r);
    EXPECT_EQ(r.force[0], 1.0 + k);
    EXPECT_EQ(r.force[1], k < 3 ? 0.0 : -2.0 * (k - 3)) << k;
  }
  c = SensorConfig{};
  c.force_resolution = Vec2(0.5, 0.0);
  c.force_noise_std = Vec2(0.0, 0.2);
  SensorChain noisy(c, kT);
  noisy.reset(Vec6::Zero());
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (std::int64_t k = 0; k < n; ++k) {
    noisy.sample_force(k, Vec2(0.3 + 1e-4 * k, 1.0), r);
    EXPECT_EQ(r.force[0], 0.5 * std::nearbyint((0.3 + 1e-4 * k) / 0.5)) << k;
    sum += r.force[1] - 1.0;
    sum2 += (r.force[1] - 1.0) * (r.force[1] - 1.0);
  }
  EXPECT_NEAR(sum / n, 0.0, 4.0 * 0.2 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.2, 0.01);
  c = SensorConfig{};
  c.force_measured = Vec2(0.0, 1.0);
  SensorChain half(c, kT);
  half.reset(Vec6::Zero());
  half.sample_force(0, Vec2(5.0, 6.0), r);
  EXPECT_TRUE(std::isnan(r.force[0]));
  EXPECT_EQ(r.force[1], 6.0);
  c.force_measured[1] = 0.5;
  EXPECT_NE(c.validate().message.find("SensorConfig.force_measured[y]"), std::string::npos) << c.validate().message;
  c = SensorConfig{};
  c.force_latency[0] = 1.5 * kT;
  EXPECT_NE(c.check_period(kT).message.find("SensorConfig.force_latency[x]"), std::string::npos);
}

TEST(Sensors, PeriodOfOneControlPeriodIsAllowed) {
  SensorConfig s;
  s.period[kTh1] = kT;
  EXPECT_TRUE(s.check_period(kT).ok()) << s.check_period(kT).message;
  s.period[kTh1] = 0.5 * kT;
  EXPECT_NE(s.check_period(kT).message.find("SensorConfig.period[th1]"), std::string::npos) << s.check_period(kT).message;
}

// The drive's mean force over a period: exactly the force when it is constant, the mean of the
// RK4 steps' forces when the lag moves it; zero before the first step.
TEST(Actuator, MeanForceIsTheMeanOverThePeriodsSteps) {
  ActuatorConfig cfg;
  Actuator ideal(cfg, kT, 3);
  EXPECT_EQ(ideal.mean_force(), Vec2::Zero());
  ideal.command(Vec2(0.1, -0.7), Vec2::Zero());
  for (int j = 0; j < 3; ++j) ideal.step(Vec2::Zero());
  EXPECT_EQ(ideal.mean_force(), Vec2(0.1, -0.7));  // bit for bit
  cfg.lag = Vec2::Constant(0.01);
  Actuator lagged(cfg, kT, 4);
  for (int period = 0; period < 3; ++period) {
    lagged.command(Vec2(10.0, -5.0), Vec2::Zero());
    Vec2 sum = Vec2::Zero();
    for (int j = 0; j < 4; ++j) sum += lagged.step(Vec2::Zero());
    EXPECT_LT((lagged.mean_force() - sum / 4.0).cwiseAbs().maxCoeff(), 1e-12) << period;
    EXPECT_LT(lagged.mean_force()[0], lagged.force()[0]);  // rising: the mean lags the last step
  }
}

TEST(Actuator, IdealDriveAppliesTheCommandUnchanged) {
  ASSERT_TRUE(ActuatorConfig{}.ideal());
  Actuator a(ActuatorConfig{}, kT, 4);
  a.command(Vec2(3.5, -2.0), Vec2::Zero());
  for (int j = 0; j < 4; ++j) EXPECT_EQ(a.step(Vec2::Zero()), Vec2(3.5, -2.0));
}

// The drive presets are the ones docs/sensing.md describes (lag 20 ms, 2,000 N/s, force or
// speed command, nothing else limited); a lag of 30 ms passed every other test.
// ideal() only when nothing stands between command and plant: any one limit, lag, dead time or
// the speed mode alone makes the drive non-ideal.
TEST(Actuator, IdealMeansNoLimitLagOrDeadTime) {
  EXPECT_TRUE(ActuatorConfig{}.ideal());
  ActuatorConfig a;
  a.max_force = Vec2(100.0, std::numeric_limits<double>::infinity());
  EXPECT_FALSE(a.ideal());
  a = ActuatorConfig{};
  a.rate_limit = Vec2(std::numeric_limits<double>::infinity(), 1e4);
  EXPECT_FALSE(a.ideal());
  a = ActuatorConfig{};
  a.lag = Vec2(0.0, 0.01);
  EXPECT_FALSE(a.ideal());
  a = ActuatorConfig{};
  a.dead_time = 2 * kT;
  EXPECT_FALSE(a.ideal());
  a = ActuatorConfig{};
  a.mode = DriveMode::kSpeed;
  EXPECT_FALSE(a.ideal());
}

// A force-mode drive's dead-time line starts with zero commands whatever speed reset() is given
// (the speed is the idle command of a speed-mode drive only): the first periods apply no force.
TEST(Actuator, ForceModeStartsIdleAtZeroForce) {
  ActuatorConfig c;
  c.dead_time = 2 * kT;
  Actuator a(c, kT, 1);
  a.reset(Vec2(0.3, -0.2));
  for (int k = 0; k < 2; ++k) {
    a.command(Vec2(10.0, 10.0), Vec2::Zero());
    EXPECT_EQ(a.step(Vec2::Zero()), Vec2::Zero()) << k;
  }
  a.command(Vec2(10.0, 10.0), Vec2::Zero());
  EXPECT_EQ(a.step(Vec2::Zero()), Vec2(10.0, 10.0));
}

TEST(Actuator, PresetsAreTheDocumentedDrives) {
  EXPECT_TRUE(actuator_preset("ideal").ideal());
  for (const char* name : {"industrial", "industrial_speed"}) {
    const ActuatorConfig a = actuator_preset(name);
    EXPECT_EQ(a.lag, Vec2::Constant(0.02)) << name;
    EXPECT_EQ(a.rate_limit, Vec2::Constant(2000.0)) << name;
    EXPECT_TRUE(a.max_force.array().isInf().all()) << name;
    EXPECT_EQ(a.dead_time, 0.0) << name;
    EXPECT_EQ(a.mode, std::string(name) == "industrial" ? DriveMode::kForce : DriveMode::kSpeed) << name;
  }
  EXPECT_THROW(actuator_preset("fast"), ConfigError);
}

TEST(Actuator, LagRateLimitAndDeadTimeFollowTheirLaws) {
  ActuatorConfig c;
  c.lag = Vec2(0.02, 0.0);
  c.rate_limit = Vec2(1e12, 2000.0);
  c.dead_time = 0.004;  // two periods
  Actuator a(c, kT, 4);
  const double h = kT / 4;
  for (int k = 0; k < 50; ++k) {
    a.command(Vec2(10.0, 10.0), Vec2::Zero());
    for (int j = 0; j < 4; ++j) {
      const Vec2 f = a.step(Vec2::Zero());
      const int steps = (k - 2) * 4 + j + 1;  // RK4 steps since the command arrived
      const double lagged = k < 2 ? 0.0 : 10.0 * -std::expm1(-steps * h / 0.02);
      const double ramped = k < 2 ? 0.0 : std::min(10.0, 2000.0 * h * steps);
      EXPECT_NEAR(f[0], lagged, 1e-12) << k << " " << j;
      EXPECT_NEAR(f[1], ramped, 1e-12) << k << " " << j;
    }
  }
  EXPECT_GT(a.limited_steps(), 0);  // the ramp of y was limited until it reached 10 N
}

// A step is counted as limited only when a limit acted on it: commands inside every limit leave
// the count at 0, one beyond the force limit counts every step it is held.
TEST(Actuator, OnlyStepsALimitActedOnAreCounted) {
  ActuatorConfig c;
  c.max_force = Vec2(50.0, 50.0);
  Actuator a(c, kT, 4);
  for (int k = 0; k < 25; ++k) {
    a.command(Vec2(0.1 * std::sin(0.1 * k), -0.1), Vec2::Zero());
    for (int j = 0; j < 4; ++j) a.step(Vec2::Zero());
  }
  EXPECT_EQ(a.limited_steps(), 0);
  a.reset(Vec2::Zero());
  for (int k = 0; k < 3; ++k) {
    a.command(Vec2(0.0, 60.0), Vec2::Zero());
    for (int j = 0; j < 4; ++j) a.step(Vec2::Zero());
  }
  EXPECT_EQ(a.limited_steps(), 12);
}

TEST(Actuator, SpeedModeTracksTheSpeedReferenceWithItsGain) {
  ActuatorConfig c;
  c.mode = DriveMode::kSpeed;
  c.speed_gain = Vec2(100.0, 200.0);
  c.max_speed = Vec2(0.5, 0.5);
  Actuator a(c, kT, 1);
  a.reset(Vec2::Zero());
  a.command(Vec2(1e9, 1e9), Vec2(0.2, 0.9));  // the force argument is ignored
  const Vec2 f = a.step(Vec2(0.1, 0.1));
  EXPECT_DOUBLE_EQ(f[0], 100.0 * (0.2 - 0.1));
  EXPECT_DOUBLE_EQ(f[1], 200.0 * (0.5 - 0.1));  // the reference clipped to max_speed, and counted
  EXPECT_EQ(a.limited_steps(), 1);
  a.command(Vec2::Zero(), Vec2(0.2, -0.3));  // both inside max_speed: not counted
  a.step(Vec2(0.1, 0.1));
  EXPECT_EQ(a.limited_steps(), 1);
}

// ---------------------------------------------------------------- estimator model

// On the default crane and on one whose masses and lengths tell each other apart.
TEST(Estimator, AxisModelIsTheLinearisationOfTheDynamicsAtRest) {
  for (const CraneParams& crane : {CraneParams{}, test::generic_crane()}) {
    EstimatorConfig c;
    c.nominal = crane;
    c.nominal.f_rx = c.nominal.f_ry = 0.0;  // Coulomb friction is the unknown force's job
    c.nominal.k_rx = c.nominal.k_ry = 0.0;
    c.nominal.d_x = 0.3;
    c.nominal.d_y = 0.4;
    c.nominal.d_2 = 0.07;
    c.nominal.d_4 = 0.09;
    for (int axis = 0; axis < 2; ++axis) {
      const AxisModel m = estimator_axis_model(c, axis, kT);
      const int coord[3] = {axis, kTh1 + axis, kTh3 + axis};
      // Central differences of the nonlinear forward dynamics at rest.
      for (int j = 0; j < 7; ++j) {
        const double e = 1e-6;
        Vec6 q = Vec6::Zero(), qd = Vec6::Zero();
        Vec2 F = Vec2::Zero();
        auto acc = [&](double s) {
          Vec6 qq = q, vv = qd, a;
          Vec2 ff = F;
          if (j < 3) qq[coord[j]] += s;
          else if (j < 6) vv[coord[j - 3]] += s;
          else ff[axis] += s;
          EXPECT_EQ(forward_dynamics(c.nominal, qq, vv, ff, Vec6::Zero(), a), DynamicsStatus::kOk);
          return a;
        };
        const Vec6 d = (acc(e) - acc(-e)) / (2 * e);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(m.A(3 + i, j), d[coord[i]], 1e-6 * (1 + std::abs(d[coord[i]])))
            << "axis " << axis << " row " << i << " col " << j;
        // The other axis' coordinates do not move at rest (the axes decouple).
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(d[i == 0 ? 1 - axis : (i == 1 ? kTh2 - axis : kTh4 - axis)], 0.0, 1e-6);
      }
      EXPECT_EQ((m.B.segment<3>(3)), (m.A.block<3, 1>(3, 6)));  // the force and the unknown force enter alike
    }
  }
}

EstimatorConfig kalman() {
  EstimatorConfig c;
  c.kind = EstimatorKind::kKalman;
  return c;
}

// max_coast must cover the longest sensor period, and exactly that is enough: with every channel
// read every period, one period of coasting; with a channel read every 5 periods, 5 periods.
TEST(Estimator, MaxCoastOfExactlyTheLongestSensorPeriodIsAccepted) {
  SensorConfig s;
  EstimatorConfig c = kalman();
  c.max_coast = kT;
  EXPECT_EQ(error_of([&] { StateEstimator(c, s, kT); }), "");
  s.period[kTh1] = 5 * kT;
  c.max_coast = 5 * kT;
  EXPECT_EQ(error_of([&] { StateEstimator(c, s, kT); }), "");
  c.max_coast = 5 * kT * (1 - 1e-6);
  const std::string e = error_of([&] { StateEstimator(c, s, kT); });
  EXPECT_NE(e.find("EstimatorConfig.max_coast"), std::string::npos) << e;
  EXPECT_NE(e.find(">= the longest sensor period (0.01 s)"), std::string::npos) << e;
}

// max_coast is counted in whole control periods with a tolerance of one in a billion periods
// (the rounding of max_coast / T): 5 periods less 0.9e-9 of one are still 5, less 1.2e-9 are 4,
// too few for a channel read every 5 periods.
TEST(Estimator, MaxCoastIsCountedInWholePeriodsToOneInABillion) {
  SensorConfig s;
  s.period[kTh1] = 5 * kT;
  EstimatorConfig c = kalman();
  c.max_coast = (5 - 0.9e-9) * kT;
  EXPECT_EQ(error_of([&] { StateEstimator(c, s, kT); }), "");
  c.max_coast = (5 - 1.2e-9) * kT;
  EXPECT_NE(error_of([&] { StateEstimator(c, s, kT); }).find("EstimatorConfig.max_coast"), std::string::npos);
}

// The refusals of an unmeasured channel quote its value, 0, whole.
TEST(Estimator, AnUnmeasuredChannelIsRefusedQuotingItsValue) {
  SensorConfig s;
  s.measured[kX] = 0.0;
  EXPECT_EQ(error_of([&] { StateEstimator(kalman(), s, kT); }),
            "SensorConfig.measured[x] must be 1: the 'kalman' estimator needs the trolley position of each axis "
            "(got 0)");
  s = SensorConfig{};
  s.measured[kTh3] = 0.0;
  EstimatorConfig d;
  d.kind = EstimatorKind::kDifference;
  EXPECT_EQ(error_of([&] { StateEstimator(d, s, kT); }),
            "SensorConfig.measured[th3] must be 1 for the 'difference' estimator, which differentiates every channel "
            "(the 'kalman' estimator can do without a payload angle) (got 0)");
}

TEST(Estimator, BadConfigurationNamesTheFieldAndTheRule) {
  SensorConfig s;
  s.measured[kY] = 0.0;
  EXPECT_NE(error_of([&] { StateEstimator(kalman(), s, kT); }).find("SensorConfig.measured[y]"), std::string::npos);
  s = SensorConfig{};
  s.measured[kTh1] = s.measured[kTh3] = 0.0;
  EXPECT_NE(error_of([&] { StateEstimator(kalman(), s, kT); }).find("measured[th1, th3] must not both be 0"),
            std::string::npos);
  s = SensorConfig{};  // the y axis' angles are named as its own
  s.measured[kTh2] = s.measured[kTh4] = 0.0;
  EXPECT_NE(error_of([&] { StateEstimator(kalman(), s, kT); }).find("SensorConfig.measured[th2, th4] must not both be 0"),
            std::string::npos) << error_of([&] { StateEstimator(kalman(), s, kT); });
  s = SensorConfig{};
  s.measured[kTh4] = 0.0;
  EXPECT_EQ(error_of([&] { StateEstimator(kalman(), s, kT); }), "");  // the payload angle may be missing
  EstimatorConfig d;
  d.kind = EstimatorKind::kDifference;
  EXPECT_NE(error_of([&] { StateEstimator(d, s, kT); }).find("measured[th4]"), std::string::npos);
  EXPECT_NE(error_of([&] { StateEstimator(EstimatorConfig{}, SensorConfig{}, kT); }).find("EstimatorConfig.kind"),
            std::string::npos);
  EstimatorConfig c = kalman();
  c.max_coast = 0.004;
  EXPECT_NE(error_of([&] { StateEstimator(c, sensor_preset("industrial"), kT); }).find("EstimatorConfig.max_coast"),
            std::string::npos);
  c = kalman();
  c.force_noise = -1;
  EXPECT_NE(error_of([&] { StateEstimator(c, SensorConfig{}, kT); }).find("EstimatorConfig.force_noise"),
            std::string::npos);
}

// A noise density that passes its range check but overflows the process covariance gives a
// Riccati iteration that never settles: the design is refused at construction, naming the axis
// it failed on (x, the first designed) and the fields that set the iteration.
TEST(Estimator, AnOverflowingNoiseDensityIsRefusedNamingTheAxis) {
  EstimatorConfig c = kalman();
  c.acceleration_noise = 1e300;
  const std::string e = error_of([&] { StateEstimator(c, SensorConfig{}, kT); });
  EXPECT_NE(e.find("EstimatorConfig.acceleration_noise, angular_noise, force_noise"), std::string::npos) << e;
  EXPECT_NE(e.find("does not converge for axis x with these sensors"), std::string::npos) << e;
}

// The Riccati iteration has a budget of 200 000 steps. With process noise about 1e-7 of the
// defaults and the x axis' angles read every 8 and 125 periods (a schedule of 1000 periods,
// checked once a cycle), axis x settles at step 199 000 for a noise scale of 1.052e-7 and at step
// 200 000 for 1.04975e-7 (found by bisection on an instrumented copy: at step 199 000 the change
// over a cycle is 0.969 and 1.014 times its tolerance, at step 200 000 the second's is 0.982
// times it). The first design is accepted; the second is refused, its settling step being one
// past the budget's last.
TEST(Estimator, RiccatiBudgetIsTwoHundredThousandSteps) {
  SensorConfig s;
  s.period[kTh1] = 8 * kT;
  s.period[kTh3] = 125 * kT;
  auto design = [&](double scale) {
    EstimatorConfig c = kalman();
    c.max_coast = 1.0;
    c.acceleration_noise = 0.01 * scale;
    c.angular_noise = 0.02 * scale;
    c.force_noise = 10.0 * scale;
    return error_of([&] {
      const StateEstimator est(c, s, kT);
      EXPECT_EQ(est.schedule_length(), 1000);
    });
  };
  EXPECT_EQ(design(1.052e-7), "");
  EXPECT_NE(design(1.04975e-7).find("does not converge for axis x"), std::string::npos);
}

// Runs the estimator on the exact linear model of one axis, driven by its own process noise and
// read through the industrial sensors: the measured error covariance must match the filter's
// periodic steady-state covariance. Both axes, every phase averaged.
TEST(Estimator, ErrorCovarianceMatchesTheDesignOnItsOwnModel) {
  const SensorConfig s = sensor_preset("industrial");
  SensorConfig noisy = s;
  noisy.resolution.setZero();  // quantisation as Gaussian noise of the same variance, for the model
  for (int i = 0; i < 6; ++i)
    noisy.noise_std[i] = std::sqrt(s.noise_std[i] * s.noise_std[i] + s.resolution[i] * s.resolution[i] / 12.0);
  noisy.dropout_fraction.setZero();
  const EstimatorConfig c = kalman();
  StateEstimator est(c, noisy, kT);
  std::mt19937_64 rng(12);
  std::normal_distribution<double> N01;
  for (int axis = 0; axis < 2; ++axis) {
    const AxisModel m = estimator_axis_model(c, axis, kT);
    // A square root of the (semi-definite) process noise covariance.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 7, 7>> eig(m.Qd);
    const Eigen::Matrix<double, 7, 7> L =
        eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
    SensorChain chain(noisy, kT);
    chain.reset(Vec6::Zero());
    est.reset();
    Eigen::Matrix<double, 7, 1> x = Eigen::Matrix<double, 7, 1>::Zero();
    Eigen::Matrix<double, 7, 7> sum = Eigen::Matrix<double, 7, 7>::Zero(), design = sum;
    const int coord[3] = {axis, kTh1 + axis, kTh3 + axis};
    const int n = 400000, skip = 20000;
    Estimate e;
    for (int k = 0; k < n; ++k) {
      Vec6 q = Vec6::Zero();
      for (int i = 0; i < 3; ++i) q[coord[i]] = x[i];
      SensorReading r;
      chain.sample(k, q, r);
      const Vec2 F(0.0, 0.0);
      est.update(r, F, e);
      if (k >= skip) {
        Eigen::Matrix<double, 7, 1> err;
        for (int i = 0; i < 3; ++i) {
          err[i] = e.q[coord[i]] - x[i];
          err[3 + i] = e.qd[coord[i]] - x[3 + i];
        }
        err[6] = e.force[axis] - x[6];
        sum += err * err.transpose();
        design += est.covariance(axis, k % est.schedule_length());
      }
      Eigen::Matrix<double, 7, 1> w;
      for (int i = 0; i < 7; ++i) w[i] = N01(rng);
      x = m.Phi * x + L * w;
    }
    for (int i = 0; i < 7; ++i) {
      const double measured = sum(i, i) / (n - skip), predicted = design(i, i) / (n - skip);
      std::printf("[ kalman ] axis %d state %d: error sd measured %.4g, design %.4g (ratio %.3f)\n", axis, i,
                  std::sqrt(measured), std::sqrt(predicted), measured / predicted);
      EXPECT_NEAR(measured / predicted, 1.0, 0.2) << "axis " << axis << " state " << i;
    }
  }
}

// Noise-free readings of the real (nonlinear) plant through latency and slow sampling: the
// estimate converges to the true state, with no bias.
TEST(Estimator, UnbiasedOnNoiseFreeDataOfTheNonlinearPlant) {
  SensorConfig s = sensor_preset("industrial");
  s.noise_std.setZero();
  s.resolution.setZero();
  s.dropout_fraction.setZero();
  SimulationConfig cfg;
  cfg.duration = 30.0;
  cfg.initial.q << 0, 0, 0.03, -0.02, 0.03, -0.02;
  cfg.reference.moves = {test::paper_move()};
  cfg.sensors = s;
  cfg.estimator = kalman();
  TdeLqr ctl;
  SimulationLog log(cfg.num_samples(kT));
  const SimulationSummary sum = simulate(cfg, ctl, log.view());
  ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
  const std::int64_t n = sum.samples, from = n / 3;
  for (int i = 0; i < 6; ++i) {
    double mean = 0, peak = 0, mean_rate = 0;
    for (std::int64_t k = from; k < n; ++k) {
      const double e = log.q_est[6 * k + i] - log.q[6 * k + i], er = log.qd_est[6 * k + i] - log.qd[6 * k + i];
      mean += e;
      mean_rate += er;
      peak = std::max(peak, std::abs(e));
    }
    mean /= static_cast<double>(n - from);
    mean_rate /= static_cast<double>(n - from);
    std::printf("[ kalman ] noise-free channel %d: mean error %.3g, peak %.3g, mean rate error %.3g\n", i, mean, peak,
                mean_rate);
    EXPECT_LT(std::abs(mean), 1e-6) << i;  // measured: 5e-8 at most
    EXPECT_LT(std::abs(mean_rate), 1e-5) << i;
    EXPECT_LT(peak, 1e-5) << i;  // measured: 1.6e-6 at most
  }
}

// A dropped sample is coasted through; a channel silent beyond max_coast makes the estimate NaN
// (a fault sample for the controller's policy) until it returns, and then it recovers.
// The design's covariance is the steady state of the Riccati recursion, to better than its
// 1e-13 stopping rule: the same recursion written out here (every channel read every period
// without latency, so one phase and the 7 physical states), run from another start until a step
// changes it by at most 1e-15 relative, agrees with it to 1e-9 relative (measured: 2.5e-11 at
// most). Twice: with the default noise (the covariance's largest entry is 5 to 8) and with every
// noise a thousand times quieter (7e-6 to 1.1e-5), so that the stopping rule is seen to be
// relative to the covariance's size on either side of 1: a rule divided by the size instead
// stopped the quiet design early, 0.9-1.5 % from the steady state.
TEST(Estimator, CovarianceIsTheConvergedRiccatiSolution) {
  for (const double scale : {1.0, 1e-3}) {
    SensorConfig s;
    s.noise_std << 2e-4, 3e-4, 1e-3, 2e-3, 1.5e-3, 2.5e-3;
    s.noise_std *= scale;
    EstimatorConfig c = kalman();
    c.acceleration_noise *= scale;
    c.angular_noise *= scale;
    c.force_noise *= scale;
    const StateEstimator est(c, s, kT);
    ASSERT_EQ(est.schedule_length(), 1);
    for (int axis = 0; axis < 2; ++axis) {
      const AxisModel m = estimator_axis_model(c, axis, kT);
      Eigen::Matrix<double, 3, 7> H = Eigen::Matrix<double, 3, 7>::Zero();
      Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
      const int coord[3] = {axis, kTh1 + axis, kTh3 + axis};
      for (int j = 0; j < 3; ++j) {
        H(j, j) = 1.0;  // the axis' states: positions (x or y, th1 or th2, th3 or th4), then rates
        R(j, j) = std::max(s.noise_std[coord[j]] * s.noise_std[coord[j]], c.min_variance);
      }
      Eigen::Matrix<double, 7, 7> P = Eigen::Matrix<double, 7, 7>::Identity(), post;
      const Eigen::Matrix<double, 7, 7> I = Eigen::Matrix<double, 7, 7>::Identity();
      for (int k = 0; k < 1000000; ++k) {
        const Eigen::Matrix3d S = H * P * H.transpose() + R;
        const Eigen::Matrix<double, 7, 3> K = P * H.transpose() * S.inverse();
        post = (I - K * H) * P * (I - K * H).transpose() + K * R * K.transpose();
        const Eigen::Matrix<double, 7, 7> next = m.Phi * post * m.Phi.transpose() + m.Qd;
        const double change = (next - P).cwiseAbs().maxCoeff();
        P = 0.5 * (next + next.transpose());
        if (k > 100 && change <= 1e-15 * P.cwiseAbs().maxCoeff()) break;
      }
      const Eigen::MatrixXd design = est.covariance(axis, 0);
      ASSERT_EQ(design.rows(), 7);
      EXPECT_LE((design - post).cwiseAbs().maxCoeff(), 1e-9 * post.cwiseAbs().maxCoeff())
          << "axis " << axis << ", noise x " << scale << ", largest entry " << post.cwiseAbs().maxCoeff();
    }
  }
}

// The periodic Riccati iteration checks its stopping rule once per schedule cycle, from the end
// of the second cycle on. With sample periods of 5, 7 and 9 control periods (a 315-period
// schedule) and low noise it stops at that first check, at step 630: its covariances are those
// of that cycle, bit for bit (a rule that checked from the third cycle on returned the next
// cycle's, within the 1e-13 tolerance: a difference only the bits show). Regenerate deliberately.
// covariance() answers for the phases of the schedule only: one before the first and one past
// the last give an empty matrix, not a read outside the table.
TEST(Estimator, CovarianceOutsideTheScheduleIsEmpty) {
  SensorConfig s;
  s.period[kTh1] = 3 * kT;
  const StateEstimator est(kalman(), s, kT);
  ASSERT_EQ(est.schedule_length(), 3);
  for (int axis = 0; axis < 2; ++axis) {
    EXPECT_EQ(est.covariance(axis, 2).rows(), 7);
    EXPECT_EQ(est.covariance(axis, 3).size(), 0);
    EXPECT_EQ(est.covariance(axis, -1).size(), 0);
  }
}

TEST(Estimator, LongScheduleDesignIsBitIdenticalToItsRecordedCovariances) {
  SensorConfig s;
  s.period << 5 * kT, 5 * kT, 7 * kT, 7 * kT, 9 * kT, 9 * kT;
  s.noise_std.setConstant(1e-5);
  EstimatorConfig c = kalman();
  c.max_coast = 0.5;
  const StateEstimator est(c, s, kT);
  ASSERT_EQ(est.schedule_length(), 315);
  double sum[2] = {0.0, 0.0};
  for (int axis = 0; axis < 2; ++axis)
    for (int phase = 0; phase < 315; ++phase) {
      const Eigen::MatrixXd P = est.covariance(axis, phase);
      for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 7; ++j) sum[axis] += P(i, j) * (1 + i + 7 * j);
    }
  // x86-64's bits; on ARM Eigen's scalar path rounds the design's sums differently in the last
  // bits (docs/platforms.md), so there the golden logs' cross-platform bound applies.
#if defined(__x86_64__)
  EXPECT_EQ(sum[0], 0x1.46c3d269832cbp+15) << std::hexfloat << sum[0];
  EXPECT_EQ(sum[1], 0x1.1152185af39a1p+16) << std::hexfloat << sum[1];
#else
  EXPECT_NEAR(sum[0], 0x1.46c3d269832cbp+15, 1e-9 * 0x1.46c3d269832cbp+15);
  EXPECT_NEAR(sum[1], 0x1.1152185af39a1p+16, 1e-9 * 0x1.1152185af39a1p+16);
#endif
}

// The Kalman filter starts from its first readings (at rest, no unknown force), not from zero:
// the first estimate of a crane at rest 2 m out with a swing is the reading, exactly, since the
// correction then has nothing to correct; after reset() again.
TEST(Estimator, FirstEstimateIsTheFirstReading) {
  // Exact readings every period, without latency and with 1 and 2 periods of it: the delay line
  // starts full of the first reading, so its first innovation is 0.
  for (const double latency : {0.0, kT, 2 * kT}) {
    SensorConfig s;
    s.latency.setConstant(latency);
    StateEstimator est(kalman(), s, kT);
    SensorChain chain(s, kT);
    Vec6 q;
    q << 2.0, -1.0, 0.05, -0.03, 0.02, 0.01;
    for (int round = 0; round < 2; ++round) {
      chain.reset(q);
      est.reset();
      SensorReading r;
      chain.sample(0, q, r);
      Estimate e;
      ASSERT_EQ(est.update(r, Vec2::Zero(), e), EstimatorStatus::kOk);
      for (int i = 0; i < 6; ++i)
        EXPECT_EQ(e.q[i], q[i]) << "latency " << latency << " round " << round << " channel " << i;
      EXPECT_EQ(e.qd, Vec6::Zero()) << latency;
      EXPECT_EQ(e.force, Vec2::Zero()) << latency;
    }
  }
}

// A dropped sample is left out of the correction, as if it had read exactly what the filter
// predicted: at rest (trolleys anywhere, angles 0) on exact readings the estimate stays the
// state whichever channel's sample is lost, and however often.
TEST(Estimator, ADroppedSampleLeavesAnEstimateAtRestWhereItIs) {
  Vec6 q;
  q << 2.0, -1.0, 0.0, 0.0, 0.0, 0.0;
  for (int lost = 0; lost < 6; ++lost) {
    StateEstimator est(kalman(), SensorConfig{}, kT);
    SensorReading r;
    r.value = q;
    Estimate e;
    for (int k = 0; k < 20; ++k) {
      r.fresh = k % 3 == 1 ? static_cast<std::uint8_t>(0x3fu & ~(1u << lost)) : 0x3fu;
      est.update(r, Vec2::Zero(), e);
      EXPECT_EQ(e.q, q) << "lost " << lost << " cycle " << k;
      EXPECT_EQ(e.qd, Vec6::Zero()) << "lost " << lost << " cycle " << k;
    }
  }
}

// A sample is left out of the correction when it is flagged not fresh exactly as when it is
// NaN: in motion, the two estimates are the same bit for bit, whichever channel it is.
TEST(Estimator, ASampleNotFreshIsLeftOutLikeANaNOne) {
  for (int lost = 0; lost < 6; ++lost) {
    StateEstimator flagged(kalman(), SensorConfig{}, kT), nan(kalman(), SensorConfig{}, kT);
    Estimate a, b;
    for (int k = 0; k < 40; ++k) {
      SensorReading r;
      r.value = wave(k);
      r.fresh = 0x3fu;
      SensorReading s = r;
      if (k % 4 == 2) {
        r.fresh = static_cast<std::uint8_t>(0x3fu & ~(1u << lost));  // the held value stays in r
        s.value[lost] = std::numeric_limits<double>::quiet_NaN();
      }
      flagged.update(r, Vec2::Zero(), a);
      nan.update(s, Vec2::Zero(), b);
      EXPECT_EQ(a.q, b.q) << "lost " << lost << " cycle " << k;
      EXPECT_EQ(a.qd, b.qd) << "lost " << lost << " cycle " << k;
    }
  }
}

// With no fresh sample in its first cycle the estimator starts from the held readings and makes
// no correction: they are its estimate bit for bit, the sign of a -0.0 included.
TEST(Estimator, AFirstCycleWithoutFreshSamplesIsTheHeldReadings) {
  StateEstimator est(kalman(), SensorConfig{}, kT);
  SensorReading r;
  r.value.setConstant(-0.0);
  r.fresh = 0;
  Estimate e;
  est.update(r, Vec2::Zero(), e);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(e.q[i], 0.0) << i;
    EXPECT_TRUE(std::signbit(e.q[i])) << i;
  }
}

// The difference estimator's first rate of a channel whose first readings were lost: no
// difference with nothing before it (the rate stays 0), then the slope over the periods since
// that first valid reading.
TEST(Estimator, DifferenceRateStartsAtTheFirstValidReading) {
  EstimatorConfig c;
  c.kind = EstimatorKind::kDifference;
  c.filter_time_constant = 0.0;  // the raw difference
  c.max_coast = 0.02;
  StateEstimator est(c, SensorConfig{}, kT);
  SensorReading r;
  Estimate e;
  for (int k = 0; k < 6; ++k) {
    r.value.setConstant(0.01 * k);
    r.fresh = k < 3 ? 0x3eu : 0x3fu;  // x lost in the first three periods
    est.update(r, Vec2::Zero(), e);
    if (k <= 3) EXPECT_EQ(e.qd[kX], 0.0) << k;
    else EXPECT_NEAR(e.qd[kX], 0.01 / kT, 1e-9) << k;
    EXPECT_NEAR(e.qd[kY], k == 0 ? 0.0 : 0.01 / kT, 1e-9) << k;
  }
}

// The sampling schedule (the least common multiple of the measured channels' periods) may be
// 1000 control periods long, not more: periods of 8 and 125 periods give exactly 1000; 8, 125 and 3
// give 3000 and are refused, naming the field.
TEST(Estimator, ScheduleOfExactlyTheLimitIsAccepted) {
  SensorConfig s;
  s.period << 8 * kT, 125 * kT, 8 * kT, 8 * kT, 8 * kT, 8 * kT;
  EstimatorConfig c = kalman();
  c.max_coast = 0.5;
  const StateEstimator est(c, s, kT);
  EXPECT_EQ(est.schedule_length(), 1000);
  s.period[kTh1] = 3 * kT;
  EXPECT_NE(error_of([&] { StateEstimator(c, s, kT); }).find("SensorConfig.period"), std::string::npos)
      << error_of([&] { StateEstimator(c, s, kT); });
}

// A first reading that is already a dropout (NaN) starts its state at 0, not at the NaN: the
// other channels' states are their readings, and the filter stays finite.
TEST(Estimator, FirstReadingDroppedStartsThatStateAtZero) {
  SensorConfig s;
  StateEstimator est(kalman(), s, kT);
  SensorChain chain(s, kT);
  Vec6 q;
  q << 2.0, -1.0, 0.05, -0.03, 0.02, 0.01;
  chain.reset(q);
  SensorReading r;
  chain.sample(0, q, r);
  r.value[kTh1] = std::numeric_limits<double>::quiet_NaN();
  Estimate e;
  est.update(r, Vec2::Zero(), e);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(e.q[i], i == kTh1 ? 0.0 : q[i]) << "channel " << i;
  EXPECT_TRUE(e.qd.allFinite());
}

// A channel sampled every 3 periods and delivered 1 period late is fresh at phases 1, 4, 7, ...
// of the schedule (the design's gains must sit at those phases: 2 x latency is not a multiple
// of the period here, so a schedule read backwards, phase + latency, misses every sample). On a
// moving crane with exact readings the trolley's estimate then stays within 1 mm; with its only
// sensor never used it would coast on the model.
TEST(Estimator, ASlowLateChannelIsUsedAtItsFreshPhases) {
  SensorConfig s;
  s.period[kX] = 3 * kT;
  s.latency[kX] = 1 * kT;
  StateEstimator est(kalman(), s, kT);
  ASSERT_EQ(est.schedule_length(), 3);
  SensorChain chain(s, kT);
  chain.reset(wave(0));
  double worst = 0.0;
  Estimate e;
  for (int k = 0; k < 3000; ++k) {
    SensorReading r;
    chain.sample(k, wave(k), r);
    est.update(r, Vec2::Zero(), e);
    if (k > 300) worst = std::max(worst, std::abs(e.q[kX] - wave(k)[kX]));
  }
  std::printf("[ schedule ] x sampled every 3 periods, 1 late: worst estimate error %.3g m\n", worst);
  EXPECT_LT(worst, 1e-3);
}

// reset() is a fresh start: the same readings after a reset give the estimates of a new estimator.
TEST(Estimator, ResetIsAFreshStart) {
  const SensorConfig s = sensor_preset("industrial");
  for (EstimatorKind kind : {EstimatorKind::kKalman, EstimatorKind::kDifference}) {
    EstimatorConfig c;
    c.kind = kind;
    StateEstimator fresh(c, s, kT), used(c, s, kT);
    SensorChain chain(s, kT);
    std::vector<SensorReading> readings(300);
    chain.reset(Vec6::Zero());
    for (int k = 0; k < 300; ++k) chain.sample(k, wave(k), readings[k]);
    Estimate a, b;
    for (int k = 0; k < 300; ++k) used.update(readings[(k * 7) % 300], Vec2(1.0, -1.0), b);  // other data
    used.reset();
    for (int k = 0; k < 300; ++k) {
      const EstimatorStatus sa = fresh.update(readings[k], Vec2(0.5, 0.25), a);
      const EstimatorStatus sb = used.update(readings[k], Vec2(0.5, 0.25), b);
      ASSERT_EQ(sa, sb) << k;
      for (int i = 0; i < 6; ++i) {
        ASSERT_TRUE(a.q[i] == b.q[i] || (std::isnan(a.q[i]) && std::isnan(b.q[i]))) << k << " " << i;
        ASSERT_TRUE(a.qd[i] == b.qd[i] || (std::isnan(a.qd[i]) && std::isnan(b.qd[i]))) << k << " " << i;
      }
    }
  }
}

TEST(Estimator, CoastsThroughDropoutsAndFaultsOnAStaleChannel) {
  const SensorConfig s = sensor_preset("lab");
  EstimatorConfig c = kalman();
  c.max_coast = 0.02;  // 10 periods
  StateEstimator est(c, s, kT);
  SensorReading r;
  r.value = Vec6::Constant(0.01);
  r.fresh = 0x3F;
  Estimate e;
  for (int k = 0; k < 100; ++k) ASSERT_EQ(est.update(r, Vec2::Zero(), e), EstimatorStatus::kOk);
  r.value[kTh3] = std::numeric_limits<double>::quiet_NaN();  // th3 drops out
  EXPECT_EQ(est.update(r, Vec2::Zero(), e), EstimatorStatus::kCoasting);
  EXPECT_TRUE(e.q.allFinite());
  for (int k = 0; k < 9; ++k) EXPECT_EQ(est.update(r, Vec2::Zero(), e), EstimatorStatus::kCoasting) << k;
  EXPECT_EQ(est.update(r, Vec2::Zero(), e), EstimatorStatus::kFault);  // the 11th period without th3
  EXPECT_EQ(e.stale, 1u << kTh3);
  EXPECT_TRUE(e.q.array().isNaN().all() && e.qd.array().isNaN().all());
  r.value[kTh3] = 0.01;  // back
  EXPECT_EQ(est.update(r, Vec2::Zero(), e), EstimatorStatus::kOk);
  EXPECT_TRUE(e.q.allFinite());
  EXPECT_NEAR(e.q[kTh3], 0.01, 1e-3);
}

// The difference estimator on ramps of six different slopes: q is the reading, qd the slope
// through the first-order low-pass, r_n = s (1 - (1 - beta)^n) after n differences with
// beta = 1 - exp(-T / tau) (no rate value was checked before: a rate of (y - y_last) times the
// time span survived); a channel fresh every third period differences over its three periods;
// tau = 0 gives the slope at the second sample.
TEST(Estimator, DifferenceRatesAreTheFilteredSlopeOfEachChannel) {
  for (const double tau : {0.01, 0.0}) {
    EstimatorConfig c;
    c.kind = EstimatorKind::kDifference;
    c.filter_time_constant = tau;
    StateEstimator est(c, SensorConfig{}, kT);
    const double beta = tau > 0.0 ? 1.0 - std::exp(-kT / tau) : 1.0;
    const Vec6 slope = (Vec6() << 0.3, -0.2, 0.05, -0.07, 0.11, 0.013).finished();
    SensorReading r;
    Estimate e;
    int n[6] = {0, 0, 0, 0, 0, 0};  // differences taken so far per channel
    for (int k = 0; k < 60; ++k) {
      r.fresh = 0;
      for (int i = 0; i < 6; ++i) {
        if (i == 1 && k % 3 != 0) continue;  // y: a sample every third period, held between
        r.value[i] = 0.1 * (i + 1) + slope[i] * k * kT;
        r.fresh |= static_cast<std::uint8_t>(1u << i);
        if (k > 0) ++n[i];
      }
      ASSERT_EQ(est.update(r, Vec2::Zero(), e), EstimatorStatus::kOk) << k;
      for (int i = 0; i < 6; ++i) {
        ASSERT_EQ(e.q[i], r.value[i]) << k;
        const double want = slope[i] * (1.0 - std::pow(1.0 - beta, n[i]));
        ASSERT_NEAR(e.qd[i], want, 1e-9 * std::abs(slope[i])) << "k " << k << " channel " << i;
      }
      ASSERT_TRUE(e.force.array().isNaN().all());
    }
    EXPECT_NEAR(e.qd[0], 0.3, tau > 0.0 ? 1e-3 : 1e-12);
  }
}

TEST(Simulation, SpeedDriveNeedsAControllerThatCommandsSpeed) {
  SimulationConfig cfg;
  cfg.duration = 1.0;
  cfg.actuator = actuator_preset("industrial_speed");
  ShapedPd pd;  // a force law: no desired acceleration to integrate
  SimulationLog log(cfg.num_samples(kT));
  EXPECT_NE(error_of([&] { simulate(cfg, pd, log.view()); }).find("ActuatorConfig.mode"), std::string::npos);
  TdeLqr lqr;
  EXPECT_EQ(simulate(cfg, lqr, log.view()).status, SimulationStatus::kCompleted);
  cfg.sensors = sensor_preset("lab");
  cfg.estimator = kalman();
  // The drive reports its force (every preset's sensors): the filter takes that as its input.
  EXPECT_EQ(simulate(cfg, lqr, log.view()).status, SimulationStatus::kCompleted);
  cfg.sensors.force_measured[kY] = 0.0;  // one axis without the report: the force is unknown there
  EXPECT_NE(error_of([&] { simulate(cfg, lqr, log.view()); }).find("EstimatorConfig.input"), std::string::npos);
  cfg.estimator.input = EstimatorInput::kNone;
  EXPECT_EQ(simulate(cfg, lqr, log.view()).status, SimulationStatus::kCompleted);
}

TEST(Simulation, TruthNeedsIdealSensors) {
  SimulationConfig cfg;
  cfg.sensors = sensor_preset("lab");
  TdeLqr lqr;
  SimulationLog log(cfg.num_samples(kT));
  EXPECT_NE(error_of([&] { simulate(cfg, lqr, log.view()); }).find("EstimatorConfig.kind is 'truth'"), std::string::npos);
}

// The estimator's update, the sensors' sample and the drive's step allocate nothing.
TEST(NoAlloc, SensingChainAllocatesNothing) {
  const SensorConfig s = sensor_preset("industrial");
  SensorChain chain(s, kT);
  StateEstimator est(kalman(), s, kT);
  EstimatorConfig dc;
  dc.kind = EstimatorKind::kDifference;
  StateEstimator diff(dc, s, kT);
  Actuator drive(actuator_preset("industrial"), kT, 4);
  SensorReading r;
  Estimate e;
  test_support::AllocationCounter count;
  for (std::int64_t k = 0; k < 100000; ++k) {
    chain.sample(k, wave(k), r);
    est.update(r, Vec2(1.0, -1.0), e);
    diff.update(r, Vec2(1.0, -1.0), e);
    drive.command(Vec2(1.0, 2.0), Vec2::Zero());
    for (int j = 0; j < 4; ++j) drive.step(Vec2::Zero());
  }
  est.reset();
  chain.reset(Vec6::Zero());
  drive.reset();
  EXPECT_EQ(count.count(), 0u);
}

// The Kalman estimator's design: each axis needs its trolley channel and one of its two angles,
// either one (a check reading the axis' third channel past its end survived: only both angles
// missing was tried); the augmented state is the 7 physical states plus one register per period
// of each measured channel's latency (a state count starting at 8 survived); the max_coast
// refusal names the longest sensor period in seconds (the number was not checked).
TEST(Estimator, KalmanDesignTakesEitherAngleAndCountsItsRegisters) {
  constexpr double T = 0.002;
  EstimatorConfig c;
  c.kind = EstimatorKind::kKalman;
  const SensorConfig industrial = sensor_preset("industrial");  // angles 10 periods late
  {
    const StateEstimator est(c, industrial, T);
    EXPECT_EQ(est.state_size(0), 7 + 10 + 10);
    EXPECT_EQ(est.state_size(1), 7 + 10 + 10);
  }
  for (const int hook : {kTh1, kTh2}) {
    SensorConfig s = industrial;
    s.measured[hook] = 0.0;  // that axis reads only its payload angle
    const StateEstimator est(c, s, T);
    EXPECT_EQ(est.state_size(hook - kTh1), 7 + 10);
    EXPECT_EQ(est.state_size(1 - (hook - kTh1)), 7 + 10 + 10);
  }
  SensorConfig slow = industrial;
  slow.period[kTh3] = 0.014;  // 7 periods, the longest
  c.max_coast = 0.012;
  std::string message;
  try {
    const StateEstimator est(c, slow, T);
  } catch (const ConfigError& e) {
    message = e.what();
  }
  EXPECT_EQ(message, "EstimatorConfig.max_coast must be >= the longest sensor period (0.014 s) (got 0.012)");
}

// whole_periods accepts a duration within 1e-9 relative of a whole number of periods, no more
// (a tolerance of 1.5e-9 passed every other test).
TEST(Sensors, WholePeriodsToleranceIsOneInOneBillion) {
  EXPECT_EQ(whole_periods(0.02 * (1 + 0.9e-9), 0.002), 10);
  EXPECT_EQ(whole_periods(0.02 * (1 + 1.1e-9), 0.002), -1);
  EXPECT_EQ(whole_periods(0.002 * (1 - 1.1e-9), 0.002), -1);  // below one period: 1e-9 of 1
  // Neither a non-finite duration nor a period that is not positive has whole periods.
  EXPECT_EQ(whole_periods(std::numeric_limits<double>::infinity(), 0.002), -1);
  EXPECT_EQ(whole_periods(std::numeric_limits<double>::quiet_NaN(), 0.002), -1);
  EXPECT_EQ(whole_periods(0.02, 0.0), -1);
  EXPECT_EQ(whole_periods(0.02, -0.002), -1);  // not -10
  EXPECT_EQ(whole_periods(0.02, std::numeric_limits<double>::quiet_NaN()), -1);
}

// The hoist encoder: quantised, delayed by whole periods (the initial length before t = 0),
// dropping bursts at its fraction, counted in the chain's dropouts, and not ideal.
TEST(Sensors, HoistEncoderQuantisesDelaysAndDrops) {
  SensorConfig c;
  c.rope_resolution = 1e-3;
  c.rope_latency = 0.006;  // 3 periods
  SensorChain chain(c, 0.002);
  chain.reset_rope(0.6004);
  EXPECT_EQ(chain.rope_latency_samples(), 3);
  SensorReading r;
  std::vector<double> seen;
  for (int k = 0; k < 10; ++k) {
    chain.sample_rope(k, 0.6 + 0.01 * k, r);
    seen.push_back(r.rope_length);
  }
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(seen[k], 0.600);  // 0.6004 quantised, before t = 0
  for (int k = 3; k < 10; ++k) EXPECT_NEAR(seen[k], 0.6 + 0.01 * (k - 3), 1e-12);
  EXPECT_FALSE(c.ideal());
  SensorConfig d;
  d.rope_dropout_fraction = 0.05;
  d.dropout_length = 4;
  SensorChain drops(d, 0.002);
  drops.reset_rope(1.0);
  int nan = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    drops.sample_rope(k, 1.0, r);
    nan += std::isnan(r.rope_length) ? 1 : 0;
  }
  EXPECT_EQ(drops.rope_dropped(), nan);
  EXPECT_EQ(drops.dropped_total(), nan);
  EXPECT_NEAR(static_cast<double>(nan) / n, 0.05, 0.005);
  SensorConfig bad;
  bad.rope_latency = 0.003;
  EXPECT_EQ(bad.check_period(0.002).field, "rope_latency");
  // Every preset reads the rope: lab and industrial with an encoder's resolution.
  EXPECT_GT(sensor_preset("lab").rope_resolution, 0.0);
  EXPECT_GT(sensor_preset("industrial").rope_resolution, 0.0);
  EXPECT_GT(sensor_preset("industrial").rope_latency, 0.0);
}

}  // namespace
}  // namespace antisway
