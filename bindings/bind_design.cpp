// Bindings of the crane presets (model/crane_presets.hpp) and of the controller design from the
// nominal crane (control/design.hpp).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "antisway/control/design.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/crane_presets.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace antisway::bindings {

namespace {

constexpr const char* kCranePresetDoc = R"doc(A named crane with its standard move and reference limits.

Attributes
----------
name, description : str
params : CraneParams
    The crane (plant and, by default, nominal).
start, goal : numpy.ndarray
    The standard move [m], from rest at q0 at t = 0.
travel_time : numpy.ndarray
    Its durations T_x, T_y [s]; NaN: derived from the limits.
q0 : numpy.ndarray
    Initial coordinates of the standard experiment.
duration : float
    Simulated time of the standard experiment [s].
max_velocity, max_acceleration, max_jerk : numpy.ndarray
    Reference limits per axis [m/s, m/s^2, m/s^3].
rated_load : float
    [kg].
rated_force : numpy.ndarray
    The drive's rated force per axis, 1.5 (moving mass x max_acceleration + Coulomb friction) [N].
)doc";
constexpr const char* kCranePresetFunctionDoc = R"doc(Return a named crane (docs/cranes.md).

Parameters
----------
name : str
    'lab' (Table 1), 'overhead_10t' or 'gantry_40t'.

Returns
-------
CranePreset

Raises
------
ConfigError
    If the name is not a preset (the message lists the known ones).
)doc";
constexpr const char* kWithScaledLossesDoc = R"doc(Return a crane with the losses of an industrial one, from its masses and lengths.

Coulomb friction a fraction of each axis' moving weight, the quadratic friction at Table 1's value
per kg of moving mass, the air damping of each stage at Table 1's ratio d / (I sqrt(g / l))
(docs/cranes.md).

Parameters
----------
params : CraneParams
friction_fraction_x, friction_fraction_y : float
    Coulomb friction over the moving weight per axis (0.01: steel wheels on rails).

Returns
-------
CraneParams
)doc";
constexpr const char* kCraneActuatorPresetDoc = R"doc(Return a named drive sized for a crane (docs/cranes.md).

The rate limit of each axis is the preset's per kg of Table 1's moving mass times the crane's;
lag and dead time stay. On the lab crane it equals actuator_preset(name).

Parameters
----------
name : str
    'ideal', 'industrial' or 'industrial_speed'.
crane : CraneParams
    The crane the drive moves (the plant).

Returns
-------
ActuatorConfig

Raises
------
ConfigError
    If the name is not a preset.
)doc";
constexpr const char* kDesignRuleDoc = R"doc(One designed gain and the rule behind it.

Attributes
----------
family : str
    'asmc_tde', 'smc_sac', 'tde_lqr', 'shaped_pd' or 'estimator'.
field : str
    The configuration field it sets.
value : list of float
rule : str
    The rule, as a sentence with its numbers.
)doc";
constexpr const char* kControllerDesignDoc = R"doc(Every controller's configuration designed from a nominal crane.

Attributes
----------
frequency_ratio : float
    rho = w / w_lab, w the slow swing frequency of the undamped nominal pendulum.
mass_ratio : float
    mu = min(m_x, m_y) / 25 kg.
slow_frequency : float
    w [rad/s].
asmc_tde, smc_sac : SlidingModeConfig
tde_lqr : TdeLqrConfig
shaped_pd : ShapedPdConfig
acceleration_noise, angular_noise, force_noise : float
    The Kalman filter's designed process noise densities.
rules : list of DesignRule
)doc";
constexpr const char* kDesignControllersDoc = R"doc(Design every controller from the nominal crane (docs/controllers.md, "Design from the crane").

Parameters
----------
nominal : CraneParams
    The crane the controllers are built for.
T : float, optional
    Control period [s].
max_force : sequence of 2 floats, optional
    The drive's force limit per axis [N] (default: none).
actuator : ActuatorConfig, optional
    The drive: every controller's limit is its max_force, rate_limit and lag (the model of the
    drive the TDE laws predict the applied force from). Not together with ``max_force``.

Returns
-------
ControllerDesign
    On the lab crane (CraneParams()) the configurations equal Table 1 and this project's defaults.

Raises
------
ConfigError
    A value out of range, or a design a controller refuses.
)doc";

// CranePreset and the functions on the crane presets.
void bind_crane_presets(py::module_& m) {
  using py_convert::to_numpy;
  py::class_<CranePreset>(m, "CranePreset", kCranePresetDoc)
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
  using py_convert::Arg;
  using py_convert::name_arg;
  m.def("crane_preset", [](const Arg<std::string>& name) { return crane_preset(name_arg(name, "crane_preset: name")); },
        py::arg("name"), kCranePresetFunctionDoc);
  m.def("with_scaled_losses", [](const CraneParams& p, const Arg<double>& fx, const Arg<double>& fy) {
          return with_scaled_losses(p, py_convert::real_arg(fx.obj, "with_scaled_losses: friction_fraction_x"),
                                    py_convert::real_arg(fy.obj, "with_scaled_losses: friction_fraction_y"));
        }, py::arg("params"), py::arg("friction_fraction_x"), py::arg("friction_fraction_y"), kWithScaledLossesDoc);
  m.def("crane_actuator_preset", [](const Arg<std::string>& name, const CraneParams& crane) {
          return crane_actuator_preset(name_arg(name, "crane_actuator_preset: name"), crane);
        }, py::arg("name"), py::arg("crane"), kCraneActuatorPresetDoc);
  m.def("crane_preset_names", &crane_preset_names, "Return the names of the crane presets.\n\nReturns\n-------\nlist of str");

}

// DesignRule, ControllerDesign and the design functions.
void bind_controller_design(py::module_& m) {
  py::class_<DesignRule>(m, "DesignRule", kDesignRuleDoc)
      .def_readonly("family", &DesignRule::family, "The configuration family: asmc_tde, smc_sac, tde_lqr, shaped_pd or estimator.")
      .def_readonly("field", &DesignRule::field, "The field it sets.")
      .def_readonly("value", &DesignRule::value, "The designed value (per axis or per weight).")
      .def_readonly("rule", &DesignRule::rule, "The rule, as a sentence with its numbers.")
      .def("__repr__", [](const DesignRule& r) { return "DesignRule('" + r.family + "." + r.field + "')"; });
  py::class_<ControllerDesign>(m, "ControllerDesign", kControllerDesignDoc)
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
      kDesignControllersDoc);
  m.def("slow_swing_frequency", &slow_swing_frequency, py::arg("nominal"),
        "Return the slow swing mode's natural frequency of the undamped pendulum [rad/s].\n\nParameters\n----------\n"
        "nominal : CraneParams\n\nReturns\n-------\nfloat");
  m.def("with_designed_noise", &with_designed_noise, py::arg("config"),
        "Return the estimator configuration with the process noise densities designed for its nominal crane.\n\n"
        "Parameters\n----------\nconfig : EstimatorConfig\n\nReturns\n-------\nEstimatorConfig");
}

}  // namespace

void bind_design(py::module_& m) {
  bind_crane_presets(m);
  bind_controller_design(m);
}

}  // namespace antisway::bindings
