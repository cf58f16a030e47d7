// The hoist section of the C ABI (antisway.h, ABI minor version 3) over the rope-length
// reference (control/hoist_reference.hpp), the hoist position loop (control/hoist_loop.hpp) and
// the 7-DOF plant (model/hoist_integrator.hpp). Every entry point catches everything: no
// exception crosses into C. Only the create calls allocate.
#include <cmath>
#include <cstring>
#include <memory>
#include <new>
#include <string>

#include "antisway/antisway.h"
#include "antisway/control/hoist_loop.hpp"
#include "antisway/control/hoist_reference.hpp"
#include "antisway/model/hoist_integrator.hpp"
#include "antisway/model/integrator.hpp"
#include "c_api_config.hpp"

using antisway::detail::ConfigKind;

struct as_hoist_reference {
  antisway::HoistReference value;
};
struct as_hoist_loop {
  antisway::HoistLoop value;
};
struct as_hoist_plant {
  antisway::CraneParams crane;
  antisway::HoistParams hoist;
  antisway::hoist::HoistState state;
  double time = 0.0;
};

namespace {

static_assert(static_cast<int>(antisway::HoistReferenceResult::kLeavesRange) == 6,
              "antisway.h documents the hoist reference results 0 .. 6");
static_assert(static_cast<int>(antisway::DriveMode::kForce) == AS_HOIST_FORCE &&
                  static_cast<int>(antisway::DriveMode::kSpeed) == AS_HOIST_SPEED,
              "as_hoist_mode lists DriveMode's values");

// The caller's message buffer: the text truncated and NUL-terminated (AS_BUFFER_TOO_SMALL when
// it did not fit and the call itself succeeded).
as_status hoist_message(const std::string& text, char* buf, size_t size, as_status status) {
  if (buf == nullptr || size == 0) return (status == AS_OK && !text.empty()) ? AS_BUFFER_TOO_SMALL : status;
  const size_t n = text.size() < size - 1 ? text.size() : size - 1;
  std::memcpy(buf, text.data(), n);
  buf[n] = '\0';
  return (n < text.size() && status == AS_OK) ? AS_BUFFER_TOO_SMALL : status;
}

// Runs a create call's body; an exception becomes its status and message.
template <class Fn>
as_status guarded_create(char* buf, size_t size, Fn&& fn) noexcept {
  try {
    return fn();
  } catch (const antisway::ConfigError& e) {
    return hoist_message(e.what(), buf, size, AS_CONFIG_ERROR);
  } catch (const std::bad_alloc&) {
    return hoist_message("out of memory", buf, size, AS_INTERNAL_ERROR);
  } catch (const std::exception& e) {
    return hoist_message(e.what(), buf, size, AS_INTERNAL_ERROR);
  } catch (...) {
    return hoist_message("unknown error", buf, size, AS_INTERNAL_ERROR);
  }
}

// `c` NULL (the defaults) or of kind `k`; otherwise AS_WRONG_KIND with a message naming `what`.
bool of_kind(const as_config* c, ConfigKind k, const char* what, const char* kind_name, char* buf, size_t size) {
  if (c == nullptr || c->value.kind() == k) return true;
  hoist_message(std::string(what) + " must be an " + kind_name + " configuration", buf, size, AS_WRONG_KIND);
  return false;
}

template <class T>
T config_or_default(const as_config* c) {
  return c ? c->value.as<T>() : T{};
}

void write_sample(const antisway::HoistSample& s, as_hoist_sample* out) {
  out->length = s.length;
  out->rate = s.rate;
  out->acc = s.acc;
}

// "name[i] must be RANGE (got VALUE)" for the first entry of the 7-DOF initial state outside
// the ranges as_plant_create applies, with the rope length in the hoist's range; "" when in range.
std::string initial_state_error(const antisway::HoistParams& h, const double q0[7], const double qd0[7]) {
  antisway::State s;
  for (int i = 0; i < 6; ++i) {
    s.q[i] = q0[i];
    s.qd[i] = qd0[i];
  }
  if (const antisway::ConfigStatus st = antisway::check_initial_state(s); !st.ok()) return st.message;
  const antisway::Range rope = antisway::Range::closed(h.min_rope_length, h.max_rope_length);
  if (!rope.contains(q0[6]))
    return "q0[6] (the rope length) must be " + rope.describe() + " (got " + antisway::format_value(q0[6]) + ")";
  if (!antisway::initial_rate_range().contains(qd0[6]))
    return "qd0[6] (the rope rate) must be " + antisway::initial_rate_range().describe() + " (got " +
           antisway::format_value(qd0[6]) + ")";
  return {};
}

}  // namespace

extern "C" {

as_status as_hoist_reference_create(const as_config* hoist, const as_config* limits, double length, double t0,
                                    as_hoist_reference** reference, char* message, size_t message_size) {
  if (reference != nullptr) *reference = nullptr;
  if (reference == nullptr) return hoist_message("reference must not be NULL", message, message_size, AS_NULL_ARGUMENT);
  if (!of_kind(hoist, ConfigKind::kHoist, "hoist", "AS_CONFIG_HOIST", message, message_size) ||
      !of_kind(limits, ConfigKind::kHoistLimits, "limits", "AS_CONFIG_HOIST_LIMITS", message, message_size))
    return AS_WRONG_KIND;
  return guarded_create(message, message_size, [&]() -> as_status {
    const antisway::HoistParams h = config_or_default<antisway::HoistParams>(hoist);
    antisway::throw_if(h.validate());
    const antisway::HoistLimits l = config_or_default<antisway::HoistLimits>(limits);
    antisway::throw_if(l.validate());
    auto r = std::make_unique<as_hoist_reference>(as_hoist_reference{antisway::HoistReference(h, l)});
    if (!std::isfinite(t0))
      return hoist_message("t0 must be finite (got " + antisway::format_value(t0) + ")", message, message_size,
                           AS_CONFIG_ERROR);
    if (r->value.reset(length, t0) != antisway::HoistReferenceResult::kOk)
      return hoist_message("length must be " + antisway::Range::closed(h.min_rope_length, h.max_rope_length).describe() +
                               " (the hoist's rope range; got " + antisway::format_value(length) + ")",
                           message, message_size, AS_CONFIG_ERROR);
    *reference = r.release();
    return hoist_message("", message, message_size, AS_OK);
  });
}

void as_hoist_reference_destroy(as_hoist_reference* reference) { delete reference; }

as_status as_hoist_reference_set_goal(as_hoist_reference* reference, double rope_length, double t, double duration,
                                      int32_t* result) {
  if (reference == nullptr) return AS_NULL_ARGUMENT;
  const antisway::HoistReferenceResult r = reference->value.set_goal(rope_length, t, duration);
  if (result) *result = static_cast<int32_t>(r);
  return AS_OK;
}

as_status as_hoist_reference_set_velocity(as_hoist_reference* reference, double rate, double t, int32_t* result) {
  if (reference == nullptr) return AS_NULL_ARGUMENT;
  const antisway::HoistReferenceResult r = reference->value.set_velocity(rate, t);
  if (result) *result = static_cast<int32_t>(r);
  return AS_OK;
}

as_status as_hoist_reference_sample_at(as_hoist_reference* reference, double t, as_hoist_sample* out) {
  if (reference == nullptr || out == nullptr) return AS_NULL_ARGUMENT;
  write_sample(reference->value.sample(t), out);
  return AS_OK;
}

as_status as_hoist_loop_create(const as_config* loop, const as_config* crane, const as_config* hoist, int32_t mode,
                               double T, as_hoist_loop** out_loop, char* message, size_t message_size) {
  if (out_loop != nullptr) *out_loop = nullptr;
  if (out_loop == nullptr) return hoist_message("out_loop must not be NULL", message, message_size, AS_NULL_ARGUMENT);
  if (!of_kind(loop, ConfigKind::kHoistLoop, "loop", "AS_CONFIG_HOIST_LOOP", message, message_size) ||
      !of_kind(crane, ConfigKind::kCrane, "crane", "AS_CONFIG_CRANE", message, message_size) ||
      !of_kind(hoist, ConfigKind::kHoist, "hoist", "AS_CONFIG_HOIST", message, message_size))
    return AS_WRONG_KIND;
  if (mode != AS_HOIST_FORCE && mode != AS_HOIST_SPEED)
    return hoist_message("mode must be AS_HOIST_FORCE (0) or AS_HOIST_SPEED (1), got " + std::to_string(mode), message,
                         message_size, AS_CONFIG_ERROR);
  return guarded_create(message, message_size, [&]() -> as_status {
    *out_loop = new as_hoist_loop{antisway::HoistLoop(
        config_or_default<antisway::HoistLoopConfig>(loop), config_or_default<antisway::CraneParams>(crane),
        config_or_default<antisway::HoistParams>(hoist), static_cast<antisway::DriveMode>(mode), T)};
    return hoist_message("", message, message_size, AS_OK);
  });
}

void as_hoist_loop_destroy(as_hoist_loop* loop) { delete loop; }

as_status as_hoist_loop_update(as_hoist_loop* loop, const as_hoist_sample* reference, double length, double rate,
                               int32_t brake_open, as_hoist_command* out) {
  if (loop == nullptr || reference == nullptr || out == nullptr) return AS_NULL_ARGUMENT;
  const antisway::HoistSample r{reference->length, reference->rate, reference->acc};
  const antisway::HoistCommand c = loop->value.update(r, length, rate, brake_open != 0);  // noexcept
  out->value = c.value;
  out->intended_speed = c.intended_speed;
  return AS_OK;
}

as_status as_hoist_loop_reset(as_hoist_loop* loop) {
  if (loop == nullptr) return AS_NULL_ARGUMENT;
  loop->value.reset();
  return AS_OK;
}

as_status as_hoist_loop_dropouts(const as_hoist_loop* loop, uint64_t* count) {
  if (loop == nullptr || count == nullptr) return AS_NULL_ARGUMENT;
  *count = loop->value.dropouts();
  return AS_OK;
}

as_status as_hoist_plant_create(const as_config* crane, const as_config* hoist, const double q0[7],
                                const double qd0[7], as_hoist_plant** plant, char* message, size_t message_size) {
  if (plant != nullptr) *plant = nullptr;
  if (plant == nullptr || q0 == nullptr || qd0 == nullptr)
    return hoist_message("plant, q0 and qd0 must not be NULL", message, message_size, AS_NULL_ARGUMENT);
  if (!of_kind(crane, ConfigKind::kCrane, "crane", "AS_CONFIG_CRANE", message, message_size) ||
      !of_kind(hoist, ConfigKind::kHoist, "hoist", "AS_CONFIG_HOIST", message, message_size))
    return AS_WRONG_KIND;
  return guarded_create(message, message_size, [&]() -> as_status {
    auto p = std::make_unique<as_hoist_plant>();
    p->crane = config_or_default<antisway::CraneParams>(crane);
    p->hoist = config_or_default<antisway::HoistParams>(hoist);
    antisway::throw_if(p->crane.validate());
    antisway::throw_if(p->hoist.validate());
    if (const std::string e = initial_state_error(p->hoist, q0, qd0); !e.empty())
      return hoist_message(e, message, message_size, AS_CONFIG_ERROR);
    for (int i = 0; i < 7; ++i) {
      p->state.q[i] = q0[i];
      p->state.qd[i] = qd0[i];
    }
    *plant = p.release();
    return hoist_message("", message, message_size, AS_OK);
  });
}

void as_hoist_plant_destroy(as_hoist_plant* plant) { delete plant; }

as_status as_hoist_plant_step(as_hoist_plant* plant, const double force[3], const double disturbance[6], double dt) {
  if (plant == nullptr || force == nullptr) return AS_NULL_ARGUMENT;
  if (!(dt > 0.0) || !(dt <= antisway::kMaxPlantStep)) return AS_CONFIG_ERROR;
  antisway::Vec6 d = antisway::Vec6::Zero();
  if (disturbance)
    for (int i = 0; i < 6; ++i) d[i] = disturbance[i];
  const antisway::hoist::Vec3 f(force[0], force[1], force[2]);
  antisway::hoist::HoistState next = plant->state;  // the state stays as it was if the step fails
  const antisway::DynamicsStatus s =
      antisway::hoist::rk4_step(plant->crane, plant->hoist, next, plant->time, dt, f, [&d](double) { return d; });
  if (s != antisway::DynamicsStatus::kOk || !next.q.allFinite() || !next.qd.allFinite()) return AS_INTERNAL_ERROR;
  plant->state = next;
  plant->time += dt;
  return AS_OK;
}

as_status as_hoist_plant_state(const as_hoist_plant* plant, double q[7], double qd[7], double* time) {
  if (plant == nullptr) return AS_NULL_ARGUMENT;
  for (int i = 0; i < 7; ++i) {
    if (q) q[i] = plant->state.q[i];
    if (qd) qd[i] = plant->state.qd[i];
  }
  if (time) *time = plant->time;
  return AS_OK;
}

}  // extern "C"
