// The hoist section of the C ABI (ABI minor version 3): its configurations come from the field
// tables, the rope length reaches the controller, the rope-length reference, the hoist loop and
// the 7-DOF plant through the ABI are the C++ ones bit for bit, every bad input is a status
// with a message naming it, and a lowering driven through the ABI alone lands on its goal.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "alloc_counter.hpp"
#include "antisway/antisway.h"
#include "antisway/antisway.hpp"
#include "antisway/control/hoist_loop.hpp"
#include "antisway/control/hoist_reference.hpp"
#include "antisway/model/hoist_integrator.hpp"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(CApiHoist, MinorVersionThreeAndTheHoistConfigurations) {
  EXPECT_GE(as_abi_minor_version(), 3);
  struct Kind {
    int32_t kind;
    size_t fields;
  };
  for (const Kind k : {Kind{AS_CONFIG_HOIST, antisway::fields<antisway::HoistParams>().fields.size()},
                       Kind{AS_CONFIG_HOIST_LIMITS, antisway::fields<antisway::HoistLimits>().fields.size()},
                       Kind{AS_CONFIG_HOIST_LOOP, antisway::fields<antisway::HoistLoopConfig>().fields.size()}}) {
    as_config* c = as_config_create(k.kind);
    ASSERT_NE(c, nullptr) << k.kind;
    int32_t n = 0;
    ASSERT_EQ(as_config_field_count(c, &n), AS_OK);
    EXPECT_EQ(static_cast<size_t>(n), k.fields) << k.kind;
    as_config_kind kind = AS_CONFIG_CRANE;
    ASSERT_EQ(as_config_kind_of(c, &kind), AS_OK);
    EXPECT_EQ(kind, k.kind);
    as_config_destroy(c);
  }
  as_config* hoist = as_config_create(AS_CONFIG_HOIST);
  char msg[256];
  EXPECT_EQ(as_config_set(hoist, "max_rope_length", 0, 5000.0, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::strstr(msg, "HoistParams.max_rope_length"), nullptr) << msg;
  ASSERT_EQ(as_config_set(hoist, "min_rope_length", 0, 3.0, msg, sizeof msg), AS_OK);  // above the max 2 m
  EXPECT_EQ(as_config_validate(hoist, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::strstr(msg, "min_rope_length"), nullptr) << msg;
  as_config_destroy(hoist);
}

// as_controller_update_v3 hands the rope length and rate to the law: the same outputs as the
// C++ controller given the same Measurement, over a run with a changing length.
TEST(CApiHoist, UpdateV3GivesTheLawTheRopeLengthAndRate) {
  char msg[256];
  as_config* law = as_config_create(AS_CONFIG_TDE_LQR);
  as_controller* c = nullptr;
  ASSERT_EQ(as_controller_create(AS_CONTROLLER_TDE_LQR, law, nullptr, nullptr, nullptr, &c, msg, sizeof msg), AS_OK);
  antisway::TdeLqr cpp;
  antisway::ControlOutput o;
  as_measurement_v3 m{};
  m.applied_force[0] = m.applied_force[1] = kNaN;
  as_reference_sample r{};
  r.pos[0] = 0.3;
  as_output out{};
  for (int k = 0; k < 500; ++k) {
    const double t = 0.002 * k;
    m.q[0] = 0.2 * std::sin(t);
    m.q[2] = 0.03 * std::cos(2 * t);
    m.rope_length = 0.6 + 0.05 * t;
    m.rope_rate = 0.05;
    antisway::Measurement cm;
    for (int i = 0; i < 6; ++i) cm.q[i] = m.q[i];
    cm.rope_length = m.rope_length;
    cm.rope_rate = m.rope_rate;
    antisway::ReferenceSample cr;
    cr.pos = antisway::Vec2(0.3, 0.0);
    ASSERT_EQ(as_controller_update_v3(c, &m, &r, t, &out), AS_OK);
    cpp.update(cm, cr, t, o);
    ASSERT_EQ(out.force[0], o.force[0]) << k;
    ASSERT_EQ(out.force[1], o.force[1]) << k;
    ASSERT_EQ(out.status, static_cast<int32_t>(o.status)) << k;
  }
  EXPECT_EQ(as_controller_update_v3(nullptr, &m, &r, 0.0, &out), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_controller_update_v3(c, nullptr, &r, 0.0, &out), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_controller_update_v3(c, &m, nullptr, 0.0, &out), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_controller_update_v3(c, &m, &r, 0.0, nullptr), AS_NULL_ARGUMENT);
  as_controller_destroy(c);
  as_config_destroy(law);
}

// The rope-length reference through the ABI is HoistReference: the same samples, results and
// refusals (a refused goal keeps the plan), and no allocation after create.
TEST(CApiHoist, HoistReferenceIsTheCppReference) {
  char msg[256];
  as_config* limits = as_config_create(AS_CONFIG_HOIST_LIMITS);
  ASSERT_EQ(as_config_set(limits, "max_hoist_velocity", 0, 0.08, msg, sizeof msg), AS_OK);
  ASSERT_EQ(as_config_set(limits, "max_hoist_acceleration", 0, 0.1, msg, sizeof msg), AS_OK);
  as_hoist_reference* ref = nullptr;
  ASSERT_EQ(as_hoist_reference_create(nullptr, limits, 0.6, 0.0, &ref, msg, sizeof msg), AS_OK) << msg;
  antisway::HoistLimits l;
  l.max_hoist_velocity = 0.08;
  l.max_hoist_acceleration = 0.1;
  antisway::HoistReference cpp(antisway::HoistParams{}, l);
  ASSERT_EQ(cpp.reset(0.6, 0.0), antisway::HoistReferenceResult::kOk);
  int32_t result = -1;
  antisway::test_support::AllocationCounter allocs;
  ASSERT_EQ(as_hoist_reference_set_goal(ref, 1.4, 0.0, kNaN, &result), AS_OK);
  EXPECT_EQ(result, static_cast<int32_t>(cpp.set_goal(1.4, 0.0)));
  EXPECT_EQ(result, 0);
  ASSERT_EQ(as_hoist_reference_set_goal(ref, 2.5, 1.0, kNaN, &result), AS_OK);  // beyond the 2 m range
  EXPECT_EQ(result, 5);
  ASSERT_EQ(as_hoist_reference_set_velocity(ref, 1.0, 1.0, nullptr), AS_OK);  // no result wanted
  EXPECT_EQ(cpp.set_velocity(1.0, 1.0), antisway::HoistReferenceResult::kLimited);
  ASSERT_EQ(as_hoist_reference_set_goal(ref, 1.4, 3.0, kNaN, &result), AS_OK);
  EXPECT_EQ(result, static_cast<int32_t>(cpp.set_goal(1.4, 3.0)));
  as_hoist_sample s{};
  for (int k = 0; k <= 15000; ++k) {
    const double t = 0.002 * k;
    ASSERT_EQ(as_hoist_reference_sample_at(ref, t, &s), AS_OK);
    const antisway::HoistSample c = cpp.sample(t);
    ASSERT_EQ(s.length, c.length) << t;
    ASSERT_EQ(s.rate, c.rate) << t;
    ASSERT_EQ(s.acc, c.acc) << t;
  }
  EXPECT_EQ(allocs.count(), 0u);
  EXPECT_DOUBLE_EQ(s.length, 1.4);
  EXPECT_EQ(as_hoist_reference_sample_at(ref, 30.0, nullptr), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_hoist_reference_set_goal(nullptr, 1.0, 0.0, kNaN, &result), AS_NULL_ARGUMENT);
  as_hoist_reference_destroy(ref);
  as_config_destroy(limits);
}

TEST(CApiHoist, HoistReferenceCreateRefusesWhatIsOutOfRange) {
  char msg[256];
  as_hoist_reference* ref = reinterpret_cast<as_hoist_reference*>(&msg);  // cleared on failure
  EXPECT_EQ(as_hoist_reference_create(nullptr, nullptr, 2.5, 0.0, &ref, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_EQ(ref, nullptr);
  EXPECT_NE(std::strstr(msg, "length must be in [0.2, 2]"), nullptr) << msg;
  EXPECT_EQ(as_hoist_reference_create(nullptr, nullptr, 1.0, kNaN, &ref, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::strstr(msg, "t0 must be finite"), nullptr) << msg;
  as_config* crane = as_config_create(AS_CONFIG_CRANE);
  EXPECT_EQ(as_hoist_reference_create(crane, nullptr, 1.0, 0.0, &ref, msg, sizeof msg), AS_WRONG_KIND);
  EXPECT_NE(std::strstr(msg, "hoist must be an AS_CONFIG_HOIST"), nullptr) << msg;
  EXPECT_EQ(as_hoist_reference_create(nullptr, crane, 1.0, 0.0, &ref, msg, sizeof msg), AS_WRONG_KIND);
  EXPECT_NE(std::strstr(msg, "limits must be an AS_CONFIG_HOIST_LIMITS"), nullptr) << msg;
  EXPECT_EQ(as_hoist_reference_create(nullptr, nullptr, 1.0, 0.0, nullptr, msg, sizeof msg), AS_NULL_ARGUMENT);
  as_config_destroy(crane);
}

// The hoist loop through the ABI is HoistLoop in both modes; bad modes and periods are refused.
TEST(CApiHoist, HoistLoopIsTheCppLoop) {
  char msg[256];
  for (const int32_t mode : {AS_HOIST_FORCE, AS_HOIST_SPEED}) {
    as_hoist_loop* loop = nullptr;
    ASSERT_EQ(as_hoist_loop_create(nullptr, nullptr, nullptr, mode, 0.002, &loop, msg, sizeof msg), AS_OK) << msg;
    antisway::HoistLoop cpp(antisway::HoistLoopConfig{}, antisway::CraneParams{}, antisway::HoistParams{},
                            static_cast<antisway::DriveMode>(mode), 0.002);
    for (int k = 0; k < 200; ++k) {
      const as_hoist_sample r{0.6 + 0.001 * k, 0.05, 0.01};
      const double length = 0.6 + 0.0009 * k, rate = k % 7 == 0 ? kNaN : 0.04;
      as_hoist_command out{};
      ASSERT_EQ(as_hoist_loop_update(loop, &r, length, rate, k > 20, &out), AS_OK);
      const antisway::HoistCommand c = cpp.update({r.length, r.rate, r.acc}, length, rate, k > 20);
      ASSERT_EQ(out.value, c.value) << mode << " " << k;
      ASSERT_EQ(out.intended_speed, c.intended_speed) << mode << " " << k;
    }
    EXPECT_EQ(as_hoist_loop_reset(loop), AS_OK);
    EXPECT_EQ(as_hoist_loop_update(loop, nullptr, 0.6, 0.0, 1, nullptr), AS_NULL_ARGUMENT);
    as_hoist_loop_destroy(loop);
  }
  as_hoist_loop* loop = nullptr;
  EXPECT_EQ(as_hoist_loop_create(nullptr, nullptr, nullptr, 2, 0.002, &loop, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::strstr(msg, "mode must be AS_HOIST_FORCE (0) or AS_HOIST_SPEED (1), got 2"), nullptr) << msg;
  EXPECT_EQ(as_hoist_loop_create(nullptr, nullptr, nullptr, AS_HOIST_FORCE, 0.0, &loop, msg, sizeof msg),
            AS_CONFIG_ERROR);
  EXPECT_NE(std::strstr(msg, "T"), nullptr) << msg;
  EXPECT_EQ(loop, nullptr);
  as_config* cfg = as_config_create(AS_CONFIG_HOIST_LOOP);
  EXPECT_EQ(as_hoist_loop_create(nullptr, cfg, nullptr, AS_HOIST_FORCE, 0.002, &loop, msg, sizeof msg), AS_WRONG_KIND);
  EXPECT_NE(std::strstr(msg, "crane must be an AS_CONFIG_CRANE"), nullptr) << msg;
  as_config_destroy(cfg);
}

// The 7-DOF plant: hoist::rk4_step bit for bit, its initial state checked entry by entry.
// A rope length no rope has (<= 0, beyond 1000 m, 1e300) holds the last command like a dropout,
// and a rate beyond 100 m/s counts as none: the loop's force stays what a plausible reading gives
// (1e300 m gave -1.8e303 N through the controller FMU's rope input).
TEST(CApiHoist, AWildRopeLengthOrRateIsADropoutNotAForce) {
  char msg[256];
  as_hoist_loop* loop = nullptr;
  ASSERT_EQ(as_hoist_loop_create(nullptr, nullptr, nullptr, AS_HOIST_FORCE, 0.002, &loop, msg, sizeof msg), AS_OK) << msg;
  const as_hoist_sample r{1.0, 0.0, 0.0};
  as_hoist_command good{}, out{};
  ASSERT_EQ(as_hoist_loop_update(loop, &r, 1.0, 0.0, 1, &good), AS_OK);
  for (const double length : {1e300, -5.0, 0.0, 1000.5, -kNaN}) {
    ASSERT_EQ(as_hoist_loop_update(loop, &r, length, 0.0, 1, &out), AS_OK);
    EXPECT_EQ(out.value, good.value) << length;
  }
  for (const double rate : {1e300, -1e300, 100.5}) {
    ASSERT_EQ(as_hoist_loop_update(loop, &r, 1.0, rate, 1, &out), AS_OK);
    EXPECT_LT(std::abs(out.value - good.value), 1.0) << rate;  // as with no rate reading
  }
  as_hoist_loop_destroy(loop);
}

TEST(CApiHoist, HoistPlantStepsAsTheCppIntegrator) {
  char msg[256];
  const double q0[7] = {0.1, -0.2, 0.05, -0.03, 0.04, 0.02, 0.8};
  const double qd0[7] = {0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.05};
  as_hoist_plant* plant = nullptr;
  ASSERT_EQ(as_hoist_plant_create(nullptr, nullptr, q0, qd0, &plant, msg, sizeof msg), AS_OK) << msg;
  antisway::hoist::HoistState s;
  for (int i = 0; i < 7; ++i) {
    s.q[i] = q0[i];
    s.qd[i] = qd0[i];
  }
  const antisway::CraneParams p;
  const double weight = (p.m1 + p.m2) * p.g;
  const double force[3] = {3.0, -2.0, -weight + 1.5};
  const double dist[6] = {0.1, 0.0, 0.0, 0.01, 0.0, 0.0};
  antisway::Vec6 d;
  for (int i = 0; i < 6; ++i) d[i] = dist[i];
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(as_hoist_plant_step(plant, force, dist, 0.0005), AS_OK) << k;
    ASSERT_EQ(antisway::hoist::rk4_step(p, antisway::HoistParams{}, s, 0.0005 * k, 0.0005,
                                        antisway::hoist::Vec3(force[0], force[1], force[2]), [&d](double) { return d; }),
              antisway::DynamicsStatus::kOk);
  }
  double q[7], qd[7], t = 0;
  ASSERT_EQ(as_hoist_plant_state(plant, q, qd, &t), AS_OK);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(q[i], s.q[i]) << i;
    EXPECT_EQ(qd[i], s.qd[i]) << i;
  }
  EXPECT_NEAR(t, 1.0, 1e-12);
  EXPECT_GT(q[6], 0.8);  // the hoist force short of the weight pays the rope out
  EXPECT_EQ(as_hoist_plant_step(plant, force, nullptr, 0.02), AS_CONFIG_ERROR);  // beyond 0.01 s
  EXPECT_EQ(as_hoist_plant_step(plant, force, nullptr, 0.0), AS_CONFIG_ERROR);
  EXPECT_EQ(as_hoist_plant_step(plant, nullptr, nullptr, 0.001), AS_NULL_ARGUMENT);
  as_hoist_plant_destroy(plant);
}

TEST(CApiHoist, HoistPlantCreateNamesTheEntryOutOfRange) {
  char msg[256];
  double q0[7] = {0, 0, 0, 0, 0, 0, 2.5};
  double qd0[7] = {0, 0, 0, 0, 0, 0, 0};
  as_hoist_plant* plant = nullptr;
  EXPECT_EQ(as_hoist_plant_create(nullptr, nullptr, q0, qd0, &plant, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::strstr(msg, "q0[6] (the rope length) must be in [0.2, 2]"), nullptr) << msg;
  EXPECT_EQ(plant, nullptr);
  q0[6] = 1.0;
  qd0[6] = 200.0;
  EXPECT_EQ(as_hoist_plant_create(nullptr, nullptr, q0, qd0, &plant, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::strstr(msg, "qd0[6] (the rope rate)"), nullptr) << msg;
  qd0[6] = 0.0;
  q0[2] = 2.0;  // beyond pi/2
  EXPECT_EQ(as_hoist_plant_create(nullptr, nullptr, q0, qd0, &plant, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::strstr(msg, "q0[2]"), nullptr) << msg;
  q0[2] = 0.0;
  as_config* hoist = as_config_create(AS_CONFIG_HOIST);
  ASSERT_EQ(as_config_set(hoist, "max_rope_length", 0, 12.0, msg, sizeof msg), AS_OK);
  q0[6] = 6.0;
  ASSERT_EQ(as_hoist_plant_create(nullptr, hoist, q0, qd0, &plant, msg, sizeof msg), AS_OK) << msg;
  as_hoist_plant_destroy(plant);
  EXPECT_EQ(as_hoist_plant_create(hoist, nullptr, q0, qd0, &plant, msg, sizeof msg), AS_WRONG_KIND);
  EXPECT_EQ(as_hoist_plant_create(nullptr, nullptr, nullptr, qd0, &plant, msg, sizeof msg), AS_NULL_ARGUMENT);
  as_config_destroy(hoist);
}

// Through the ABI alone: the paper's crane lowers 0.6 m -> 1.4 m (0.08 m/s, 0.1 m/s^2) with the
// trolley held by TDE-LQR at the origin and an initial swing of 0.02-0.03 rad; the hoist loop in
// force mode lands the rope within 1 mm of the goal, the trolley ends within 1 mm of the origin
// and the swing below 1e-3 rad.
TEST(CApiHoist, LoweringThroughTheAbiLandsOnTheGoal) {
  char msg[256];
  as_config* limits = as_config_create(AS_CONFIG_HOIST_LIMITS);
  as_config_set(limits, "max_hoist_velocity", 0, 0.08, msg, sizeof msg);
  as_config_set(limits, "max_hoist_acceleration", 0, 0.1, msg, sizeof msg);
  as_hoist_reference* ref = nullptr;
  ASSERT_EQ(as_hoist_reference_create(nullptr, limits, 0.6, 0.0, &ref, msg, sizeof msg), AS_OK) << msg;
  as_hoist_loop* loop = nullptr;
  ASSERT_EQ(as_hoist_loop_create(nullptr, nullptr, nullptr, AS_HOIST_FORCE, 0.002, &loop, msg, sizeof msg), AS_OK);
  const double q0[7] = {0, 0, 0.03, -0.02, 0.03, -0.02, 0.6}, qd0[7] = {0, 0, 0, 0, 0, 0, 0};  // swinging
  as_hoist_plant* plant = nullptr;
  ASSERT_EQ(as_hoist_plant_create(nullptr, nullptr, q0, qd0, &plant, msg, sizeof msg), AS_OK) << msg;
  as_config* law = as_config_create(AS_CONFIG_TDE_LQR);
  as_controller* c = nullptr;
  ASSERT_EQ(as_controller_create(AS_CONTROLLER_TDE_LQR, law, nullptr, nullptr, nullptr, &c, msg, sizeof msg), AS_OK);
  int32_t result = -1;
  ASSERT_EQ(as_hoist_reference_set_goal(ref, 1.4, 0.0, kNaN, &result), AS_OK);
  ASSERT_EQ(result, 0);
  const as_reference_sample trolley{};  // held at the origin
  double q[7], qd[7];
  for (int k = 0; k < 12500; ++k) {  // 25 s: the 18.75 s move and the settling after it
    const double t = 0.002 * k;
    as_hoist_plant_state(plant, q, qd, nullptr);
    as_measurement_v3 m{};
    for (int i = 0; i < 6; ++i) {
      m.q[i] = q[i];
      m.qd[i] = qd[i];
    }
    m.applied_force[0] = m.applied_force[1] = kNaN;
    m.rope_length = q[6];
    m.rope_rate = qd[6];
    as_output out{};
    ASSERT_EQ(as_controller_update_v3(c, &m, &trolley, t, &out), AS_OK);
    as_hoist_sample r{};
    as_hoist_reference_sample_at(ref, t, &r);
    as_hoist_command hc{};
    as_hoist_loop_update(loop, &r, q[6], qd[6], 1, &hc);
    const double force[3] = {out.force[0], out.force[1], hc.value};
    for (int j = 0; j < 4; ++j) ASSERT_EQ(as_hoist_plant_step(plant, force, nullptr, 0.0005), AS_OK) << t;
  }
  as_hoist_plant_state(plant, q, qd, nullptr);
  std::printf("lowering through the ABI: rope %.6f m (goal 1.4), trolley (%.2e, %.2e) m, swing %.2e %.2e %.2e %.2e rad\n",
              q[6], q[0], q[1], q[2], q[3], q[4], q[5]);
  EXPECT_NEAR(q[6], 1.4, 1e-3);
  EXPECT_NEAR(q[0], 0.0, 1e-3);
  EXPECT_NEAR(q[1], 0.0, 1e-3);
  for (int i = 2; i < 6; ++i) EXPECT_LT(std::abs(q[i]), 1e-3) << i;  // the initial 0.02-0.03 rad damped
  as_controller_destroy(c);
  as_config_destroy(law);
  as_hoist_plant_destroy(plant);
  as_hoist_loop_destroy(loop);
  as_hoist_reference_destroy(ref);
  as_config_destroy(limits);
}

}  // namespace
