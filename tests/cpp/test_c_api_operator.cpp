// The operator's reference through the C ABI (antisway.h, minor version 4): the same jog and stop
// as a scenario's operator commands give TDE-LQR the simulator's reference and forces, sample
// for sample; the options follow the law; bad arguments are refused with the field named.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "alloc_counter.hpp"
#include "antisway/antisway.h"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/sim/simulation.hpp"

namespace antisway {
namespace {

constexpr double kT = 0.002;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::int64_t kJogAt = 500, kStopAt = 3000;

// The lab crane with jog limits, a jog from 1 s and an operator stop at 6 s.
SimulationConfig jog_and_stop() {
  SimulationConfig c;
  c.duration = 16.0;
  c.disturbance = Disturbance::none();
  c.reference.limits.max_velocity = Vec2::Constant(0.5);
  c.reference.limits.max_acceleration = Vec2::Constant(0.5);
  c.reference.limits.max_jerk = Vec2::Constant(1.0);
  OperatorCommand jog, stop;
  jog.at = kJogAt * kT;
  jog.velocity = Vec2(0.4, 0.2);
  stop.at = kStopAt * kT;
  stop.stop = true;
  c.operator_input.commands = {jog, stop};
  return c;
}

as_config* reference_limits(const ReferenceLimits& l) {
  as_config* c = as_config_create(AS_CONFIG_REFERENCE);
  for (int i = 0; i < 2; ++i) {
    as_config_set(c, "max_velocity", i, l.max_velocity[i], nullptr, 0);
    as_config_set(c, "max_acceleration", i, l.max_acceleration[i], nullptr, 0);
    as_config_set(c, "max_jerk", i, l.max_jerk[i], nullptr, 0);
  }
  return c;
}

struct CLoop {
  as_config* law = as_config_create(AS_CONFIG_TDE_LQR);
  as_config* limits = nullptr;
  as_controller* controller = nullptr;
  as_operator_reference* reference = nullptr;
  ~CLoop() {
    as_operator_reference_destroy(reference);
    as_controller_destroy(controller);
    as_config_destroy(limits);
    as_config_destroy(law);
  }
};

TEST(CApiOperator, AJogAndAStopGiveTdeLqrTheSimulatorsReferenceAndForces) {
  const SimulationConfig sc = jog_and_stop();
  TdeLqr law{TdeLqrConfig{}};
  SimulationLog log(sc.num_samples(kT));
  const SimulationSummary s = simulate(sc, law, log.view());
  ASSERT_EQ(s.samples, sc.num_samples(kT)) << s.reason;

  CLoop c;
  char msg[256];
  ASSERT_EQ(as_controller_create(AS_CONTROLLER_TDE_LQR, c.law, nullptr, nullptr, nullptr, &c.controller, msg, sizeof msg), AS_OK) << msg;
  int32_t options = 0;
  ASSERT_EQ(as_operator_reference_options(c.controller, &options), AS_OK);
  EXPECT_EQ(options, AS_OPERATOR_SHAPE_JOGS | AS_OPERATOR_MOVE_BACK);
  c.limits = reference_limits(sc.reference.limits);
  const double start[2] = {0.0, 0.0};
  ASSERT_EQ(as_operator_reference_create(nullptr, c.limits, kT, nullptr, options, start, 0.0, &c.reference, msg, sizeof msg),
            AS_OK) << msg;
  const double velocity[2] = {0.4, 0.2};
  double worst_ref = 0.0, worst_force = 0.0, largest_swing_reference = 0.0;
  for (std::int64_t k = 0; k < s.samples; ++k) {
    const double t = static_cast<double>(k) * kT;
    int32_t result = -1;
    if (k == kJogAt) EXPECT_EQ(as_operator_reference_jog(c.reference, velocity, t, &result), AS_OK);
    if (k == kStopAt) EXPECT_EQ(as_operator_reference_stop(c.reference, t, &result), AS_OK);
    if (k == kJogAt || k == kStopAt) EXPECT_EQ(result, 0);
    as_operator_sample r;
    ASSERT_EQ(as_operator_reference_sample(c.reference, t, kNaN, kNaN, &r), AS_OK);
    as_measurement_v3 m;
    const auto row = static_cast<std::size_t>(k);
    for (int i = 0; i < 6; ++i) {
      m.q[i] = log.q[6 * row + i];
      m.qd[i] = log.qd[6 * row + i];
    }
    for (int i = 0; i < 2; ++i) m.applied_force[i] = log.applied_report[2 * row + i];
    m.rope_length = m.rope_rate = kNaN;
    as_output out;
    ASSERT_EQ(as_controller_update_operator(c.controller, &m, &r, t, &out), AS_OK);
    for (int i = 0; i < 2; ++i) {
      worst_ref = std::max(worst_ref, std::abs(r.pos[i] - log.q_ref[2 * row + i]) + std::abs(r.acc[i] - log.qdd_ref[2 * row + i]));
      worst_force = std::max(worst_force, std::abs(out.force[i] - log.force[2 * row + i]));
    }
    for (double a : r.swing_angle) largest_swing_reference = std::max(largest_swing_reference, std::abs(a));
  }
  EXPECT_EQ(worst_ref, 0.0);
  EXPECT_EQ(worst_force, 0.0);
  EXPECT_GT(largest_swing_reference, 1e-3);  // the stop's move back and its swing reference came through
}

TEST(CApiOperator, BadArgumentsAreRefusedNamingTheField) {
  as_operator_reference* r = nullptr;
  char msg[256];
  const double start[2] = {0.0, 0.0};
  EXPECT_EQ(as_operator_reference_create(nullptr, nullptr, 0.0, nullptr, 0, start, 0.0, &r, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("period"), std::string::npos) << msg;
  EXPECT_EQ(as_operator_reference_create(nullptr, nullptr, kT, nullptr, AS_OPERATOR_SHAPE_JOGS, start, 0.0, &r, msg,
                                         sizeof msg),
            AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("shape_jogs"), std::string::npos) << msg;
  EXPECT_EQ(as_operator_reference_create(nullptr, nullptr, kT, nullptr, 8, start, 0.0, &r, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("options"), std::string::npos) << msg;
  as_config* wrong = as_config_create(AS_CONFIG_TDE_LQR);
  EXPECT_EQ(as_operator_reference_create(wrong, nullptr, kT, nullptr, 0, start, 0.0, &r, msg, sizeof msg), AS_WRONG_KIND);
  EXPECT_NE(std::string(msg).find("crane"), std::string::npos) << msg;
  as_config_destroy(wrong);
  EXPECT_EQ(r, nullptr);
  EXPECT_EQ(as_operator_reference_stop(nullptr, 0.0, nullptr), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_operator_reference_sample(nullptr, 0.0, kNaN, kNaN, nullptr), AS_NULL_ARGUMENT);
}

// A host's operator sample with a wild swing reference: TDE-LQR would have turned 1e300 rad into
// a force of that order with status OK; it is a held sample with the fault named.
TEST(CApiOperator, AWildSwingReferenceInTheOperatorSampleIsAFaultNotAForce) {
  CLoop c;
  char msg[256];
  ASSERT_EQ(as_controller_create(AS_CONTROLLER_TDE_LQR, c.law, nullptr, nullptr, nullptr, &c.controller, msg, sizeof msg), AS_OK) << msg;
  ASSERT_EQ(as_operator_reference_create(nullptr, nullptr, kT, nullptr, 0, std::array<double, 2>{0.0, 0.0}.data(), 0.0,
                                         &c.reference, msg, sizeof msg),
            AS_OK) << msg;
  as_measurement_v3 m{};
  m.rope_length = m.rope_rate = kNaN;
  for (int i = 0; i < 2; ++i) m.applied_force[i] = kNaN;
  as_operator_sample r;
  as_output out;
  ASSERT_EQ(as_operator_reference_sample(c.reference, 0.0, kNaN, kNaN, &r), AS_OK);
  ASSERT_EQ(as_controller_update_operator(c.controller, &m, &r, 0.0, &out), AS_OK);
  ASSERT_EQ(out.status, 0);
  for (int k = 1; k <= 3; ++k) {
    ASSERT_EQ(as_operator_reference_sample(c.reference, k * kT, kNaN, kNaN, &r), AS_OK);
    r.swing_angle[k] = k == 2 ? kNaN : 1e300;
    ASSERT_EQ(as_controller_update_operator(c.controller, &m, &r, k * kT, &out), AS_OK);
    EXPECT_EQ(out.status, 2) << k;  // holding the last force
    EXPECT_EQ(out.fault, k == 2 ? 7 : 2) << k;
    EXPECT_LT(std::abs(out.force[0]) + std::abs(out.force[1]), 1e6) << k;
  }
}

// A rope range no shaper can serve is refused at create; a measured rope length no rope has
// (1e300, -5, 0) gives a shaped jog that stays finite and within the jog limits.
TEST(CApiOperator, WildRopeRangesAreRefusedAndWildRopeLengthsGiveABoundedJog) {
  CLoop c;
  c.limits = reference_limits(jog_and_stop().reference.limits);
  char msg[256];
  const double start[2] = {0.0, 0.0};
  for (const auto& range : {std::array<double, 2>{1e300, 1e300}, {-1.0, 5.0}, {kNaN, kNaN}, {5.0, 1.0}}) {
    as_operator_reference* r = nullptr;
    EXPECT_EQ(as_operator_reference_create(nullptr, c.limits, kT, range.data(), AS_OPERATOR_SHAPE_JOGS, start, 0.0, &r,
                                           msg, sizeof msg),
              AS_CONFIG_ERROR) << range[0] << " " << range[1];
    EXPECT_EQ(r, nullptr);
  }
  const double range[2] = {0.5, 2.0}, v[2] = {0.4, 0.2};
  for (const double rope : {1e300, -5.0, 0.0, kNaN}) {
    as_operator_reference* r = nullptr;
    ASSERT_EQ(as_operator_reference_create(nullptr, c.limits, kT, range, AS_OPERATOR_SHAPE_JOGS, start, 0.0, &r, msg,
                                           sizeof msg),
              AS_OK) << msg;
    int32_t result = -1;
    ASSERT_EQ(as_operator_reference_jog(r, v, 0.0, &result), AS_OK);
    double fastest = 0.0;
    for (int k = 0; k < 3000; ++k) {
      as_operator_sample out;
      ASSERT_EQ(as_operator_reference_sample(r, k * kT, rope, 0.0, &out), AS_OK);
      for (int i = 0; i < 2; ++i) {
        ASSERT_TRUE(std::isfinite(out.pos[i]) && std::isfinite(out.vel[i]) && std::isfinite(out.acc[i])) << rope << " " << k;
        fastest = std::max(fastest, std::abs(out.vel[i]));
      }
    }
    EXPECT_LE(fastest, 0.5 + 1e-9) << rope;
    as_operator_reference_destroy(r);
  }
}

TEST(CApiOperator, TheCommandsAndSamplesAllocateNothing) {
  CLoop c;
  c.limits = reference_limits(jog_and_stop().reference.limits);
  const double start[2] = {0.0, 0.0}, v[2] = {0.4, 0.2}, step[2] = {0.1, 0.0}, goal[2] = {1.0, 1.0};
  ASSERT_EQ(as_operator_reference_create(nullptr, c.limits, kT, nullptr, AS_OPERATOR_SHAPE_JOGS | AS_OPERATOR_MOVE_BACK,
                                         start, 0.0, &c.reference, nullptr, 0),
            AS_OK);
  as_operator_sample r;
  int32_t result = 0;
  test_support::AllocationCounter count;
  as_operator_reference_set_micro_speed(c.reference, 0.5, &result);
  for (std::int64_t k = 0; k < 10000; ++k) {
    const double t = static_cast<double>(k) * kT;
    if (k == 100) as_operator_reference_jog(c.reference, v, t, &result);
    if (k == 3000) as_operator_reference_stop(c.reference, t, &result);
    if (k == 7000) as_operator_reference_inch(c.reference, step, t, &result);
    if (k == 8000) as_operator_reference_set_goal(c.reference, goal, t, nullptr, &result);
    if (k == 9000) as_operator_reference_brake(c.reference, t, &result);
    as_operator_reference_sample(c.reference, t, kNaN, kNaN, &r);
  }
  EXPECT_EQ(count.count(), 0u);
}

}  // namespace
}  // namespace antisway
