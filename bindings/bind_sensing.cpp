// Bindings of the sensing chain: SensorConfig, ActuatorConfig, EstimatorConfig (from their field
// tables), the presets, and StateEstimator for Python hosts: update() one sample, or run() over
// arrays of readings with the GIL released.
#include <pybind11/eigen.h>
#include <pybind11/native_enum.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "antisway/control/estimator.hpp"
#include "antisway/model/actuator.hpp"
#include "antisway/model/sensors.hpp"
#include "antisway_docstrings.hpp"
#include "convert.hpp"
#include "fields.hpp"
#include "value_type.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {


std::vector<ValueField> estimate_fields() {
  return {member_field("q", "Estimated coordinates [x, y, th1, th2, th3, th4] [m, rad].", &Estimate::q),
          member_field("qd", "Estimated rates [m/s, rad/s].", &Estimate::qd),
          member_field("force", "kalman: the unknown force per axis [N]; difference: NaN.", &Estimate::force),
          member_field("status", "OK, COASTING or FAULT (EstimatorStatus).", &Estimate::status),
          member_field("stale", "Bit i set: channel i is stale (no valid sample within max_coast).", &Estimate::stale)};
}

py::dict run_estimator(StateEstimator& est, const py::handle& readings_arg, const py::handle& fresh_arg,
                       const py::handle& forces_arg) {
  const py_convert::DoubleArray readings = py_convert::array_arg(readings_arg, "StateEstimator.run: readings");
  const py_convert::DoubleArray forces = py_convert::array_arg(forces_arg, "StateEstimator.run: forces");
  const std::vector<std::int64_t> fresh = py_convert::integer_array_arg(fresh_arg, "StateEstimator.run: fresh", 0, 63);
  if (readings.ndim() != 2 || readings.shape(1) != 6)
    throw py::value_error("StateEstimator.run: readings must have shape (n, 6), got " + py_convert::shape_of(readings));
  const py::ssize_t n = readings.shape(0);
  if (static_cast<py::ssize_t>(fresh.size()) != n)
    throw py::value_error("StateEstimator.run: fresh must be an array of n = " + std::to_string(n) +
                          " bit masks in [0, 63], got " + std::to_string(fresh.size()));
  if (forces.ndim() != 2 || forces.shape(0) != n || forces.shape(1) != 2)
    throw py::value_error("StateEstimator.run: forces must have shape (" + std::to_string(n) + ", 2), got " +
                          py_convert::shape_of(forces));
  py::array_t<double> q({n, py::ssize_t{6}}), qd({n, py::ssize_t{6}}), force({n, py::ssize_t{2}});
  py::array_t<std::uint8_t> status(n);
  const double* r = readings.data();
  const double* f = forces.data();
  const std::int64_t* fr = fresh.data();
  double *qo = q.mutable_data(), *qdo = qd.mutable_data(), *fo = force.mutable_data();
  std::uint8_t* so = status.mutable_data();
  {
    py::gil_scoped_release release;
    SensorReading reading;
    Estimate e;
    for (py::ssize_t k = 0; k < n; ++k) {
      for (int i = 0; i < 6; ++i) reading.value[i] = r[6 * k + i];
      reading.fresh = static_cast<std::uint8_t>(fr[k]);
      so[k] = static_cast<std::uint8_t>(est.update(reading, Vec2(f[2 * k], f[2 * k + 1]), e));
      for (int i = 0; i < 6; ++i) {
        qo[6 * k + i] = e.q[i];
        qdo[6 * k + i] = e.qd[i];
      }
      fo[2 * k] = e.force[0];
      fo[2 * k + 1] = e.force[1];
    }
  }
  py::dict out;
  out["q"] = q;
  out["qd"] = qd;
  out["force"] = force;
  out["status"] = status;
  return out;
}

}  // namespace

namespace {

constexpr const char* kRunDoc = R"doc(Run update() over arrays of samples (the GIL released).

Parameters
----------
readings : array_like, shape (n, 6)
    Held readings per control sample.
fresh : array_like of uint8, shape (n,)
    Fresh-sample bit masks.
forces : array_like, shape (n, 2)
    The force commanded over the period before each sample [N].

Returns
-------
dict
    q, qd (n, 6), force (n, 2), status (n,) uint8 EstimatorStatus codes.
)doc";


// SensorConfig, ActuatorConfig, EstimatorConfig and their presets.
void bind_sensing_configs(py::module_& m) {
  bind_fields<SensorConfig>(m, {[] { return SensorConfig{}; }, doc::SensorConfig});
  bind_fields<ActuatorConfig>(m, {[] { return ActuatorConfig{}; }, doc::ActuatorConfig});
  bind_fields<EstimatorConfig>(
      m, {[] { return EstimatorConfig{}; }, doc::EstimatorConfig});

  using py_convert::def_checked;
  def_checked(m, "sensor_preset", &sensor_preset, doc::sensor_preset, py::arg("name"));
  m.def("sensor_preset_names", &sensor_preset_names, doc::sensor_preset_names);
  def_checked(m, "crane_sensor_preset", &crane_sensor_preset, doc::crane_sensor_preset, py::arg("name"), py::arg("crane"));
  def_checked(m, "actuator_preset", &actuator_preset, doc::actuator_preset, py::arg("name"));
  m.def("actuator_preset_names", &actuator_preset_names, doc::actuator_preset_names);
}

// EstimatorStatus and StateEstimator.
void bind_state_estimator(py::module_& m) {
  py::native_enum<EstimatorStatus>(m, "EstimatorStatus", "enum.IntEnum", "Result of one estimator update.")
      .value("OK", EstimatorStatus::kOk, "Every expected sample arrived.")
      .value("COASTING", EstimatorStatus::kCoasting, "An expected sample was missing: predicted without it.")
      .value("FAULT", EstimatorStatus::kFault, "A channel is stale beyond max_coast: the estimate is NaN.")
      .finalize();

  bind_value<Estimate>(m, "Estimate", "What one StateEstimator.update() gives, immutable.", &estimate_fields);
  py::class_<StateEstimator> cls(m, "StateEstimator", doc::StateEstimator);
  py_convert::def_init<const EstimatorConfig&, const SensorConfig&, double>(cls, py::arg("config"), py::arg("sensors"),
                                                                           py::arg("T"));
  cls.def("update",
           [](StateEstimator& est, const py::handle& value, const py_convert::Arg<int>& fresh_arg, const py::handle& force) {
             long long fresh = 0;
             try {
               fresh = py_convert::int_arg(fresh_arg.obj, "fresh", 0, 63);
             } catch (const py::value_error&) {
               throw py::value_error("StateEstimator.update: fresh must be a bit mask in [0, 63] (an integer), got " +
                                     py_convert::repr_of(fresh_arg.obj));
             }
             SensorReading r;
             r.value = py_convert::vector_arg<6>(value, "StateEstimator.update: value", false);
             r.fresh = static_cast<std::uint8_t>(fresh);
             Estimate e;
             est.update(r, py_convert::vector_arg<2>(force, "StateEstimator.update: force"), e);
             return e;
           },
           py::arg("value"), py::arg("fresh"), py::arg("force"), doc::StateEstimator_update)
      .def("run", &run_estimator, py::arg("readings"), py::arg("fresh"), py::arg("forces"),
           kRunDoc)
      .def("reset", &StateEstimator::reset, "Forget the history; the next update() starts again.")
      .def("covariance",
           [](const StateEstimator& est, const py_convert::Arg<int>& axis_arg, const py_convert::Arg<int>& phase_arg) {
             const int axis = static_cast<int>(py_convert::int_arg(axis_arg.obj, "StateEstimator.covariance: axis", 0, 1));
             const int phase = static_cast<int>(
                 py_convert::int_arg(phase_arg.obj, "StateEstimator.covariance: phase", 0, est.schedule_length() - 1));
             return est.covariance(axis, phase);  // a numpy copy (pybind11/eigen.h)
           },
           py::arg("axis"), py::arg("phase"),
           doc::StateEstimator_covariance)
      .def_property_readonly("schedule_length", &StateEstimator::schedule_length,
                             "Control periods of the sensors' sampling schedule (the gains' period).")
      .def_property_readonly("period", &StateEstimator::period, "The control period T [s].");
}

}  // namespace

void bind_sensing(py::module_& m) {
  bind_sensing_configs(m);
  bind_state_estimator(m);
}

}  // namespace antisway::bindings
