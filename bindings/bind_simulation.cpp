// Bindings of the closed-loop simulator's configuration: Move and SimulationConfig (the run
// itself, _simulate, is bound in bind_run.cpp).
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

bool same_disturbance(const Disturbance& a, const Disturbance& b);  // bind_disturbance.cpp
void bind_run(py::module_& m);  // bind_run.cpp: _simulate

namespace {

using py_convert::instance_arg;
using py_convert::real_arg;

bool same_move(const Move& a, const Move& b) { return same_fields(a, b); }

Member<SimulationConfig> moves_member() {
  Member<SimulationConfig> m;
  m.name = "moves";
  m.type = "sequence of Move";
  m.doc = "goals for the reference generator, in order of their time (Move, or a dict of its fields)";
  m.set = [](SimulationConfig& c, const py::handle& v) {
    if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v))
      wrong_type("SimulationConfig", "moves", "a sequence of Move", v);
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(v);
    const std::size_t n = seq.size();
    if (n > static_cast<std::size_t>(kMaxMoves))  // before converting anything
      throw ConfigError(ConfigStatus::violation("SimulationConfig", "moves", static_cast<double>(n),
                                                "at most " + std::to_string(kMaxMoves) + " moves"));
    std::vector<Move> moves;
    moves.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      const py::object item = seq[k];
      if (py::isinstance<Move>(item)) moves.push_back(item.cast<Move>());
      else if (py::isinstance<py::dict>(item)) moves.push_back(py::type::of<Move>()(**item).cast<Move>());
      else wrong_type("SimulationConfig", "moves[" + std::to_string(k) + "]", "a Move (or a dict of its fields)", item);
    }
    c.moves = std::move(moves);
  };
  m.get = [](const SimulationConfig& c) -> py::object {
    py::list l;
    for (const Move& mv : c.moves) l.append(py::cast(mv));
    return std::move(l);
  };
  m.equal = [](const SimulationConfig& a, const SimulationConfig& b) {
    if (a.moves.size() != b.moves.size()) return false;
    for (std::size_t k = 0; k < a.moves.size(); ++k)
      if (!same_move(a.moves[k], b.moves[k])) return false;
    return true;
  };
  m.property = [](py::class_<SimulationConfig>& c, const std::string& d) {
    c.def_property_readonly("moves", [](const SimulationConfig& s) { return s.moves; }, d.c_str());
  };
  return m;
}

Vec6& initial_q(SimulationConfig& c) { return c.initial.q; }
Vec6& initial_qd(SimulationConfig& c) { return c.initial.qd; }
Vec2& reference_start(SimulationConfig& c) { return c.reference_start; }

Disturbance disturbance_from_dict(const py::dict& d) {
  py::object obj = py::type::of<Disturbance>().attr("__new__")(py::type::of<Disturbance>());
  obj.attr("__setstate__")(d);
  return obj.cast<Disturbance>();
}

// SimulationConfig's checks name the initial state as C++ has it; Python calls it q0 and qd0.
ConfigStatus python_names(ConfigStatus s) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"initial.qd", "qd0"}, {"initial.q", "q0"}})
    if (s.field.rfind(from, 0) == 0) {
      const std::string field = to + s.field.substr(from.size());
      const std::string old = s.owner + "." + s.field;
      if (s.message.rfind(old, 0) == 0) s.message = s.owner + "." + field + s.message.substr(old.size());
      s.field = field;
      break;
    }
  return s;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::native_enum<SimulationStatus>(m, "SimulationStatus", "enum.IntEnum", "How a closed-loop run ended.")
      .value("COMPLETED", SimulationStatus::kCompleted, "The whole duration was simulated.")
      .value("DIVERGED", SimulationStatus::kDiverged, "A non-finite state or an angle beyond divergence_angle.")
      .value("PLANT_FAILURE", SimulationStatus::kPlantFailure, "The dynamics could not be solved (singular mass matrix).")
      .value("INTERRUPTED", SimulationStatus::kInterrupted, "Stopped by the interrupt poll (e.g. Ctrl-C).")
      .finalize();

  Binding<Move> move;
  move.notes = "From the reference's state then (continuous position, velocity and acceleration), a quintic\n"
               "move to goal taking duration per axis.";
  bind_fields<Move>(m, std::move(move));

  Binding<SimulationConfig> sim;
  sim.members = {
      nested_member<SimulationConfig, CraneParams, &SimulationConfig::plant>(
          "plant", "CraneParams", "the true plant (may differ from the controller's nominal one)"),
      vector_member<SimulationConfig, 6>("q0", "initial coordinates [x, y, th1, th2, th3, th4] [m, m, rad x 4], finite, "
                                         "angles below divergence_angle", &initial_q),
      vector_member<SimulationConfig, 6>("qd0", "initial rates [m/s, m/s, rad/s x 4], finite", &initial_qd),
      nested_member<SimulationConfig, Disturbance, &SimulationConfig::disturbance>(
          "disturbance", "Disturbance", "external disturbance D(t) (a dict is read as Disturbance.to_dict() gives it)",
          &same_disturbance, &disturbance_from_dict),
      vector_member<SimulationConfig, 2>("reference_start", "the reference holds here until the first move [m], finite",
                                         &reference_start),
      moves_member(),
      nested_member<SimulationConfig, ReferenceLimits, &SimulationConfig::reference_limits>(
          "reference_limits", "ReferenceLimits", "limits for the moves whose duration is derived"),
      nested_member<SimulationConfig, SensorConfig, &SimulationConfig::sensors>(
          "sensors", "SensorConfig", "what the sensors read of the plant (default: ideal)"),
      nested_member<SimulationConfig, EstimatorConfig, &SimulationConfig::estimator>(
          "estimator", "EstimatorConfig", "what turns the readings into the controller's q, qd (default: truth)"),
      nested_member<SimulationConfig, ActuatorConfig, &SimulationConfig::actuator>(
          "actuator", "ActuatorConfig", "what the drives make of the command (default: ideal)"),
  };
  sim.rename = &python_names;
  sim.notes = "The control period is the controller's own (controller.period): _simulate(config, controller)\n"
              "samples it at t_k = k T, k = 0 .. round(duration / T).";
  bind_fields<SimulationConfig>(m, std::move(sim))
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

  bind_run(m);
}

}  // namespace antisway::bindings
