// The C ABI: every bad input returns a status and a message and none crashes (these run under
// ASan/UBSan in make test-sanitize too); a controller driven through the ABI matches the C++ one
// bit for bit; body positions agree with the potential energy.
#include <gtest/gtest.h>

#include <limits>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <string>

#include "antisway/antisway.h"
#include "antisway/antisway.hpp"
#include "antisway/detail/any_config.hpp"
#include "antisway/version.hpp"

namespace {

TEST(CApi, VersionAndStatusStrings) {
  EXPECT_EQ(as_abi_version(), ANTISWAY_ABI_VERSION);
  EXPECT_STREQ(as_version(), ANTISWAY_VERSION_STRING);
  EXPECT_STREQ(as_status_string(AS_OK), "ok");
  EXPECT_STREQ(as_status_string(99), "unknown");
}

TEST(CApi, ConfigFieldsComeFromTheFieldTables) {
  as_config* c = as_config_create(AS_CONFIG_SLIDING_MODE);
  ASSERT_NE(c, nullptr);
  int32_t n = 0;
  ASSERT_EQ(as_config_field_count(c, &n), AS_OK);
  EXPECT_EQ(n, static_cast<int32_t>(antisway::fields<antisway::SlidingModeConfig>().fields.size()));
  as_field_info info;
  ASSERT_EQ(as_config_field(c, 0, &info), AS_OK);
  EXPECT_STREQ(info.name, antisway::fields<antisway::SlidingModeConfig>().fields[0].name);
  EXPECT_EQ(as_config_field(c, n, &info), AS_UNKNOWN_FIELD);
  EXPECT_EQ(as_config_field(c, -1, &info), AS_UNKNOWN_FIELD);
  double v = 0;
  ASSERT_EQ(as_config_get(c, "Gamma", 1, &v), AS_OK);
  EXPECT_EQ(v, 15.0);
  // A component outside 0 .. size - 1 is refused on either side, and the value is left alone.
  v = -7.0;
  EXPECT_EQ(as_config_get(c, "Gamma", 2, &v), AS_UNKNOWN_FIELD);
  EXPECT_EQ(as_config_get(c, "Gamma", -1, &v), AS_UNKNOWN_FIELD);
  EXPECT_EQ(as_config_get(c, "Gamma", INT32_MIN, &v), AS_UNKNOWN_FIELD);
  EXPECT_EQ(as_config_get(c, "gamma", 0, &v), AS_UNKNOWN_FIELD);
  EXPECT_EQ(v, -7.0);
  as_config_destroy(c);
  EXPECT_EQ(as_config_create(42), nullptr);
  EXPECT_EQ(as_config_create(-1), nullptr);
  EXPECT_EQ(as_config_create(AS_CONFIG_HOIST_LOOP + 1), nullptr);  // one past the last kind
  as_config* last = as_config_create(AS_CONFIG_HOIST_LOOP);
  EXPECT_NE(last, nullptr);
  as_config_destroy(last);
  as_config_destroy(nullptr);  // allowed
}

// An error message longer than the buffer is cut to its first size - 1 characters and
// NUL-terminated; not a byte past the buffer is written, and the error keeps its code.
TEST(CApi, AnErrorMessageIsCutToTheBufferAndNothingPastItIsWritten) {
  as_config* c = as_config_create(AS_CONFIG_SLIDING_MODE);
  char whole[512];
  ASSERT_EQ(as_config_set(c, "Gamma", 0, -1.0, whole, sizeof whole), AS_CONFIG_ERROR);
  const std::string full(whole);
  ASSERT_GT(full.size(), 20u);
  ASSERT_LT(full.size() + 3, sizeof whole);
  for (const size_t size : {std::size_t{1}, std::size_t{2}, std::size_t{8}, full.size(), full.size() + 1, full.size() + 2}) {
    char buf[sizeof whole];
    std::memset(buf, '#', sizeof buf);
    EXPECT_EQ(as_config_set(c, "Gamma", 0, -1.0, buf, size), AS_CONFIG_ERROR) << "size " << size;
    const std::size_t n = std::min(full.size(), size - 1);
    EXPECT_EQ(std::string(buf, n), full.substr(0, n)) << "size " << size;
    EXPECT_EQ(buf[n], '\0') << "size " << size;
    std::size_t touched = 0;
    for (std::size_t k = size; k < sizeof buf; ++k) touched += buf[k] != '#';
    EXPECT_EQ(touched, 0u) << "bytes written past a buffer of " << size;
  }
  as_config_destroy(c);
}

TEST(CApi, BadValuesNameTheFieldAndTheRule) {
  as_config* c = as_config_create(AS_CONFIG_SLIDING_MODE);
  char msg[256];
  EXPECT_EQ(as_config_set(c, "Gamma", 0, -1.0, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("SlidingModeConfig.Gamma[0] must be > 0"), std::string::npos) << msg;
  EXPECT_EQ(as_config_set(c, "Gamma", 0, NAN, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_EQ(as_config_set(c, "Gamma", 2, 1.0, msg, sizeof msg), AS_UNKNOWN_FIELD);
  EXPECT_NE(std::string(msg).find("components 0 .. 1"), std::string::npos) << msg;
  EXPECT_EQ(as_config_set(c, "gamma", 0, 1.0, msg, sizeof msg), AS_UNKNOWN_FIELD);
  EXPECT_NE(std::string(msg).find("no field 'gamma'"), std::string::npos) << msg;
  EXPECT_EQ(as_config_set(c, "switching", 0, 0.5, msg, sizeof msg), AS_CONFIG_ERROR);  // a choice is whole
  double v = 0;
  ASSERT_EQ(as_config_get(c, "Gamma", 0, &v), AS_OK);
  EXPECT_EQ(v, 12.0);  // unchanged by the refused sets
  as_config_destroy(c);
}

// A refused value is named as the field is written: a scalar by its name alone, a vector's
// component with its index.
TEST(CApi, ARefusedScalarIsNamedWithoutAnIndex) {
  as_config* c = as_config_create(AS_CONFIG_TDE_LQR);
  char msg[256];
  ASSERT_EQ(as_config_set(c, "T", 0, -1.0, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_EQ(std::string(msg).rfind("TdeLqrConfig.T must be", 0), 0u) << msg;
  as_config_destroy(c);
  c = as_config_create(AS_CONFIG_SLIDING_MODE);
  ASSERT_EQ(as_config_set(c, "Gamma", 1, -1.0, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_EQ(std::string(msg).rfind("SlidingModeConfig.Gamma[1] must be", 0), 0u) << msg;
  as_config_destroy(c);
}

// Without a message buffer (NULL, or size 0) an error keeps its own code: only a success whose
// message did not fit says AS_BUFFER_TOO_SMALL.
TEST(CApi, AnErrorWithoutAMessageBufferKeepsItsCode) {
  as_config* c = as_config_create(AS_CONFIG_SLIDING_MODE);
  EXPECT_EQ(as_config_set(c, "Gamma", 0, -1.0, nullptr, 0), AS_CONFIG_ERROR);
  char one[1] = {'x'};
  EXPECT_EQ(as_config_set(c, "Gamma", 0, -1.0, one, 0), AS_CONFIG_ERROR);
  EXPECT_EQ(one[0], 'x');  // size 0: nothing written
  EXPECT_EQ(as_config_set(c, "gamma", 0, 1.0, nullptr, 0), AS_UNKNOWN_FIELD);
  EXPECT_EQ(as_config_set(c, "Gamma", 0, 3.0, nullptr, 0), AS_OK);  // an empty message fits anywhere
  as_config_destroy(c);
}

TEST(CApi, NullArgumentsAreRefused) {
  char msg[64];
  as_config* c = as_config_create(AS_CONFIG_TDE_LQR);
  double v;
  int32_t n;
  as_field_info info;
  EXPECT_EQ(as_config_set(nullptr, "T", 0, 1.0, msg, sizeof msg), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_config_set(c, nullptr, 0, 1.0, msg, sizeof msg), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_config_get(c, "T", 0, nullptr), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_config_get(nullptr, "T", 0, &v), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_config_field_count(nullptr, &n), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_config_field(c, 0, nullptr), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_config_validate(nullptr, msg, sizeof msg), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_controller_create(AS_CONTROLLER_TDE_LQR, c, nullptr, nullptr, nullptr, nullptr, msg, sizeof msg),
            AS_NULL_ARGUMENT);
  as_controller* ctl = reinterpret_cast<as_controller*>(0x1);
  EXPECT_EQ(as_controller_create(AS_CONTROLLER_TDE_LQR, nullptr, nullptr, nullptr, nullptr, &ctl, msg, sizeof msg),
            AS_NULL_ARGUMENT);
  EXPECT_EQ(ctl, nullptr);  // an out handle is cleared on failure
  as_measurement m{};
  as_reference_sample r{};
  as_output o{};
  EXPECT_EQ(as_controller_update(nullptr, &m, &r, 0.0, &o), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_controller_reset(nullptr), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_controller_period(nullptr, &v), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_reference_sample_at(nullptr, 0.0, &r), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_reference_set_goal(nullptr, r.pos, 0.0, nullptr, nullptr), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_plant_step(nullptr, r.pos, nullptr, 0.001), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_plant_state(nullptr, &m, nullptr), AS_NULL_ARGUMENT);
  as_controller_destroy(nullptr);
  as_reference_destroy(nullptr);
  as_plant_destroy(nullptr);
  as_config_destroy(c);
}

TEST(CApi, WrongKindsAndTooSmallBuffers) {
  as_config* law = as_config_create(AS_CONFIG_TDE_LQR);
  as_config* crane = as_config_create(AS_CONFIG_CRANE);
  as_controller* ctl = nullptr;
  char msg[256];
  EXPECT_EQ(as_controller_create(AS_CONTROLLER_ASMC_TDE, law, nullptr, nullptr, nullptr, &ctl, msg, sizeof msg),
            AS_WRONG_KIND);
  EXPECT_NE(std::string(msg).find("AS_CONFIG_SLIDING_MODE"), std::string::npos) << msg;
  EXPECT_EQ(as_controller_create(AS_CONTROLLER_TDE_LQR, law, law, nullptr, nullptr, &ctl, msg, sizeof msg),
            AS_WRONG_KIND);
  EXPECT_EQ(as_controller_create(9, law, nullptr, nullptr, nullptr, &ctl, msg,
                                 sizeof msg),
            AS_CONFIG_ERROR);
  // A message that does not fit is truncated and terminated; the error status is kept.
  char tiny[8];
  std::memset(tiny, 'x', sizeof tiny);
  EXPECT_EQ(as_config_set(crane, "l1", 0, -1.0, tiny, sizeof tiny), AS_CONFIG_ERROR);
  EXPECT_EQ(std::strlen(tiny), 7u);
  EXPECT_EQ(as_config_set(crane, "l1", 0, -1.0, nullptr, 0), AS_CONFIG_ERROR);
  // Success with no buffer at all is plain success.
  EXPECT_EQ(as_config_set(crane, "l1", 0, 1.1, nullptr, 0), AS_OK);
  as_config_destroy(law);
  as_config_destroy(crane);
}

TEST(CApi, ConstructionErrorsAreStatusesWithTheConstructorsMessage) {
  as_config* law = as_config_create(AS_CONFIG_TDE_LQR);
  char msg[256];
  // R = 1e-300 passes the field's range but makes the Riccati solve fail at construction.
  ASSERT_EQ(as_config_set(law, "R", 0, 1e-300, msg, sizeof msg), AS_OK);
  as_controller* ctl = nullptr;
  const as_status s = as_controller_create(AS_CONTROLLER_TDE_LQR, law, nullptr, nullptr, nullptr, &ctl, msg, sizeof msg);
  if (s != AS_OK) {
    EXPECT_EQ(s, AS_CONFIG_ERROR);
    EXPECT_NE(std::string(msg).find("TdeLqrConfig"), std::string::npos) << msg;
    EXPECT_EQ(ctl, nullptr);
  }
  as_controller_destroy(ctl);
  const double start[2] = {NAN, 0.0};
  as_reference* ref = nullptr;
  EXPECT_EQ(as_reference_create(nullptr, start, 0.0, &ref, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("start[0] must be finite"), std::string::npos) << msg;
  as_plant* plant = nullptr;
  const double q0[6] = {0, 0, NAN, 0, 0, 0}, qd0[6] = {0};
  EXPECT_EQ(as_plant_create(nullptr, q0, qd0, &plant, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_EQ(plant, nullptr);
  as_config_destroy(law);
}

TEST(CApi, ControllerThroughTheAbiEqualsTheCppOneBitForBit) {
  as_config* law = as_config_create(AS_CONFIG_SLIDING_MODE);
  char msg[256];
  as_controller* ctl = nullptr;
  ASSERT_EQ(as_controller_create(AS_CONTROLLER_ASMC_TDE, law, nullptr, nullptr, nullptr, &ctl, msg, sizeof msg), AS_OK)
      << msg;
  antisway::AsmcTde native(antisway::asmc_tde_defaults());
  antisway::ControlOutput no;
  as_output o{};
  for (int k = 0; k < 200; ++k) {
    const double t = k * 0.002;
    antisway::Measurement m;
    as_measurement cm;
    for (int i = 0; i < 6; ++i) {
      m.q[i] = cm.q[i] = 0.01 * std::sin(0.3 * k + i);
      m.qd[i] = cm.qd[i] = 0.02 * std::cos(0.2 * k + i);
    }
    antisway::ReferenceSample r;
    r.pos = antisway::Vec2(0.001 * k, 0.002 * k);
    as_reference_sample cr = {{r.pos[0], r.pos[1]}, {0, 0}, {0, 0}};
    native.update(m, r, t, no);
    ASSERT_EQ(as_controller_update(ctl, &cm, &cr, t, &o), AS_OK);
    ASSERT_EQ(o.force[0], no.force[0]);
    ASSERT_EQ(o.force[1], no.force[1]);
    ASSERT_EQ(o.status, static_cast<int32_t>(no.status));
  }
  // A NaN measurement is a fault sample, reported through the status, never a NaN force.
  as_measurement bad{};
  bad.q[2] = NAN;
  as_reference_sample cr{};
  ASSERT_EQ(as_controller_update(ctl, &bad, &cr, 0.4, &o), AS_OK);  // the next period
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.fault, 1);
  EXPECT_TRUE(std::isfinite(o.force[0]));
  double T = 0;
  ASSERT_EQ(as_controller_period(ctl, &T), AS_OK);
  EXPECT_EQ(T, 0.002);
  as_controller_destroy(ctl);
  as_config_destroy(law);
}

// The estimator through the ABI: configured by field name, bit-identical to the C++ one on the
// industrial sensors' readings, and its bad inputs are statuses with the library's message.
TEST(CApi, EstimatorThroughTheAbiEqualsTheCppOneBitForBit) {
  as_config* est = as_config_create(AS_CONFIG_ESTIMATOR);
  as_config* sensors = as_config_create(AS_CONFIG_SENSORS);
  ASSERT_NE(est, nullptr);
  ASSERT_NE(sensors, nullptr);
  char msg[256];
  const antisway::SensorConfig ind = antisway::sensor_preset("industrial");
  for (int i = 0; i < 6; ++i) {  // the industrial preset, set field by field
    ASSERT_EQ(as_config_set(sensors, "resolution", i, ind.resolution[i], msg, sizeof msg), AS_OK) << msg;
    ASSERT_EQ(as_config_set(sensors, "noise_std", i, ind.noise_std[i], msg, sizeof msg), AS_OK) << msg;
    ASSERT_EQ(as_config_set(sensors, "latency", i, ind.latency[i], msg, sizeof msg), AS_OK) << msg;
    ASSERT_EQ(as_config_set(sensors, "period", i, ind.period[i], msg, sizeof msg), AS_OK) << msg;
  }
  as_estimator* e = nullptr;
  ASSERT_EQ(as_estimator_create(est, sensors, nullptr, 0.002, &e, msg, sizeof msg), AS_OK) << msg;
  antisway::SensorConfig same = ind;
  same.dropout_fraction.setZero();
  antisway::EstimatorConfig kc;
  kc.kind = antisway::EstimatorKind::kKalman;
  antisway::StateEstimator native(kc, same, 0.002);
  antisway::SensorChain chain(same, 0.002);
  antisway::SensorReading r;
  antisway::Estimate ne;
  as_estimate ce{};
  for (int k = 0; k < 500; ++k) {
    antisway::Vec6 q;
    for (int i = 0; i < 6; ++i) q[i] = 0.02 * std::sin(0.01 * k + i);
    chain.sample(k, q, r);
    const double value[6] = {r.value[0], r.value[1], r.value[2], r.value[3], r.value[4], r.value[5]};
    const double force[2] = {1.0, -2.0};
    native.update(r, antisway::Vec2(1.0, -2.0), ne);
    ASSERT_EQ(as_estimator_update(e, value, r.fresh, force, &ce), AS_OK);
    for (int i = 0; i < 6; ++i) {
      ASSERT_EQ(ce.q[i], ne.q[i]) << k;
      ASSERT_EQ(ce.qd[i], ne.qd[i]) << k;
    }
    ASSERT_EQ(ce.status, static_cast<int32_t>(ne.status));
  }
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  EXPECT_EQ(as_estimator_update(e, zero, 64, zero, &ce), AS_CONFIG_ERROR);
  EXPECT_EQ(as_estimator_update(e, zero, -1, zero, &ce), AS_CONFIG_ERROR);
  EXPECT_EQ(as_estimator_update(e, zero, 0, zero, &ce), AS_OK);  // no fresh channel: the estimator coasts
  EXPECT_EQ(as_estimator_update(e, zero, 63, zero, &ce), AS_OK);  // every channel fresh
  EXPECT_EQ(as_estimator_update(nullptr, zero, 0, zero, &ce), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_estimator_reset(e), AS_OK);
  as_estimator_destroy(e);
  // A latency that is not whole periods, and a missing trolley channel: the library's message.
  ASSERT_EQ(as_config_set(sensors, "latency", 2, 0.003, msg, sizeof msg), AS_OK);
  EXPECT_EQ(as_estimator_create(est, sensors, nullptr, 0.002, &e, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("SensorConfig.latency[th1] must be a whole number of control periods"),
            std::string::npos) << msg;
  EXPECT_EQ(e, nullptr);
  EXPECT_EQ(as_estimator_create(sensors, sensors, nullptr, 0.002, &e, msg, sizeof msg), AS_WRONG_KIND);
  as_estimator_destroy(nullptr);  // allowed
  as_config_destroy(est);
  as_config_destroy(sensors);
}

// The reference generator through the ABI: a derived move, a re-plan in motion and a jog give
// the C++ generator's samples bit for bit (as_reference_sample_at was reached by no test with a
// valid `out`: a mutant refusing every non-NULL `out` survived), and a NULL `out` is refused.
TEST(CApi, ReferenceThroughTheAbiEqualsTheCppOneBitForBit) {
  as_config* limits = as_config_create(AS_CONFIG_REFERENCE);
  ASSERT_NE(limits, nullptr);
  char msg[256];
  antisway::ReferenceLimits lim;
  const double v[2] = {0.4, 0.3}, a[2] = {0.2, 0.25}, j[2] = {0.5, 0.6};
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(as_config_set(limits, "max_velocity", i, v[i], msg, sizeof msg), AS_OK) << msg;
    ASSERT_EQ(as_config_set(limits, "max_acceleration", i, a[i], msg, sizeof msg), AS_OK) << msg;
    ASSERT_EQ(as_config_set(limits, "max_jerk", i, j[i], msg, sizeof msg), AS_OK) << msg;
    lim.max_velocity[i] = v[i];
    lim.max_acceleration[i] = a[i];
    lim.max_jerk[i] = j[i];
  }
  const double start[2] = {0.5, -0.25};
  as_reference* ref = nullptr;
  ASSERT_EQ(as_reference_create(limits, start, 1.0, &ref, msg, sizeof msg), AS_OK) << msg;
  antisway::OnlineReference native(lim);
  native.reset(antisway::Vec2(start[0], start[1]), 1.0);
  const double goal[2] = {2.0, 1.0}, regoal[2] = {1.0, 1.5}, speed[2] = {-0.2, 0.1};
  int32_t res = -1;
  as_reference_sample s{};
  for (int k = 0; k <= 3000; ++k) {
    const double t = 1.0 + 0.01 * k;
    if (k == 0 || k == 400 || k == 1500) {  // a move from rest, a re-plan under way, a jog
      antisway::ReferenceResult want;
      if (k == 1500) {
        want = native.set_velocity(antisway::Vec2(speed[0], speed[1]), t);
        ASSERT_EQ(as_reference_set_velocity(ref, speed, t, &res), AS_OK);
      } else {
        const double* g = k == 0 ? goal : regoal;
        want = native.set_goal(antisway::Vec2(g[0], g[1]), t);
        ASSERT_EQ(as_reference_set_goal(ref, g, t, nullptr, &res), AS_OK);
      }
      ASSERT_EQ(res, static_cast<int32_t>(want)) << k;
    }
    const antisway::ReferenceSample r = native.sample(t);
    ASSERT_EQ(as_reference_sample_at(ref, t, &s), AS_OK) << k;
    for (int i = 0; i < 2; ++i) {
      ASSERT_EQ(s.pos[i], r.pos[i]) << k;
      ASSERT_EQ(s.vel[i], r.vel[i]) << k;
      ASSERT_EQ(s.acc[i], r.acc[i]) << k;
    }
  }
  EXPECT_NE(s.vel[0], 0.0);  // still jogging at the end
  EXPECT_EQ(as_reference_sample_at(ref, 40.0, nullptr), AS_NULL_ARGUMENT);
  as_reference_destroy(ref);
  as_config_destroy(limits);
}

// as_estimator_create refuses each NULL argument alone (a check needing two of them NULL at once,
// `||` -> `&&`, survived), with the out handle cleared where there is one.
TEST(CApi, EstimatorCreateRefusesEachNullArgumentAlone) {
  as_config* est = as_config_create(AS_CONFIG_ESTIMATOR);
  as_config* sensors = as_config_create(AS_CONFIG_SENSORS);
  char msg[256];
  as_estimator* e = reinterpret_cast<as_estimator*>(0x1);
  EXPECT_EQ(as_estimator_create(nullptr, sensors, nullptr, 0.002, &e, msg, sizeof msg), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_estimator_create(est, nullptr, nullptr, 0.002, &e, msg, sizeof msg), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_estimator_create(est, sensors, nullptr, 0.002, nullptr, msg, sizeof msg), AS_NULL_ARGUMENT);
  EXPECT_NE(std::string(msg).find("must not be NULL"), std::string::npos) << msg;
  ASSERT_EQ(as_estimator_create(est, sensors, nullptr, 0.002, &e, msg, sizeof msg), AS_OK) << msg;
  as_estimator_destroy(e);
  as_config_destroy(est);
  as_config_destroy(sensors);
}

TEST(CApi, PlantStepChecksItsArguments) {
  const double q0[6] = {0, 0, 0.05, 0, 0, 0}, qd0[6] = {0};
  as_plant* plant = nullptr;
  char msg[128];
  ASSERT_EQ(as_plant_create(nullptr, q0, qd0, &plant, msg, sizeof msg), AS_OK);
  const double f[2] = {0, 0};
  EXPECT_EQ(as_plant_step(plant, f, nullptr, 0.0), AS_CONFIG_ERROR);
  EXPECT_EQ(as_plant_step(plant, f, nullptr, NAN), AS_CONFIG_ERROR);
  EXPECT_EQ(as_plant_step(plant, f, nullptr, 0.001), AS_OK);
  as_measurement s;
  double t = 0;
  ASSERT_EQ(as_plant_state(plant, &s, &t), AS_OK);
  EXPECT_EQ(t, 0.001);
  antisway::Plant native(antisway::CraneParams{}, antisway::State{});
  as_plant_destroy(plant);
}

// The C ABI's run-time inputs obey the library's own limits: the plant step, a scenario's
// initial state, reference starts and goals.
TEST(CApi, PlantStepAndInitialStateObeyTheLibrarysLimits) {
  const double qd0[6] = {0};
  as_plant* plant = nullptr;
  char msg[256];
  for (const auto& [index, value] : {std::pair<int, double>{0, 5000.0}, {1, -1e300}, {2, 2.0}, {3, 1.5707963267948966},
                                     {5, -1.5707963267948966}}) {
    double q0[6] = {0, 0, 0, 0, 0, 0};
    q0[index] = value;
    EXPECT_EQ(as_plant_create(nullptr, q0, qd0, &plant, msg, sizeof msg), AS_CONFIG_ERROR) << index;
    EXPECT_EQ(plant, nullptr);
    EXPECT_NE(std::string(msg).find("q0[" + std::to_string(index) + "]"), std::string::npos) << msg;
  }
  const double q0[6] = {0};
  double fast[6] = {0, 0, 0, 0, 0, 0};
  fast[4] = 1e3;
  EXPECT_EQ(as_plant_create(nullptr, q0, fast, &plant, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("qd0[4]"), std::string::npos) << msg;
  ASSERT_EQ(as_plant_create(nullptr, q0, qd0, &plant, msg, sizeof msg), AS_OK) << msg;
  const double f[2] = {0, 0};
  EXPECT_EQ(as_plant_step(plant, f, nullptr, std::nextafter(antisway::kMaxPlantStep, 1.0)), AS_CONFIG_ERROR);
  EXPECT_EQ(as_plant_step(plant, f, nullptr, 1.0), AS_CONFIG_ERROR);
  EXPECT_EQ(as_plant_step(plant, f, nullptr, antisway::kMaxPlantStep), AS_OK);
  as_plant_destroy(plant);
}

// An integer field takes whole numbers within its range only; 1e300 and NaN are refused without
// a cast to an integer (that of a value beyond its range is undefined behaviour).
TEST(CApi, IntegerFieldsRefuseFractionsHugeValuesAndNaN) {
  as_config* faults = as_config_create(AS_CONFIG_FAULT_POLICY);
  ASSERT_NE(faults, nullptr);
  char msg[256];
  for (const double bad : {2.5, 1e300, -1e300, std::nan(""), HUGE_VAL, 1e7})
    EXPECT_EQ(as_config_set(faults, "max_hold_samples", 0, bad, msg, sizeof msg), AS_CONFIG_ERROR) << bad;
  double v = 0;
  ASSERT_EQ(as_config_get(faults, "max_hold_samples", 0, &v), AS_OK);
  EXPECT_EQ(v, 5.0);
  EXPECT_EQ(as_config_set(faults, "max_hold_samples", 0, 7.0, msg, sizeof msg), AS_OK) << msg;
  as_config_destroy(faults);
}

TEST(CApi, ReferenceStartsAndGoalsBeyondTheScenarioRangeAreRefused) {
  char msg[256];
  as_reference* ref = nullptr;
  for (const double wild : {1e300, -5000.0, std::nextafter(antisway::kMaxAbsPosition, 2e3)}) {
    const double start[2] = {0.0, wild};
    EXPECT_EQ(as_reference_create(nullptr, start, 0.0, &ref, msg, sizeof msg), AS_CONFIG_ERROR) << wild;
    EXPECT_EQ(ref, nullptr);
    EXPECT_NE(std::string(msg).find("start[1] must be in [-1000, 1000]"), std::string::npos) << msg;
  }
  const double start[2] = {0.0, 0.0};
  ASSERT_EQ(as_reference_create(nullptr, start, 0.0, &ref, msg, sizeof msg), AS_OK) << msg;
  const double goal[2] = {1e300, 0.0}, duration[2] = {30.0, 20.0};
  int32_t result = -1;
  ASSERT_EQ(as_reference_set_goal(ref, goal, 0.0, duration, &result), AS_OK);
  EXPECT_EQ(result, 5);  // the documented code, ReferenceResult::kOutOfRange
  const double jog[2] = {0.0, 1e3};
  ASSERT_EQ(as_reference_set_velocity(ref, jog, 0.0, &result), AS_OK);
  EXPECT_EQ(result, 5);
  as_reference_sample s;
  ASSERT_EQ(as_reference_sample_at(ref, 1.0, &s), AS_OK);
  EXPECT_EQ(s.pos[0], 0.0);
  EXPECT_EQ(s.vel[0], 0.0);
  as_reference_destroy(ref);
}

TEST(BodyPositions, AgreeWithThePotentialEnergyAndTheCableLengths) {
  const antisway::CraneParams p;
  for (int k = 0; k < 50; ++k) {
    antisway::Vec6 q;
    for (int i = 0; i < 6; ++i) q[i] = 0.6 * std::sin(1.7 * k + 2.3 * i);
    const antisway::BodyPositions b = antisway::body_positions(p, q);
    const Eigen::Vector3d trolley(q[0], q[1], 0.0);
    EXPECT_NEAR((b.hook - trolley).norm(), p.l1, 1e-14);
    EXPECT_NEAR((b.payload - b.hook).norm(), p.l2, 1e-14);
    // V = g (m1 z_hook + m2 z_payload): an independent reading of the heights.
    EXPECT_NEAR(antisway::potential_energy(p, q), p.g * (p.m1 * b.hook.z() + p.m2 * b.payload.z()), 1e-12);
  }
}

// as_config_kind_of names the kind each configuration was created as.
TEST(CApi, ConfigKindOfIsTheKindCreated) {
  for (int k = AS_CONFIG_CRANE; k <= AS_CONFIG_HOIST_LOOP; ++k) {
    as_config* c = as_config_create(k);
    ASSERT_NE(c, nullptr) << k;
    as_config_kind kind = k == AS_CONFIG_CRANE ? AS_CONFIG_ESTIMATOR : AS_CONFIG_CRANE;  // not k
    ASSERT_EQ(as_config_kind_of(c, &kind), AS_OK) << k;
    EXPECT_EQ(kind, k);
    EXPECT_EQ(as_config_kind_of(c, nullptr), AS_NULL_ARGUMENT);
    as_config_destroy(c);
  }
  as_config_kind kind;
  EXPECT_EQ(as_config_kind_of(nullptr, &kind), AS_NULL_ARGUMENT);
}

// SMC-SAC's two readings through the ABI are the C++ controllers of the same reading, bit for
// bit, and differ from each other (the model reading uses the plant model's coupling).
TEST(CApi, SmcSacReadingsThroughTheAbiAreTheirCppControllers) {
  as_config* law = as_config_create(AS_CONFIG_SMC_SAC);
  char msg[256];
  for (const auto& [kind, reading] : {std::pair{AS_CONTROLLER_SMC_SAC_MODEL, antisway::SmcSacReading::kModel},
                                      std::pair{AS_CONTROLLER_SMC_SAC_PLAIN, antisway::SmcSacReading::kPlain}}) {
    as_controller* ctl = nullptr;
    ASSERT_EQ(as_controller_create(kind, law, nullptr, nullptr, nullptr, &ctl, msg, sizeof msg), AS_OK) << msg;
    antisway::SmcSac native(reading, antisway::smc_sac_defaults());
    antisway::SmcSac other(reading == antisway::SmcSacReading::kModel ? antisway::SmcSacReading::kPlain
                                                                      : antisway::SmcSacReading::kModel,
                           antisway::smc_sac_defaults());
    antisway::ControlOutput no, oo;
    as_output o{};
    int differ = 0;
    for (int k = 0; k < 50; ++k) {
      const double t = k * 0.002;
      antisway::Measurement m;
      as_measurement cm;
      for (int i = 0; i < 6; ++i) {
        m.q[i] = cm.q[i] = 0.05 * std::sin(0.3 * k + i);
        m.qd[i] = cm.qd[i] = 0.1 * std::cos(0.2 * k + i);
      }
      antisway::ReferenceSample r;
      r.pos = antisway::Vec2(0.01 * k, 0.02 * k);
      as_reference_sample cr = {{r.pos[0], r.pos[1]}, {0, 0}, {0, 0}};
      native.update(m, r, t, no);
      other.update(m, r, t, oo);
      ASSERT_EQ(as_controller_update(ctl, &cm, &cr, t, &o), AS_OK);
      ASSERT_EQ(o.force[0], no.force[0]) << k;
      ASSERT_EQ(o.force[1], no.force[1]) << k;
      differ += o.force[0] != oo.force[0];
    }
    EXPECT_GT(differ, 0);
    as_controller_destroy(ctl);
  }
  as_config_destroy(law);
}

// as_reference_create reads start[0] and start[1] and nothing beyond; as_plant_step applies all
// six disturbance components, as Plant::step does with the same ones.
TEST(CApi, ArraysAreReadToTheirDeclaredLength) {
  char msg[256];
  const double start[3] = {0.5, -0.25, NAN};  // the third is not the ABI's
  as_reference* ref = nullptr;
  ASSERT_EQ(as_reference_create(nullptr, start, 0.0, &ref, msg, sizeof msg), AS_OK) << msg;
  as_reference_sample rs{};
  ASSERT_EQ(as_reference_sample_at(ref, 0.0, &rs), AS_OK);
  EXPECT_EQ(rs.pos[0], 0.5);
  EXPECT_EQ(rs.pos[1], -0.25);
  as_reference_destroy(ref);

  const double q0[6] = {0, 0, 0.02, -0.01, 0.03, 0.01}, qd0[6] = {0};
  as_plant* plant = nullptr;
  ASSERT_EQ(as_plant_create(nullptr, q0, qd0, &plant, msg, sizeof msg), AS_OK) << msg;
  antisway::State s0;
  for (int i = 0; i < 6; ++i) s0.q[i] = q0[i], s0.qd[i] = qd0[i];
  antisway::Plant native(antisway::CraneParams{}, s0);
  const double force[2] = {3.0, -2.0}, disturbance[6] = {1.0, -1.5, 0.2, -0.3, 0.4, -0.5};
  const antisway::Vec6 d = antisway::Vec6(disturbance);
  for (int k = 0; k < 20; ++k) {
    ASSERT_EQ(as_plant_step(plant, force, disturbance, 0.001), AS_OK);
    ASSERT_EQ(native.step(antisway::Vec2(force[0], force[1]), d, 0.001), antisway::DynamicsStatus::kOk);
  }
  as_measurement st{};
  double t = 0;
  ASSERT_EQ(as_plant_state(plant, &st, &t), AS_OK);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(st.q[i], native.state().q[i]) << i;
    EXPECT_EQ(st.qd[i], native.state().qd[i]) << i;
  }
  as_plant_destroy(plant);
}

// Every pointer an entry point requires, set to NULL alone with every other argument valid, is
// AS_NULL_ARGUMENT (and an out handle is left NULL): a check of one pointer cannot stand in for
// another's. The optional pointers (documented as "may be NULL") are left out.
TEST(CApi, EachRequiredPointerAloneIsRefused) {
  char msg[128];
  as_config* crane = as_config_create(AS_CONFIG_CRANE);
  as_config* law = as_config_create(AS_CONFIG_SLIDING_MODE);
  as_config* est_cfg = as_config_create(AS_CONFIG_ESTIMATOR);
  as_config* sensors = as_config_create(AS_CONFIG_SENSORS);
  ASSERT_EQ(as_config_set(est_cfg, "kind", 0, 2.0, msg, sizeof msg), AS_OK) << msg;  // kalman
  as_config_kind kind;
  int32_t n = 0;
  as_field_info info;
  double v = 0;
  EXPECT_EQ(as_config_kind_of(crane, nullptr), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_config_kind_of(nullptr, &kind), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_config_field_count(crane, nullptr), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_config_field(nullptr, 0, &info), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_config_get(nullptr, "l1", 0, &v), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_config_get(crane, nullptr, 0, &v), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_config_set(nullptr, "l1", 0, 1.0, msg, sizeof msg), AS_NULL_ARGUMENT);

  as_controller* ctl = nullptr;
  ASSERT_EQ(as_controller_create(AS_CONTROLLER_ASMC_TDE, law, nullptr, nullptr, nullptr, &ctl, msg, sizeof msg), AS_OK);
  as_measurement m{};
  as_reference_sample r{};
  as_output o{};
  EXPECT_EQ(as_controller_update(nullptr, &m, &r, 0.0, &o), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_controller_update(ctl, nullptr, &r, 0.0, &o), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_controller_update(ctl, &m, nullptr, 0.0, &o), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_controller_update(ctl, &m, &r, 0.0, nullptr), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_controller_period(ctl, nullptr), AS_NULL_ARGUMENT);

  const double two[2] = {0.0, 0.0};
  as_reference* ref = reinterpret_cast<as_reference*>(0x1);
  EXPECT_EQ(as_reference_create(nullptr, nullptr, 0.0, &ref, msg, sizeof msg), AS_NULL_ARGUMENT);
  EXPECT_EQ(ref, nullptr);
  EXPECT_EQ(as_reference_create(nullptr, two, 0.0, nullptr, msg, sizeof msg), AS_NULL_ARGUMENT);
  ASSERT_EQ(as_reference_create(nullptr, two, 0.0, &ref, msg, sizeof msg), AS_OK) << msg;
  int32_t result = 0;
  EXPECT_EQ(as_reference_set_goal(nullptr, two, 0.0, nullptr, &result), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_reference_set_goal(ref, nullptr, 0.0, nullptr, &result), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_reference_set_velocity(nullptr, two, 0.0, &result), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_reference_set_velocity(ref, nullptr, 0.0, &result), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_reference_sample_at(ref, 0.0, nullptr), AS_NULL_ARGUMENT);

  const double six[6] = {0, 0, 0, 0, 0, 0};
  as_plant* plant = reinterpret_cast<as_plant*>(0x1);
  EXPECT_EQ(as_plant_create(crane, nullptr, six, &plant, msg, sizeof msg), AS_NULL_ARGUMENT);
  EXPECT_EQ(plant, nullptr);
  EXPECT_EQ(as_plant_create(crane, six, nullptr, &plant, msg, sizeof msg), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_plant_create(crane, six, six, nullptr, msg, sizeof msg), AS_NULL_ARGUMENT);
  ASSERT_EQ(as_plant_create(crane, six, six, &plant, msg, sizeof msg), AS_OK) << msg;
  double t = 0;
  EXPECT_EQ(as_plant_step(plant, nullptr, nullptr, 0.001), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_plant_state(plant, nullptr, &t), AS_NULL_ARGUMENT);

  as_estimator* est = reinterpret_cast<as_estimator*>(0x1);
  EXPECT_EQ(as_estimator_create(nullptr, sensors, nullptr, 0.002, &est, msg, sizeof msg), AS_NULL_ARGUMENT);
  EXPECT_EQ(est, nullptr);
  EXPECT_EQ(as_estimator_create(est_cfg, nullptr, nullptr, 0.002, &est, msg, sizeof msg), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_estimator_create(est_cfg, sensors, nullptr, 0.002, nullptr, msg, sizeof msg), AS_NULL_ARGUMENT);
  ASSERT_EQ(as_estimator_create(est_cfg, sensors, nullptr, 0.002, &est, msg, sizeof msg), AS_OK) << msg;
  as_estimate e{};
  EXPECT_EQ(as_estimator_update(nullptr, six, 0x3F, two, &e), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_estimator_update(est, nullptr, 0x3F, two, &e), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_estimator_update(est, six, 0x3F, nullptr, &e), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_estimator_update(est, six, 0x3F, two, nullptr), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_estimator_update(est, six, 0x3F, two, &e), AS_OK);  // the valid call, for contrast
  EXPECT_EQ(as_estimator_reset(nullptr), AS_NULL_ARGUMENT);

  as_estimator_destroy(est);
  as_plant_destroy(plant);
  as_reference_destroy(ref);
  as_controller_destroy(ctl);
  for (as_config* c : {crane, law, est_cfg, sensors}) as_config_destroy(c);
}

// as_config_validate runs the cross-field rules as_config_set cannot: a sensor channel's
// `measured` is in [0, 1] field by field, but only 0 or 1 is a configuration.
TEST(CApi, ValidateReportsTheWholeConfigurationsRule) {
  char msg[256] = "untouched";
  as_config* s = as_config_create(AS_CONFIG_SENSORS);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(as_config_validate(s, msg, sizeof msg), AS_OK);
  EXPECT_STREQ(msg, "");
  ASSERT_EQ(as_config_set(s, "measured", 2, 0.5, msg, sizeof msg), AS_OK) << msg;
  EXPECT_EQ(as_config_validate(s, msg, sizeof msg), AS_CONFIG_ERROR);
  EXPECT_NE(std::string(msg).find("SensorConfig.measured[th1]"), std::string::npos) << msg;
  EXPECT_NE(std::string(msg).find("0 (not measured) or 1 (measured)"), std::string::npos) << msg;
  ASSERT_EQ(as_config_set(s, "measured", 2, 1.0, msg, sizeof msg), AS_OK) << msg;
  EXPECT_EQ(as_config_validate(s, msg, sizeof msg), AS_OK) << msg;
  as_config_destroy(s);
}

// A goal with a duration per axis: each axis arrives in its own time, sample for sample as the
// native OnlineReference plans it. The array passed has a third element, a sentinel that must
// not be read (the C signature is duration[2]).
TEST(CApi, GoalDurationsArePerAxis) {
  char msg[256];
  const double start[2] = {0.0, 0.0}, goal[2] = {1.0, -0.5};
  as_reference* ref = nullptr;
  ASSERT_EQ(as_reference_create(nullptr, start, 0.0, &ref, msg, sizeof msg), AS_OK) << msg;
  antisway::OnlineReference native;
  native.reset(antisway::Vec2(start[0], start[1]), 0.0);
  const double duration[3] = {2.0, 3.0, 100.0};
  int32_t res = -1;
  ASSERT_EQ(as_reference_set_goal(ref, goal, 0.0, duration, &res), AS_OK);
  ASSERT_EQ(res, static_cast<int32_t>(native.set_goal(antisway::Vec2(goal[0], goal[1]), 0.0,
                                                       antisway::Vec2(duration[0], duration[1]))));
  as_reference_sample s{};
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.01 * k;
    const antisway::ReferenceSample r = native.sample(t);
    ASSERT_EQ(as_reference_sample_at(ref, t, &s), AS_OK);
    for (int i = 0; i < 2; ++i) ASSERT_EQ(s.pos[i], r.pos[i]) << "t " << t << " axis " << i;
    if (k == 200) {
      EXPECT_EQ(s.pos[0], goal[0]);  // x has arrived at 2 s
      EXPECT_NE(s.pos[1], goal[1]);  // y is still on its way
    }
    if (k == 300) EXPECT_EQ(s.pos[1], goal[1]);
  }
  as_reference_destroy(ref);
}

// The name lookup behind as_config_set and as_config_get: each field's own index, and -1 (as
// any_config.hpp states) for a name no configuration has, an empty one and a field's name with
// one letter more.
TEST(AnyConfig, FindGivesEachFieldsIndexOrMinusOne) {
  using antisway::detail::AnyConfig;
  using antisway::detail::ConfigKind;
  for (int k = 0; k < antisway::detail::kNumConfigKinds; ++k) {
    const AnyConfig c(static_cast<ConfigKind>(k));
    ASSERT_GT(c.field_count(), 0) << k;
    for (int i = 0; i < c.field_count(); ++i) EXPECT_EQ(c.find(c.field(i).name), i) << c.owner() << " " << i;
    EXPECT_EQ(c.find("no_such_field"), -1) << c.owner();
    EXPECT_EQ(c.find(""), -1) << c.owner();
    EXPECT_EQ(c.find((std::string(c.field(0).name) + "x").c_str()), -1) << c.owner();
  }
}

}  // namespace

namespace {

// ABI minor version 1: as_controller_update_v2 carries the drive's applied-force report; NaN is
// no report (the same output as as_controller_update), a report moves f_hat; NULLs are refused.
TEST(CApi, UpdateV2TakesTheDrivesForceReport) {
  EXPECT_EQ(as_abi_minor_version(), ANTISWAY_ABI_MINOR_VERSION);
  EXPECT_GE(ANTISWAY_ABI_MINOR_VERSION, 1);
  char msg[256];
  as_config* law = as_config_create(AS_CONFIG_SLIDING_MODE);
  as_controller *a = nullptr, *b = nullptr;
  ASSERT_EQ(as_controller_create(AS_CONTROLLER_ASMC_TDE, law, nullptr, nullptr, nullptr, &a, msg, sizeof msg), AS_OK);
  ASSERT_EQ(as_controller_create(AS_CONTROLLER_ASMC_TDE, law, nullptr, nullptr, nullptr, &b, msg, sizeof msg), AS_OK);
  as_measurement m{};
  m.q[2] = 0.05;
  as_measurement_v2 m2{};
  m2.q[2] = 0.05;
  m2.applied_force[0] = m2.applied_force[1] = std::numeric_limits<double>::quiet_NaN();
  as_reference_sample r{};
  as_output oa{}, ob{};
  ASSERT_EQ(as_controller_update(a, &m, &r, 0.0, &oa), AS_OK);
  ASSERT_EQ(as_controller_update_v2(b, &m2, &r, 0.0, &ob), AS_OK);
  EXPECT_EQ(oa.force[0], ob.force[0]);
  EXPECT_EQ(oa.force[1], ob.force[1]);
  m.qd[0] = m2.qd[0] = 0.01;
  m2.applied_force[0] = ob.force[0] + 1.0;
  m2.applied_force[1] = ob.force[1];
  ASSERT_EQ(as_controller_update(a, &m, &r, 0.002, &oa), AS_OK);
  ASSERT_EQ(as_controller_update_v2(b, &m2, &r, 0.002, &ob), AS_OK);
  EXPECT_GT(ob.f_hat[0], oa.f_hat[0]);
  EXPECT_EQ(ob.f_hat[1], oa.f_hat[1]);
  EXPECT_EQ(as_controller_update_v2(nullptr, &m2, &r, 0.0, &ob), AS_NULL_ARGUMENT);
  EXPECT_EQ(as_controller_update_v2(b, nullptr, &r, 0.0, &ob), AS_NULL_ARGUMENT);
  as_controller_destroy(a);
  as_controller_destroy(b);
  as_config_destroy(law);
}

}  // namespace
