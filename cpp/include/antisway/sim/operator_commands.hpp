// The operator in a simulated run: joystick speeds, micro-speed, inching, the manual/automatic
// mode, an operator stop and an emergency stop, each given at a time (SimulationConfig::operator_input,
// the TOML tables [[operator.commands]]), and the crane's reaction to a controller fault. The
// simulator applies them beside the moves (docs/operator.md, "Operator commands in a scenario").
#pragma once

#include "antisway/export.h"

#include <cstdint>
#include <limits>
#include <vector>

#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

// The most operator commands of one run.
inline constexpr int kMaxOperatorCommands = 10'000;

// What a command says of the mode. kImplied: a speed, an inching or a stop switches to manual;
// a command with none of these only changes the micro-speed.
enum class OperatorMode : std::uint8_t { kImplied = 0, kManual = 1, kAutomatic = 2 };

// The reaction to a controller fault (a held or latched sample, an estimator fault).
// kAuto: controlled_stop with a drive that is not ideal and the reference's finite acceleration
// and jerk limits, hold_then_zero otherwise (the paper's scenarios).
enum class FaultReaction : std::uint8_t { kAuto = 0, kHoldThenZero = 1, kControlledStop = 2 };

// How the first stop of a run came (SimulationSummary::stop_kind).
enum class StopKind : std::uint8_t { kNone = 0, kOperator = 1, kEmergency = 2, kFault = 3 };
ANTISWAY_API const char* to_string(StopKind k) noexcept;

// One command of the operator, given at the first control sample t_k >= at (after a move due at
// the same sample).
struct ANTISWAY_API OperatorCommand {
  double at = 0.0;  // [s]
  // Joystick speed per trolley axis [m/s], before the micro-speed scale; NaN: none.
  Vec2 velocity = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  // Joystick speed of the hoist's rope [m/s] (positive lowers); NaN: none. Needs a hoisting run.
  double hoist_velocity = std::numeric_limits<double>::quiet_NaN();
  OperatorMode mode = OperatorMode::kImplied;
  // The scale of the operator's speeds from this command on, in (0, 1]; NaN: unchanged (1 at the start).
  double micro_speed = std::numeric_limits<double>::quiet_NaN();
  // A short fixed move by this distance per axis from the reference's position [m]; NaN: none.
  Vec2 inching = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  bool stop = false;            // the reference ramps to rest within its limits (manual mode)
  bool emergency_stop = false;  // the drives off and the trolley brakes on, to the end of the run
};
template <>
ANTISWAY_API const FieldTable<OperatorCommand>& fields<OperatorCommand>();

struct ANTISWAY_API OperatorConfig {
  std::vector<OperatorCommand> commands;  // in order of `at`
  FaultReaction reaction = FaultReaction::kAuto;
  // The trolley brakes of an emergency stop: the deceleration they give the whole moving mass
  // (trolley, hook and payload) [m/s^2], reached within brake_time_constant of speed.
  double brake_deceleration = 1.0;
  double brake_time_constant = 0.01;  // [s]
};
// reaction, brake_deceleration, brake_time_constant (the commands are a child list).
template <>
ANTISWAY_API const FieldTable<OperatorConfig>& fields<OperatorConfig>();

struct SimulationConfig;
class Controller;
struct OperatorReferenceOptions;

// Whether the command puts the trolley axes in manual mode (its mode, or implied by what it gives).
ANTISWAY_API bool switches_to_manual(const OperatorCommand& c) noexcept;
// Whether a command jogs the hoist (the run then hoists).
ANTISWAY_API bool operator_hoists(const OperatorConfig& o) noexcept;
// Whether a controller fault stops the reference (the reaction, kAuto resolved for the run).
ANTISWAY_API bool stops_on_fault(const SimulationConfig& c) noexcept;
// Whether the run shapes the operator's jogs for the law (JogShaper): it has operator commands,
// the reference's jog limits are finite and no envelope is in use (the envelope's guard predicts
// its stops on the unshaped jog, which a shaped one would trail past a limit).
ANTISWAY_API bool shapes_jogs(const SimulationConfig& c) noexcept;
// The rope lengths the jog shaper is designed over: the hoist's range in a run that hoists,
// [0, 0] (the crane's l1) otherwise.
ANTISWAY_API Vec2 jog_rope_range(const SimulationConfig& c) noexcept;
// What the run's operator reference does for `law`: the jog shaped for a law that tracks the
// reference (shapes_jogs and not Controller::shapes_reference), and an operator stop's move back
// for one of those that follows the swing reference, in a run that does not hoist.
ANTISWAY_API OperatorReferenceOptions operator_reference_options(const SimulationConfig& c, const Controller& law) noexcept;
// The commands and the reaction against the rest of the run (order, what each needs of the
// reference limits, a move for 'automatic' to resume); the first violation, naming the command.
ANTISWAY_API ConfigStatus check_operator(const SimulationConfig& c);

}  // namespace antisway
