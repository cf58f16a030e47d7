// The C ABI (antisway/antisway.h) over the C++ core. Every entry point catches everything: no
// exception crosses into C. Allocation happens in the create and config calls only.
#include "antisway/antisway.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/estimator.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/detail/any_config.hpp"
#include "antisway/model/integrator.hpp"
#include "antisway/version.hpp"
#include "c_api_config.hpp"

using antisway::detail::AnyConfig;
using antisway::detail::ConfigKind;

struct as_reference {
  antisway::OnlineReference value;
};
struct as_plant {
  antisway::Plant value;
};
struct as_estimator {
  antisway::StateEstimator value;
  antisway::Estimate out;  // reused every cycle
};

namespace {

// The results of as_reference_set_goal and _set_velocity are ReferenceResult's values, as
// antisway.h lists them.
static_assert(static_cast<int>(antisway::ReferenceResult::kNoLimits) == 4 &&
                  static_cast<int>(antisway::ReferenceResult::kOutOfRange) == 5,
              "antisway.h documents the reference results 0 .. 5");

// Copies text into the caller's buffer, truncated and NUL-terminated; AS_BUFFER_TOO_SMALL when
// it did not fit (unless `status` is already an error, which is kept).
as_status write_message(const std::string& text, char* buf, size_t size, as_status status) {
  if (buf == nullptr || size == 0) return (status == AS_OK && !text.empty()) ? AS_BUFFER_TOO_SMALL : status;
  const size_t n = text.size() < size - 1 ? text.size() : size - 1;
  std::memcpy(buf, text.data(), n);
  buf[n] = '\0';
  if (n < text.size() && status == AS_OK) return AS_BUFFER_TOO_SMALL;
  return status;
}

as_status fail(const std::string& text, char* buf, size_t size, as_status status) {
  write_message(text, buf, size, status);
  return status;
}

bool kind_is(const as_config* c, ConfigKind k) { return c->value.kind() == k; }

const char* config_kind_name(ConfigKind k) {
  static const char* const names[] = {"AS_CONFIG_CRANE",        "AS_CONFIG_SLIDING_MODE", "AS_CONFIG_SMC_SAC",
                                      "AS_CONFIG_TDE_LQR",      "AS_CONFIG_FAULT_POLICY", "AS_CONFIG_ACTUATOR",
                                      "AS_CONFIG_REFERENCE",    "AS_CONFIG_SENSORS",      "AS_CONFIG_ESTIMATOR",
                                      "AS_CONFIG_HOIST",        "AS_CONFIG_HOIST_LIMITS", "AS_CONFIG_HOIST_LOOP"};
  static_assert(sizeof names / sizeof names[0] == antisway::detail::kNumConfigKinds, "a name per as_config_kind");
  return names[static_cast<int>(k)];
}

// `what` must be NULL or of kind `k`.
bool optional_of_kind(const as_config* c, ConfigKind k, const char* what, char* buf, size_t size) {
  if (c == nullptr || kind_is(c, k)) return true;
  write_message(std::string(what) + " must be an " + config_kind_name(k) + " configuration (got " +
                    config_kind_name(c->value.kind()) + ")",
                buf, size, AS_WRONG_KIND);
  return false;
}

template <class Fn>
as_status guarded(char* buf, size_t size, Fn&& fn) noexcept {
  try {
    return fn();
  } catch (const antisway::ConfigError& e) {
    return fail(e.what(), buf, size, AS_CONFIG_ERROR);
  } catch (const std::bad_alloc&) {
    return fail("out of memory", buf, size, AS_INTERNAL_ERROR);
  } catch (const std::exception& e) {
    return fail(e.what(), buf, size, AS_INTERNAL_ERROR);
  } catch (...) {
    return fail("unknown error", buf, size, AS_INTERNAL_ERROR);
  }
}

void copy2(const antisway::Vec2& v, double* out) {
  out[0] = v[0];
  out[1] = v[1];
}

}  // namespace

extern "C" {

int32_t as_abi_version(void) { return ANTISWAY_ABI_VERSION; }
int32_t as_abi_minor_version(void) { return ANTISWAY_ABI_MINOR_VERSION; }
const char* as_version(void) { return antisway::version(); }

const char* as_status_string(int32_t status) {
  switch (status) {
    case AS_OK: return "ok";
    case AS_NULL_ARGUMENT: return "a handle or pointer argument is NULL";
    case AS_CONFIG_ERROR: return "a value or configuration is out of its range";
    case AS_UNKNOWN_FIELD: return "no such field in this configuration";
    case AS_WRONG_KIND: return "a configuration of another kind than the call needs";
    case AS_BUFFER_TOO_SMALL: return "the message was truncated to the buffer";
    case AS_INTERNAL_ERROR: return "internal error";
  }
  return "unknown";
}

as_config* as_config_create(int32_t kind) {
  if (kind < 0 || kind >= antisway::detail::kNumConfigKinds) return nullptr;
  try {
    return new as_config{AnyConfig(static_cast<ConfigKind>(kind))};
  } catch (...) {
    return nullptr;
  }
}

void as_config_destroy(as_config* config) { delete config; }

as_status as_config_kind_of(const as_config* config, as_config_kind* kind) {
  if (config == nullptr || kind == nullptr) return AS_NULL_ARGUMENT;
  *kind = static_cast<as_config_kind>(config->value.kind());
  return AS_OK;
}

as_status as_config_field_count(const as_config* config, int32_t* count) {
  if (config == nullptr || count == nullptr) return AS_NULL_ARGUMENT;
  *count = config->value.field_count();
  return AS_OK;
}

as_status as_config_field(const as_config* config, int32_t index, as_field_info* info) {
  if (config == nullptr || info == nullptr) return AS_NULL_ARGUMENT;
  if (index < 0 || index >= config->value.field_count()) return AS_UNKNOWN_FIELD;
  // The strings of the field table are static; the range is copied.
  const antisway::detail::FieldInfo f = config->value.field(index);
  info->name = f.name;
  info->unit = f.unit;
  info->doc = f.doc;
  info->size = f.size;
  info->kind = static_cast<int32_t>(f.kind);
  info->lo = f.range.lo;
  info->hi = f.range.hi;
  return AS_OK;
}

as_status as_config_set(as_config* config, const char* name, int32_t component, double value, char* message,
                        size_t message_size) {
  if (config == nullptr || name == nullptr) return fail("config and name must not be NULL", message, message_size,
                                                        AS_NULL_ARGUMENT);
  return guarded(message, message_size, [&]() -> as_status {
    const int i = config->value.find(name);
    if (i < 0)
      return fail(std::string(config->value.owner()) + " has no field '" + name + "'", message, message_size,
                  AS_UNKNOWN_FIELD);
    const antisway::detail::FieldInfo f = config->value.field(i);
    if (component < 0 || component >= f.size)
      return fail(std::string(config->value.owner()) + "." + name + " has components 0 .. " +
                      std::to_string(f.size - 1) + " (got " + std::to_string(component) + ")",
                  message, message_size, AS_UNKNOWN_FIELD);
    const antisway::ConfigStatus s = config->value.set(i, component, value);
    if (!s.ok()) return fail(s.message, message, message_size, AS_CONFIG_ERROR);
    return write_message("", message, message_size, AS_OK);
  });
}

as_status as_config_get(const as_config* config, const char* name, int32_t component, double* value) {
  if (config == nullptr || name == nullptr || value == nullptr) return AS_NULL_ARGUMENT;
  const int i = config->value.find(name);
  if (i < 0) return AS_UNKNOWN_FIELD;
  try {
    if (component < 0 || component >= config->value.field(i).size) return AS_UNKNOWN_FIELD;
  } catch (...) {
    return AS_INTERNAL_ERROR;
  }
  *value = config->value.get(i, component);
  return AS_OK;
}

as_status as_config_validate(const as_config* config, char* message, size_t message_size) {
  if (config == nullptr) return fail("config must not be NULL", message, message_size, AS_NULL_ARGUMENT);
  return guarded(message, message_size, [&]() -> as_status {
    const antisway::ConfigStatus s = config->value.validate();
    if (!s.ok()) return fail(s.message, message, message_size, AS_CONFIG_ERROR);
    return write_message("", message, message_size, AS_OK);
  });
}

as_status as_controller_create(int32_t kind, const as_config* law, const as_config* nominal,
                               const as_config* faults, const as_config* actuator, as_controller** controller,
                               char* message, size_t message_size) {
  if (controller == nullptr) return fail("controller must not be NULL", message, message_size, AS_NULL_ARGUMENT);
  *controller = nullptr;
  if (law == nullptr) return fail("law must not be NULL", message, message_size, AS_NULL_ARGUMENT);
  if (!optional_of_kind(nominal, ConfigKind::kCrane, "nominal", message, message_size) ||
      !optional_of_kind(faults, ConfigKind::kFaultPolicy, "faults", message, message_size) ||
      !optional_of_kind(actuator, ConfigKind::kActuator, "actuator", message, message_size))
    return AS_WRONG_KIND;
  return guarded(message, message_size, [&]() -> as_status {
    auto fill = [&](auto cfg) {
      if (nominal) cfg.nominal = nominal->value.as<antisway::CraneParams>();
      if (faults) cfg.faults = faults->value.as<antisway::FaultPolicy>();
      if (actuator) cfg.limit = actuator->value.as<antisway::ActuatorLimit>();
      return cfg;
    };
    auto c = std::make_unique<as_controller>();
    const bool sliding = kind_is(law, ConfigKind::kSlidingMode) || kind_is(law, ConfigKind::kSmcSac);
    switch (kind) {
      case AS_CONTROLLER_ASMC_TDE:
      case AS_CONTROLLER_SMC_SAC_MODEL:
      case AS_CONTROLLER_SMC_SAC_PLAIN: {
        if (!sliding)
          return fail("law must be an AS_CONFIG_SLIDING_MODE or AS_CONFIG_SMC_SAC configuration for this controller",
                      message, message_size, AS_WRONG_KIND);
        const antisway::SlidingModeConfig cfg = fill(law->value.as<antisway::SlidingModeConfig>());
        if (kind == AS_CONTROLLER_ASMC_TDE) c->law = std::make_unique<antisway::AsmcTde>(cfg);
        else
          c->law = std::make_unique<antisway::SmcSac>(
              kind == AS_CONTROLLER_SMC_SAC_MODEL ? antisway::SmcSacReading::kModel : antisway::SmcSacReading::kPlain,
              cfg);
        break;
      }
      case AS_CONTROLLER_TDE_LQR:
        if (!kind_is(law, ConfigKind::kTdeLqr))
          return fail("law must be an AS_CONFIG_TDE_LQR configuration for this controller", message, message_size,
                      AS_WRONG_KIND);
        c->law = std::make_unique<antisway::TdeLqr>(fill(law->value.as<antisway::TdeLqrConfig>()));
        break;
      default:
        return fail("kind must be one of AS_CONTROLLER_ASMC_TDE .. AS_CONTROLLER_TDE_LQR (0 .. 3), got " +
                        std::to_string(kind),
                    message, message_size, AS_CONFIG_ERROR);
    }
    *controller = c.release();
    return write_message("", message, message_size, AS_OK);
  });
}

void as_controller_destroy(as_controller* controller) { delete controller; }

namespace {
as_status run_update(as_controller* controller, const antisway::Measurement& m, const as_reference_sample* reference,
                     double time, as_output* out) noexcept {
  antisway::ReferenceSample r;
  for (int i = 0; i < 2; ++i) {
    r.pos[i] = reference->pos[i];
    r.vel[i] = reference->vel[i];
    r.acc[i] = reference->acc[i];
  }
  return antisway::c_api::update_law(controller, m, r, time, out);
}
}  // namespace

as_status as_controller_update(as_controller* controller, const as_measurement* measurement,
                               const as_reference_sample* reference, double time, as_output* out) {
  if (controller == nullptr || measurement == nullptr || reference == nullptr || out == nullptr)
    return AS_NULL_ARGUMENT;
  antisway::Measurement m;  // applied_force NaN: not reported
  for (int i = 0; i < 6; ++i) {
    m.q[i] = measurement->q[i];
    m.qd[i] = measurement->qd[i];
  }
  return run_update(controller, m, reference, time, out);
}

as_status as_controller_update_v2(as_controller* controller, const as_measurement_v2* measurement,
                                  const as_reference_sample* reference, double time, as_output* out) {
  if (controller == nullptr || measurement == nullptr || reference == nullptr || out == nullptr)
    return AS_NULL_ARGUMENT;
  antisway::Measurement m;
  for (int i = 0; i < 6; ++i) {
    m.q[i] = measurement->q[i];
    m.qd[i] = measurement->qd[i];
  }
  for (int i = 0; i < 2; ++i) m.applied_force[i] = measurement->applied_force[i];
  return run_update(controller, m, reference, time, out);
}

as_status as_controller_update_v3(as_controller* controller, const as_measurement_v3* measurement,
                                  const as_reference_sample* reference, double time, as_output* out) {
  if (controller == nullptr || measurement == nullptr || reference == nullptr || out == nullptr)
    return AS_NULL_ARGUMENT;
  antisway::Measurement m;
  for (int i = 0; i < 6; ++i) {
    m.q[i] = measurement->q[i];
    m.qd[i] = measurement->qd[i];
  }
  for (int i = 0; i < 2; ++i) m.applied_force[i] = measurement->applied_force[i];
  m.rope_length = measurement->rope_length;
  m.rope_rate = measurement->rope_rate;
  return run_update(controller, m, reference, time, out);
}

as_status as_controller_reset(as_controller* controller) {
  if (controller == nullptr) return AS_NULL_ARGUMENT;
  controller->law->reset();
  controller->out = antisway::ControlOutput{};
  return AS_OK;
}

as_status as_controller_period(const as_controller* controller, double* period) {
  if (controller == nullptr || period == nullptr) return AS_NULL_ARGUMENT;
  *period = controller->law->period();
  return AS_OK;
}

as_status as_reference_create(const as_config* limits, const double start[2], double t0, as_reference** reference,
                              char* message, size_t message_size) {
  if (reference != nullptr) *reference = nullptr;  // cleared on every failure, a NULL input included
  if (reference == nullptr || start == nullptr)
    return fail("reference and start must not be NULL", message, message_size, AS_NULL_ARGUMENT);
  if (!optional_of_kind(limits, ConfigKind::kReference, "limits", message, message_size)) return AS_WRONG_KIND;
  const antisway::Range position = antisway::Range::closed(-antisway::kMaxAbsPosition, antisway::kMaxAbsPosition);
  for (int i = 0; i < 2; ++i)
    if (!position.contains(start[i]))
      return fail("start[" + std::to_string(i) + "] must be " +
                      (std::isfinite(start[i]) ? position.describe() : std::string("finite")) + " (got " +
                      antisway::format_value(start[i]) + ")",
                  message, message_size, AS_CONFIG_ERROR);
  if (!std::isfinite(t0))
    return fail("t0 must be finite (got " + antisway::format_value(t0) + ")", message, message_size, AS_CONFIG_ERROR);
  return guarded(message, message_size, [&]() -> as_status {
    const antisway::ReferenceLimits l = limits ? limits->value.as<antisway::ReferenceLimits>() : antisway::ReferenceLimits{};
    antisway::throw_if(l.validate());
    auto r = std::make_unique<as_reference>(as_reference{antisway::OnlineReference(l)});
    r->value.reset(antisway::Vec2(start[0], start[1]), t0);
    *reference = r.release();
    return write_message("", message, message_size, AS_OK);
  });
}

void as_reference_destroy(as_reference* reference) { delete reference; }

as_status as_reference_set_goal(as_reference* reference, const double goal[2], double t, const double duration[2],
                                int32_t* result) {
  if (reference == nullptr || goal == nullptr) return AS_NULL_ARGUMENT;
  const double nan = std::nan("");
  const antisway::Vec2 d = duration ? antisway::Vec2(duration[0], duration[1]) : antisway::Vec2(nan, nan);
  const antisway::ReferenceResult res = reference->value.set_goal(antisway::Vec2(goal[0], goal[1]), t, d);
  if (result) *result = static_cast<int32_t>(res);
  return AS_OK;
}

as_status as_reference_set_velocity(as_reference* reference, const double velocity[2], double t, int32_t* result) {
  if (reference == nullptr || velocity == nullptr) return AS_NULL_ARGUMENT;
  const antisway::ReferenceResult res = reference->value.set_velocity(antisway::Vec2(velocity[0], velocity[1]), t);
  if (result) *result = static_cast<int32_t>(res);
  return AS_OK;
}

as_status as_reference_sample_at(as_reference* reference, double t, as_reference_sample* out) {
  if (reference == nullptr || out == nullptr) return AS_NULL_ARGUMENT;
  const antisway::ReferenceSample r = reference->value.sample(t);
  copy2(r.pos, out->pos);
  copy2(r.vel, out->vel);
  copy2(r.acc, out->acc);
  return AS_OK;
}

as_status as_plant_create(const as_config* crane, const double q0[6], const double qd0[6], as_plant** plant,
                          char* message, size_t message_size) {
  if (plant != nullptr) *plant = nullptr;  // cleared on every failure, a NULL input included
  if (plant == nullptr || q0 == nullptr || qd0 == nullptr)
    return fail("plant, q0 and qd0 must not be NULL", message, message_size, AS_NULL_ARGUMENT);
  if (!optional_of_kind(crane, ConfigKind::kCrane, "crane", message, message_size)) return AS_WRONG_KIND;
  return guarded(message, message_size, [&]() -> as_status {
    antisway::State s;
    for (int i = 0; i < 6; ++i) {
      s.q[i] = q0[i];
      s.qd[i] = qd0[i];
    }
    const antisway::CraneParams p = crane ? crane->value.as<antisway::CraneParams>() : antisway::CraneParams{};
    antisway::Plant checked(p, s);  // parameters, finiteness, the angle chart
    antisway::throw_if(antisway::check_initial_state(s));  // a scenario's ranges
    *plant = new as_plant{checked};
    return write_message("", message, message_size, AS_OK);
  });
}

void as_plant_destroy(as_plant* plant) { delete plant; }

as_status as_plant_step(as_plant* plant, const double force[2], const double disturbance[6], double dt) {
  if (plant == nullptr || force == nullptr) return AS_NULL_ARGUMENT;
  if (!(dt > 0.0) || !(dt <= antisway::kMaxPlantStep)) return AS_CONFIG_ERROR;
  antisway::Vec6 d = antisway::Vec6::Zero();
  if (disturbance)
    for (int i = 0; i < 6; ++i) d[i] = disturbance[i];
  const antisway::DynamicsStatus s = plant->value.step(antisway::Vec2(force[0], force[1]), d, dt);
  return s == antisway::DynamicsStatus::kOk ? AS_OK : AS_INTERNAL_ERROR;
}

as_status as_plant_state(const as_plant* plant, as_measurement* state, double* time) {
  if (plant == nullptr || state == nullptr) return AS_NULL_ARGUMENT;
  const antisway::State& s = plant->value.state();
  for (int i = 0; i < 6; ++i) {
    state->q[i] = s.q[i];
    state->qd[i] = s.qd[i];
  }
  if (time) *time = plant->value.time();
  return AS_OK;
}

as_status as_estimator_create(const as_config* config, const as_config* sensors, const as_config* nominal, double T,
                              as_estimator** estimator, char* message, size_t message_size) {
  if (estimator != nullptr) *estimator = nullptr;  // cleared on every failure, a NULL input included
  if (estimator == nullptr || config == nullptr || sensors == nullptr)
    return fail("estimator, config and sensors must not be NULL", message, message_size, AS_NULL_ARGUMENT);
  if (!kind_is(config, ConfigKind::kEstimator))
    return fail("config must be AS_CONFIG_ESTIMATOR", message, message_size, AS_WRONG_KIND);
  if (!kind_is(sensors, ConfigKind::kSensors))
    return fail("sensors must be AS_CONFIG_SENSORS", message, message_size, AS_WRONG_KIND);
  if (!optional_of_kind(nominal, ConfigKind::kCrane, "nominal", message, message_size)) return AS_WRONG_KIND;
  return guarded(message, message_size, [&]() -> as_status {
    antisway::EstimatorConfig c = config->value.as<antisway::EstimatorConfig>();
    if (nominal) c.nominal = nominal->value.as<antisway::CraneParams>();
    *estimator = new as_estimator{antisway::StateEstimator(c, sensors->value.as<antisway::SensorConfig>(), T),
                                  antisway::Estimate{}};
    return write_message("", message, message_size, AS_OK);
  });
}

void as_estimator_destroy(as_estimator* estimator) { delete estimator; }

as_status as_estimator_update(as_estimator* estimator, const double value[6], int32_t fresh, const double force[2],
                              as_estimate* out) {
  if (estimator == nullptr || value == nullptr || force == nullptr || out == nullptr) return AS_NULL_ARGUMENT;
  if (fresh < 0 || fresh > 63) return AS_CONFIG_ERROR;
  antisway::SensorReading r;
  for (int i = 0; i < 6; ++i) r.value[i] = value[i];
  r.fresh = static_cast<std::uint8_t>(fresh);
  antisway::Estimate& e = estimator->out;
  estimator->value.update(r, antisway::Vec2(force[0], force[1]), e);  // noexcept
  for (int i = 0; i < 6; ++i) {
    out->q[i] = e.q[i];
    out->qd[i] = e.qd[i];
  }
  copy2(e.force, out->force);
  out->status = static_cast<int32_t>(e.status);
  out->stale = static_cast<int32_t>(e.stale);
  return AS_OK;
}

as_status as_estimator_reset(as_estimator* estimator) {
  if (estimator == nullptr) return AS_NULL_ARGUMENT;
  estimator->value.reset();
  return AS_OK;
}

}  // extern "C"
