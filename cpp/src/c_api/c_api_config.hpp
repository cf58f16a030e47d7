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
