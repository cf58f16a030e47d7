// SimulationSummary: how one closed-loop run ended, an immutable value that _simulate returns
// beside its log (and a saved result file reads back, from_dict).
#include <pybind11/pybind11.h>

#include <cstring>
#include <limits>
#include <string>

#include "antisway/sim/simulation.hpp"
#include "convert.hpp"
#include "run_summary.hpp"
#include "value_type.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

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

}  // namespace antisway::bindings
