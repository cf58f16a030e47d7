#include "antisway/core/config.hpp"

#include "antisway/core/fields.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <utility>

namespace antisway {

bool Range::contains(double v) const noexcept {
  if (std::isnan(v)) return allow_nan;
  if (std::isinf(v) && !allow_inf) return false;
  const bool above = lo_closed ? v >= lo : v > lo;
  const bool below = hi_closed ? v <= hi : v < hi;
  return above && below;
}

std::string Range::describe() const {
  std::ostringstream os;
  const bool lo_inf = std::isinf(lo), hi_inf = std::isinf(hi);
  if (lo_inf && hi_inf) {
    os << "finite";
    return os.str();
  }
  if (hi_inf) {
    os << (lo_closed ? ">= " : "> ") << format_value(lo);
  } else if (lo_inf) {
    os << (hi_closed ? "<= " : "< ") << format_value(hi);
  } else {
    os << "in " << (lo_closed ? '[' : '(') << format_value(lo) << ", " << format_value(hi) << (hi_closed ? ']' : ')');
  }
  os << (allow_inf ? " (inf allowed)" : " and finite");
  if (allow_nan) os << ", or NaN (not given)";
  return os.str();
}

ConfigStatus ConfigStatus::violation(const std::string& owner, const std::string& field, double value,
                                     const std::string& rule) {
  ConfigStatus s;
  s.owner = owner;
  s.field = field;
  s.rule = rule;
  s.value = value;
  s.message = owner + "." + field + " must be " + rule + " (got " + format_value(value) + ")";
  return s;
}

ConfigStatus ConfigStatus::sentence(const std::string& owner, const std::string& field, const std::string& rule) {
  ConfigStatus s;
  s.owner = owner;
  s.field = field;
  s.rule = rule;
  s.message = owner + "." + field + " " + rule;
  return s;
}

ConfigError::ConfigError(ConfigStatus status) : std::invalid_argument(status.message), status_(std::move(status)) {}

std::string format_value(double value) {
  // The shortest decimal that reads back as the same double: -0.7, not -0.69999999999999996.
  char buf[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value || std::isnan(value)) break;
  }
  return buf;
}

template <>
const FieldTable<State>& fields<State>() {
  static const FieldTable<State> table{
      "State",
      "The state of the plant: coordinates [x, y, th1, th2, th3, th4] and their rates.",
      {
          real_field<&State::q>("q", "m, m, rad x 4", Range::finite(), "coordinates [x, y, th1, th2, th3, th4]"),
          real_field<&State::qd>("qd", "m/s, m/s, rad/s x 4", Range::finite(), "rates of the coordinates"),
      }};
  return table;
}

}  // namespace antisway
