// Bindings of the PLCopen motion blocks (control/motion_blocks.hpp): an axis of the reference
// and the blocks MC_MoveAbsolute, MC_MoveVelocity and MC_Stop with their outputs, called once per
// cycle as a PLC program calls them (the Python module antisway.operator re-exports them).
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>

#include <string>

#include "antisway/control/motion_blocks.hpp"
#include "antisway_docstrings.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::Arg;
using py_convert::instance_arg;
using py_convert::int_arg;
using py_convert::real_arg;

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
           doc::McMoveAbsolute_call)
      .def_property_readonly("outputs", &McMoveAbsolute::outputs, "The outputs of the last call (McOutputs).");
  py::class_<McMoveVelocity>(m, "McMoveVelocity", "MC_MoveVelocity: the axis at a speed (manual assist).")
      .def(py::init<>())
      .def("__call__", [](McMoveVelocity& b, MotionAxis& axis, bool execute, const Arg<double>& velocity,
                          const Arg<double>& t) {
        return b.call(axis, execute, real_arg(velocity.obj, "McMoveVelocity: velocity"), real_arg(t.obj, "McMoveVelocity: t"));
      }, py::arg("axis"), py::arg("execute"), py::arg("velocity"), py::arg("t"),
           doc::McMoveVelocity_call)
      .def_property_readonly("outputs", &McMoveVelocity::outputs, "The outputs of the last call (McOutputs).");
  py::class_<McStop>(m, "McStop", "MC_Stop: a controlled stop of the axis; it holds the axis while Execute is TRUE.")
      .def(py::init<>())
      .def("__call__", [](McStop& b, MotionAxis& axis, bool execute, const Arg<double>& t) {
        return b.call(axis, execute, real_arg(t.obj, "McStop: t"));
      }, py::arg("axis"), py::arg("execute"), py::arg("t"), doc::McStop_call)
      .def_property_readonly("outputs", &McStop::outputs, "The outputs of the last call (McOutputs).");
}

}  // namespace

void bind_operator_motion_blocks(py::module_& m) {
  bind_outputs(m);
  bind_axis(m);
  bind_blocks(m);
}

}  // namespace antisway::bindings
