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
#include "antisway_docstrings.hpp"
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
  cls.def(py::init([](const py::object& config, const py::object& crane) {
        return SwayFilter(instance_arg<SwayFilterConfig>(config, "SwayFilter: config", "a SwayFilterConfig"),
                          instance_arg<CraneParams>(crane, "SwayFilter: crane", "a CraneParams"));
      }), py::arg("config"), py::arg("crane"))
      .def("update", &update, py::arg("speed"), py::arg("t"), py::arg("rope_length") = py::none(),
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
