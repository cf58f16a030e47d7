// The operator's commands in the closed loop: their field tables, their checks at configuration
// time, and the ClosedLoop phases that apply them (moves and commands interleaved in time, the
// manual/automatic mode, the stops, the fault reaction and the emergency brakes).
#include "antisway/sim/operator_commands.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "antisway/control/operator_reference.hpp"
#include "antisway/sim/closed_loop.hpp"
#include "antisway/sim/simulation.hpp"

namespace antisway {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A finite value within +-bound, or NaN ("not given").
Range bounded_or_nan(double bound) noexcept { return Range{-bound, bound, true, true, false, true}; }

bool given(const Vec2& v) noexcept { return !std::isnan(v[0]) || !std::isnan(v[1]); }

// Whether a reference jog (a joystick speed, a stop) can be planned within these limits.
bool jog_limits(const ReferenceLimits& l) noexcept {
  return l.max_acceleration.allFinite() && l.max_jerk.allFinite();
}

std::string command_name(std::size_t k) { return "operator.commands[" + std::to_string(k) + "]"; }

}  // namespace

const char* to_string(StopKind k) noexcept {
  switch (k) {
    case StopKind::kNone: return "none";
    case StopKind::kOperator: return "operator stop";
    case StopKind::kEmergency: return "emergency stop";
    case StopKind::kFault: return "fault reaction";
  }
  return "unknown";
}

template <>
const FieldTable<OperatorCommand>& fields<OperatorCommand>() {
  using C = OperatorCommand;
  static const FieldTable<OperatorCommand> table{
      "OperatorCommand",
      "One command of the operator, given at the first control sample t_k >= at (after a move due then).",
      {
          real_field<&C::at>("at", "s", Range::non_negative(), "time the command is given"),
          real_field<&C::velocity>("velocity", "m/s", bounded_or_nan(kMaxAbsRate),
                                   "joystick speed per trolley axis before the micro-speed scale; NaN: none"),
          real_field<&C::hoist_velocity>("hoist_velocity", "m/s", bounded_or_nan(kMaxAbsRate),
                                         "joystick speed of the rope (positive lowers); NaN: none"),
          choice_field<&C::mode>("mode", {"implied", "manual", "automatic"},
                                 "implied: a speed, an inching or a stop switches to manual; automatic resumes the "
                                 "last move's goal from the current motion"),
          real_field<&C::micro_speed>("micro_speed", "", Range{0.0, 1.0, false, true, false, true},
                                      "scale of the operator's speeds from this command on; NaN: unchanged"),
          real_field<&C::inching>("inching", "m", bounded_or_nan(kMaxAbsPosition),
                                  "a short move by this distance per axis from the reference's position; NaN: none"),
          flag_field<&C::stop>("stop", "ramp the reference to rest within its limits (manual mode)"),
          flag_field<&C::emergency_stop>("emergency_stop", "drives off, trolley brakes on, to the end of the run"),
      }};
  return table;
}

template <>
const FieldTable<OperatorConfig>& fields<OperatorConfig>() {
  using C = OperatorConfig;
  static const FieldTable<OperatorConfig> table{
      "OperatorConfig",
      "The operator's commands and the crane's reaction to a controller fault.",
      {
          choice_field<&C::reaction>("reaction", {"auto", "hold_then_zero", "controlled_stop"},
                                     "fault reaction; auto: controlled_stop with a drive that is not ideal and finite "
                                     "reference acceleration and jerk limits, else hold_then_zero"),
          real_field<&C::brake_deceleration>("brake_deceleration", "m/s^2", Range::positive(),
                                             "deceleration the trolley brakes of an emergency stop give the moving mass"),
          real_field<&C::brake_time_constant>("brake_time_constant", "s", Range::positive(),
                                              "speed within which the brakes reach their force, as a time"),
      }};
  return table;
}

bool switches_to_manual(const OperatorCommand& c) noexcept {
  if (c.mode != OperatorMode::kImplied) return c.mode == OperatorMode::kManual;
  return given(c.velocity) || !std::isnan(c.hoist_velocity) || given(c.inching) || c.stop || c.emergency_stop;
}

bool operator_hoists(const OperatorConfig& o) noexcept {
  return std::any_of(o.commands.begin(), o.commands.end(),
                     [](const OperatorCommand& c) { return !std::isnan(c.hoist_velocity); });
}

bool stops_on_fault(const SimulationConfig& c) noexcept {
  switch (c.operator_input.reaction) {
    case FaultReaction::kHoldThenZero: return false;
    case FaultReaction::kControlledStop: return true;
    case FaultReaction::kAuto: return !c.actuator.ideal() && jog_limits(c.reference.limits);
  }
  return false;
}

bool shapes_jogs(const SimulationConfig& c) noexcept {
  return !c.operator_input.commands.empty() && jog_limits(c.reference.limits) && !envelope_in_use(c.envelope);
}

Vec2 jog_rope_range(const SimulationConfig& c) noexcept {
  if (!c.hoists()) return Vec2::Zero();
  return Vec2(c.hoist.params.min_rope_length, c.hoist.params.max_rope_length);
}

namespace {

// One command's own consistency: what it gives and what that needs of the configuration.
ConfigStatus check_command(const SimulationConfig& sc, std::size_t k) {
  const OperatorCommand& c = sc.operator_input.commands[k];
  const std::string at = command_name(k);
  if (ConfigStatus s = check_fields(c); !s.ok()) return ConfigStatus::violation("SimulationConfig", at + "." + s.field, s.value, s.rule);
  for (int i = 0; i < 2; ++i) {
    if (std::isnan(c.velocity[i]) != std::isnan(c.velocity[0]))
      return ConfigStatus::sentence("SimulationConfig", at + ".velocity", "must give both trolley axes or neither");
    if (std::isnan(c.inching[i]) != std::isnan(c.inching[0]))
      return ConfigStatus::sentence("SimulationConfig", at + ".inching", "must give both trolley axes or neither");
  }
  const bool moves = given(c.velocity) || given(c.inching) || c.stop || c.emergency_stop;
  if (given(c.velocity) + given(c.inching) + c.stop + c.emergency_stop > 1)
    return ConfigStatus::sentence("SimulationConfig", at,
                                  "gives at most one of velocity, inching, stop and emergency_stop");
  if (c.mode == OperatorMode::kAutomatic && (moves || !std::isnan(c.hoist_velocity)))
    return ConfigStatus::sentence("SimulationConfig", at + ".mode",
                                  "is 'automatic', which resumes the last move: it gives no velocity, hoist_velocity, "
                                  "inching or stop");
  const bool jogs = given(c.velocity) || c.stop || c.emergency_stop || c.mode == OperatorMode::kManual;
  if (jogs && !jog_limits(sc.reference.limits))
    return ConfigStatus::sentence("SimulationConfig", at,
                                  "ramps the reference (a speed or a stop), so reference.limits.max_acceleration and "
                                  "max_jerk must be finite");
  if (given(c.inching) && !(sc.reference.limits.max_velocity.allFinite() || sc.reference.limits.max_acceleration.allFinite()))
    return ConfigStatus::sentence("SimulationConfig", at + ".inching",
                                  "is a move whose duration is derived, so reference.limits.max_velocity or "
                                  "max_acceleration must be finite");
  if (!std::isnan(c.hoist_velocity) && envelope_in_use(sc.envelope))
    return ConfigStatus::sentence("SimulationConfig", at + ".hoist_velocity",
                                  "is a hoist jog, but the envelope is in use and its planner plans the rope (jog the "
                                  "trolley only, or give the rope length in a move)");
  if (!std::isnan(c.hoist_velocity) && !(std::isfinite(sc.reference.limits.max_hoist_acceleration)))
    return ConfigStatus::sentence("SimulationConfig", at + ".hoist_velocity",
                                  "is a hoist jog, so reference.limits.max_hoist_acceleration must be finite");
  if (c.mode == OperatorMode::kAutomatic &&
      std::none_of(sc.reference.moves.begin(), sc.reference.moves.end(), [&](const Move& m) { return m.at <= c.at; }))
    return ConfigStatus::sentence("SimulationConfig", at + ".mode",
                                  "is 'automatic', which resumes the last move's goal: a reference.moves entry must "
                                  "come at or before it");
  return {};
}

}  // namespace

ConfigStatus check_operator(const SimulationConfig& sc) {
  const OperatorConfig& o = sc.operator_input;
  if (ConfigStatus s = check_fields(o); !s.ok()) return ConfigStatus::violation("SimulationConfig", "operator." + s.field, s.value, s.rule);
  if (o.commands.size() > static_cast<std::size_t>(kMaxOperatorCommands))
    return ConfigStatus::violation("SimulationConfig", "operator.commands", static_cast<double>(o.commands.size()),
                                   "at most " + std::to_string(kMaxOperatorCommands) + " commands");
  for (std::size_t k = 0; k < o.commands.size(); ++k) {
    if (k > 0 && o.commands[k].at < o.commands[k - 1].at)
      return ConfigStatus::violation("SimulationConfig", command_name(k) + ".at", o.commands[k].at,
                                     ">= " + command_name(k - 1) + ".at (commands in order of time)");
    if (ConfigStatus s = check_command(sc, k); !s.ok()) return s;
  }
  if (o.reaction == FaultReaction::kControlledStop && !jog_limits(sc.reference.limits))
    return ConfigStatus::sentence("SimulationConfig", "operator.reaction",
                                  "is 'controlled_stop', so reference.limits.max_acceleration and max_jerk must be "
                                  "finite (or choose 'hold_then_zero')");
  return {};
}

// ---- the closed loop's operator phases -------------------------------------------------------

OperatorReferenceOptions operator_reference_options(const SimulationConfig& c, const Controller& law) noexcept {
  return operator_reference_options(law, shapes_jogs(c), !c.hoists(), true);
}

// Moves and operator commands in the order of their times (a move first at a tie), each at the
// first sample at or after its time (within rounding of k T).
void ClosedLoop::apply_due_moves(double t) noexcept {
  const auto due = [&](double at) { return at <= t + 1e-9 * T_; };
  const std::vector<Move>& moves = config_.reference.moves;
  const std::vector<OperatorCommand>& cmds = config_.operator_input.commands;
  for (;;) {
    const bool move_due = next_move_ < moves.size() && due(moves[next_move_].at);
    const bool cmd_due = next_command_ < cmds.size() && due(cmds[next_command_].at);
    if (!move_due && !cmd_due) return;
    if (move_due && (!cmd_due || moves[next_move_].at <= cmds[next_command_].at)) apply_move(moves[next_move_++], t);
    else apply_operator_command(cmds[next_command_++], t);
  }
}

// A move through the envelope's planner; one it refuses in the run (a path it cannot clear from
// where a jog left the trolley) is counted as ignored.
void ClosedLoop::plan_in_envelope(const Move& mv, double t) noexcept {
  const std::int64_t before = summary_.moves_applied;
  envelope_.apply(mv, t, summary_);
  if (summary_.moves_applied == before) ++summary_.commands_ignored;
}

// A move switches to automatic mode and plans from the current motion; refused while halted.
void ClosedLoop::apply_move(const Move& mv, double t) noexcept {
  operator_.end_stop_back(t);
  if (halted_) {
    ++summary_.commands_ignored;
    return;
  }
  last_move_ = &mv;
  operator_speed_ = Vec2::Constant(kNaN);
  if (envelope_.active()) {
    plan_in_envelope(mv, t);
    return;
  }
  if (operator_.set_goal(mv.goal, t, mv.duration) == ReferenceResult::kLimited) ++summary_.moves_limited;
  apply_hoist_goal(mv, t);
  ++summary_.moves_applied;
}

// The reference the law tracks at t: the envelope's, or the operator reference's (in manual mode
// the jog shaped on the swing modes at the measured rope length) with the operator's speed.
ReferenceSample ClosedLoop::law_reference(double t) noexcept {
  ReferenceSample r = envelope_.active() ? envelope_.sample(t) : operator_.sample(t, given_.rope_length, given_.rope_rate);
  r.operator_speed = operator_speed_;
  return r;
}

// The first stop of the run is the one the summary reports. An operator stop of a law that
// follows the swing reference gets the move back (OperatorReference::stop).
void ClosedLoop::begin_stop(StopKind kind, double t) noexcept {
  if (envelope_.active()) envelope_.stop(t);
  else if (kind == StopKind::kOperator) operator_.stop(t, out_.reference);
  else operator_.brake(t);
  if (hoisting_ && !envelope_.active()) hoist_reference_->set_velocity(0.0, t);
  if (summary_.stop_kind == StopKind::kNone) {
    summary_.stop_kind = kind;
    summary_.stop_at = t;
  }
}

void ClosedLoop::apply_operator_command(const OperatorCommand& c, double t) noexcept {
  if (halted_) {
    ++summary_.commands_ignored;
    return;
  }
  ++summary_.operator_commands_applied;
  operator_.end_stop_back(t);
  if (!std::isnan(c.micro_speed)) operator_.set_micro_speed(c.micro_speed);
  const double micro_speed = operator_.micro_speed();
  if (c.emergency_stop) {
    begin_stop(StopKind::kEmergency, t);
    halted_ = braking_ = true;
  } else if (c.stop) {
    begin_stop(StopKind::kOperator, t);
  } else if (given(c.inching)) {
    inch(c.inching, t);
  } else if (given(c.velocity)) {
    jog(c.velocity, t);
  } else if (c.mode == OperatorMode::kManual) {
    jog(Vec2::Zero(), t);  // the joystick at rest
  } else if (c.mode == OperatorMode::kAutomatic && last_move_) {
    resume_automatic(t);
    return;
  }
  if (!std::isnan(c.hoist_velocity) && hoisting_) hoist_reference_->set_velocity(micro_speed * c.hoist_velocity, t);
  if (!switches_to_manual(c)) return;
  const bool speed = given(c.velocity) || c.stop || c.emergency_stop || c.mode == OperatorMode::kManual;
  operator_speed_ = given(c.velocity) ? Vec2(micro_speed * c.velocity)
                                      : speed ? Vec2(Vec2::Zero()) : Vec2(Vec2::Constant(kNaN));
}

// A joystick speed (before the micro-speed scale): through the envelope's guard when it is in
// use (it stops the reference short of a limit or a zone; a refused jog is counted as ignored).
void ClosedLoop::jog(const Vec2& velocity, double t) noexcept {
  if (envelope_.active()) {
    if (envelope_.jog(operator_.micro_speed() * velocity, t) != EnvelopeResult::kOk) ++summary_.commands_ignored;
    return;
  }
  if (operator_.jog(velocity, t) == ReferenceResult::kLimited) ++summary_.moves_limited;
}

// Inching: a short move by `step` from where the reference is now.
void ClosedLoop::inch(const Vec2& step, double t) noexcept {
  if (envelope_.active()) {
    Move mv;
    mv.goal = envelope_.last().trolley.pos + step;
    plan_in_envelope(mv, t);
    return;
  }
  if (operator_.inch(step, t) == ReferenceResult::kLimited) ++summary_.moves_limited;
}

// Back to automatic: the last move's goal (and rope length), planned from the current motion
// with the duration derived within the limits.
void ClosedLoop::resume_automatic(double t) noexcept {
  if (envelope_.active()) {
    plan_in_envelope(*last_move_, t);
    operator_speed_ = Vec2::Constant(kNaN);
    return;
  }
  if (operator_.set_goal(last_move_->goal, t) == ReferenceResult::kLimited) ++summary_.moves_limited;
  apply_hoist_goal(*last_move_, t);
  operator_speed_ = Vec2::Constant(kNaN);
}

// The fault reaction: the first faulty sample (a held or latched force, an estimator fault)
// stops the reference; a latched controller is re-armed once its input is valid again, so that
// it damps the swing while the crane comes to rest.
void ClosedLoop::react_to_fault(double t) noexcept {
  if (!stops_on_fault_) return;
  const bool faulty = out_.status == ControlStatus::kHoldingForce || out_.status == ControlStatus::kFault ||
                      estimator_status_ == static_cast<std::uint8_t>(EstimatorStatus::kFault);
  if (faulty && !halted_) {
    begin_stop(StopKind::kFault, t);
    halted_ = true;
  }
  rearm_ = out_.status == ControlStatus::kFault;
}

void ClosedLoop::rearm_if_valid() noexcept {
  if (!rearm_ || !given_.q.allFinite() || !given_.qd.allFinite()) return;
  controller_.reset();
  rearm_ = false;
  ++summary_.controller_rearms;
}

// The trolley brakes of an emergency stop per axis: a force against the speed, the moving mass
// times the speed over the time constant, at most the moving mass times brake_deceleration.
Vec2 ClosedLoop::brake_force() const noexcept {
  const CraneParams& p = config_.plant;
  const OperatorConfig& o = config_.operator_input;
  const double hang = p.m1 + p.m2;
  const Vec2 mass(p.M1 + hang, p.M2 + hang);
  Vec2 f;
  for (int i = 0; i < 2; ++i) {
    const double cap = mass[i] * o.brake_deceleration;
    f[i] = -std::clamp(mass[i] * state_.qd[i] / o.brake_time_constant, -cap, cap);
  }
  return f;
}

}  // namespace antisway
