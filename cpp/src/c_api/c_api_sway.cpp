// The sway filter of the C ABI (antisway.h, "The sway filter") over control/sway_filter.hpp.
// Every entry point catches everything: no exception crosses into C. Only the create call
// allocates; the crane is read from its as_config through the public calls, field by field of
// CraneParams' table, so this file needs nothing of the configuration handle's inside.
#include <cmath>
#include <cstring>
#include <new>
#include <string>

#include "antisway/antisway.h"
#include "antisway/control/sway_filter.hpp"

struct as_sway_filter {
  antisway::SwayFilter value;
  bool stop = false;  // as_sway_filter_stop
};

namespace {

using antisway::Vec2;

static_assert(static_cast<int>(antisway::SwayFilterStatus::kNonFiniteSpeed) == 4,
              "antisway.h lists SwayFilterStatus's values in as_sway_filter_output.status");
static_assert(static_cast<int>(antisway::ShaperKind::kNone) == 3, "antisway.h lists ShaperKind's values");

as_status sway_message(const std::string& text, char* buf, size_t size, as_status status) {
  if (buf == nullptr || size == 0) return (status == AS_OK && !text.empty()) ? AS_BUFFER_TOO_SMALL : status;
  const size_t n = text.size() < size - 1 ? text.size() : size - 1;
  std::memcpy(buf, text.data(), n);
  buf[n] = '\0';
  return (n < text.size() && status == AS_OK) ? AS_BUFFER_TOO_SMALL : status;
}

// The C struct to SwayFilterConfig; an enum value outside its list is a ConfigError naming it.
antisway::SwayFilterConfig config_of(const as_sway_filter_config& c) {
  antisway::SwayFilterConfig s;
  if (c.mode != 0 && c.mode != 1)
    throw antisway::ConfigError(antisway::ConfigStatus::sentence("as_sway_filter_config", "mode",
                                                                 "must be 0 (open loop) or 1 (closed loop), got " +
                                                                     std::to_string(c.mode)));
  if (c.shaper < 0 || c.shaper > 3)
    throw antisway::ConfigError(antisway::ConfigStatus::sentence(
        "as_sway_filter_config", "shaper", "must be 0 (zv), 1 (zvd), 2 (ei) or 3 (none), got " + std::to_string(c.shaper)));
  s.period = c.period;
  s.mode = static_cast<antisway::SwayFilterMode>(c.mode);
  s.shaper = static_cast<antisway::ShaperKind>(c.shaper);
  s.ei_tolerance = c.ei_tolerance;
  s.min_rope_length = c.min_rope_length;
  s.max_rope_length = c.max_rope_length;
  s.feedback_damping = c.feedback_damping;
  s.max_velocity = Vec2(c.max_velocity[0], c.max_velocity[1]);
  s.max_acceleration = Vec2(c.max_acceleration[0], c.max_acceleration[1]);
  s.max_jerk = Vec2(c.max_jerk[0], c.max_jerk[1]);
  return s;
}

// CraneParams from an AS_CONFIG_CRANE handle (NULL: the defaults, the paper's crane).
antisway::CraneParams crane_of(const as_config* crane) {
  antisway::CraneParams p;
  if (crane == nullptr) return p;
  as_config_kind kind;
  if (as_config_kind_of(crane, &kind) != AS_OK || kind != AS_CONFIG_CRANE)
    throw antisway::ConfigError(
        antisway::ConfigStatus::sentence("as_sway_filter_create", "crane", "must be an AS_CONFIG_CRANE configuration"));
  for (const auto& f : antisway::fields<antisway::CraneParams>().fields)
    for (int i = 0; i < f.size; ++i) {
      double v = 0.0;
      if (as_config_get(crane, f.name, i, &v) != AS_OK)
        throw antisway::ConfigError(antisway::ConfigStatus::sentence("as_sway_filter_create", f.name, "could not be read"));
      f.set(p, i, v);
    }
  return p;
}

void copy2(const Vec2& v, double* out) {
  out[0] = v[0];
  out[1] = v[1];
}

}  // namespace

extern "C" {

void as_sway_filter_config_defaults(as_sway_filter_config* config) {
  if (config == nullptr) return;
  const antisway::SwayFilterConfig d;
  config->period = d.period;
  config->mode = static_cast<int32_t>(d.mode);
  config->shaper = static_cast<int32_t>(d.shaper);
  config->ei_tolerance = d.ei_tolerance;
  config->min_rope_length = d.min_rope_length;
  config->max_rope_length = d.max_rope_length;
  config->feedback_damping = d.feedback_damping;
  copy2(d.max_velocity, config->max_velocity);
  copy2(d.max_acceleration, config->max_acceleration);
  copy2(d.max_jerk, config->max_jerk);
}

as_status as_sway_filter_create(const as_sway_filter_config* config, const as_config* crane, as_sway_filter** filter,
                                char* message, size_t message_size) {
  if (filter != nullptr) *filter = nullptr;
  if (filter == nullptr || config == nullptr)
    return sway_message("config and filter must not be NULL", message, message_size, AS_NULL_ARGUMENT);
  try {
    *filter = new as_sway_filter{antisway::SwayFilter(config_of(*config), crane_of(crane))};
    return sway_message("", message, message_size, AS_OK);
  } catch (const antisway::ConfigError& e) {
    return sway_message(e.what(), message, message_size, AS_CONFIG_ERROR);
  } catch (const std::bad_alloc&) {
    return sway_message("out of memory", message, message_size, AS_INTERNAL_ERROR);
  } catch (...) {
    return sway_message("unexpected failure", message, message_size, AS_INTERNAL_ERROR);
  }
}

void as_sway_filter_destroy(as_sway_filter* filter) { delete filter; }

as_status as_sway_filter_update(as_sway_filter* filter, const as_sway_filter_input* in, double t,
                                as_sway_filter_output* out) {
  if (filter == nullptr || in == nullptr || out == nullptr) return AS_NULL_ARGUMENT;
  antisway::SwayFilterInput input;
  input.speed = Vec2(in->speed[0], in->speed[1]);
  input.rope_length = in->rope_length;
  for (int i = 0; i < 4; ++i) input.angles[i] = in->angles[i];
  input.stop = filter->stop;
  antisway::SwayFilterOutput o;
  filter->value.update(input, t, o);
  copy2(o.speed, out->speed);
  copy2(o.ramped, out->ramped);
  copy2(o.shaped, out->shaped);
  copy2(o.correction, out->correction);
  out->rope_length = o.rope_length;
  out->omega[0] = o.omega[0];
  out->omega[1] = o.omega[1];
  out->status = static_cast<int32_t>(o.status);
  return AS_OK;
}

as_status as_sway_filter_stop(as_sway_filter* filter, int32_t stop) {
  if (filter == nullptr) return AS_NULL_ARGUMENT;
  filter->stop = stop != 0;
  return AS_OK;
}

as_status as_sway_filter_reset(as_sway_filter* filter, double t) {
  if (filter == nullptr) return AS_NULL_ARGUMENT;
  filter->value.reset(t);
  return AS_OK;
}

as_status as_sway_filter_delay(const as_sway_filter* filter, double l1, double* delay) {
  if (filter == nullptr || delay == nullptr) return AS_NULL_ARGUMENT;
  *delay = filter->value.delay(l1);
  return AS_OK;
}

const char* as_sway_filter_status_string(int32_t status) {
  if (status < 0 || status > static_cast<int32_t>(antisway::SwayFilterStatus::kNonFiniteSpeed)) return "unknown";
  return antisway::to_string(static_cast<antisway::SwayFilterStatus>(status));
}

}  // extern "C"
