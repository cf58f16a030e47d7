// Physical parameters of the 6-DOF crane (paper section 2, Table 1) and their validation.
#pragma once

#include <array>
#include <string>

namespace antisway {

// Outcome of a configuration-time check. Empty message == valid.
struct ConfigStatus {
  std::string message;
  bool ok() const noexcept { return message.empty(); }
};

// Plant parameters. Defaults are Table 1 of the paper plus the values it omits
// (friction and air damping, see docs/model.md, "Assumed values").
struct CraneParams {
  double M1 = 15.0;   // trolley (x-motion) mass [kg]
  double M2 = 35.0;   // trolley + bridge (y-motion) mass [kg]
  double m1 = 5.0;    // hook mass [kg]
  double m2 = 5.0;    // payload mass [kg]
  double l1 = 1.0;    // hook cable length [m]
  double l2 = 0.2;    // payload rigging length [m]
  double g = 9.8;     // gravitational acceleration [m/s^2]
  // Friction of eq. 1: F_r = f_r tanh(v / eps) + k_r |v| v, per axis.
  double f_rx = 4.4, eps_x = 0.01, k_rx = 0.5;
  double f_ry = 4.4, eps_y = 0.01, k_ry = 0.5;
  // Air resistance (U_f of eq. 2): linear in the velocity of each coordinate.
  double d_x = 0.0, d_y = 0.0;
  double d_1 = 0.05, d_2 = 0.05, d_3 = 0.05, d_4 = 0.05;

  // Every mass and length > 0 and finite, g > 0, eps > 0, coefficients >= 0 and finite.
  ConfigStatus validate() const;
  // Throws std::invalid_argument with validate()'s message when invalid.
  void throw_if_invalid() const;
};

// The constraint a parameter obeys.
enum class ParamRule { kPositive, kNonNegative };

// Table of every parameter: one source of truth for validation, the Python keyword
// constructor, repr and (later) scenario files.
struct ParamField {
  const char* name;
  double CraneParams::*member;
  ParamRule rule;
  const char* unit;
};
inline constexpr int kNumParamFields = 19;
const std::array<ParamField, kNumParamFields>& param_fields() noexcept;

// "field must be > 0 and finite (got -1)": shared wording for every configuration check.
std::string describe_violation(const char* owner, const char* field, double value, ParamRule rule);
bool satisfies(double value, ParamRule rule) noexcept;
// The shortest decimal form of value that reads back exactly (for messages).
std::string format_value(double value);

}  // namespace antisway
