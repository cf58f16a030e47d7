// Binding of the closed-loop run: _simulate. The log is a set of numpy
// arrays allocated here with the GIL held; the loop then runs in C++ and writes straight into
// them, so the result is never copied. For the built-in controllers the GIL is released around
// the loop; a controller written in Python (python_controller.hpp) runs with it held.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>

#include "antisway/control/controller.hpp"
#include "antisway/sim/simulation.hpp"
#include "convert.hpp"
#include "python_controller.hpp"

namespace py = pybind11;

namespace antisway::bindings {

py::object summary_object(const SimulationSummary& s, double period);  // bind_summary.cpp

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

// One numpy array per signal of the log table (the sensing group only when `sensing`, the hoist
// group only when `hoisting`), into `arrays` by the signal's name, and the view the loop writes
// through.
LogView allocate_log(std::int64_t n, bool sensing, bool hoisting, py::dict& arrays) {
  LogView v;
  v.capacity = n;
#define ANTISWAY_LOG_ALLOCATE(name, type, width, group, ...)                                  \
  if (LogGroup::group == LogGroup::kAlways || (LogGroup::group == LogGroup::kSensing && sensing) || \
      (LogGroup::group == LogGroup::kHoist && hoisting)) {                                     \
    auto a = new_array<type>(n, width);                           \
    v.name = a.mutable_data();                                    \
    arrays[#name] = std::move(a);                                 \
  }
  ANTISWAY_LOG_SIGNALS(ANTISWAY_LOG_ALLOCATE)
#undef ANTISWAY_LOG_ALLOCATE
  return v;
}

template <class T>
void blank(T* a, int width, std::int64_t from, std::int64_t n) {
  if (!a) return;
  const T value = std::is_floating_point_v<T> ? std::numeric_limits<T>::quiet_NaN() : T{0};
  std::fill(a + from * width, a + n * width, value);
}

// Rows [from, n) of every allocated signal: NaN, and 0 for the status codes.
void blank_rows(const LogView& v, std::int64_t from, std::int64_t n) {
#define ANTISWAY_LOG_BLANK(name, type, width, ...) blank<type>(v.name, width, from, n);
  ANTISWAY_LOG_SIGNALS(ANTISWAY_LOG_BLANK)
#undef ANTISWAY_LOG_BLANK
}

// The log table as Python sees it: _core.log_signals().
py::list log_signals() {
  py::list out;
  for (const LogSignal& s : kLogSignals) {
    py::dict d;
    d["name"] = s.name;
    d["width"] = s.width;
    d["dtype"] = s.byte ? py::dtype::of<std::uint8_t>().attr("str") : py::dtype::of<double>().attr("str");
    d["group"] = s.group == LogGroup::kAlways ? "always" : s.group == LogGroup::kSensing ? "sensing" : "hoist";
    d["unit"] = s.unit;
    d["columns"] = s.columns;
    d["doc"] = s.doc;
    out.append(std::move(d));
  }
  return out;
}

// The controller a run drives: a Controller (built-in or a Python subclass) as it is, or any
// object with update() behind an ObjectController adapter. `law` is set for a controller
// written in Python (it runs with the GIL held); busy_key marks the object as in use.
struct RunController {
  Controller* controller = nullptr;
  PythonLaw* law = nullptr;
  std::unique_ptr<ObjectController> adapter;
  const void* busy_key = nullptr;
};

RunController run_controller(const py::object& controller_arg, const py::object& period_arg) {
  RunController rc;
  if (py::isinstance<Controller>(controller_arg)) {
    rc.controller = &controller_arg.cast<Controller&>();
    if (auto* pc = dynamic_cast<PyController*>(rc.controller)) rc.law = &pc->law();
    if (!period_arg.is_none()) {
      const double p = real_arg(period_arg, "_simulate: period");
      if (!(p == rc.controller->period()))
        throw py::value_error("_simulate: period (" + std::string(py::repr(py::float_(p))) +
                              ") differs from the controller's own period (" +
                              std::string(py::repr(py::float_(rc.controller->period()))) + "); leave it None");
    }
    rc.busy_key = rc.controller;
    return rc;
  }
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
  rc.adapter = std::make_unique<ObjectController>(controller_arg, real_arg(p, "_simulate: period"));
  rc.controller = rc.adapter.get();
  rc.law = &rc.adapter->law();
  rc.busy_key = controller_arg.ptr();
  return rc;
}

py::dict run(const py_convert::Arg<SimulationConfig>& config_arg, const py::object& controller_arg,
             const py_convert::Arg<std::optional<double>>& period) {
  const SimulationConfig& cfg =
      instance_arg<SimulationConfig>(config_arg.obj, "_simulate: config", "a SimulationConfig");
  const RunController rc = run_controller(controller_arg, period.obj);
  Controller* const controller = rc.controller;
  PythonLaw* const law = rc.law;
  const void* const busy_key = rc.busy_key;
  // Checked before anything is allocated, so a bad duration cannot ask for a huge log.
  LogView probe;
  probe.capacity = kMaxSamples;
  throw_if(check_simulation(cfg, *controller, probe, false));  // simulate() builds the estimator
  const double T = controller->period();
  const std::int64_t n = cfg.num_samples(T);

  // The sensing signals only when there is sensing to log (the ideal chain would copy q, qd, force).
  const bool sensing = cfg.estimated() || !cfg.actuator.ideal();
  py::dict arrays;
  const LogView v = allocate_log(n, sensing, cfg.hoists(), arrays);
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
  // Rows after a divergence were never written: NaN (status codes 0), not uninitialised memory.
  blank_rows(v, sum.samples, n);
  py::dict out;
  out["arrays"] = arrays;
  out["summary"] = summary_object(sum, T);
  return out;
}

constexpr const char* kLogSignalsDoc = R"doc(The signals a run logs, in log order (the C++ table of sim/log_signals.hpp).

Returns
-------
list of dict
    One dict per signal: name (its key in _simulate's arrays), width (values per row),
    dtype (numpy dtype string, '<f8' or '|u1'), group ('always'; 'sensing': logged only
    with a sensing chain; 'hoist': only by a run with a hoist), unit, columns (the to_pandas() column pattern: '{c}' the
    coordinate, '{i}' the 1-based index; empty: not a column) and doc.
)doc";

constexpr const char* kSimulateDoc = R"doc(Run the closed loop in C++; use antisway.simulate() instead.

The controller is reset and then sampled at t_k = k T, T its period; the reference generator
is fed config.reference.moves; the plant is integrated by RK4 with config.substeps steps per period, the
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
        One entry per signal of log_signals(), by its name: one row per control sample k,
        shape (n,) for a signal of width 1, else (n, width). The signals of group 'sensing'
        only when the sensing is not ideal (config.estimator.kind not 'truth', or
        config.actuator not ideal), those of group 'hoist' only when the run hoists
        (config.hoists()).
    summary : SimulationSummary
        How the run ended: samples written, status, reason, the fault and limit counts, period.

Raises
------
ConfigError
    If the configuration does not fit the controller's period (e.g. more than
    limits()['max_samples'] samples) or the controller's period is not > 0 and finite.
ValueError
    If an argument has the wrong type, or period is missing for a plain object.
Exception
    Whatever the update (or reset) of a Python controller raised: the run ends at that sample.
)doc";

}  // namespace

void bind_run(py::module_& m) {
  m.def("log_signals", &log_signals, kLogSignalsDoc);
  m.def("_simulate", &run, py::arg("config"), py::arg("controller"), py::arg("period") = py::none(),
        kSimulateDoc);
}

}  // namespace antisway::bindings
