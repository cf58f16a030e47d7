// The PLCopen motion blocks of the C ABI (antisway.h, ABI minor version 2) over
// control/motion_blocks.hpp. Every entry point catches everything: no exception crosses into C.
// Only the create calls allocate.
#include <cmath>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <variant>

#include "antisway/antisway.h"
#include "antisway/control/motion_blocks.hpp"
#include "c_api_config.hpp"

struct as_motion_axis {
  antisway::MotionAxis value;
};
struct as_mc_block {
  std::variant<antisway::McMoveAbsolute, antisway::McMoveVelocity, antisway::McStop> value;
};

namespace {

static_assert(static_cast<int>(antisway::McError::kRefused) == AS_MC_ERR_REFUSED,
              "antisway.h lists McError's values as as_mc_error");

// The caller's message buffer: the text truncated and NUL-terminated (AS_BUFFER_TOO_SMALL when
// it did not fit and the call itself succeeded).
as_status motion_message(const std::string& text, char* buf, size_t size, as_status status) {
  if (buf == nullptr || size == 0) return (status == AS_OK && !text.empty()) ? AS_BUFFER_TOO_SMALL : status;
  const size_t n = text.size() < size - 1 ? text.size() : size - 1;
  std::memcpy(buf, text.data(), n);
  buf[n] = '\0';
  return (n < text.size() && status == AS_OK) ? AS_BUFFER_TOO_SMALL : status;
}

void write_status(const antisway::McOutputs& o, as_mc_status* out) {
  out->done = o.done;
  out->busy = o.busy;
  out->active = o.active;
  out->command_aborted = o.command_aborted;
  out->error = o.error;
  out->error_id = static_cast<int32_t>(o.error_id);
  out->in_velocity = o.in_velocity;
}

template <class Block>
Block* block_of(as_mc_block* b) {
  return std::get_if<Block>(&b->value);
}

}  // namespace

extern "C" {

as_status as_motion_axis_create(double max_velocity, double max_acceleration, double max_jerk, double start, double t0,
                                as_motion_axis** axis, char* message, size_t message_size) {
  if (axis != nullptr) *axis = nullptr;
  if (axis == nullptr) return motion_message("axis must not be NULL", message, message_size, AS_NULL_ARGUMENT);
  try {
    antisway::ReferenceLimits l;
    l.max_velocity = antisway::Vec2::Constant(max_velocity);
    l.max_acceleration = antisway::Vec2::Constant(max_acceleration);
    l.max_jerk = antisway::Vec2::Constant(max_jerk);
    *axis = new as_motion_axis{antisway::MotionAxis(l, 0, start, t0)};
    return motion_message("", message, message_size, AS_OK);
  } catch (const antisway::ConfigError& e) {
    return motion_message(e.what(), message, message_size, AS_CONFIG_ERROR);
  } catch (const std::bad_alloc&) {
    return motion_message("out of memory", message, message_size, AS_INTERNAL_ERROR);
  } catch (...) {
    return motion_message("unexpected failure", message, message_size, AS_INTERNAL_ERROR);
  }
}

as_status as_motion_axis_create_shaped(const as_config* crane, double max_velocity, double max_acceleration,
                                       double max_jerk, double start, double t0, double period,
                                       const double rope_range[2], as_motion_axis** axis, char* message,
                                       size_t message_size) {
  if (axis != nullptr) *axis = nullptr;
  if (axis == nullptr) return motion_message("axis must not be NULL", message, message_size, AS_NULL_ARGUMENT);
  if (crane != nullptr && crane->value.kind() != antisway::detail::ConfigKind::kCrane)
    return motion_message("crane must be an AS_CONFIG_CRANE configuration", message, message_size, AS_WRONG_KIND);
  if (!(period > 0.0) || !std::isfinite(period))
    return motion_message("period must be finite and > 0 (got " + antisway::format_value(period) + ")", message,
                          message_size, AS_CONFIG_ERROR);
  try {
    antisway::ReferenceLimits l;
    l.max_velocity = antisway::Vec2::Constant(max_velocity);
    l.max_acceleration = antisway::Vec2::Constant(max_acceleration);
    l.max_jerk = antisway::Vec2::Constant(max_jerk);
    const antisway::CraneParams c = crane ? crane->value.as<antisway::CraneParams>() : antisway::CraneParams{};
    const antisway::Vec2 range = rope_range ? antisway::Vec2(rope_range[0], rope_range[1]) : antisway::Vec2::Zero();
    *axis = new as_motion_axis{antisway::MotionAxis(l, 0, start, t0, c, period, range)};
    return motion_message("", message, message_size, AS_OK);
  } catch (const antisway::ConfigError& e) {
    return motion_message(e.what(), message, message_size, AS_CONFIG_ERROR);
  } catch (const std::bad_alloc&) {
    return motion_message("out of memory", message, message_size, AS_INTERNAL_ERROR);
  } catch (...) {
    return motion_message("unexpected failure", message, message_size, AS_INTERNAL_ERROR);
  }
}

void as_motion_axis_destroy(as_motion_axis* axis) { delete axis; }

as_status as_motion_axis_sample_rope(as_motion_axis* axis, double t, double rope_length, double rope_rate,
                                     double* position, double* velocity, double* acceleration) {
  if (axis == nullptr) return AS_NULL_ARGUMENT;
  const antisway::MotionAxis::Sample s = axis->value.sample(t, rope_length, rope_rate);
  if (position) *position = s.pos;
  if (velocity) *velocity = s.vel;
  if (acceleration) *acceleration = s.acc;
  return AS_OK;
}

as_status as_motion_axis_sample(as_motion_axis* axis, double t, double* position, double* velocity,
                                double* acceleration) {
  if (axis == nullptr) return AS_NULL_ARGUMENT;
  const antisway::MotionAxis::Sample s = axis->value.sample(t);
  if (position) *position = s.pos;
  if (velocity) *velocity = s.vel;
  if (acceleration) *acceleration = s.acc;
  return AS_OK;
}

as_status as_mc_create(int32_t kind, as_mc_block** block) {
  if (block != nullptr) *block = nullptr;
  if (block == nullptr) return AS_NULL_ARGUMENT;
  try {
    switch (kind) {
      case AS_MC_MOVE_ABSOLUTE: *block = new as_mc_block{antisway::McMoveAbsolute{}}; return AS_OK;
      case AS_MC_MOVE_VELOCITY: *block = new as_mc_block{antisway::McMoveVelocity{}}; return AS_OK;
      case AS_MC_STOP: *block = new as_mc_block{antisway::McStop{}}; return AS_OK;
      default: return AS_CONFIG_ERROR;
    }
  } catch (...) {
    return AS_INTERNAL_ERROR;
  }
}

void as_mc_destroy(as_mc_block* block) { delete block; }

as_status as_mc_move_absolute(as_mc_block* block, as_motion_axis* axis, int32_t execute, double position,
                              double velocity, double acceleration, double jerk, double t, as_mc_status* out) {
  if (block == nullptr || axis == nullptr || out == nullptr) return AS_NULL_ARGUMENT;
  auto* fb = block_of<antisway::McMoveAbsolute>(block);
  if (fb == nullptr) return AS_WRONG_KIND;
  write_status(fb->call(axis->value, execute != 0, position, velocity, acceleration, jerk, t), out);
  return AS_OK;
}

as_status as_mc_move_velocity(as_mc_block* block, as_motion_axis* axis, int32_t execute, double velocity, double t,
                              as_mc_status* out) {
  if (block == nullptr || axis == nullptr || out == nullptr) return AS_NULL_ARGUMENT;
  auto* fb = block_of<antisway::McMoveVelocity>(block);
  if (fb == nullptr) return AS_WRONG_KIND;
  write_status(fb->call(axis->value, execute != 0, velocity, t), out);
  return AS_OK;
}

as_status as_mc_stop(as_mc_block* block, as_motion_axis* axis, int32_t execute, double t, as_mc_status* out) {
  if (block == nullptr || axis == nullptr || out == nullptr) return AS_NULL_ARGUMENT;
  auto* fb = block_of<antisway::McStop>(block);
  if (fb == nullptr) return AS_WRONG_KIND;
  write_status(fb->call(axis->value, execute != 0, t), out);
  return AS_OK;
}

const char* as_mc_error_string(int32_t error_id) {
  if (error_id < 0 || error_id > AS_MC_ERR_REFUSED) return "unknown";
  return antisway::to_string(static_cast<antisway::McError>(error_id));
}

}  // extern "C"
