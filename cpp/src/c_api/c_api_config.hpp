// The configuration handle of the C ABI (antisway.h), shared by its translation units: one of the
// library's field tables behind AnyConfig (not installed; the C ABI is the interface).
#pragma once

#include "antisway/antisway.h"
#include "antisway/detail/any_config.hpp"

struct as_config {
  antisway::detail::AnyConfig value;
};
