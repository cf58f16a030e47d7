// One of the library's configurations behind a uniform, name-based interface built on its field
// table: the C ABI (antisway.h) and the FMUs expose configurations this way, so neither writes
// down a field of its own (not API: the C ABI is the interface).
#pragma once

#include <string>
#include <variant>

#include "antisway/control/controller.hpp"
#include "antisway/control/estimator.hpp"
#include "antisway/control/hoist_loop.hpp"
#include "antisway/control/hoist_reference.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/model/hoist_dynamics.hpp"
#include "antisway/model/params.hpp"

namespace antisway::detail {

// The order is the C ABI's as_config_kind.
enum class ConfigKind : int {
  kCrane = 0,
  kSlidingMode = 1,
  kSmcSac = 2,  // a SlidingModeConfig with SMC-SAC's defaults
  kTdeLqr = 3,
  kFaultPolicy = 4,
  kActuator = 5,
  kReference = 6,
  kSensors = 7,
  kEstimator = 8,
  kHoist = 9,         // HoistParams
  kHoistLimits = 10,  // HoistLimits of the rope-length reference
  kHoistLoop = 11,    // HoistLoopConfig
};
inline constexpr int kNumConfigKinds = 12;

// What a field is, independent of its owner type.
struct FieldInfo {
  const char* name = "";
  const char* unit = "";
  const char* doc = "";
  int size = 1;
  FieldKind kind = FieldKind::kReal;
  Range range;
  std::string rule;  // as an error states it
};

class AnyConfig {
 public:
  explicit AnyConfig(ConfigKind kind);

  ConfigKind kind() const noexcept { return kind_; }
  const char* owner() const noexcept;
  int field_count() const noexcept;
  FieldInfo field(int index) const;
  // -1 when there is no such field.
  int find(const char* name) const noexcept;
  double get(int index, int component) const noexcept;
  // Sets one component when the value is within the field's range; otherwise the violation.
  ConfigStatus set(int index, int component, double value);
  // The whole configuration's validate().
  ConfigStatus validate() const;

  template <class T>
  const T& as() const { return std::get<T>(value_); }
  template <class T>
  T& as() { return std::get<T>(value_); }

 private:
  ConfigKind kind_;
  std::variant<CraneParams, SlidingModeConfig, TdeLqrConfig, FaultPolicy, ActuatorLimit, ReferenceLimits, SensorConfig,
               EstimatorConfig, HoistParams, HoistLimits, HoistLoopConfig>
      value_;
};

// "owner.field" or "owner.field[i]" for a vector field.
std::string component_name(const char* owner, const FieldInfo& f, int component);

}  // namespace antisway::detail
