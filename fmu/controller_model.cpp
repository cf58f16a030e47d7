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
#include <cmath>
#include <limits>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/hoist_loop.hpp"
#include "antisway/control/hoist_reference.hpp"
#include "antisway/control/online_reference.hpp"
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
    reference_ = std::make_unique<OnlineReference>(cfg[kRefLimits].as<ReferenceLimits>());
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
    return initialize_hoist(values, cfg, start_time);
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

  // The rope goal input (a change starts a move), the reference and the loop's force.
  void step_hoist(std::vector<double>& v, double t, std::string& warning) {
    const double goal = v[vr_rope_goal_];
    if (std::isfinite(goal) && goal != rope_goal_) {
      const HoistReferenceResult r = hoist_ref_->set_goal(goal, t);
      if (r == HoistReferenceResult::kOk || r == HoistReferenceResult::kLimited) rope_goal_ = goal;
      else warning += (warning.empty() ? "" : "; ") + std::string("rope_goal ") + format_value(goal) + ": " +
                      to_string(r) + "; the hoist reference keeps its plan";
    }
    const HoistSample r = hoist_ref_->sample(t);
    const HoistCommand c = hoist_loop_->update(r, v[vr_rope_], v[vr_rope_rate_], true);
    v[vr_hoist_force_] = c.value;
    v[vr_rope_ref_] = r.length;
  }

  std::string do_step(std::vector<double>& v, double t, double h, std::string& warning) override {
    if (std::abs(h - law_->period()) > 1e-9 * law_->period())
      return "communicationStepSize must equal the controller's period T = " + format_value(law_->period()) +
             " s (got " + format_value(h) + ")";
    const Vec2 goal(v[vr_goal_], v[vr_goal_ + 1]);
    // A changed goal starts a move from the reference's state now; a refused one is tried again
    // at every step until the input changes to one that is accepted.
    if (goal != goal_) {
      const ReferenceResult r = reference_->set_goal(goal, t, duration_);
      if (r == ReferenceResult::kOk || r == ReferenceResult::kLimited) goal_ = goal;
      else warning = "goal [" + format_value(goal[0]) + ", " + format_value(goal[1]) + "]: " + to_string(r) +
                     "; the reference keeps its plan";
    }
    const ReferenceSample r = reference_->sample(t);
    Measurement m;
    for (int i = 0; i < 6; ++i) {
      m.q[i] = v[vr_q_ + i];
      m.qd[i] = v[vr_qd_ + i];
    }
    if (hoist_ref_) {
      m.rope_length = v[vr_rope_];
      m.rope_rate = v[vr_rope_rate_];
      step_hoist(v, t, warning);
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
  std::unique_ptr<OnlineReference> reference_;
  std::unique_ptr<HoistReference> hoist_ref_;  // null without the hoist
  std::unique_ptr<HoistLoop> hoist_loop_;
  double rope_goal_ = 0.0;
  std::size_t vr_rope_ = 0, vr_rope_rate_ = 0, vr_rope_goal_ = 0, vr_hoist_force_ = 0, vr_rope_ref_ = 0;
  ControlOutput out_;
  Vec2 goal_ = Vec2::Zero(), duration_ = Vec2::Zero();
  std::size_t vr_q_ = 0, vr_qd_ = 0, vr_goal_ = 0, vr_force_ = 0, vr_ref_ = 0, vr_err_ = 0, vr_status_ = 0,
              vr_fault_ = 0;
};

}  // namespace

const Model& controller_model() {
  static const Model m = [] {
    Model b = build();
    b.make = []() -> std::unique_ptr<Instance> { return std::make_unique<ControllerInstance>(); };
    return b;
  }();
  return m;
}

}  // namespace antisway::fmu
