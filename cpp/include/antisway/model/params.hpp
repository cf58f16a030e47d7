// Physical parameters of the 6-DOF crane (paper section 2, Table 1). Their ranges, units and
// docs are the field table fields<CraneParams>() (params.cpp).
#pragma once

#include "antisway/export.h"

#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"

namespace antisway {

// Plant parameters. Defaults are Table 1 of the paper plus the values it omits
// (friction and air damping, see docs/model.md, "Assumed values").
/// Defaults are Table 1 of the paper plus the friction and damping values it omits
/// (docs/model.md, "Assumed values").
struct ANTISWAY_API CraneParams {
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

  // Every field within its range (fields<CraneParams>()).
  ConfigStatus validate() const;
  // Throws ConfigError with validate()'s outcome when invalid.
  void throw_if_invalid() const;
};

template <>
ANTISWAY_API const FieldTable<CraneParams>& fields<CraneParams>();

}  // namespace antisway
