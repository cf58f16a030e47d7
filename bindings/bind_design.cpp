// Bindings of the crane presets (model/crane_presets.hpp) and of the controller design from the
// nominal crane (control/design.hpp).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "antisway/control/design.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/crane_presets.hpp"
#include "antisway_docstrings.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace antisway::bindings {

namespace {

// CranePreset and the functions on the crane presets.
void bind_crane_presets(py::module_& m) {
  using py_convert::to_numpy;
  py::class_<CranePreset>(m, "CranePreset", doc::CranePreset)
      .def_readonly("name", &CranePreset::name, "The preset's name.")
      .def_readonly("description", &CranePreset::description, "One line on the crane.")
      .def_readonly("params", &CranePreset::params, "The crane (CraneParams): the plant and, by default, the nominal.")
      .def_property_readonly("start", [](const CranePreset& c) { return to_numpy(c.start); }, "Start of the standard move [m].")
      .def_property_readonly("goal", [](const CranePreset& c) { return to_numpy(c.goal); }, "Goal of the standard move [m].")
      .def_property_readonly("travel_time", [](const CranePreset& c) { return to_numpy(c.travel_time); }, "Durations T_x, T_y of the standard move [s]; NaN: derived from the limits.")
      .def_property_readonly("q0", [](const CranePreset& c) { return to_numpy(c.q0); }, "Initial coordinates of the standard experiment.")
      .def_readonly("duration", &CranePreset::duration, "Simulated time of the standard experiment [s].")
      .def_property_readonly("max_velocity", [](const CranePreset& c) { return to_numpy(c.max_velocity); }, "Reference speed limit per axis [m/s].")
      .def_property_readonly("max_acceleration", [](const CranePreset& c) { return to_numpy(c.max_acceleration); }, "Reference acceleration limit per axis [m/s^2].")
      .def_property_readonly("max_jerk", [](const CranePreset& c) { return to_numpy(c.max_jerk); }, "Reference jerk limit per axis [m/s^3].")
      .def_readonly("rated_load", &CranePreset::rated_load, "Rated load [kg].")
      .def_property_readonly("rated_force", [](const CranePreset& c) { return to_numpy(c.rated_force); }, "The drive's rated force per axis [N]: 1.5 (moving mass x max_acceleration + Coulomb friction).")
      .def("__repr__", [](const CranePreset& c) { return "CranePreset('" + c.name + "')"; });
  using py_convert::def_checked;
  def_checked(m, "crane_preset", &crane_preset, doc::crane_preset, py::arg("name"));
  def_checked(m, "with_scaled_losses", &with_scaled_losses, doc::with_scaled_losses, py::arg("params"),
              py::arg("friction_fraction_x"), py::arg("friction_fraction_y"));
  def_checked(m, "crane_actuator_preset", &crane_actuator_preset, doc::crane_actuator_preset, py::arg("name"),
              py::arg("crane"));
  m.def("crane_preset_names", &crane_preset_names, doc::crane_preset_names);
}

// DesignRule, ControllerDesign and the design functions.
void bind_controller_design(py::module_& m) {
  py::class_<DesignRule>(m, "DesignRule", doc::DesignRule)
      .def_readonly("family", &DesignRule::family, "The configuration family: asmc_tde, smc_sac, tde_lqr, shaped_pd or estimator.")
      .def_readonly("field", &DesignRule::field, "The field it sets.")
      .def_readonly("value", &DesignRule::value, "The designed value (per axis or per weight).")
      .def_readonly("rule", &DesignRule::rule, "The rule, as a sentence with its numbers.")
      .def("__repr__", [](const DesignRule& r) { return "DesignRule('" + r.family + "." + r.field + "')"; });
  py::class_<ControllerDesign>(m, "ControllerDesign", doc::ControllerDesign)
      .def_readonly("frequency_ratio", &ControllerDesign::frequency_ratio, "rho = w / w_lab.")
      .def_readonly("mass_ratio", &ControllerDesign::mass_ratio, "mu = min(m_x, m_y) / 25 kg.")
      .def_readonly("slow_frequency", &ControllerDesign::slow_frequency, "w, the slow swing frequency of the undamped nominal pendulum [rad/s].")
      .def_readonly("asmc_tde", &ControllerDesign::asmc_tde, "ASMC-TDE's configuration (SlidingModeConfig).")
      .def_readonly("smc_sac", &ControllerDesign::smc_sac, "SMC-SAC's configuration (SlidingModeConfig).")
      .def_readonly("tde_lqr", &ControllerDesign::tde_lqr, "TDE-LQR's configuration (TdeLqrConfig).")
      .def_readonly("shaped_pd", &ControllerDesign::shaped_pd, "The shaped loops' configuration (ShapedPdConfig).")
      .def_readonly("acceleration_noise", &ControllerDesign::acceleration_noise, "The Kalman filter's trolley acceleration noise density [m/s^2/sqrt(Hz)].")
      .def_readonly("angular_noise", &ControllerDesign::angular_noise, "The Kalman filter's angular acceleration noise density [rad/s^2/sqrt(Hz)].")
      .def_readonly("force_noise", &ControllerDesign::force_noise, "The Kalman filter's force rate noise density [N/s/sqrt(Hz)].")
      .def_readonly("rules", &ControllerDesign::rules, "Every designed value with its rule (list of DesignRule).");
  m.def(
      "design_controllers",
      [](const CraneParams& nominal, double T, const py::object& max_force, const py::object& actuator) {
        if (!actuator.is_none()) {
          if (!max_force.is_none()) throw py::value_error("design_controllers: give max_force or actuator, not both");
          return design_controllers(nominal, T, actuator.cast<ActuatorConfig>());
        }
        Vec2 f = Vec2::Constant(std::numeric_limits<double>::infinity());
        if (!max_force.is_none()) {
          const auto v = max_force.cast<std::vector<double>>();
          if (v.size() != 2) throw py::value_error("design_controllers: max_force must have 2 entries");
          f = Vec2(v[0], v[1]);
        }
        return design_controllers(nominal, T, f);
      },
      py::arg("nominal"), py::arg("T") = 0.002, py::arg("max_force") = py::none(), py::arg("actuator") = py::none(),
      doc::design_controllers);
  m.def("slow_swing_frequency", &slow_swing_frequency, py::arg("nominal"), doc::slow_swing_frequency);
  m.def("with_designed_noise", &with_designed_noise, py::arg("config"), doc::with_designed_noise);
}

}  // namespace

void bind_design(py::module_& m) {
  bind_crane_presets(m);
  bind_controller_design(m);
}

}  // namespace antisway::bindings
