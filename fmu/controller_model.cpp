// antisway_controller.fmu: one of the library's controllers with its reference generator.
// Each doStep over one control period T: a changed goal input re-plans the reference
// (OnlineReference::set_goal at the step's start time), the reference is sampled, and the
// controller's update() turns the measured q, qd into the force held over the step. A goal the
// reference generator refuses (beyond +-1000 m, not finite) leaves the plan as it was: the step
// still runs and returns fmi2Warning, as every later one does while the input stays refused.
//
// With hoist.enabled the controller is given the measured rope length and rate (the laws that
// schedule on the length read them), and a hoist position loop (force mode, as the crane FMU
// takes a hoist force) follows a rope-length reference: it rests at rope_start, a change of the
// rope_goal input to a finite value starts a move there (a refused one is a warning, as for the
// trolley goal; NaN asks for none), and hoist_force is the loop's force. The loop is told the
// brake is open (the crane FMU has none). Without it the rope inputs are not read and hoist_force
// is 0.
//
// The mode input switches the operator's manual mode (1) and automatic positioning (0). In manual
// mode the velocity input jogs the trolley (OnlineReference::set_velocity within the reference
// limits' acceleration and jerk) and, with the hoist, hoist_velocity jogs the rope; each change
// is a new jog. Back in automatic mode the goal input is planned from the current motion (and
// the rope_goal input, or the rope brought to rest when it is NaN), so both switches are
// bumpless: the reference re-plans from its position, velocity and acceleration. A mode other
// than 0 or 1 is a warning and the mode stays. The micro_speed input scales both jogs (a
// scenario's micro_speed); in manual mode a change of the inching input to a finite value is a
// short move by that distance from the reference's position (a scenario's inching), after the
// step's jog. A rising edge of the stop input is the operator stop (a scenario's stop = true);
// while it stays true the other trolley commands are not read, and once it is false only a
// later change of them is a new command.
//
// The reference is the simulator's operator reference (control/operator_reference.hpp): with
// shape_jogs (the default) and finite jog limits the jog is shaped on the nominal crane's swing
// modes at the measured rope length, and for TDE-LQR (a law that follows the swing reference,
// without the hoist) an operator stop moves back to cancel the braking's swing, as simulate()
// does; shape_jogs false gives the raw ramp (a downstream law that shapes its own reference).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/hoist_loop.hpp"
#include "antisway/control/hoist_reference.hpp"
#include "antisway/control/operator_reference.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "model.hpp"

namespace antisway::fmu {
namespace {

using detail::AnyConfig;
using detail::ConfigKind;

// Configuration slots, in the order add_config_parameters() is called below.
enum Slot : std::size_t { kAsmc, kSmcSac, kTdeLqr, kNominal, kFaults, kLimit, kRefLimits, kHoist, kHoistLimits,
                          kHoistLoop };

// The hoist's variables, appended after the fixed-length ones.
void add_hoist_variables(Model& m) {
  add_hoist_parameters(m, "a hoist: the rope inputs are read and the hoist loop commands hoist_force");
  add_config_parameters(m, ConfigKind::kHoistLimits, "hoist_limits");
  add_config_parameters(m, ConfigKind::kHoistLoop, "hoist_loop");
  Variable& start = add_scalar(m, "rope_start", VarType::kReal, Causality::kParameter, "m",
                               "the rope-length reference rests here until the rope_goal input changes", 1.0);
  start.range = Range::open_closed(0.0, kMaxAbsPosition);
  start.rule = start.range.describe();
  add_scalar(m, "rope_length", VarType::kReal, Causality::kInput, "m", "measured hook rope length l1", 1.0);
  add_scalar(m, "rope_rate", VarType::kReal, Causality::kInput, "m/s", "its rate, positive lowers");
  add_scalar(m, "rope_goal", VarType::kReal, Causality::kInput, "m",
             "rope length at the end of a hoist move; a change to a finite value starts one",
             std::numeric_limits<double>::quiet_NaN());
  add_scalar(m, "hoist_force", VarType::kReal, Causality::kOutput, "N",
             "hoist force command Fh (positive lengthens the rope), held over the step");
  add_scalar(m, "rope_length_reference", VarType::kReal, Causality::kOutput, "m", "rope-length reference of this step");
}

// The operator's inputs: the mode and the jog speeds of manual mode.
void add_operator_variables(Model& m) {
  add_scalar(m, "mode", VarType::kInteger, Causality::kInput, "",
             "0 automatic (goal, rope_goal), 1 manual (velocity, hoist_velocity jog); a switch is bumpless");
  add_vector(m, "velocity", 2, Causality::kInput, "m/s", "manual mode: the trolley's jog speed; a change is a new jog");
  add_scalar(m, "hoist_velocity", VarType::kReal, Causality::kInput, "m/s",
             "manual mode with the hoist: the rope's jog speed, positive lowers");
}

// Micro-speed and inching, after every other variable (their value references are new ones).
void add_fine_positioning_variables(Model& m) {
  add_scalar(m, "micro_speed", VarType::kReal, Causality::kInput, "",
             "manual mode: the scale of the velocity and hoist_velocity jogs, in (0, 1]; a change is a new jog", 1.0);
  add_vector(m, "inching", 2, Causality::kInput, "m",
             "manual mode: a change to a finite value is a short move by this distance per axis from the reference's "
             "position (its duration from reference_limits); NaN: none",
             std::numeric_limits<double>::quiet_NaN());
}

// The operator stop and the jog's shaping, after every other variable.
void add_stop_variables(Model& m) {
  add_scalar(m, "stop", VarType::kBoolean, Causality::kInput, "",
             "a rising edge is the operator stop (to rest within reference_limits; TDE-LQR then moves back to cancel "
             "the braking's swing); while true the velocity, goal and inching inputs are not read");
  add_scalar(m, "shape_jogs", VarType::kBoolean, Causality::kParameter, "",
             "shape the jog on the nominal crane's swing modes (as simulate() does for a tracking law); false: the "
             "raw ramp",
             1.0);
}

// The hoist loop's report of the rope_length input, after every other variable.
void add_hoist_status_variables(Model& m) {
  add_scalar(m, "hoist_status", VarType::kInteger, Causality::kOutput, "",
             "0 ok, 1 the rope_length input a dropout (NaN, infinite or outside (0, 1000] m): hoist_force held; "
             "0 without the hoist");
  add_scalar(m, "hoist_dropouts", VarType::kInteger, Causality::kOutput, "",
             "the steps since initialization whose rope_length input was a dropout");
}

Model build() {
  Model m{"antisway_controller",
          "antisway controller (ASMC-TDE, SMC-SAC or TDE-LQR) with its online reference generator",
          {}, {}, 0.002, nullptr};
  Variable kind;
  kind.name = "controller";
  kind.type = VarType::kInteger;
  kind.description = "0 asmc_tde, 1 smc_sac_model, 2 smc_sac_plain, 3 tde_lqr";
  kind.range = Range::closed(0.0, 3.0);
  kind.rule = "an integer in [0, 3]";
  m.variables.push_back(kind);
  add_config_parameters(m, ConfigKind::kSlidingMode, "asmc_tde");
  add_config_parameters(m, ConfigKind::kSmcSac, "smc_sac");
  add_config_parameters(m, ConfigKind::kTdeLqr, "tde_lqr");
  add_config_parameters(m, ConfigKind::kCrane, "nominal");
  add_config_parameters(m, ConfigKind::kFaultPolicy, "faults");
  add_config_parameters(m, ConfigKind::kActuator, "limit");
  add_config_parameters(m, ConfigKind::kReference, "reference_limits");
  add_vector(m, "start", 2, Causality::kParameter, "m", "the reference rests here until the goal input changes");
  // Table 1's move durations (T_x = 30 s, T_y = 20 s); NaN derives them from reference_limits.
  add_vector(m, "duration", 2, Causality::kParameter, "s", "duration of a move per axis; NaN derives it");
  for (std::size_t i = m.variables.size() - 4; i < m.variables.size(); ++i) {
    Variable& v = m.variables[i];
    const bool is_duration = v.name.rfind("duration", 0) == 0;
    v.range = is_duration ? Range::positive_or_nan() : Range::closed(-kMaxAbsPosition, kMaxAbsPosition);
    v.rule = v.range.describe();
    if (is_duration) v.start = v.name == "duration[0]" ? 30.0 : 20.0;
  }
  add_vector(m, "q", 6, Causality::kInput, "", "measured coordinates [x, y (m), th1..th4 (rad)]");
  add_vector(m, "qd", 6, Causality::kInput, "", "their rates [m/s, rad/s]");
  add_vector(m, "goal", 2, Causality::kInput, "m", "goal of the trolley; a change starts a move");
  add_vector(m, "force", 2, Causality::kOutput, "N", "force command, held over the step");
  add_vector(m, "reference", 2, Causality::kOutput, "m", "reference position of this step");
  add_vector(m, "tracking_error", 2, Causality::kOutput, "m", "q_a - q_r of this step");
  for (const char* name : {"status", "fault"}) {
    Variable v;
    v.name = name;
    v.type = VarType::kInteger;
    v.causality = Causality::kOutput;
    v.description = name[0] == 's' ? "0 ok, 1 saturated, 2 holding force, 3 fault (latched)"
                                   : "0 none, 1 non-finite, 2 out of range, 3 time, 4 force, 5 singular, 6 latched, "
                                     "7 reference, 8 time jump";
    m.variables.push_back(v);
  }
  add_hoist_variables(m);
  add_operator_variables(m);
  add_fine_positioning_variables(m);
  add_stop_variables(m);
  add_hoist_status_variables(m);
  m.make = []() -> std::unique_ptr<Instance> { return nullptr; };  // set below
  return m;
}

class ControllerInstance final : public Instance {
 public:
  std::string initialize(std::vector<double>& values, double start_time) override {
    const Model& m = controller_model();
    AnyConfig cfg[] = {AnyConfig(ConfigKind::kSlidingMode), AnyConfig(ConfigKind::kSmcSac),
                       AnyConfig(ConfigKind::kTdeLqr),      AnyConfig(ConfigKind::kCrane),
                       AnyConfig(ConfigKind::kFaultPolicy), AnyConfig(ConfigKind::kActuator),
                       AnyConfig(ConfigKind::kReference),   AnyConfig(ConfigKind::kHoist),
                       AnyConfig(ConfigKind::kHoistLimits), AnyConfig(ConfigKind::kHoistLoop)};
    for (std::size_t s = 0; s < m.configs.size(); ++s)
      if (std::string e = load_config(m, s, values, cfg[s]); !e.empty()) return e;
    const int kind = static_cast<int>(values[vr_of(m, "controller")]);
    auto fill = [&](auto c) {
      c.nominal = cfg[kNominal].as<CraneParams>();
      c.faults = cfg[kFaults].as<FaultPolicy>();
      c.limit = cfg[kLimit].as<ActuatorLimit>();
      return c;
    };
    if (kind == 0) law_ = std::make_unique<AsmcTde>(fill(cfg[kAsmc].as<SlidingModeConfig>()));
    else if (kind == 1) law_ = std::make_unique<SmcSac>(SmcSacReading::kModel, fill(cfg[kSmcSac].as<SlidingModeConfig>()));
    else if (kind == 2) law_ = std::make_unique<SmcSac>(SmcSacReading::kPlain, fill(cfg[kSmcSac].as<SlidingModeConfig>()));
    else law_ = std::make_unique<TdeLqr>(fill(cfg[kTdeLqr].as<TdeLqrConfig>()));
    if (std::string e = make_reference(values, cfg); !e.empty()) return e;
    const Vec2 start(values[vr_of(m, "start[0]")], values[vr_of(m, "start[1]")]);
    duration_ = Vec2(values[vr_of(m, "duration[0]")], values[vr_of(m, "duration[1]")]);
    for (int i = 0; i < 2; ++i)
      if (std::isnan(duration_[i]) && std::isinf(cfg[kRefLimits].as<ReferenceLimits>().max_velocity[i]) &&
          std::isinf(cfg[kRefLimits].as<ReferenceLimits>().max_acceleration[i]))
        return "duration[" + std::to_string(i) +
               "] is NaN (derive), so reference_limits.max_velocity or max_acceleration must be finite";
    if (reference_->reset(start, start_time) != ReferenceResult::kOk)  // the parameters' range, checked on set
      return "start must be " + Range::closed(-kMaxAbsPosition, kMaxAbsPosition).describe() + " and the start time finite";
    goal_ = start;
    vr_q_ = vr_of(m, "q[0]");
    vr_qd_ = vr_of(m, "qd[0]");
    vr_goal_ = vr_of(m, "goal[0]");
    vr_force_ = vr_of(m, "force[0]");
    vr_ref_ = vr_of(m, "reference[0]");
    vr_err_ = vr_of(m, "tracking_error[0]");
    vr_status_ = vr_of(m, "status");
    vr_fault_ = vr_of(m, "fault");
    vr_mode_ = vr_of(m, "mode");
    vr_velocity_ = vr_of(m, "velocity[0]");
    vr_hoist_velocity_ = vr_of(m, "hoist_velocity");
    vr_micro_speed_ = vr_of(m, "micro_speed");
    vr_inching_ = vr_of(m, "inching[0]");
    vr_stop_ = vr_of(m, "stop");
    manual_ = stopping_ = false;
    micro_speed_ = 1.0;
    inching_ = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
    return initialize_hoist(values, cfg, start_time);
  }

  // The operator reference for the law: the jog shaped with shape_jogs and finite jog limits
  // (unless the law shapes its own reference), the stop's move back for a law that follows the
  // swing reference on a fixed rope, as ClosedLoop does (operator_reference_options).
  std::string make_reference(const std::vector<double>& values, const AnyConfig* cfg) {
    const Model& m = controller_model();
    const ReferenceLimits& limits = cfg[kRefLimits].as<ReferenceLimits>();
    const bool hoist = values[vr_of(m, "hoist.enabled")] != 0.0;
    const HoistParams& h = cfg[kHoist].as<HoistParams>();
    const bool shapeable = values[vr_of(m, "shape_jogs")] != 0.0 && limits.max_acceleration.allFinite() &&
                           limits.max_jerk.allFinite();
    const OperatorReferenceOptions o = operator_reference_options(*law_, shapeable, !hoist, true);
    const Vec2 rope_range = hoist ? Vec2(h.min_rope_length, h.max_rope_length) : Vec2(Vec2::Zero());
    reference_ = std::make_unique<OperatorReference>(cfg[kNominal].as<CraneParams>(), limits, law_->period(), rope_range, o);
    return {};
  }

  // With the hoist: the rope-length reference at rest at rope_start and the force-mode loop.
  std::string initialize_hoist(const std::vector<double>& values, const AnyConfig* cfg, double start_time) {
    const Model& m = controller_model();
    hoist_ref_.reset();
    hoist_loop_.reset();
    vr_rope_ = vr_of(m, "rope_length");
    vr_rope_rate_ = vr_of(m, "rope_rate");
    vr_rope_goal_ = vr_of(m, "rope_goal");
    vr_hoist_force_ = vr_of(m, "hoist_force");
    vr_rope_ref_ = vr_of(m, "rope_length_reference");
    vr_hoist_status_ = vr_of(m, "hoist_status");
    vr_hoist_dropouts_ = vr_of(m, "hoist_dropouts");
    if (values[vr_of(m, "hoist.enabled")] == 0.0) return {};
    const HoistParams& hoist = cfg[kHoist].as<HoistParams>();
    hoist_ref_ = std::make_unique<HoistReference>(hoist, cfg[kHoistLimits].as<HoistLimits>());
    const double start = values[vr_of(m, "rope_start")];
    if (hoist_ref_->reset(start, start_time) != HoistReferenceResult::kOk)
      return "rope_start must be within the hoist's rope range [" + format_value(hoist.min_rope_length) + ", " +
             format_value(hoist.max_rope_length) + "] m (got " + format_value(start) + ")";
    hoist_loop_ = std::make_unique<HoistLoop>(cfg[kHoistLoop].as<HoistLoopConfig>(), cfg[kNominal].as<CraneParams>(),
                                              hoist, DriveMode::kForce, law_->period());
    rope_goal_ = start;
    return {};
  }

  // The mode input; true when it switched the mode at this step.
  bool read_mode(const std::vector<double>& v, std::string& warning) {
    const double mode = v[vr_mode_];
    if (mode != 0.0 && mode != 1.0) {
      add_warning(warning, "mode " + format_value(mode) + " is neither 0 (automatic) nor 1 (manual); the mode stays");
      return false;
    }
    const bool manual = mode == 1.0;
    const bool switched = manual != manual_;
    manual_ = manual;
    return switched;
  }

  // Automatic mode: a changed goal (or the goal on a switch from manual) starts a move from the
  // reference's state now; a refused one is tried again at every step until it is accepted.
  void plan_goal(const std::vector<double>& v, double t, bool switched, std::string& warning) {
    const Vec2 goal(v[vr_goal_], v[vr_goal_ + 1]);
    if (goal == goal_ && !switched) return;
    const ReferenceResult r = reference_->set_goal(goal, t, duration_);
    if (r == ReferenceResult::kOk || r == ReferenceResult::kLimited) goal_ = goal;
    else add_warning(warning, "goal [" + format_value(goal[0]) + ", " + format_value(goal[1]) + "]: " + to_string(r) +
                                  "; the reference keeps its plan");
  }

  // The micro_speed input: kept while it is outside (0, 1], with a warning.
  void read_micro_speed(const std::vector<double>& v, std::string& warning) {
    const double scale = v[vr_micro_speed_];
    if (reference_->set_micro_speed(scale) == ReferenceResult::kOk) micro_speed_ = scale;
    else add_warning(warning, "micro_speed " + format_value(scale) + " is outside (0, 1]; the scale stays " +
                                  format_value(micro_speed_));
  }

  // Manual mode: a change of the inching input to a finite value is a short move from the
  // reference's position now, its duration derived within the limits (as a scenario's inching).
  void inch(const std::vector<double>& v, double t, std::string& warning) {
    const Vec2 step(v[vr_inching_], v[vr_inching_ + 1]);
    const bool same = (step.array() == inching_.array() || (step.array().isNaN() && inching_.array().isNaN())).all();
    if (same) return;
    inching_ = step;
    if (!step.allFinite()) return;
    const ReferenceResult r = reference_->inch(step, t);
    if (r != ReferenceResult::kOk && r != ReferenceResult::kLimited)
      add_warning(warning, "inching [" + format_value(step[0]) + ", " + format_value(step[1]) + "]: " + to_string(r) +
                               "; the reference keeps its plan");
  }

  // Manual mode: a changed velocity input (or the velocity on a switch into manual) is a new jog.
  void jog(const std::vector<double>& v, double t, bool switched, std::string& warning) {
    const Vec2 stick(v[vr_velocity_], v[vr_velocity_ + 1]);
    const Vec2 velocity = micro_speed_ * stick;
    if (velocity == jog_ && !switched) return;
    const OnlineReference& ramp = reference_->ramp();
    const bool at_rest = ramp.mode(0) == ReferenceMode::kHold && ramp.mode(1) == ReferenceMode::kHold;
    if (at_rest && velocity == Vec2::Zero()) {  // a zero jog of a reference at rest: nothing to do
      jog_ = velocity;
      return;
    }
    const ReferenceResult r = reference_->jog(stick, t);
    if (r == ReferenceResult::kOk || r == ReferenceResult::kLimited) jog_ = velocity;
    else add_warning(warning, "velocity [" + format_value(velocity[0]) + ", " + format_value(velocity[1]) + "]: " +
                                  to_string(r) + "; the reference keeps its plan");
  }

  static void add_warning(std::string& warning, const std::string& text) {
    warning += (warning.empty() ? "" : "; ") + text;
  }

  // The rope's command of this step: in manual mode the hoist_velocity jog, in automatic mode
  // the rope_goal (a change, or a switch, starts a move; NaN on a switch brings the rope to rest).
  void command_rope(const std::vector<double>& v, double t, bool switched, std::string& warning) {
    if (manual_) {
      const double rate = micro_speed_ * v[vr_hoist_velocity_];
      if (rate == rope_jog_ && !switched) return;
      if (rate == 0.0 && hoist_ref_->mode() == ReferenceMode::kHold) {  // at rest already
        rope_jog_ = rate;
        return;
      }
      const HoistReferenceResult r = hoist_ref_->set_velocity(rate, t);
      if (r == HoistReferenceResult::kOk || r == HoistReferenceResult::kLimited) rope_jog_ = rate;
      else add_warning(warning, "hoist_velocity " + format_value(rate) + ": " + to_string(r) +
                                    "; the hoist reference keeps its plan");
      return;
    }
    rope_jog_ = std::numeric_limits<double>::quiet_NaN();
    if (switched) rope_goal_ = std::numeric_limits<double>::quiet_NaN();  // re-plan from the jog
    const double goal = v[vr_rope_goal_];
    if (switched && !std::isfinite(goal)) {
      hoist_ref_->set_velocity(0.0, t);  // to rest within max_hoist_acceleration
      return;
    }
    if (std::isfinite(goal) && goal != rope_goal_) {
      const HoistReferenceResult r = hoist_ref_->set_goal(goal, t);
      if (r == HoistReferenceResult::kOk || r == HoistReferenceResult::kLimited) rope_goal_ = goal;
      else add_warning(warning, "rope_goal " + format_value(goal) + ": " + to_string(r) +
                                    "; the hoist reference keeps its plan");
    }
  }

  // The rope's command (none while the stop input holds), the reference and the loop's force.
  void step_hoist(std::vector<double>& v, double t, bool switched, std::string& warning) {
    if (!stopping_) command_rope(v, t, switched, warning);
    const HoistSample r = hoist_ref_->sample(t);
    const HoistCommand c = hoist_loop_->update(r, v[vr_rope_], v[vr_rope_rate_], true);
    v[vr_hoist_force_] = c.value;
    v[vr_rope_ref_] = r.length;
    v[vr_hoist_status_] = static_cast<double>(c.status);
    // an FMI Integer is 32 bits: the count stops at its largest value (2^31 - 1 steps, 49 days at 2 ms)
    v[vr_hoist_dropouts_] = static_cast<double>(std::min<std::uint64_t>(hoist_loop_->dropouts(), 2147483647u));
  }

  // The stop input's rising edge stops the trolley (and the rope); while it holds, the trolley's
  // inputs are not read; when it falls, their values become the ones seen, so that only a later
  // change is a new command.
  bool read_stop(const std::vector<double>& v, double t) {
    const bool stop = v[vr_stop_] != 0.0;
    if (stop && !stopping_) {
      reference_->stop(t, out_.reference);
      if (hoist_ref_) hoist_ref_->set_velocity(0.0, t);
    } else if (!stop && stopping_) {
      jog_ = micro_speed_ * Vec2(v[vr_velocity_], v[vr_velocity_ + 1]);
      goal_ = Vec2(v[vr_goal_], v[vr_goal_ + 1]);
      inching_ = Vec2(v[vr_inching_], v[vr_inching_ + 1]);
      if (hoist_ref_) {
        rope_jog_ = micro_speed_ * v[vr_hoist_velocity_];
        rope_goal_ = v[vr_rope_goal_];
      }
    }
    stopping_ = stop;
    return stop;
  }

  // The trolley's commands of this step: the stop, else the jog and inching (manual) or the goal.
  void command_trolley(const std::vector<double>& v, double t, bool switched, std::string& warning) {
    if (read_stop(v, t)) return;
    if (manual_) {
      jog(v, t, switched, warning);
      inch(v, t, warning);
    } else {
      plan_goal(v, t, switched, warning);
    }
  }

  std::string do_step(std::vector<double>& v, double t, double h, std::string& warning) override {
    if (std::abs(h - law_->period()) > 1e-9 * law_->period())
      return "communicationStepSize must equal the controller's period T = " + format_value(law_->period()) +
             " s (got " + format_value(h) + ")";
    const bool switched = read_mode(v, warning);
    read_micro_speed(v, warning);
    command_trolley(v, t, switched, warning);
    const double rope = hoist_ref_ ? v[vr_rope_] : std::numeric_limits<double>::quiet_NaN();
    const double rope_rate = hoist_ref_ ? v[vr_rope_rate_] : std::numeric_limits<double>::quiet_NaN();
    const ReferenceSample r = reference_->sample(t, rope, rope_rate);
    Measurement m;
    for (int i = 0; i < 6; ++i) {
      m.q[i] = v[vr_q_ + i];
      m.qd[i] = v[vr_qd_ + i];
    }
    if (hoist_ref_) {
      m.rope_length = v[vr_rope_];
      m.rope_rate = v[vr_rope_rate_];
      step_hoist(v, t, switched, warning);
    }
    law_->update(m, r, t, out_);
    for (int i = 0; i < 2; ++i) {
      v[vr_force_ + i] = out_.force[i];
      v[vr_ref_ + i] = r.pos[i];
      v[vr_err_ + i] = out_.e_a[i];
    }
    v[vr_status_] = static_cast<double>(out_.status);
    v[vr_fault_] = static_cast<double>(out_.fault);
    return {};
  }

 private:
  std::unique_ptr<Controller> law_;
  std::unique_ptr<OperatorReference> reference_;
  std::unique_ptr<HoistReference> hoist_ref_;  // null without the hoist
  std::unique_ptr<HoistLoop> hoist_loop_;
  double rope_goal_ = 0.0;
  bool manual_ = false;
  bool stopping_ = false;  // the stop input is held
  Vec2 jog_ = Vec2::Zero();  // the last jog speed commanded in manual mode
  double rope_jog_ = std::numeric_limits<double>::quiet_NaN();
  double micro_speed_ = 1.0;
  Vec2 inching_ = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());  // the last inching input seen
  std::size_t vr_stop_ = 0, vr_mode_ = 0, vr_velocity_ = 0, vr_hoist_velocity_ = 0, vr_micro_speed_ = 0, vr_inching_ = 0;
  std::size_t vr_rope_ = 0, vr_rope_rate_ = 0, vr_rope_goal_ = 0, vr_hoist_force_ = 0, vr_rope_ref_ = 0;
  std::size_t vr_hoist_status_ = 0, vr_hoist_dropouts_ = 0;
  ControlOutput out_;
  Vec2 goal_ = Vec2::Zero(), duration_ = Vec2::Zero();
  std::size_t vr_q_ = 0, vr_qd_ = 0, vr_goal_ = 0, vr_force_ = 0, vr_ref_ = 0, vr_err_ = 0, vr_status_ = 0,
              vr_fault_ = 0;
};

}  // namespace

const Model& controller_model() {
  static const Model m = [] {
    Model b = build();
    assign_value_references(b);
    b.make = []() -> std::unique_ptr<Instance> { return std::make_unique<ControllerInstance>(); };
    return b;
  }();
  return m;
}

}  // namespace antisway::fmu
