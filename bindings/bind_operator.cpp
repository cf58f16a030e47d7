// Bindings of the operator's pieces: the sway filter of a speed-controlled crane
// (SwayFilterConfig, SwayFilterStatus, SwayFilter, pendulum_modes), the filter as a controller
// (SwayFilterControllerConfig, SwayFilterController) and the braking distance and time of the
// controlled stop; the envelope planner and the stop of a reference are in bind_envelope.cpp,
// the motion blocks in bind_motion_blocks.cpp (the Python module antisway.operator re-exports them).
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "antisway/control/controlled_stop.hpp"
#include "antisway/control/sway_filter.hpp"
#include "antisway/control/sway_filter_controller.hpp"
#include "controller_binding.hpp"
#include "convert.hpp"
#include "fields.hpp"
#include "value_type.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::Arg;
using py_convert::instance_arg;
using py_convert::real_arg;
using py_convert::to_numpy;
using py_convert::vector_arg;

constexpr const char* kSwayFilterDoc = R"doc(The sway filter: the operator's speed in, a sway-free speed reference out.

The speed is ramped within max_acceleration and max_jerk, shaped for both swing modes at the
current rope length (the impulses re-timed each call from the same buffer), and in closed loop
the payload's measured offset from the trolley is fed back as a speed (docs/operator.md).

Parameters
----------
config : SwayFilterConfig
    Period, mode, shaper, rope range, feedback damping and the speed limits.
crane : CraneParams
    The crane: its hook and payload masses, rigging length l2, g and damping set the swing modes;
    its l1 is the rope length when update() is given none.

Raises
------
ConfigError
    If the configuration or the crane is invalid, or the rope range does not hold the crane's l1.
)doc";

constexpr const char* kUpdateDoc = R"doc(One period of the filter at time t (called once per period, t increasing).

Parameters
----------
speed : array_like, shape (2,)
    The operator's speed command per trolley axis [m/s].
t : float
    Time [s].
rope_length : float, optional
    The current hook rope length l1 [m]; None: the crane's l1.
angles : array_like, shape (4,), optional
    The measured swing angles th1 .. th4 [rad]; None: no sway sensor (closed loop then runs open
    loop for this call and says so in the status).
stop : bool, optional
    The operator stop, held while true: the output brakes at the limits unshaped from this
    period's motion, then moves back so that the braking's slow swing cancels; when it falls, the
    filter carries on from the stop's speed.

Returns
-------
SwayFilterOutput
    speed (the reference for the drives), ramped, shaped and correction (numpy arrays [m/s]),
    rope_length (the length it was timed for [m]), omega (the two swing frequencies [rad/s]) and
    status (SwayFilterStatus); out["speed"] reads a field by name, as from a dict.
)doc";

SwayFilterOutput update(SwayFilter& f, const py::object& speed, const Arg<double>& t,
                        const std::optional<Arg<double>>& rope_length, const py::object& angles, bool stop) {
  SwayFilterInput in;
  in.stop = stop;
  in.speed = vector_arg<2>(speed, "SwayFilter.update: speed", false);
  if (rope_length && !rope_length->obj.is_none()) in.rope_length = real_arg(rope_length->obj, "SwayFilter.update: rope_length");
  if (!angles.is_none()) in.angles = vector_arg<4>(angles, "SwayFilter.update: angles", false);
  SwayFilterOutput out;
  f.update(in, real_arg(t.obj, "SwayFilter.update: t"), out);
  return out;
}

template <Vec2 SwayFilterOutput::*member>
ValueField filter_array(const char* name, const char* doc) {
  return value_field<SwayFilterOutput>(name, doc, [](const SwayFilterOutput& o) { return to_numpy(o.*member); });
}

std::vector<ValueField> filter_output_fields() {
  using O = SwayFilterOutput;
  return {filter_array<&O::speed>("speed", "The speed reference for the drives [m/s], shape (2,)."),
          filter_array<&O::ramped>("ramped", "The operator speed after the jog ramp [m/s], shape (2,)."),
          filter_array<&O::shaped>("shaped", "The ramped speed after the shaper [m/s], shape (2,)."),
          filter_array<&O::correction>("correction", "The swing feedback [m/s], shape (2,) (zero open loop)."),
          value_field<O>("rope_length", "The rope length the filter was timed for [m].",
                         [](const O& o) { return o.rope_length; }),
          value_field<O>("omega", "The two swing frequencies at that length [rad/s], slow first.",
                         [](const O& o) { return py::make_tuple(o.omega[0], o.omega[1]); }),
          value_field<O>("status", "The most severe condition of the call (SwayFilterStatus).",
                         [](const O& o) { return o.status; })};
}

SwayFilterOutput filter_output_from_dict(const py::dict& d) {
  SwayFilterOutput o;
  for (auto [name, v] : {std::pair{"speed", &o.speed}, {"ramped", &o.ramped}, {"shaped", &o.shaped},
                         {"correction", &o.correction}})
    *v = vector_arg<2>(d[name], std::string("SwayFilterOutput.") + name, false);
  o.rope_length = real_arg(d["rope_length"], "SwayFilterOutput.rope_length");
  const Vec2 omega = vector_arg<2>(d["omega"], "SwayFilterOutput.omega", false);
  o.omega = {omega[0], omega[1]};
  o.status = d["status"].cast<SwayFilterStatus>();
  return o;
}

void bind_sway_filter_types(py::module_& m) {
  bind_fields<SwayFilterConfig>(m, {[] { return SwayFilterConfig{}; },
                                    "min_rope_length < max_rope_length, and the range holds the crane's l1."});
  py::native_enum<SwayFilterStatus>(m, "SwayFilterStatus", "enum.IntEnum",
                                    "Outcome of one SwayFilter.update(), the most severe condition of the call.")
      .value("OK", SwayFilterStatus::kOk, "Nothing to report.")
      .value("SPEED_LIMITED", SwayFilterStatus::kSpeedLimited,
             "The operator speed or the output beyond max_velocity: held at it.")
      .value("NO_ANGLES", SwayFilterStatus::kNoAngles, "Closed loop without finite angles: open loop for this call.")
      .value("ROPE_OUT_OF_RANGE", SwayFilterStatus::kRopeOutOfRange,
             "The rope length outside the rope range: timed for the nearest end of it.")
      .value("NON_FINITE_SPEED", SwayFilterStatus::kNonFiniteSpeed, "NaN or infinity in the speed: the last one kept.")
      .finalize();
  bind_value<SwayFilterOutput>(m, "SwayFilterOutput", "What one SwayFilter.update() gives, immutable.",
                               &filter_output_fields, &filter_output_from_dict);
}

void bind_sway_filter(py::module_& m) {
  py::class_<SwayFilter> cls(m, "SwayFilter", kSwayFilterDoc);
  py_convert::def_method(cls, "reset", &SwayFilter::reset,
                         "At rest: the buffer filled with zero speed, the ramp at rest from time t.\n\nParameters\n"
                         "----------\nt : float, optional\n    Time [s] (default 0).",
                         py::arg("t") = 0.0);
  py_convert::def_method(cls, "delay", &SwayFilter::delay,
                         "The shaper's duration at rope length l1, the longer axis' [s].\n\nParameters\n----------\n"
                         "l1 : float\n    Hook rope length [m].\n\nReturns\n-------\nfloat\n    How long after its "
                         "ramp the reference still moves [s].",
                         py::arg("l1"));
  cls.def(py::init([](const py::object& config, const py::object& crane) {
        return SwayFilter(instance_arg<SwayFilterConfig>(config, "SwayFilter: config", "a SwayFilterConfig"),
                          instance_arg<CraneParams>(crane, "SwayFilter: crane", "a CraneParams"));
      }), py::arg("config"), py::arg("crane"))
      .def("update", &update, py::arg("speed"), py::arg("t"), py::arg("rope_length") = py::none(),
           py::arg("angles") = py::none(), py::arg("stop").noconvert() = false, kUpdateDoc)
      .def_property_readonly("capacity", &SwayFilter::capacity, "Periods the ring buffer holds.")
      .def_property_readonly("config", &SwayFilter::config, "The configuration (SwayFilterConfig).");
}

constexpr const char* kControllerDoc = R"doc(The sway filter as a controller ("sway_filter"): a speed reference for the drives.

Each update() filters the reference's operator_speed per axis (manual mode), or its velocity
where that is NaN (automatic mode), with the measured rope length and, closed loop, the measured
angles; ControlOutput.speed is the filter's output. On a force drive the controller closes the
speed loop itself: force = m_a (speed - xd) / speed_loop_time plus the nominal friction at that
speed. A rejected sample holds the last speed, a latched fault commands zero speed.)doc";

void bind_sway_filter_controller(py::module_& m) {
  bind_fields<SwayFilterControllerConfig>(
      m, {[] { return SwayFilterControllerConfig{}; },
          "The filter's period is the controller's; its rope range must hold the nominal crane's l1."});
  bind_controller(m, ControllerSpec<SwayFilterController, SwayFilterControllerConfig>{
      "SwayFilterController", kControllerDoc, {"config"}, {"SwayFilterControllerConfig()"},
      "the configuration is invalid or the filter's rope range does not hold the crane's l1",
      {SwayFilterControllerConfig{}},
      [](const SwayFilterController& c) { return std::tuple(c.config()); },
      update_doc("NaN (no sliding surface).", "the tracking error q_a - q_r, as e_a [m].", "NaN (no estimate)."),
      "its filter's buffer and ramp, held speed and latch"})
      .def_property_readonly("commands_speed", &SwayFilterController::commands_speed,
                             "True: ControlOutput.speed is the speed reference for a speed drive.")
      .def_property_readonly("filter_status", [](const SwayFilterController& c) { return c.filter_output().status; },
                             "The filter's status of the last accepted sample (SwayFilterStatus).");
}

void bind_stop(py::module_& m) {
  using py_convert::def_checked;
  def_checked(m, "pendulum_modes", +[](double l1, double l2, double m1, double m2, double g) {
    const std::array<double, 2> w = pendulum_modes(l1, l2, m1, m2, g);
    return py::make_tuple(w[0], w[1]);
  }, "The two swing frequencies of the double pendulum under an imposed trolley motion, slow first.\n\n"
     "Parameters\n----------\nl1, l2 : float\n    Hook rope and rigging lengths [m].\nm1, m2 : float\n"
     "    Hook and payload masses [kg].\ng : float\n    Gravity [m/s^2].\n\nReturns\n-------\ntuple of float\n"
     "    (slow, fast) [rad/s]; NaN for an input that is not > 0 and finite.",
     py::arg("l1"), py::arg("l2"), py::arg("m1"), py::arg("m2"), py::arg("g"));
  def_checked(m, "braking_distance", &braking_distance,
              "The distance of the time-optimal stop from speed |v| at the acceleration and jerk limits.\n\n"
              "Parameters\n----------\nspeed : float\n    [m/s].\nmax_acceleration : float\n    [m/s^2].\n"
              "max_jerk : float\n    [m/s^3].\n\nReturns\n-------\nfloat\n    [m]: |v| (|v|/A + A/J)/2 for |v| >= A^2/J, "
              "else |v| sqrt(|v|/J).",
              py::arg("speed"), py::arg("max_acceleration"), py::arg("max_jerk"));
  def_checked(m, "braking_time", &braking_time,
              "The duration of that stop.\n\nParameters\n----------\nspeed : float\n    [m/s].\nmax_acceleration : float\n"
              "    [m/s^2].\nmax_jerk : float\n    [m/s^3].\n\nReturns\n-------\nfloat\n    [s].",
              py::arg("speed"), py::arg("max_acceleration"), py::arg("max_jerk"));
}

}  // namespace

void bind_operator_envelope(py::module_& m);
void bind_operator_motion_blocks(py::module_& m);

void bind_operator(py::module_& m) {
  bind_sway_filter_types(m);
  bind_sway_filter(m);
  bind_sway_filter_controller(m);
  bind_stop(m);
  bind_operator_envelope(m);
  bind_operator_motion_blocks(m);
}

}  // namespace antisway::bindings
