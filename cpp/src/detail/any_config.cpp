#include "antisway/detail/any_config.hpp"

#include <cmath>

#include <cstring>

namespace antisway::detail {
namespace {

template <class T>
FieldInfo info_of(const Field<T>& f) {
  FieldInfo i;
  i.name = f.name;
  i.unit = f.unit;
  i.doc = f.doc;
  i.size = f.size;
  i.kind = f.kind;
  i.range = f.range;
  i.rule = rule_of(f);
  return i;
}

template <class T>
ConfigStatus validate_of(const T& v) {
  return v.validate();
}

}  // namespace

AnyConfig::AnyConfig(ConfigKind kind) : kind_(kind) {
  switch (kind) {
    case ConfigKind::kCrane: value_ = CraneParams{}; break;
    case ConfigKind::kSlidingMode: value_ = asmc_tde_defaults(); break;
    case ConfigKind::kSmcSac: value_ = smc_sac_defaults(); break;
    case ConfigKind::kTdeLqr: value_ = TdeLqrConfig{}; break;
    case ConfigKind::kFaultPolicy: value_ = FaultPolicy{}; break;
    case ConfigKind::kActuator: value_ = ActuatorLimit{}; break;
    case ConfigKind::kReference: value_ = ReferenceLimits{}; break;
    case ConfigKind::kSensors: value_ = SensorConfig{}; break;
    case ConfigKind::kEstimator: {  // a C host estimates: the Kalman filter, not the simulator's truth
      EstimatorConfig e;
      e.kind = EstimatorKind::kKalman;
      value_ = e;
      break;
    }
    case ConfigKind::kHoist: value_ = HoistParams{}; break;
    case ConfigKind::kHoistLimits: value_ = HoistLimits{}; break;
    case ConfigKind::kHoistLoop: value_ = HoistLoopConfig{}; break;
  }
}

const char* AnyConfig::owner() const noexcept {
  return std::visit([](const auto& v) { return fields<std::decay_t<decltype(v)>>().owner; }, value_);
}

int AnyConfig::field_count() const noexcept {
  return std::visit([](const auto& v) { return static_cast<int>(fields<std::decay_t<decltype(v)>>().fields.size()); },
                    value_);
}

FieldInfo AnyConfig::field(int index) const {
  return std::visit([index](const auto& v) { return info_of(fields<std::decay_t<decltype(v)>>().fields.at(index)); },
                    value_);
}

int AnyConfig::find(const char* name) const noexcept {
  return std::visit(
      [name](const auto& v) {
        const auto& t = fields<std::decay_t<decltype(v)>>();
        for (std::size_t i = 0; i < t.fields.size(); ++i)
          if (std::strcmp(t.fields[i].name, name) == 0) return static_cast<int>(i);
        return -1;
      },
      value_);
}

double AnyConfig::get(int index, int component) const noexcept {
  return std::visit([&](const auto& v) { return fields<std::decay_t<decltype(v)>>().fields[index].get(v, component); },
                    value_);
}

ConfigStatus AnyConfig::set(int index, int component, double value) {
  return std::visit(
      [&](auto& v) {
        const auto& t = fields<std::decay_t<decltype(v)>>();
        const auto& f = t.fields[index];
        // Integers, choices and flags take whole numbers only: a fraction would be truncated. (No
        // cast to an integer here: that of a value beyond its range, 1e300 or NaN, is undefined.)
        const bool whole = f.kind == FieldKind::kReal || std::floor(value) == value;
        if (!f.range.contains(value) || !whole)
          return ConfigStatus::violation(t.owner, component_name(t.owner, info_of(f), component).substr(
                                                      std::strlen(t.owner) + 1),
                                         value, rule_of(f));
        f.set(v, component, value);
        return ConfigStatus{};
      },
      value_);
}

ConfigStatus AnyConfig::validate() const {
  return std::visit([](const auto& v) { return validate_of(v); }, value_);
}

std::string component_name(const char* owner, const FieldInfo& f, int component) {
  std::string s = std::string(owner) + "." + f.name;
  if (f.size > 1) s += "[" + std::to_string(component) + "]";
  return s;
}

}  // namespace antisway::detail
