// Bindings of the closed-loop simulator's configuration: Move, ReferenceConfig and SimulationConfig (their
// children come from antisway/config_tree.hpp). The run itself, _simulate, is bound in
// bind_run.cpp.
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

using py_convert::real_arg;

namespace {

// The control period argument T of a method `where`: a real number > 0 and finite.
double period_arg(const py_convert::Arg<double>& T_arg, const std::string& where) {
  const double T = real_arg(T_arg.obj, where + ": T");
  if (!Range::positive().contains(T)) throw py::value_error(where + ": T must be > 0 and finite");
  return T;
}

}  // namespace

constexpr const char* kCheckSensingDoc = R"doc(Check the sensing chain at control period T (the simulator checks it again).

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
)doc";

constexpr const char* kCheckTimingDoc = R"doc(Check what a scenario needs of its control period T (the simulator checks it again).

Parameters
----------
T : float
    Control period [s].

Raises
------
ConfigError
    T not > 0 and finite, a duration shorter than T or longer than the sample cap (duration / T),
    or what check_sensing(T) refuses (naming the field and the rule). The budgets of one run into
    one log (RK4 steps, plant step, memory) are the simulator's.
)doc";

constexpr const char* kNumSamplesDoc = R"doc(Return the number of control samples of a run at period T.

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
)doc";

void bind_simulation(py::module_& m) {
  py::native_enum<SimulationStatus>(m, "SimulationStatus", "enum.IntEnum", "How a closed-loop run ended.")
      .value("COMPLETED", SimulationStatus::kCompleted, "The whole duration was simulated.")
      .value("DIVERGED", SimulationStatus::kDiverged, "A non-finite state or an angle beyond divergence_angle.")
      .value("PLANT_FAILURE", SimulationStatus::kPlantFailure, "The dynamics could not be solved (singular mass matrix).")
      .value("INTERRUPTED", SimulationStatus::kInterrupted, "Stopped by the interrupt poll (e.g. Ctrl-C).")
      .value("FAULTED", SimulationStatus::kFaulted, "Simulated to the end, but the controller's fault latched.")
      .value("COMPLETED_WITH_FAULTS", SimulationStatus::kCompletedWithFaults, "Simulated to the end, samples held.")
      .finalize();

  bind_fields<Move>(m, {[] { return Move{}; },
                        "From the reference's state then (continuous position, velocity and acceleration), a quintic\n"
                        "move to goal taking duration per axis."});
  bind_fields<ReferenceConfig>(m, {[] { return ReferenceConfig{}; },
                                   "SimulationConfig.reference: the reference holds at start until the first move; a move\n"
                                   "without a duration derives it within limits."});
  bind_fields<OperatorCommand>(m, {[] { return OperatorCommand{}; },
                                   "At the first control sample t_k >= at: a joystick speed, micro-speed, an inching, the\n"
                                   "mode or a stop; each switch bumpless (from the reference's state then)."});
  bind_fields<OperatorConfig>(m, {[] { return OperatorConfig{}; },
                                  "SimulationConfig.operator: the operator's commands and the reaction to a controller fault."});
  bind_fields<SimulationConfig>(m, {[] { return SimulationConfig{}; },
                                    "The control period is the controller's own (controller.period): _simulate(config, controller)\n"
                                    "samples it at t_k = k T, k = 0 .. round(duration / T)."})
      .def("check_sensing", [](const SimulationConfig& c, const py_convert::Arg<double>& T) {
        throw_if(check_sensing(c, period_arg(T, "SimulationConfig.check_sensing")));
      }, py::arg("T"), kCheckSensingDoc)
      .def("check_timing", [](const SimulationConfig& c, const py_convert::Arg<double>& T_arg) {
        throw_if(check_timing(c, real_arg(T_arg.obj, "SimulationConfig.check_timing: T")));
      }, py::arg("T"), kCheckTimingDoc)
      .def("num_samples", [](const SimulationConfig& c, const py_convert::Arg<double>& T) {
        return c.num_samples(period_arg(T, "SimulationConfig.num_samples"));
      }, py::arg("T"), kNumSamplesDoc);
}

}  // namespace antisway::bindings
