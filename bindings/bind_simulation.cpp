// Bindings of the closed-loop simulator: Move, SimulationConfig (their children come from
// antisway/config_tree.hpp) and _simulate. The log is a set
// of numpy arrays allocated here with the GIL held; the loop then runs in C++ and writes straight
// into them, so the result is never copied. For the built-in controllers the GIL is released
// around the loop; a controller written in Python (python_controller.hpp) runs with it held.
#include <pybind11/numpy.h>
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "antisway/control/controller.hpp"
#include "antisway/model/disturbance.hpp"
#include "antisway/sim/simulation.hpp"
#include "convert.hpp"
#include "fields.hpp"
#include "python_controller.hpp"

namespace py = pybind11;


namespace antisway::bindings {

namespace {

using py_convert::instance_arg;
using py_convert::real_arg;

// Ctrl-C during a run: every kInterruptPollSamples samples the loop takes the GIL for a moment
// and lets Python run its signal handlers; an exception they raise (KeyboardInterrupt) stops the
// run and is raised once the GIL is back.
struct SignalPoll {
  std::optional<py::error_already_set> error;
  static bool poll(void* self) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() == 0) return false;
    static_cast<SignalPoll*>(self)->error.emplace();  // takes the pending exception
    return true;
  }
};

template <class T>
py::array_t<T> new_array(std::int64_t rows, int cols) {
  if (cols == 1) return py::array_t<T>(static_cast<py::ssize_t>(rows));
  return py::array_t<T>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
}


py::dict run(const py_convert::Arg<SimulationConfig>& config_arg, const py::object& controller_arg,
             const py_convert::Arg<std::optional<double>>& period) {
  const py::object& period_arg = period.obj;
  const SimulationConfig& cfg =
      instance_arg<SimulationConfig>(config_arg.obj, "_simulate: config", "a SimulationConfig");
  Controller* controller = nullptr;
  PythonLaw* law = nullptr;  // set for a controller written in Python
  std::unique_ptr<ObjectController> adapter;
  const void* busy_key = nullptr;
  if (py::isinstance<Controller>(controller_arg)) {
    controller = &controller_arg.cast<Controller&>();
    if (auto* pc = dynamic_cast<PyController*>(controller)) law = &pc->law();
    if (!period_arg.is_none()) {
      const double p = real_arg(period_arg, "_simulate: period");
      if (!(p == controller->period()))
        throw py::value_error("_simulate: period (" + std::string(py::repr(py::float_(p))) +
                              ") differs from the controller's own period (" +
                              std::string(py::repr(py::float_(controller->period()))) + "); leave it None");
    }
    busy_key = controller;
  } else {
    if (controller_arg.is_none() || !py::hasattr(controller_arg, "update") ||
        !PyCallable_Check(controller_arg.attr("update").ptr()))
      throw py::value_error("_simulate: controller must be a Controller (AsmcTde, SmcSac, TdeLqr, a subclass) or an "
                            "object with a method update(q, qd, reference, t), got " +
                            (controller_arg.is_none() ? std::string("None") : py_convert::type_name(controller_arg)));
    py::object p = period_arg;
    if (p.is_none()) p = py::getattr(controller_arg, "period", py::none());
    if (p.is_none())
      throw py::value_error("_simulate: period is required for a controller that is not a Controller (pass "
                            "period=T or give the object a `period` attribute)");
    adapter = std::make_unique<ObjectController>(controller_arg, real_arg(p, "_simulate: period"));
    controller = adapter.get();
    law = &adapter->law();
    busy_key = controller_arg.ptr();
  }
  // Checked before anything is allocated, so a bad duration cannot ask for a huge log.
  LogView probe;
  probe.capacity = kMaxSamples;
  throw_if(check_simulation(cfg, *controller, probe, false));  // simulate() builds the estimator
  const double T = controller->period();
  const std::int64_t n = cfg.num_samples(T);

  auto t = new_array<double>(n, 1), q = new_array<double>(n, 6), qd = new_array<double>(n, 6),
       q_ref = new_array<double>(n, 2), qd_ref = new_array<double>(n, 2), qdd_ref = new_array<double>(n, 2),
       force = new_array<double>(n, 2), s = new_array<double>(n, 2), e = new_array<double>(n, 2),
       f_hat = new_array<double>(n, 2), dist = new_array<double>(n, 6), qdd = new_array<double>(n, 6);
  auto status = new_array<std::uint8_t>(n, 1), fault = new_array<std::uint8_t>(n, 1);
  // The sensing signals only when there is sensing to log (the ideal chain would copy q, qd, force).
  const bool sensing = cfg.estimated() || !cfg.actuator.ideal();
  const std::int64_t ns = sensing ? n : 0;
  auto reading = new_array<double>(ns, 6), q_est = new_array<double>(ns, 6), qd_est = new_array<double>(ns, 6),
       applied = new_array<double>(ns, 2);
  auto est_status = new_array<std::uint8_t>(ns, 1);
  LogView v;
  v.capacity = n;
  v.t = t.mutable_data();
  v.q = q.mutable_data();
  v.qd = qd.mutable_data();
  v.q_ref = q_ref.mutable_data();
  v.qd_ref = qd_ref.mutable_data();
  v.qdd_ref = qdd_ref.mutable_data();
  v.force = force.mutable_data();
  v.s = s.mutable_data();
  v.e = e.mutable_data();
  v.f_hat = f_hat.mutable_data();
  v.disturbance = dist.mutable_data();
  v.qdd = qdd.mutable_data();
  v.status = status.mutable_data();
  v.fault = fault.mutable_data();
  if (sensing) {
    v.reading = reading.mutable_data();
    v.q_est = q_est.mutable_data();
    v.qd_est = qd_est.mutable_data();
    v.applied = applied.mutable_data();
    v.estimator_status = est_status.mutable_data();
  }
  throw_if(check_simulation(cfg, *controller, v, false));

  SimulationSummary sum;
  SignalPoll signals;
  {
    const py_convert::BusyScope busy(busy_key, "_simulate");  // GIL held here and at its end
    const InterruptPoll poll{&SignalPoll::poll, &signals};
    if (law) {
      sum = simulate(cfg, *controller, v, poll);  // calls back into Python: the GIL stays held
    } else {
      py::gil_scoped_release release;
      sum = simulate(cfg, *controller, v, poll);
    }
  }
  if (signals.error) throw std::move(*signals.error);  // KeyboardInterrupt: the partial log is dropped
  if (law) law->rethrow_if_failed();  // the Python update's exception, which ended the run
  // Rows after a divergence were never written: NaN, not uninitialised memory.
  for (std::int64_t k = sum.samples; k < n; ++k) {
    for (double* a : {v.t}) a[k] = std::numeric_limits<double>::quiet_NaN();
    for (double* a : {v.q, v.qd, v.disturbance, v.qdd})
      for (int i = 0; i < 6; ++i) a[6 * k + i] = std::numeric_limits<double>::quiet_NaN();
    for (double* a : {v.q_ref, v.qd_ref, v.qdd_ref, v.force, v.s, v.e, v.f_hat})
      for (int i = 0; i < 2; ++i) a[2 * k + i] = std::numeric_limits<double>::quiet_NaN();
    v.status[k] = 0;
    v.fault[k] = 0;
    if (!sensing) continue;
    for (double* a : {v.reading, v.q_est, v.qd_est})
      for (int i = 0; i < 6; ++i) a[6 * k + i] = std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < 2; ++i) v.applied[2 * k + i] = std::numeric_limits<double>::quiet_NaN();
    v.estimator_status[k] = 0;
  }
  py::dict arrays;
  arrays["t"] = t;
  arrays["q"] = q;
  arrays["qd"] = qd;
  arrays["q_ref"] = q_ref;
  arrays["qd_ref"] = qd_ref;
  arrays["qdd_ref"] = qdd_ref;
  arrays["force"] = force;
  arrays["s"] = s;
  arrays["e"] = e;
  arrays["f_hat"] = f_hat;
  arrays["disturbance"] = dist;
  arrays["qdd"] = qdd;
  arrays["status"] = status;
  arrays["fault"] = fault;
  if (sensing) {
    arrays["reading"] = reading;
    arrays["q_est"] = q_est;
    arrays["qd_est"] = qd_est;
    arrays["applied"] = applied;
    arrays["estimator_status"] = est_status;
  }
  py::dict out;
  out["arrays"] = arrays;
  out["samples"] = sum.samples;
  out["status"] = sum.status;
  out["reason"] = std::string(sum.reason);
  out["t_end"] = sum.t_end;
  out["faulty_samples"] = sum.faulty_samples;
  out["saturated_samples"] = sum.saturated_samples;
  out["moves_applied"] = sum.moves_applied;
  out["moves_limited"] = sum.moves_limited;
  out["dropped_readings"] = sum.dropped_readings;
  out["estimator_coasting"] = sum.estimator_coasting;
  out["estimator_faults"] = sum.estimator_faults;
  out["actuator_limited"] = sum.actuator_limited;
  out["period"] = T;
  return out;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::native_enum<SimulationStatus>(m, "SimulationStatus", "enum.IntEnum", "How a closed-loop run ended.")
      .value("COMPLETED", SimulationStatus::kCompleted, "The whole duration was simulated.")
      .value("DIVERGED", SimulationStatus::kDiverged, "A non-finite state or an angle beyond divergence_angle.")
      .value("PLANT_FAILURE", SimulationStatus::kPlantFailure, "The dynamics could not be solved (singular mass matrix).")
      .value("INTERRUPTED", SimulationStatus::kInterrupted, "Stopped by the interrupt poll (e.g. Ctrl-C).")
      .finalize();

  bind_fields<Move>(m, {[] { return Move{}; },
                        "From the reference's state then (continuous position, velocity and acceleration), a quintic\n"
                        "move to goal taking duration per axis."});
  bind_fields<SimulationConfig>(m, {[] { return SimulationConfig{}; },
                                    "The control period is the controller's own (controller.period): _simulate(config, controller)\n"
                                    "samples it at t_k = k T, k = 0 .. round(duration / T)."})
      .def("check_sensing", [](const SimulationConfig& c, const py_convert::Arg<double>& T_arg) {
        const double T = real_arg(T_arg.obj, "SimulationConfig.check_sensing: T");
        if (!Range::positive().contains(T)) throw py::value_error("SimulationConfig.check_sensing: T must be > 0 and finite");
        throw_if(check_sensing(c, T));
      }, py::arg("T"), R"doc(Check the sensing chain at control period T (the simulator checks it again).

Parameters
----------
T : float
    Control period [s], > 0 and finite.

Raises
------
ConfigError
    A sensor latency or period, or the drive's dead time, that is not whole control periods, or
    an estimator that cannot be built on these sensors (naming the field and the rule).
ValueError
    If T is not > 0 and finite.
)doc")
      .def("num_samples", [](const SimulationConfig& c, const py_convert::Arg<double>& T_arg) {
        const double T = real_arg(T_arg.obj, "SimulationConfig.num_samples: T");
        if (!Range::positive().contains(T)) throw py::value_error("SimulationConfig.num_samples: T must be > 0 and finite");
        return c.num_samples(T);
      }, py::arg("T"), R"doc(Return the number of control samples of a run at period T.

Parameters
----------
T : float
    Control period [s], > 0 and finite.

Returns
-------
int
    round(duration / T) + 1.

Raises
------
ValueError
    If T is not > 0 and finite.
)doc");

  m.def("_simulate", &run, py::arg("config"), py::arg("controller"), py::arg("period") = py::none(),
        R"doc(Run the closed loop in C++; use antisway.simulate() instead.

The controller is reset and then sampled at t_k = k T, T its period; the reference generator
is fed config.moves; the plant is integrated by RK4 with config.substeps steps per period, the
force held over each period. The GIL is released for the built-in controllers.

Parameters
----------
config : SimulationConfig
    The run.
controller : Controller or object
    AsmcTde, SmcSac, TdeLqr, a Python subclass of Controller, or any object with a method
    update(q, qd, reference, t) returning the force [Fx, Fy] [N] (a length-2 sequence, or a
    dict with key "force") and optionally reset(). Python controllers run with the GIL held,
    behind the fault policy of the built-in ones (FaultPolicy() for a plain object): a
    non-finite or wrongly shaped force holds the last force, then latches zero force.
period : float, optional
    The control period [s] of a plain object (else its `period` attribute is used); for a
    Controller it must be None or equal to controller.period (default None).

Returns
-------
dict
    arrays : dict of numpy.ndarray
        One row per control sample k: t (n,) [s]; q, qd (n, 6); q_ref, qd_ref, qdd_ref, force,
        s, e, f_hat (n, 2); disturbance (n, 6), D(t_k); qdd (n, 6), the true plant acceleration
        under the applied force; status, fault (n,), uint8 codes of ControlStatus and
        MeasurementFault. q, qd are the true plant state. When the sensing is not ideal
        (config.estimator.kind not 'truth', or config.actuator not ideal) also: reading (n, 6),
        the sensors' readings (NaN: dropped or not measured); q_est, qd_est (n, 6), what the
        controller was given; applied (n, 2), the drive's force over the first RK4 step;
        estimator_status (n,), uint8 EstimatorStatus codes.
    samples : int
        Rows written (fewer than the arrays hold if the run stopped early).
    status : SimulationStatus
        How the run ended.
    reason : str
        Why it stopped early (empty when completed).
    t_end : float
        Time of the last row [s].
    faulty_samples : int
        Rows whose controller status was neither OK nor SATURATED.
    saturated_samples : int
        Rows whose force was clipped.
    moves_applied : int
        Moves given to the reference generator.
    moves_limited : int
        Of those, derived durations that could not meet a limit.
    dropped_readings : int
        Sensor samples that read NaN (all channels).
    estimator_coasting, estimator_faults : int
        Rows whose EstimatorStatus was COASTING, FAULT.
    actuator_limited : int
        RK4 steps in which a drive limit (force, rate, speed) acted.
    period : float
        The control period T of the run [s].

Raises
------
ConfigError
    If the configuration does not fit the controller's period (e.g. more than
    limits()['max_samples'] samples) or the controller's period is not > 0 and finite.
ValueError
    If an argument has the wrong type, or period is missing for a plain object.
Exception
    Whatever the update (or reset) of a Python controller raised: the run ends at that sample.
)doc");
}

}  // namespace antisway::bindings
