// Configuration-time checks: the allowed range of a value, the structured outcome of a check
// (owner, field, value, rule) and the exception that carries it. Nothing here is used on the
// real-time path.
#pragma once

#include "antisway/export.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace antisway {

// An interval of allowed values. Infinities are refused unless allow_inf says otherwise (an
// actuator limit of +inf means "no limit"); NaN is refused unless allow_nan says it stands for
// "not given" (a move's duration left to be derived).
struct ANTISWAY_API Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_closed = true;
  bool hi_closed = true;
  bool allow_inf = false;
  bool allow_nan = false;

  bool contains(double v) const noexcept;
  // "> 0 and finite", "in [1, 100000]", "> 0 (inf allowed)": the rule as an error states it.
  std::string describe() const;

  static Range positive() noexcept { return {0.0, kInf, false, true, false, false}; }
  static Range non_negative() noexcept { return {0.0, kInf, true, true, false, false}; }
  static Range finite() noexcept { return {}; }
  static Range positive_or_inf() noexcept { return {0.0, kInf, false, true, true, false}; }
  static Range positive_or_nan() noexcept { return {0.0, kInf, false, true, false, true}; }
  static Range closed(double lo, double hi) noexcept { return {lo, hi, true, true, false, false}; }
  static Range open_closed(double lo, double hi) noexcept { return {lo, hi, false, true, false, false}; }
  static Range closed_open(double lo, double hi) noexcept { return {lo, hi, true, false, false, false}; }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

// Outcome of a configuration-time check; ok() when nothing is wrong. A violation names the
// configuration type (owner), the field ("M_const[1]"), the value and the rule it breaks.
struct ANTISWAY_API ConfigStatus {
  std::string owner;
  std::string field;
  std::string rule;
  double value = std::numeric_limits<double>::quiet_NaN();
  std::string message;  // "owner.field must be RULE (got VALUE)", or a sentence for cross-field checks

  bool ok() const noexcept { return message.empty(); }
  static ConfigStatus violation(const std::string& owner, const std::string& field, double value,
                                const std::string& rule);
  // A check that is not about one value (e.g. two fields that must agree): `rule` is the sentence.
  static ConfigStatus sentence(const std::string& owner, const std::string& field, const std::string& rule);
};

// Thrown by every constructor that takes a configuration (and by throw_if_invalid()).
class ANTISWAY_API ConfigError : public std::invalid_argument {
 public:
  explicit ConfigError(ConfigStatus status);
  const ConfigStatus& status() const noexcept { return status_; }

 private:
  ConfigStatus status_;
};

inline void throw_if(const ConfigStatus& s) {
  if (!s.ok()) throw ConfigError(s);
}

// The shortest decimal form of value that reads back exactly (for messages).
ANTISWAY_API std::string format_value(double value);

}  // namespace antisway
