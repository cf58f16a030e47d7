// The operator's reference in the C ABI (antisway.h, ABI minor version 4) over
// control/operator_reference.hpp, and the controller's update with its sample. Every entry
// point catches everything: no exception crosses into C. Only the create call allocates.
#include <cmath>
#include <cstring>
#include <memory>
#include <new>
#include <string>

#include "antisway/antisway.h"
#include "antisway/control/operator_reference.hpp"
#include "c_api_config.hpp"

using antisway::detail::ConfigKind;

struct as_operator_reference {
  antisway::OperatorReference value;
};

namespace {

// The caller's message buffer: the text truncated and NUL-terminated (AS_BUFFER_TOO_SMALL when
// it did not fit and the call itself succeeded).
as_status operator_message(const std::string& text, char* buf, size_t size, as_status status) {
  if (buf == nullptr || size == 0) return (status == AS_OK && !text.empty()) ? AS_BUFFER_TOO_SMALL : status;
  const size_t n = text.size() < size - 1 ? text.size() : size - 1;
  std::memcpy(buf, text.data(), n);
  buf[n] = '\0';
  return (n < text.size() && status == AS_OK) ? AS_BUFFER_TOO_SMALL : status;
}

// NULL, or a configuration of kind `k`.
bool null_or(const as_config* c, ConfigKind k) { return c == nullptr || c->value.kind() == k; }

antisway::Vec2 vec2(const double* v) { return antisway::Vec2(v[0], v[1]); }

as_status result_of(antisway::ReferenceResult r, int32_t* result) {
  if (result) *result = static_cast<int32_t>(r);
  return AS_OK;
}

template <int N>
void copy(const Eigen::Matrix<double, N, 1>& v, double* out) {
  for (int i = 0; i < N; ++i) out[i] = v[i];
}

antisway::OperatorReferenceOptions options_of(int32_t bits) {
  antisway::OperatorReferenceOptions o;
  o.shape_jogs = (bits & AS_OPERATOR_SHAPE_JOGS) != 0;
  o.move_back = (bits & AS_OPERATOR_MOVE_BACK) != 0;
  return o;
}

// The create call's checks that need no library object; "" when they pass.
std::string check_create(const as_config* crane, const as_config* limits, double period, int32_t options,
                         const double start[2], double t0) {
  if (!null_or(crane, ConfigKind::kCrane)) return "crane must be an AS_CONFIG_CRANE configuration";
  if (!null_or(limits, ConfigKind::kReference)) return "limits must be an AS_CONFIG_REFERENCE configuration";
  if (!(period > 0.0) || !std::isfinite(period)) return "period must be finite and > 0 (got " + antisway::format_value(period) + ")";
  if ((options & ~(AS_OPERATOR_SHAPE_JOGS | AS_OPERATOR_MOVE_BACK)) != 0)
    return "options must be a combination of AS_OPERATOR_SHAPE_JOGS and AS_OPERATOR_MOVE_BACK (got " +
           std::to_string(options) + ")";
  for (int i = 0; i < 2; ++i)
    if (!(std::abs(start[i]) <= antisway::kMaxAbsPosition))
      return "start[" + std::to_string(i) + "] must be in [-1000, 1000] (got " + antisway::format_value(start[i]) + ")";
  if (!std::isfinite(t0)) return "t0 must be finite (got " + antisway::format_value(t0) + ")";
  return {};
}

}  // namespace

extern "C" {

as_status as_operator_reference_options(const as_controller* controller, int32_t* options) {
  if (controller == nullptr || options == nullptr) return AS_NULL_ARGUMENT;
  const antisway::Controller& law = *controller->law;
  // Every law of the C ABI tracks the reference (none shapes its own), so none reads the stop flag
  // and as_operator_sample carries none.
  const antisway::OperatorReferenceOptions o = antisway::operator_reference_options(law, true, true, false);
  *options = (o.shape_jogs ? AS_OPERATOR_SHAPE_JOGS : 0) | (o.move_back ? AS_OPERATOR_MOVE_BACK : 0);
  return AS_OK;
}

as_status as_operator_reference_create(const as_config* crane, const as_config* limits, double period,
                                       const double rope_range[2], int32_t options, const double start[2], double t0,
                                       as_operator_reference** reference, char* message, size_t message_size) {
  if (reference != nullptr) *reference = nullptr;
  if (reference == nullptr || start == nullptr)
    return operator_message("reference and start must not be NULL", message, message_size, AS_NULL_ARGUMENT);
  if (std::string e = check_create(crane, limits, period, options, start, t0); !e.empty())
    return operator_message(e, message, message_size, e.find("must be an AS_CONFIG") != std::string::npos ? AS_WRONG_KIND : AS_CONFIG_ERROR);
  try {
    const antisway::CraneParams c = crane ? crane->value.as<antisway::CraneParams>() : antisway::CraneParams{};
    const antisway::ReferenceLimits l = limits ? limits->value.as<antisway::ReferenceLimits>() : antisway::ReferenceLimits{};
    const antisway::Vec2 range = rope_range ? vec2(rope_range) : antisway::Vec2::Zero();
    auto r = std::make_unique<as_operator_reference>(
        as_operator_reference{antisway::OperatorReference(c, l, period, range, options_of(options))});
    r->value.reset(vec2(start), t0);
    *reference = r.release();
    return operator_message("", message, message_size, AS_OK);
  } catch (const antisway::ConfigError& e) {
    return operator_message(e.what(), message, message_size, AS_CONFIG_ERROR);
  } catch (const std::bad_alloc&) {
    return operator_message("out of memory", message, message_size, AS_INTERNAL_ERROR);
  } catch (...) {
    return operator_message("unexpected failure", message, message_size, AS_INTERNAL_ERROR);
  }
}

void as_operator_reference_destroy(as_operator_reference* reference) { delete reference; }

as_status as_operator_reference_set_goal(as_operator_reference* reference, const double goal[2], double t,
                                         const double duration[2], int32_t* result) {
  if (reference == nullptr || goal == nullptr) return AS_NULL_ARGUMENT;
  const antisway::Vec2 d = duration ? vec2(duration) : antisway::Vec2::Constant(std::nan(""));
  return result_of(reference->value.set_goal(vec2(goal), t, d), result);
}

as_status as_operator_reference_jog(as_operator_reference* reference, const double velocity[2], double t,
                                    int32_t* result) {
  if (reference == nullptr || velocity == nullptr) return AS_NULL_ARGUMENT;
  return result_of(reference->value.jog(vec2(velocity), t), result);
}

as_status as_operator_reference_inch(as_operator_reference* reference, const double step[2], double t,
                                     int32_t* result) {
  if (reference == nullptr || step == nullptr) return AS_NULL_ARGUMENT;
  return result_of(reference->value.inch(vec2(step), t), result);
}

as_status as_operator_reference_stop(as_operator_reference* reference, double t, int32_t* result) {
  if (reference == nullptr) return AS_NULL_ARGUMENT;
  return result_of(reference->value.stop(t), result);
}

as_status as_operator_reference_brake(as_operator_reference* reference, double t, int32_t* result) {
  if (reference == nullptr) return AS_NULL_ARGUMENT;
  return result_of(reference->value.brake(t), result);
}

as_status as_operator_reference_set_micro_speed(as_operator_reference* reference, double scale, int32_t* result) {
  if (reference == nullptr) return AS_NULL_ARGUMENT;
  return result_of(reference->value.set_micro_speed(scale), result);
}

as_status as_operator_reference_sample(as_operator_reference* reference, double t, double rope_length,
                                       double rope_rate, as_operator_sample* out) {
  if (reference == nullptr || out == nullptr) return AS_NULL_ARGUMENT;
  const antisway::ReferenceSample r = reference->value.sample(t, rope_length, rope_rate);
  copy(r.pos, out->pos);
  copy(r.vel, out->vel);
  copy(r.acc, out->acc);
  copy(r.operator_speed, out->operator_speed);
  copy(r.swing_angle, out->swing_angle);
  copy(r.swing_rate, out->swing_rate);
  return AS_OK;
}

as_status as_controller_update_operator(as_controller* controller, const as_measurement_v3* measurement,
                                        const as_operator_sample* reference, double time, as_output* out) {
  if (controller == nullptr || measurement == nullptr || reference == nullptr || out == nullptr)
    return AS_NULL_ARGUMENT;
  antisway::Measurement m;
  for (int i = 0; i < 6; ++i) {
    m.q[i] = measurement->q[i];
    m.qd[i] = measurement->qd[i];
  }
  m.applied_force = vec2(measurement->applied_force);
  m.rope_length = measurement->rope_length;
  m.rope_rate = measurement->rope_rate;
  antisway::ReferenceSample r;
  r.pos = vec2(reference->pos);
  r.vel = vec2(reference->vel);
  r.acc = vec2(reference->acc);
  r.operator_speed = vec2(reference->operator_speed);
  for (int i = 0; i < 4; ++i) {
    r.swing_angle[i] = reference->swing_angle[i];
    r.swing_rate[i] = reference->swing_rate[i];
  }
  return antisway::c_api::update_law(controller, m, r, time, out);
}

}  // extern "C"
