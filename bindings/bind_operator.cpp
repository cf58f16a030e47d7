// Bindings of the operator's pieces: the sway filter of a speed-controlled crane
// (SwayFilterConfig, SwayFilterStatus, SwayFilter, pendulum_modes), the filter as a controller
// (SwayFilterControllerConfig, SwayFilterController) and the braking distance and time of the
// controlled stop, and the PLCopen motion blocks (control/motion_blocks.hpp: an axis of the
// reference and MC_MoveAbsolute, MC_MoveVelocity and MC_Stop with their outputs, called once per
// cycle as a PLC program calls them); the envelope planner and the stop of a reference are in
// bind_envelope.cpp (the Python module antisway.operator re-exports them).
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "antisway/control/controlled_stop.hpp"
#include "antisway/control/motion_blocks.hpp"
#include "antisway/control/sway_filter.hpp"
#include "antisway/control/sway_filter_controller.hpp"
#include "controller_binding.hpp"
#include "antisway_docstrings.hpp"
#include "convert.hpp"
#include "fields.hpp"
#include "value_type.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::Arg;
using py_convert::instance_arg;
using py_convert::int_arg;
using py_convert::real_arg;
using py_convert::to_numpy;
using py_convert::vector_arg;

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
  bind_fields<SwayFilterConfig>(m, {[] { return SwayFilterConfig{}; }, doc::SwayFilterConfig});
  py::native_enum<SwayFilterStatus>(m, "SwayFilterStatus", "enum.IntEnum",
                                    "Outcome of one SwayFilter.update(), the most severe condition of the call.")
      .value("OK", SwayFilterStatus::kOk, "Nothing to report.")
      .value("SPEED_LIMITED", SwayFilterStatus::kSpeedLimited,
             "The operator speed or the output beyond max_velocity: held at it.")
      .value("NO_ANGLES", SwayFilterStatus::kNoAngles, doc::SwayFilterStatus_kNoAngles)
      .value("ROPE_OUT_OF_RANGE", SwayFilterStatus::kRopeOutOfRange,
             "The rope length outside the rope range: timed for the nearest end of it.")
      .value("NON_FINITE_SPEED", SwayFilterStatus::kNonFiniteSpeed, "NaN or infinity in the speed: the last one kept.")
      .finalize();
  bind_value<SwayFilterOutput>(m, "SwayFilterOutput", "What one SwayFilter.update() gives, immutable.",
                               &filter_output_fields, &filter_output_from_dict);
}

void bind_sway_filter(py::module_& m) {
  py::class_<SwayFilter> cls(m, "SwayFilter", doc::SwayFilter);
  py_convert::def_method(cls, "reset", &SwayFilter::reset,
                         doc::SwayFilter_reset, py::arg("t") = 0.0);
  py_convert::def_method(cls, "delay", &SwayFilter::delay,
                         doc::SwayFilter_delay, py::arg("l1"));
  py_convert::def_init<const SwayFilterConfig&, const CraneParams&>(cls, py::arg("config"), py::arg("crane"));
  cls.def("update", &update, py::arg("speed"), py::arg("t"), py::arg("rope_length") = py::none(),
           py::arg("angles") = py::none(), py::arg("stop").noconvert() = false, doc::SwayFilter_update)
      .def_property_readonly("capacity", &SwayFilter::capacity, "Periods the ring buffer holds.")
      .def_property_readonly("config", &SwayFilter::config, "The configuration (SwayFilterConfig).");
}

void bind_sway_filter_controller(py::module_& m) {
  bind_fields<SwayFilterControllerConfig>(
      m, {[] { return SwayFilterControllerConfig{}; }, doc::SwayFilterControllerConfig});
  bind_controller(m, ControllerSpec<SwayFilterController, SwayFilterControllerConfig>{
      "SwayFilterController", doc::SwayFilterController, {"config"}, {"SwayFilterControllerConfig()"},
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
  }, doc::pendulum_modes, py::arg("l1"), py::arg("l2"), py::arg("m1"), py::arg("m2"), py::arg("g"));
  def_checked(m, "braking_distance", &braking_distance, doc::braking_distance, py::arg("speed"), py::arg("max_acceleration"), py::arg("max_jerk"));
  def_checked(m, "braking_time", &braking_time, doc::braking_time, py::arg("speed"), py::arg("max_acceleration"), py::arg("max_jerk"));
}

// The motion blocks.
void bind_outputs(py::module_& m) {
  py::native_enum<McError>(m, "McError", "enum.IntEnum", "ErrorID of a motion block.")
      .value("NONE", McError::kNone, "No error.")
      .value("INVALID_PARAMETER", McError::kInvalidParameter, "A non-finite input, or a limit input not > 0.")
      .value("EXCEEDS_AXIS_LIMIT", McError::kExceedsAxisLimit, "Velocity, Acceleration or Jerk above the axis' limit.")
      .value("OUT_OF_RANGE", McError::kOutOfRange, "A position beyond 1000 m or a speed beyond 100 m/s.")
      .value("AXIS_STOPPING", McError::kAxisStopping, "An MC_Stop holds the axis.")
      .value("REFUSED", McError::kRefused, "The reference generator refused the command.")
      .finalize();
  py::class_<McOutputs>(m, "McOutputs", "The outputs of a motion block after a call, immutable.")
      .def_readonly("done", &McOutputs::done, "Done: the command completed.")
      .def_readonly("busy", &McOutputs::busy, "Busy: the block has not finished.")
      .def_readonly("active", &McOutputs::active, "Active: the block has control of the axis.")
      .def_readonly("command_aborted", &McOutputs::command_aborted, "CommandAborted: a later block took over.")
      .def_readonly("error", &McOutputs::error, "Error: the command was refused (see error_id).")
      .def_readonly("in_velocity", &McOutputs::in_velocity, "InVelocity (MC_MoveVelocity): at the commanded speed.")
      .def_readonly("error_id", &McOutputs::error_id, "ErrorID (McError).")
      .def("__repr__", [](const McOutputs& o) {
        auto b = [](bool v) { return v ? std::string("True") : std::string("False"); };
        return "McOutputs(done=" + b(o.done) + ", busy=" + b(o.busy) + ", active=" + b(o.active) +
               ", command_aborted=" + b(o.command_aborted) + ", error=" + b(o.error) + ", in_velocity=" +
               b(o.in_velocity) + ", error_id=" + std::string(to_string(o.error_id)) + ")";
      });
}

void bind_axis(py::module_& m) {
  py::class_<MotionAxis>(m, "MotionAxis", doc::MotionAxis)
      .def(py::init([](const py::object& limits, const py::object& component, const Arg<double>& start,
                       const Arg<double>& t0) {
        return MotionAxis(instance_arg<ReferenceLimits>(limits, "MotionAxis: limits", "a ReferenceLimits"),
                          static_cast<int>(int_arg(component, "MotionAxis: component", 0, 1)),
                          real_arg(start.obj, "MotionAxis: start"), real_arg(t0.obj, "MotionAxis: t0"));
      }), py::arg("limits"), py::arg("component"), py::arg("start") = 0.0, py::arg("t0") = 0.0)
      .def("sample", [](MotionAxis& a, const Arg<double>& t) {
        const MotionAxis::Sample s = a.sample(real_arg(t.obj, "MotionAxis.sample: t"));
        return py::make_tuple(s.pos, s.vel, s.acc);
      }, py::arg("t"), doc::MotionAxis_sample)
      .def_property_readonly("max_velocity", &MotionAxis::max_velocity, "The axis' velocity limit [m/s].")
      .def_property_readonly("max_acceleration", &MotionAxis::max_acceleration, "The axis' acceleration limit [m/s^2].")
      .def_property_readonly("max_jerk", &MotionAxis::max_jerk, "The axis' jerk limit [m/s^3].");
}

void bind_blocks(py::module_& m) {
  using py_convert::def_method_as;
  py::class_<McMoveAbsolute> absolute(m, "McMoveAbsolute", "MC_MoveAbsolute: automatic positioning of an axis to a goal.");
  def_method_as(absolute.def(py::init<>()), "McMoveAbsolute", "__call__", &McMoveAbsolute::call, doc::McMoveAbsolute_call,
                py::arg("axis"), py::arg("execute"), py::arg("position"), py::arg("velocity"), py::arg("acceleration"),
                py::arg("jerk"), py::arg("t"));
  py::class_<McMoveVelocity> velocity(m, "McMoveVelocity", "MC_MoveVelocity: the axis at a speed (manual assist).");
  def_method_as(velocity.def(py::init<>()), "McMoveVelocity", "__call__", &McMoveVelocity::call, doc::McMoveVelocity_call,
                py::arg("axis"), py::arg("execute"), py::arg("velocity"), py::arg("t"));
  py::class_<McStop> stop(m, "McStop", "MC_Stop: a controlled stop of the axis; it holds the axis while Execute is TRUE.");
  def_method_as(stop.def(py::init<>()), "McStop", "__call__", &McStop::call, doc::McStop_call, py::arg("axis"),
                py::arg("execute"), py::arg("t"));
  absolute.def_property_readonly("outputs", &McMoveAbsolute::outputs, "The outputs of the last call (McOutputs).");
  velocity.def_property_readonly("outputs", &McMoveVelocity::outputs, "The outputs of the last call (McOutputs).");
  stop.def_property_readonly("outputs", &McStop::outputs, "The outputs of the last call (McOutputs).");
}
}  // namespace

void bind_operator_envelope(py::module_& m);

void bind_operator(py::module_& m) {
  bind_sway_filter_types(m);
  bind_sway_filter(m);
  bind_sway_filter_controller(m);
  bind_stop(m);
  bind_operator_envelope(m);
  bind_outputs(m);
  bind_axis(m);
  bind_blocks(m);
}

}  // namespace antisway::bindings
