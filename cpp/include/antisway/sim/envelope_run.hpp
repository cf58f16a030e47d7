// The envelope in the simulator (docs/operator.md, "The envelope in a scenario"): when
// SimulationConfig::envelope is in use, the run's reference comes from an EnvelopePlanner
// (control/envelope.hpp) instead of the bare generators. Each move goes through move_to (a path
// over a zone lifts over it when the run hoists: lift, travel, lower), and the planner's guard
// runs every control period.
//
// Every move is planned at configuration time by a dry run of the planner alone (its commands
// depend on nothing the plant does), so a move the planner would refuse stops the run before it
// starts, with the move, the reason and the zone. In the loop the same planner then only
// repeats what the dry run accepted; it never throws or allocates.
#pragma once

#include "antisway/export.h"

#include <cstdint>
#include <optional>

#include "antisway/control/envelope.hpp"
#include "antisway/core/config.hpp"

namespace antisway {

class Controller;
class SwayFilterController;
struct Move;
struct SimulationConfig;
struct SimulationSummary;

// The envelope is in use when it has a zone or a travel or rope range narrower than the default
// (EnvelopeConfig{}); the default envelope leaves the run as it was, bit for bit.
ANTISWAY_API bool envelope_in_use(const EnvelopeConfig& e) noexcept;

// The dry run at control period T: the planner's construction (finite trolley limits, finite
// hoist limits), the start (reference.start with plant.l1) and every move, each at its first
// control sample, as the loop gives them. Empty when the envelope is not in use.
ANTISWAY_API ConfigStatus check_envelope_run(const SimulationConfig& config, double T);

class ANTISWAY_API EnvelopeRun {
 public:
  // Builds the planner when the envelope is in use (check_envelope_run() passed).
  EnvelopeRun(const SimulationConfig& config, double T);
  // Unbinds the controller bind() guarded.
  ~EnvelopeRun();
  EnvelopeRun(const EnvelopeRun&) = delete;
  EnvelopeRun& operator=(const EnvelopeRun&) = delete;

  // A controller that commands its own speed outside the planner's reference (the sway filter)
  // is guarded by the planner for the life of this run (SwayFilterController::guard_with); any
  // other controller tracks the planner's reference and needs nothing.
  void bind(Controller& controller) noexcept;

  bool active() const noexcept { return planner_.has_value(); }
  // At rest at reference.start with the rope at plant.l1, t = 0.
  void reset() noexcept;
  // The move to the planner (its goal and rope_length); counted in the summary.
  void apply(const Move& mv, double t, SimulationSummary& summary) noexcept;
  // A jog or a controlled stop of the trolley through the guard (operator commands).
  EnvelopeResult jog(const Vec2& velocity, double t) noexcept;
  EnvelopeResult stop(double t) noexcept;
  // Once per control period: the trolley's reference; hoist() is the rope's of the same period.
  const ReferenceSample& sample(double t) noexcept;
  const HoistSample& hoist() const noexcept { return last_.hoist; }
  const EnvelopeSample& last() const noexcept { return last_; }
  // The stops of the planner's guard and of the guarded controller's.
  std::int64_t guard_stops() const noexcept;

 private:
  const SimulationConfig& config_;
  std::optional<EnvelopePlanner> planner_;
  SwayFilterController* guarded_ = nullptr;
  EnvelopeSample last_;
};

}  // namespace antisway
