#include "antisway/model/params.hpp"

namespace antisway {

template <>
const FieldTable<CraneParams>& fields<CraneParams>() {
  using P = CraneParams;
  // Physical ranges: generous for any overhead crane, tight enough that nothing accepted
  // overflows (a 1e308 m cable failed at the first step before).
  const Range mass = Range::open_closed(0.0, 1e6), length = Range::open_closed(0.0, 1e3);
  const Range gravity = Range::open_closed(0.0, 100.0), scale = Range::open_closed(0.0, 1e3);
  const Range coeff = Range::closed(0.0, 1e7);
  static const FieldTable<CraneParams> table{
      "CraneParams",
      "Physical parameters of the crane (Table 1 plus the friction and damping the paper omits).",
      {
          real_field<&P::M1>("M1", "kg", mass, "trolley mass moved along x"),
          real_field<&P::M2>("M2", "kg", mass, "trolley + bridge mass moved along y"),
          real_field<&P::m1>("m1", "kg", mass, "hook mass"),
          real_field<&P::m2>("m2", "kg", mass, "payload mass"),
          real_field<&P::l1>("l1", "m", length, "hook cable length"),
          real_field<&P::l2>("l2", "m", length, "payload rigging length"),
          real_field<&P::g>("g", "m/s^2", gravity, "gravitational acceleration"),
          real_field<&P::f_rx>("f_rx", "N", coeff, "Coulomb friction of the x trolley (f_r tanh(v / eps))"),
          real_field<&P::eps_x>("eps_x", "m/s", scale, "velocity scale of the smooth Coulomb friction, x"),
          real_field<&P::k_rx>("k_rx", "N s^2/m^2", coeff, "quadratic friction k_r |v| v, x"),
          real_field<&P::f_ry>("f_ry", "N", coeff, "Coulomb friction of the y trolley"),
          real_field<&P::eps_y>("eps_y", "m/s", scale, "velocity scale of the smooth Coulomb friction, y"),
          real_field<&P::k_ry>("k_ry", "N s^2/m^2", coeff, "quadratic friction, y"),
          real_field<&P::d_x>("d_x", "N s/m", coeff, "viscous damping of x"),
          real_field<&P::d_y>("d_y", "N s/m", coeff, "viscous damping of y"),
          real_field<&P::d_1>("d_1", "N m s/rad", coeff, "air damping of th1 (hook, in the x-z plane)"),
          real_field<&P::d_2>("d_2", "N m s/rad", coeff, "air damping of th2 (hook, out of the plane)"),
          real_field<&P::d_3>("d_3", "N m s/rad", coeff, "air damping of th3 (payload, in the x-z plane)"),
          real_field<&P::d_4>("d_4", "N m s/rad", coeff, "air damping of th4 (payload, out of the plane)"),
      }};
  return table;
}

ConfigStatus CraneParams::validate() const { return check_fields(*this); }

void CraneParams::throw_if_invalid() const { throw_if(validate()); }

}  // namespace antisway
