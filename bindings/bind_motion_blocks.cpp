// Bindings of the PLCopen motion blocks (control/motion_blocks.hpp): an axis of the reference
// and the blocks MC_MoveAbsolute, MC_MoveVelocity and MC_Stop with their outputs, called once per
// cycle as a PLC program calls them (the Python module antisway.operator re-exports them).
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>

#include <string>

#include "antisway/control/motion_blocks.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::Arg;
using py_convert::instance_arg;
using py_convert::int_arg;
using py_convert::real_arg;

constexpr const char* kAxisDoc = R"doc(One trolley axis of the reference, commanded by the motion blocks.

Parameters
----------
limits : ReferenceLimits
    Its component `component` gives the axis' velocity, acceleration and jerk limits (finite, > 0).
component : int
    0: x (trolley), 1: y (bridge).
start : float, optional
    The position it rests at from t0 [m] (default 0).
t0 : float, optional
    [s] (default 0).

Raises
------
ConfigError
    A limit that is not finite and > 0 (the message names it).
)doc";

constexpr const char* kCallDoc = R"doc(

Call it once per cycle, before MotionAxis.sample(t) of that cycle; it acts on the rising edge
of execute, and a later block on the same axis takes over (this one then reports
command_aborted).

Returns
-------
McOutputs
    done (in_velocity for MC_MoveVelocity), busy, active, command_aborted, error, error_id.
)doc";

std::string call_doc(const char* head, const char* params) {
  return std::string(head) + "\n\nParameters\n----------\naxis : MotionAxis\n    The axis it commands.\n"
                             "execute : bool\n    Execute.\n" + params + "t : float\n    The cycle's time [s]." + kCallDoc;
}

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
  py::class_<MotionAxis>(m, "MotionAxis", kAxisDoc)
      .def(py::init([](const py::object& limits, const py::object& component, const Arg<double>& start,
                       const Arg<double>& t0) {
        return MotionAxis(instance_arg<ReferenceLimits>(limits, "MotionAxis: limits", "a ReferenceLimits"),
                          static_cast<int>(int_arg(component, "MotionAxis: component", 0, 1)),
                          real_arg(start.obj, "MotionAxis: start"), real_arg(t0.obj, "MotionAxis: t0"));
      }), py::arg("limits"), py::arg("component"), py::arg("start") = 0.0, py::arg("t0") = 0.0)
      .def("sample", [](MotionAxis& a, const Arg<double>& t) {
        const MotionAxis::Sample s = a.sample(real_arg(t.obj, "MotionAxis.sample: t"));
        return py::make_tuple(s.pos, s.vel, s.acc);
      }, py::arg("t"),
           "The axis at time t, once per cycle after its blocks.\n\nParameters\n----------\nt : float\n"
           "    [s], non-decreasing.\n\nReturns\n-------\ntuple of float\n    (position [m], velocity [m/s], "
           "acceleration [m/s^2]).")
      .def_property_readonly("max_velocity", &MotionAxis::max_velocity, "The axis' velocity limit [m/s].")
      .def_property_readonly("max_acceleration", &MotionAxis::max_acceleration, "The axis' acceleration limit [m/s^2].")
      .def_property_readonly("max_jerk", &MotionAxis::max_jerk, "The axis' jerk limit [m/s^3].");
}

void bind_blocks(py::module_& m) {
  py::class_<McMoveAbsolute>(m, "McMoveAbsolute", "MC_MoveAbsolute: automatic positioning of an axis to a goal.")
      .def(py::init<>())
      .def("__call__", [](McMoveAbsolute& b, MotionAxis& axis, bool execute, const Arg<double>& position,
                          const Arg<double>& velocity, const Arg<double>& acceleration, const Arg<double>& jerk,
                          const Arg<double>& t) {
        return b.call(axis, execute, real_arg(position.obj, "McMoveAbsolute: position"),
                      real_arg(velocity.obj, "McMoveAbsolute: velocity"),
                      real_arg(acceleration.obj, "McMoveAbsolute: acceleration"), real_arg(jerk.obj, "McMoveAbsolute: jerk"),
                      real_arg(t.obj, "McMoveAbsolute: t"));
      }, py::arg("axis"), py::arg("execute"), py::arg("position"), py::arg("velocity"), py::arg("acceleration"),
           py::arg("jerk"), py::arg("t"),
           call_doc("One cycle of MC_MoveAbsolute.", "position : float\n    [m].\nvelocity : float\n    [m/s].\n"
                    "acceleration : float\n    [m/s^2].\njerk : float\n    [m/s^3], the peaks of the move within them.\n").c_str())
      .def_property_readonly("outputs", &McMoveAbsolute::outputs, "The outputs of the last call (McOutputs).");
  py::class_<McMoveVelocity>(m, "McMoveVelocity", "MC_MoveVelocity: the axis at a speed (manual assist).")
      .def(py::init<>())
      .def("__call__", [](McMoveVelocity& b, MotionAxis& axis, bool execute, const Arg<double>& velocity,
                          const Arg<double>& t) {
        return b.call(axis, execute, real_arg(velocity.obj, "McMoveVelocity: velocity"), real_arg(t.obj, "McMoveVelocity: t"));
      }, py::arg("axis"), py::arg("execute"), py::arg("velocity"), py::arg("t"),
           call_doc("One cycle of MC_MoveVelocity (the axis' acceleration and jerk).",
                    "velocity : float\n    [m/s], signed.\n").c_str())
      .def_property_readonly("outputs", &McMoveVelocity::outputs, "The outputs of the last call (McOutputs).");
  py::class_<McStop>(m, "McStop", "MC_Stop: a controlled stop of the axis; it holds the axis while Execute is TRUE.")
      .def(py::init<>())
      .def("__call__", [](McStop& b, MotionAxis& axis, bool execute, const Arg<double>& t) {
        return b.call(axis, execute, real_arg(t.obj, "McStop: t"));
      }, py::arg("axis"), py::arg("execute"), py::arg("t"), call_doc("One cycle of MC_Stop.", "").c_str())
      .def_property_readonly("outputs", &McStop::outputs, "The outputs of the last call (McOutputs).");
}

}  // namespace

void bind_operator_motion_blocks(py::module_& m) {
  bind_outputs(m);
  bind_axis(m);
  bind_blocks(m);
}

}  // namespace antisway::bindings
