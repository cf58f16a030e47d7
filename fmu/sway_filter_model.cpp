// antisway_sway_filter.fmu: the sway filter of a speed-controlled crane (control/sway_filter.hpp)
// as its own FMU, for a drive model whose input is a speed reference. Each doStep over one
// filter period: the operator's speed, the rope length, the measured angles and the stop in, the speed
// reference for the drives out (held over the step), with the filter's status. The filter's
// parameters are SwayFilterConfig's fields ("filter.<field>"), the crane's CraneParams' ("crane.").
#include <cmath>
#include <memory>

#include "antisway/control/sway_filter.hpp"
#include "model.hpp"

namespace antisway::fmu {
namespace {

using detail::AnyConfig;
using detail::ConfigKind;

constexpr const char* kFilterPrefix = "filter.";

// One parameter per component of every SwayFilterConfig field, outside the configuration slots
// (config = -1): initialize() reads them through the same field table.
void add_filter_parameters(Model& m) {
  const SwayFilterConfig defaults;
  for (const auto& f : fields<SwayFilterConfig>().fields)
    for (int c = 0; c < f.size; ++c) {
      Variable v;
      v.name = std::string(kFilterPrefix) + f.name + (f.size > 1 ? "[" + std::to_string(c) + "]" : "");
      v.type = f.kind == FieldKind::kReal ? VarType::kReal : VarType::kInteger;
      v.start = f.get(defaults, c);
      v.unit = f.unit;
      v.description = f.doc;
      v.range = f.range;
      v.rule = rule_of(f);
      m.variables.push_back(std::move(v));
    }
}

void add_integer_output(Model& m, const char* name, const char* description) {
  Variable v;
  v.name = name;
  v.type = VarType::kInteger;
  v.causality = Causality::kOutput;
  v.description = description;
  m.variables.push_back(v);
}

Model build() {
  Model m{"antisway_sway_filter",
          "antisway sway filter: the operator's speed in, a sway-free speed reference for the drives out",
          {}, {}, 0.002, nullptr};
  add_filter_parameters(m);
  add_config_parameters(m, ConfigKind::kCrane, "crane");
  add_vector(m, "speed_command", 2, Causality::kInput, "m/s", "the operator's speed command per trolley axis");
  Variable rope;
  rope.name = "rope_length";
  rope.causality = Causality::kInput;
  rope.unit = "m";
  rope.description = "the hook rope length l1; NaN: the crane's l1";
  rope.rule = "any value";
  m.variables.push_back(rope);
  add_vector(m, "angles", 4, Causality::kInput, "rad", "measured th1 .. th4; NaN where there is no sway sensor");
  add_vector(m, "speed", 2, Causality::kOutput, "m/s", "the speed reference for the drives, held over the step");
  add_vector(m, "ramped", 2, Causality::kOutput, "m/s", "the operator speed after the ramp");
  add_vector(m, "correction", 2, Causality::kOutput, "m/s", "the swing feedback (zero open loop)");
  add_integer_output(m, "status", "0 ok, 1 speed limited, 2 no angles, 3 rope out of range, 4 non-finite speed");
  // The inputs start at rest with no measured rope or angles.
  for (Variable& v : m.variables)
    if (v.causality == Causality::kInput && v.name != "speed_command[0]" && v.name != "speed_command[1]")
      v.start = std::nan("");
  add_scalar(m, "stop", VarType::kBoolean, Causality::kInput, "",
             "the operator's stop while true: the output brakes at the limits, unshaped, then moves back to cancel "
             "the slow swing; back to false, the filter continues from the stop's speed");
  return m;
}

class SwayFilterInstance final : public Instance {
 public:
  std::string initialize(std::vector<double>& values, double start_time) override {
    const Model& m = sway_filter_model();
    SwayFilterConfig config;
    for (const auto& f : fields<SwayFilterConfig>().fields)
      for (int c = 0; c < f.size; ++c)
        f.set(config, c, values[vr_of(m, std::string(kFilterPrefix) + f.name + (f.size > 1 ? "[" + std::to_string(c) + "]" : ""))]);
    AnyConfig crane(ConfigKind::kCrane);
    if (std::string e = load_config(m, 0, values, crane); !e.empty()) return e;
    try {
      filter_ = std::make_unique<SwayFilter>(config, crane.as<CraneParams>());
    } catch (const ConfigError& e) {
      return e.what();
    }
    filter_->reset(start_time);
    vr_in_ = vr_of(m, "speed_command[0]");
    vr_rope_ = vr_of(m, "rope_length");
    vr_angles_ = vr_of(m, "angles[0]");
    vr_speed_ = vr_of(m, "speed[0]");
    vr_ramped_ = vr_of(m, "ramped[0]");
    vr_correction_ = vr_of(m, "correction[0]");
    vr_status_ = vr_of(m, "status");
    vr_stop_ = vr_of(m, "stop");
    return {};
  }

  std::string do_step(std::vector<double>& v, double t, double h, std::string&) override {
    const double T = filter_->config().period;
    if (std::abs(h - T) > 1e-9 * T)
      return "communicationStepSize must equal the filter's period = " + format_value(T) + " s (got " +
             format_value(h) + ")";
    SwayFilterInput in;
    in.speed = Vec2(v[vr_in_], v[vr_in_ + 1]);
    in.rope_length = v[vr_rope_];
    for (int i = 0; i < 4; ++i) in.angles[i] = v[vr_angles_ + i];
    in.stop = v[vr_stop_] != 0.0;
    SwayFilterOutput out;
    filter_->update(in, t, out);
    for (int i = 0; i < 2; ++i) {
      v[vr_speed_ + i] = out.speed[i];
      v[vr_ramped_ + i] = out.ramped[i];
      v[vr_correction_ + i] = out.correction[i];
    }
    v[vr_status_] = static_cast<double>(out.status);
    return {};
  }

 private:
  std::unique_ptr<SwayFilter> filter_;
  std::size_t vr_in_ = 0, vr_rope_ = 0, vr_angles_ = 0, vr_speed_ = 0, vr_ramped_ = 0, vr_correction_ = 0,
              vr_status_ = 0, vr_stop_ = 0;
};

}  // namespace

const Model& sway_filter_model() {
  static const Model m = [] {
    Model b = build();
    assign_value_references(b);
    b.make = []() -> std::unique_ptr<Instance> { return std::make_unique<SwayFilterInstance>(); };
    return b;
  }();
  return m;
}

}  // namespace antisway::fmu
