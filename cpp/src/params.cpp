#include "antisway/params.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace antisway {

const std::array<ParamField, kNumParamFields>& param_fields() noexcept {
  using R = ParamRule;
  static const std::array<ParamField, kNumParamFields> fields{{
      {"M1", &CraneParams::M1, R::kPositive, "kg"},
      {"M2", &CraneParams::M2, R::kPositive, "kg"},
      {"m1", &CraneParams::m1, R::kPositive, "kg"},
      {"m2", &CraneParams::m2, R::kPositive, "kg"},
      {"l1", &CraneParams::l1, R::kPositive, "m"},
      {"l2", &CraneParams::l2, R::kPositive, "m"},
      {"g", &CraneParams::g, R::kPositive, "m/s^2"},
      {"f_rx", &CraneParams::f_rx, R::kNonNegative, "N"},
      {"eps_x", &CraneParams::eps_x, R::kPositive, "m/s"},
      {"k_rx", &CraneParams::k_rx, R::kNonNegative, "N s^2/m^2"},
      {"f_ry", &CraneParams::f_ry, R::kNonNegative, "N"},
      {"eps_y", &CraneParams::eps_y, R::kPositive, "m/s"},
      {"k_ry", &CraneParams::k_ry, R::kNonNegative, "N s^2/m^2"},
      {"d_x", &CraneParams::d_x, R::kNonNegative, "N s/m"},
      {"d_y", &CraneParams::d_y, R::kNonNegative, "N s/m"},
      {"d_1", &CraneParams::d_1, R::kNonNegative, "N m s/rad"},
      {"d_2", &CraneParams::d_2, R::kNonNegative, "N m s/rad"},
      {"d_3", &CraneParams::d_3, R::kNonNegative, "N m s/rad"},
      {"d_4", &CraneParams::d_4, R::kNonNegative, "N m s/rad"},
  }};
  return fields;
}

bool satisfies(double value, ParamRule rule) noexcept {
  if (!std::isfinite(value)) return false;
  return rule == ParamRule::kPositive ? value > 0.0 : value >= 0.0;
}

std::string format_value(double value) {
  // The shortest decimal that reads back as the same double: -0.7, not -0.69999999999999996.
  char buf[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value || std::isnan(value)) break;
  }
  return buf;
}

std::string describe_violation(const char* owner, const char* field, double value, ParamRule rule) {
  std::ostringstream os;
  os << owner << '.' << field << " must be "
     << (rule == ParamRule::kPositive ? "> 0" : ">= 0") << " and finite (got " << format_value(value) << ')';
  return os.str();
}

ConfigStatus CraneParams::validate() const {
  for (const ParamField& f : param_fields()) {
    const double v = this->*(f.member);
    if (!satisfies(v, f.rule)) return {describe_violation("CraneParams", f.name, v, f.rule)};
  }
  return {};
}

void CraneParams::throw_if_invalid() const {
  const ConfigStatus st = validate();
  if (!st.ok()) throw std::invalid_argument(st.message);
}

}  // namespace antisway
