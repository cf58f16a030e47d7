// Binding of the closed-loop run: _simulate, its log (RunLog) and how it ended
// (SimulationSummary, also read back from a saved result file by from_dict). The log is a set of
// numpy arrays allocated here with the GIL held; the loop then runs in C++ and writes straight
// into them, so the result is never copied. For the built-in controllers the GIL is released
// around the loop; a controller written in Python (python_controller.hpp) runs with it held.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "antisway/control/controller.hpp"
#include "antisway/sim/simulation.hpp"
#include "convert.hpp"
#include "python_controller.hpp"
#include "value_type.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

// The summary of one run with its control period: SimulationSummary in Python.
struct RunSummary {
  SimulationSummary summary;
  double period = std::numeric_limits<double>::quiet_NaN();
};

constexpr const char* kSummaryDoc = R"doc(How one closed-loop run ended, immutable: what _simulate returns beside the log.)doc";

using Count = std::int64_t SimulationSummary::*;
struct CountField {
  const char* name;
  Count member;
  const char* doc;
};
constexpr CountField kCounts[] = {
    {"faulty_samples", &SimulationSummary::faulty_samples,
     "Rows whose controller status was neither OK nor SATURATED."},
    {"saturated_samples", &SimulationSummary::saturated_samples, "Rows whose force was clipped."},
    {"moves_applied", &SimulationSummary::moves_applied, "Moves given to the reference generator."},
    {"moves_limited", &SimulationSummary::moves_limited,
     "Of the moves, derived durations that could not meet a limit."},
    {"dropped_readings", &SimulationSummary::dropped_readings, "Sensor samples that read NaN (all channels)."},
    {"estimator_coasting", &SimulationSummary::estimator_coasting, "Rows whose EstimatorStatus was COASTING."},
    {"estimator_faults", &SimulationSummary::estimator_faults, "Rows whose EstimatorStatus was FAULT."},
    {"actuator_limited", &SimulationSummary::actuator_limited,
     "RK4 steps in which a drive limit (force, rate, speed) acted."},
    {"holding_samples", &SimulationSummary::holding_samples,
     "Of the faulty rows, those whose controller status was HOLDING_FORCE."},
    {"fault_latched_samples", &SimulationSummary::fault_latched_samples,
     "Of the faulty rows, those whose controller status was FAULT."},
    {"hoist_moves_refused", &SimulationSummary::hoist_moves_refused,
     "Rope-length goals the hoist reference refused (they would leave the rope range)."},
    {"hoist_limited", &SimulationSummary::hoist_limited,
     "RK4 steps in which a hoist drive limit (force, rate, speed) acted."},
    {"brake_slips", &SimulationSummary::brake_slips, "RK4 steps in which the hoist's brake slipped."},
    {"operator_commands_applied", &SimulationSummary::operator_commands_applied, "Operator commands applied."},
    {"commands_ignored", &SimulationSummary::commands_ignored,
     "Moves and operator commands ignored after an emergency stop or the fault reaction's stop."},
    {"controller_rearms", &SimulationSummary::controller_rearms,
     "Times a latched controller was re-armed during the fault reaction's stop."},
};

std::vector<ValueField> summary_fields() {
  std::vector<ValueField> f = {
      value_field<RunSummary>("samples", "Rows written.", [](const RunSummary& r) { return r.summary.samples; }),
      value_field<RunSummary>("status", "How the run ended.", [](const RunSummary& r) { return r.summary.status; }),
      value_field<RunSummary>("reason", "Why the run stopped early, or which faults it had (empty when completed).",
                              [](const RunSummary& r) { return std::string(r.summary.reason); }),
      value_field<RunSummary>("t_end", "Time of the last row [s].", [](const RunSummary& r) { return r.summary.t_end; }),
  };
  for (const CountField& c : kCounts)
    f.push_back(value_field<RunSummary>(c.name, c.doc, [m = c.member](const RunSummary& r) { return r.summary.*m; }));
  f.push_back(value_field<RunSummary>("fault_latched_at", "Time of the first row whose controller status was FAULT [s] "
                                      "(NaN if none).",
                                      [](const RunSummary& r) { return r.summary.fault_latched_at; }));
  f.push_back(value_field<RunSummary>("stop_at", "Time of the run's first stop (operator, emergency or fault "
                                      "reaction) [s] (NaN if none).",
                                      [](const RunSummary& r) { return r.summary.stop_at; }));
  f.push_back(value_field<RunSummary>("stop_kind", "How the first stop came: 'none', 'operator stop', 'emergency "
                                      "stop' or 'fault reaction'.",
                                      [](const RunSummary& r) { return std::string(to_string(r.summary.stop_kind)); }));
  f.push_back(value_field<RunSummary>("period", "The control period T of the run [s].",
                                      [](const RunSummary& r) { return r.period; }));
  return f;
}

// A stop kind by its to_string() name.
StopKind stop_kind_named(const std::string& v, const std::string& name) {
  for (StopKind k : {StopKind::kNone, StopKind::kOperator, StopKind::kEmergency, StopKind::kFault})
    if (v == to_string(k)) return k;
  throw py::value_error(name + " must be 'none', 'operator stop', 'emergency stop' or 'fault reaction', got '" + v + "'");
}

// From to_dict()'s keys; a key left out keeps its default (0, COMPLETED, '', NaN times), an
// unknown one is refused.
RunSummary summary_from_dict(const py::dict& d) {
  using py_convert::int_arg;
  constexpr long long kMax = std::numeric_limits<long long>::max();
  RunSummary r;
  SimulationSummary& s = r.summary;
  for (const auto& [key, value] : d) {
    const std::string k = py::str(key), name = "SimulationSummary." + k;
    if (k == "samples") s.samples = int_arg(value, name, 0, kMax);
    else if (k == "status") s.status = static_cast<SimulationStatus>(
        int_arg(value, name, 0, static_cast<long long>(SimulationStatus::kCompletedWithFaults)));
    else if (k == "t_end") s.t_end = py_convert::real_arg(value, name);
    else if (k == "period") r.period = py_convert::real_arg(value, name);
    else if (k == "fault_latched_at") s.fault_latched_at = py_convert::real_arg(value, name);
    else if (k == "stop_at") s.stop_at = py_convert::real_arg(value, name);
    else if (k == "stop_kind") s.stop_kind = stop_kind_named(py_convert::string_arg(value, name, "a str"), name);
    else if (k == "reason")
      std::strncpy(s.reason, py_convert::string_arg(value, name, "a str").c_str(), sizeof(s.reason) - 1);
    else {
      bool known = false;
      for (const CountField& c : kCounts)
        if (k == c.name) s.*c.member = int_arg(value, name, 0, kMax), known = true;
      if (!known) throw py::value_error("SimulationSummary: unknown key " + py_convert::repr_of(key));
    }
  }
  return r;
}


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
#define ANTISWAY_LOG_ALLOCATE(name, type, width, group, ...)                                           \
  if (LogGroup::group == LogGroup::kAlways || (LogGroup::group == LogGroup::kSensing && sensing) || \
      (LogGroup::group == LogGroup::kHoist && hoisting)) {                                         \
    auto a = new_array<type>(n, width);                                                            \
    v.name = a.mutable_data();                                                                     \
    arrays[#name] = std::move(a);                                                                  \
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

// What _simulate returns: one numpy array per logged signal (the arrays the loop wrote into) and
// the summary. Bound as RunLog, with one property per signal of the log table.
struct RunLog {
  py::dict arrays;
  RunSummary summary;
};

// A RunLog of arrays named after signals of the log table and a SimulationSummary (a result read
// back from a file, or to_dict()'s keys).
RunLog make_run_log(const py::dict& arrays, const RunSummary& summary) {
  for (const auto& item : arrays) {
    const std::string name = py::str(item.first);
    const bool known = std::any_of(std::begin(kLogSignals), std::end(kLogSignals),
                                   [&](const LogSignal& s) { return name == s.name; });
    if (!known) throw py::value_error("RunLog: arrays['" + name + "'] is not a signal of log_signals()");
    if (!py::isinstance<py::array>(item.second))
      throw py::type_error("RunLog: arrays['" + name + "'] must be a numpy.ndarray, got " +
                           py_convert::type_name(item.second));
  }
  return {arrays, summary};
}

py::dict run_log_dict(const RunLog& log) {
  py::dict d;
  d["arrays"] = log.arrays;
  d["summary"] = log.summary;
  return d;
}

// "doc [unit], shape (n, width); None when not logged" for the property of one signal.
std::string signal_doc(const LogSignal& s) {
  std::string d = std::string(s.doc) + (*s.unit ? std::string(" [") + s.unit + "]" : std::string()) + ", " +
                  (s.byte ? "uint8" : "float64") + " array of shape " +
                  (s.width == 1 ? std::string("(n,)") : "(n, " + std::to_string(s.width) + ")") + ".";
  d[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(d[0])));
  if (s.group == LogGroup::kSensing) d += " None without a sensing chain.";
  if (s.group == LogGroup::kHoist) d += " None for a run without a hoist.";
  return d;
}

constexpr const char* kRunLogDoc = R"doc(The log of one closed-loop run, as _simulate returns it, read-only.

One property per signal of log_signals() (the numpy array the C++ loop wrote into, one row per
control sample; None for a signal of a group the run did not log), the summary, and to_dict()
with the keys arrays and summary (also as log["arrays"], log["summary"]).

Parameters
----------
arrays : dict of numpy.ndarray
    Arrays named after signals of log_signals(), taken as they are (no copy).
summary : SimulationSummary
    How the run ended.

Raises
------
ValueError
    A name that is not a signal of log_signals().
TypeError
    A value that is not a numpy.ndarray, or a summary that is not a SimulationSummary.
)doc";

constexpr const char* kRunLogToDictDoc = R"doc(Return the log as a dict (also the pickle state).

Returns
-------
dict
    arrays (dict of numpy.ndarray, the arrays themselves) and summary (SimulationSummary).
)doc";

void bind_run_log(py::module_& m) {
  py::class_<RunLog> cls(m, "RunLog", kRunLogDoc);
  cls.def(py::init(&make_run_log), py::arg("arrays"), py::arg("summary"),
          "Wrap arrays named after signals of log_signals() and a SimulationSummary (no copy).")
      .def_property_readonly("arrays", [](const RunLog& l) { return l.arrays; },
                             "dict of numpy.ndarray: every logged signal by its name (the same arrays as the properties).")
      .def_property_readonly("summary", [](const RunLog& l) -> const RunSummary& { return l.summary; },
                             "SimulationSummary: how the run ended (samples, status, reason, fault counts, period).")
      .def("to_dict", &run_log_dict, kRunLogToDictDoc)
      .def("__getitem__", [](const RunLog& l, const std::string& key) -> py::object {
        if (key == "arrays") return l.arrays;
        if (key == "summary") return py::cast(l.summary);
        throw py::key_error(key);
      }, py::arg("key"), "to_dict()[key]: 'arrays' or 'summary'.")
      .def("__repr__", [](const RunLog& l) {
        return "RunLog(signals=" + std::string(py::repr(py::list(l.arrays.attr("keys")()))) +
               ", summary=" + std::string(py::repr(py::cast(l.summary))) + ")";
      })
      .def(py::pickle(&run_log_dict, [](const py::dict& d) {
        return make_run_log(d["arrays"].cast<py::dict>(), d["summary"].cast<const RunSummary&>());
      }));
  static std::vector<std::string> docs;  // the properties' docstrings live as long as the module
  docs.reserve(std::size(kLogSignals));
  for (const LogSignal& s : kLogSignals) {
    const std::string name = s.name;
    docs.push_back(signal_doc(s));
    cls.def_property_readonly(s.name, [name](const RunLog& l) -> std::optional<py::array> {
      if (!l.arrays.contains(name)) return std::nullopt;
      return l.arrays[py::str(name)].cast<py::array>();
    }, docs.back().c_str());
  }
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

RunLog run(const py_convert::Arg<SimulationConfig>& config_arg, const py::object& controller_arg,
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
  return RunLog{arrays, RunSummary{sum, T}};
}

constexpr const char* kLogSignalsDoc = R"doc(The signals a run logs, in log order (the C++ table of sim/log_signals.hpp).

Returns
-------
list of dict
    One dict per signal: name (its attribute of RunLog and key of RunLog.arrays), width (values per row),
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
RunLog
    One array per signal of log_signals() (its attribute, and arrays[name]): one row per
    control sample k, shape (n,) for a signal of width 1, else (n, width). The signals of
    group 'sensing' only when the sensing is not ideal (config.estimator.kind not 'truth', or
    config.actuator not ideal), those of group 'hoist' only when the run hoists
    (config.hoists()); the others are None. summary: how the run ended (samples written,
    status, reason, the fault and limit counts, period).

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

void bind_summary(py::module_& m) {
  bind_value<RunSummary>(m, "SimulationSummary", kSummaryDoc, &summary_fields, &summary_from_dict)
      .def_static("from_dict", &summary_from_dict, py::arg("d"), R"doc(Build a summary from to_dict()'s keys.

A key left out keeps its default (0, COMPLETED, '', a NaN period and fault_latched_at).

Parameters
----------
d : dict
    As to_dict() gives it (status as a SimulationStatus or its int).

Returns
-------
SimulationSummary

Raises
------
ValueError
    An unknown key, or a value of the wrong type or range (named).
)doc");
}

void bind_run(py::module_& m) {
  bind_run_log(m);
  m.def("log_signals", &log_signals, kLogSignalsDoc);
  m.def("_simulate", &run, py::arg("config"), py::arg("controller"), py::arg("period") = py::none(),
        kSimulateDoc);
}

}  // namespace antisway::bindings
