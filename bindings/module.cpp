// antisway._core: one module, one init function per concept (bind_*.cpp). This file adds what
// they share: the version, ConfigError (the Python face of antisway::ConfigError) and limits().
// The order of the bind_* calls matters: a class is registered before the signatures that name
// it (configurations, then the model, the reference, the controllers, the simulator).
#include <pybind11/eval.h>
#include <pybind11/pybind11.h>

#include <exception>
#include <string>
#include <vector>

#include "antisway/core/config.hpp"
#include "antisway/sim/simulation.hpp"
#include "antisway/version.hpp"
#include "fields.hpp"
#include "uninitialised.hpp"

namespace py = pybind11;

namespace antisway::bindings {
void bind_configs(py::module_& m);
void bind_model(py::module_& m);
void bind_disturbance(py::module_& m);
void bind_reference(py::module_& m);
void bind_control(py::module_& m);
void bind_lqr(py::module_& m);
void bind_sensing(py::module_& m);
void bind_simulation(py::module_& m);
void bind_summary(py::module_& m);  // in bind_run.cpp
void bind_run(py::module_& m);      // after bind_summary: RunLog holds a SimulationSummary
void bind_design(py::module_& m);
void bind_hoist(py::module_& m);
void bind_hoist_records(py::module_& m);
void bind_envelope_records(py::module_& m);
void bind_operator(py::module_& m);

namespace {

// Defined in Python so that it is an ordinary exception class (pickles, subclasses ValueError,
// carries its attributes); created once and kept for the life of the process.
constexpr const char* kConfigErrorSource = R"py(
class ConfigError(ValueError):
    """A configuration value out of range, of the wrong type, or an unknown field.

    Raised by the keyword constructors and replace() of every configuration class and by the
    constructors that take a configuration (the controllers, OnlineReference, _simulate). It is
    a ValueError whose message states the rule, e.g. "CraneParams.m1 must be > 0 and finite
    (got -1)".

    Parameters
    ----------
    message : str
        The message.
    owner : str, optional
        The configuration type, e.g. 'CraneParams' (default '').
    field : str, optional
        The field, with the component for a vector, e.g. 'Gamma[1]' (default '').
    value : float, optional
        The offending value; NaN when it is not a number (default NaN).
    rule : str, optional
        What the field allows, e.g. '> 0 and finite' (default '').

    Attributes
    ----------
    owner, field, value, rule
        As given.
    """

    owner: str
    field: str
    value: float
    rule: str

    def __init__(self, message: str, owner: str = "", field: str = "", value: float = float("nan"),
                 rule: str = "") -> None:
        super().__init__(message)
        self.owner = owner
        self.field = field
        self.value = value
        self.rule = rule

    def __reduce__(self):  # keep the attributes through pickle (multiprocessing, dask)
        return (type(self), (str(self), self.owner, self.field, self.value, self.rule))


ConfigError.__doc__ = __import__("inspect").cleandoc(ConfigError.__doc__)
)py";

PyObject* config_error_type = nullptr;  // a strong reference, never released

// ConfigError (a ValueError with owner, field, value and rule) made in Python, and the
// translator that raises it for a C++ ConfigError.
void bind_config_error(py::module_& m) {
  py::dict ns;
  ns["__name__"] = "antisway._core";
  py::exec(kConfigErrorSource, ns);
  py::object error = ns["ConfigError"];
  config_error_type = error.inc_ref().ptr();
  m.attr("ConfigError") = error;
  py::register_local_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      const ConfigStatus& s = e.status();
      const py::object instance = py::reinterpret_borrow<py::object>(config_error_type)(
          std::string(e.what()), s.owner, s.field, s.value, s.rule);
      PyErr_SetObject(config_error_type, instance.ptr());
    }
  });
}

// limits(): the caps every layer shares, each with its Returns entry.
struct Limit {
  const char* name;
  py::object value;
  const char* doc;
};

std::vector<Limit> shared_limits() {
  const Range substeps = fields<SimulationConfig>().find("substeps")->range;
  return {
      {"max_samples", py::int_(kMaxSamples), "Control samples of one run (kMaxSamples): duration / T must stay below it."},
      {"max_moves", py::int_(kMaxMoves), "Moves of one scenario (kMaxMoves)."},
      {"min_substeps", py::int_(static_cast<long long>(substeps.lo)), "The least SimulationConfig.substeps (its field table)."},
      {"max_substeps", py::int_(static_cast<long long>(substeps.hi)), "The most SimulationConfig.substeps (its field table)."},
      {"max_table_rows", py::int_(kMaxTableRows), "Rows of a table disturbance (kMaxTableRows)."},
      {"log_bytes_per_sample", py::int_(kLogBytesPerSample),
       "Bytes of one logged sample with every signal but the sensing ones (kLogBytesPerSample)."},
      {"sensing_log_bytes_per_sample", py::int_(kSensingLogBytesPerSample),
       "Bytes a sensing chain adds to a logged sample (kSensingLogBytesPerSample)."},
      {"hoist_log_bytes_per_sample", py::int_(kHoistLogBytesPerSample),
       "Bytes a hoist adds to a logged sample (kHoistLogBytesPerSample)."},
      {"max_log_bytes", py::int_(kMaxLogBytes), "The memory budget of the logs held at once (kMaxLogBytes): one run in "
       "the simulator, the runs of one ``antisway run`` together."},
      {"max_plant_steps", py::float_(kMaxPlantSteps), "RK4 steps of one run, (samples - 1) x substeps (kMaxPlantSteps)."},
      {"max_plant_step", py::float_(kMaxPlantStep), "Largest plant step T / substeps, also of Plant.step [s] (kMaxPlantStep)."},
  };
}

// limits() and its docstring, one entry per cap.
void bind_limits(py::module_& m) {
  std::string doc = "Return the caps every layer shares (the C++ core, the Python package, the TOML files).\n\n"
                    "Returns\n-------\ndict\n";
  for (const Limit& l : shared_limits())
    doc += "    " + std::string(l.name) + " : " + std::string(py::str(py::type::of(l.value).attr("__name__"))) + "\n" +
           wrapped(l.doc, "        ");
  m.def("limits", [] {
    py::dict d;
    for (const Limit& l : shared_limits()) d[l.name] = l.value;
    return d;
  }, doc.c_str());
}

}  // namespace
}  // namespace antisway::bindings

PYBIND11_MODULE(_core, m) {
  using namespace antisway;
  using namespace antisway::bindings;
  m.doc() = "C++ core of antisway: crane dynamics, controllers and the closed-loop simulator.";
  m.attr("__version__") = ANTISWAY_VERSION_STRING;

  bind_config_error(m);
  bind_limits(m);

  bind_configs(m);
  bind_model(m);
  bind_disturbance(m);
  bind_reference(m);
  bind_control(m);
  bind_lqr(m);
  bind_sensing(m);
  bind_hoist_records(m);
  bind_envelope_records(m);
  bind_simulation(m);
  bind_summary(m);
  bind_run(m);
  bind_design(m);
  bind_hoist(m);
  bind_operator(m);
  refuse_uninitialised(m);
}
