// The summary of one run with its control period: SimulationSummary in Python (bind_summary.cpp),
// held by the run's log (bind_run.cpp).
#pragma once

#include <limits>

#include "antisway/sim/simulation.hpp"

namespace antisway::bindings {

struct RunSummary {
  SimulationSummary summary;
  double period = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace antisway::bindings
