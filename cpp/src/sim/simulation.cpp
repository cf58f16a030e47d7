// simulate(): the checked entry point, the divergence rule and the log's storage.
#include "antisway/sim/simulation.hpp"

#include <cmath>

#include "antisway/sim/closed_loop.hpp"

namespace antisway {

bool diverged(const State& s, double divergence_angle) noexcept {
  if (!s.q.allFinite() || !s.qd.allFinite()) return true;
  for (int i = kTh1; i <= kTh4; ++i)
    if (std::abs(s.q[i]) > divergence_angle) return true;
  return false;
}

const char* to_string(SimulationStatus s) noexcept {
  switch (s) {
    case SimulationStatus::kCompleted: return "completed";
    case SimulationStatus::kDiverged: return "diverged";
    case SimulationStatus::kPlantFailure: return "plant failure";
    case SimulationStatus::kInterrupted: return "interrupted";
    case SimulationStatus::kFaulted: return "faulted";
    case SimulationStatus::kCompletedWithFaults: return "completed with faults";
  }
  return "unknown";
}

SimulationLog::SimulationLog(std::int64_t rows) : rows_(rows) {
  const auto n = static_cast<std::size_t>(rows);
#define ANTISWAY_LOG_RESIZE(name, type, width, ...) name.resize(width * n);
  ANTISWAY_LOG_SIGNALS(ANTISWAY_LOG_RESIZE)
#undef ANTISWAY_LOG_RESIZE
}

LogView SimulationLog::view() noexcept {
  LogView v;
  v.capacity = rows_;
#define ANTISWAY_LOG_WIRE(name, ...) v.name = name.data();
  ANTISWAY_LOG_SIGNALS(ANTISWAY_LOG_WIRE)
#undef ANTISWAY_LOG_WIRE
  return v;
}

SimulationSummary simulate(const SimulationConfig& config, Controller& controller, const LogView& log,
                           InterruptPoll interrupt) {
  // The estimator is not built twice: the ClosedLoop's construction runs its own checks (ConfigError).
  throw_if(check_simulation(config, controller, log, false));
  ClosedLoop loop(config, controller);  // allocates; from here on: no allocation, no exceptions
  return loop.run(log, interrupt);
}

}  // namespace antisway
