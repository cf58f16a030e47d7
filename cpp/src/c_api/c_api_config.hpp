// The handles of the C ABI (antisway.h) shared by its translation units: the configuration (one
// of the library's field tables behind AnyConfig) and the controller (not installed; the C ABI
// is the interface).
#pragma once

#include <memory>

#include "antisway/antisway.h"
#include "antisway/control/controller.hpp"
#include "antisway/detail/any_config.hpp"

struct as_config {
  antisway::detail::AnyConfig value;
};
struct as_controller {
  std::unique_ptr<antisway::Controller> law;
  antisway::ControlOutput out;  // reused every cycle
};

namespace antisway::c_api {
// One cycle of `controller`'s law, its output written to `out`: what every update call of the C
// ABI ends with. noexcept, no allocation.
inline as_status update_law(as_controller* controller, const Measurement& m, const ReferenceSample& r, double time,
                            as_output* out) noexcept {
  ControlOutput& o = controller->out;
  controller->law->update(m, r, time, o);  // noexcept
  for (int i = 0; i < 2; ++i) {
    out->force[i] = o.force[i];
    out->unclipped[i] = o.unclipped[i];
    out->s[i] = o.s[i];
    out->e_a[i] = o.e_a[i];
    out->f_hat[i] = o.f_hat[i];
  }
  out->status = static_cast<int32_t>(o.status);
  out->fault = static_cast<int32_t>(o.fault);
  return AS_OK;
}
}  // namespace antisway::c_api
