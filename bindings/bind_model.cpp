// Bindings of the plant: the dynamics functions and Plant (CraneParams is bound with the other
// configurations, bind_config.cpp).
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>

#include "antisway/model/analysis.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/model/integrator.hpp"
#include "antisway/model/params.hpp"
#include "antisway_docstrings.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::Arg;
using py_convert::def_checked;
using py_convert::instance_arg;
using py_convert::real_arg;
using py_convert::to_numpy;
using py_convert::vector_arg;

void raise_for(DynamicsStatus st, const char* where) {
  if (st == DynamicsStatus::kOk) return;
  throw py::value_error(std::string(where) + ": " + to_string(st));
}

using ParamsArg = Arg<CraneParams>;

const CraneParams& params_arg(const ParamsArg& p, const char* where) {
  return instance_arg<CraneParams>(p.obj, std::string(where) + ": params", "a CraneParams");
}

void bind_dynamics_status(py::module_& m) {
  py::native_enum<DynamicsStatus>(m, "DynamicsStatus", "enum.IntEnum", "Outcome of a dynamics evaluation or plant step.")
      .value("OK", DynamicsStatus::kOk, "Evaluated.")
      .value("SINGULAR_MASS_MATRIX", DynamicsStatus::kSingularMassMatrix,
             "|th2| or |th4| at pi/2, where the angle chart and M(q) are singular.")
      .value("NON_FINITE", DynamicsStatus::kNonFinite, "A non-finite input or result.")
      .value("INVALID_STEP", DynamicsStatus::kInvalidStep, "The integration step is not > 0 and finite.")
      .finalize();

  def_checked(m, "mass_matrix", +[](const CraneParams& p, const Vec6& q) { return to_numpy(mass_matrix(p, q)); },
              doc::mass_matrix, py::arg("params"), py::arg("q"));
  def_checked(m, "coriolis", +[](const CraneParams& p, const Vec6& q, const Vec6& qd) { return to_numpy(coriolis(p, q, qd)); },
              doc::coriolis, py::arg("params"), py::arg("q"), py::arg("qd"));
  def_checked(m, "gravity", +[](const CraneParams& p, const Vec6& q) { return to_numpy(gravity(p, q)); },
              doc::gravity, py::arg("params"), py::arg("q"));
  def_checked(m, "resistance", +[](const CraneParams& p, const Vec6& qd) { return to_numpy(resistance(p, qd)); },
              doc::resistance, py::arg("params"), py::arg("qd"));
  def_checked(m, "forward_dynamics", +[](const CraneParams& p, const Vec6& q, const Vec6& qd, const Vec2& force,
                                          const std::optional<Vec6>& disturbance) {
    Vec6 qdd;
    raise_for(forward_dynamics(p, q, qd, force, disturbance.value_or(Vec6::Zero()), qdd), "forward_dynamics");
    return to_numpy(qdd);
  }, doc::forward_dynamics,
     py::arg("params"), py::arg("q"), py::arg("qd"), py::arg("force"), py::arg("disturbance") = py::none());
  def_checked(m, "total_energy", +[](const CraneParams& p, const Vec6& q, const Vec6& qd) { return total_energy(p, q, qd); },
              doc::total_energy, py::arg("params"), py::arg("q"), py::arg("qd"));
  def_checked(m, "potential_energy", +[](const CraneParams& p, const Vec6& q) { return potential_energy(p, q); },
              doc::potential_energy, py::arg("params"), py::arg("q"));
  def_checked(m, "minimum_potential_energy", +[](const CraneParams& p) { return minimum_potential_energy(p); },
              doc::minimum_potential_energy, py::arg("params"));
  def_checked(m, "zero_dynamics_matrix", +[](const CraneParams& p, const std::optional<double>& l1n,
                                              const std::optional<double>& l2n) {
    const double a = l1n.value_or(p.l1), b = l2n.value_or(p.l2);
    if (!(a > 0.0) || !std::isfinite(a) || !(b > 0.0) || !std::isfinite(b))
      throw py::value_error("zero_dynamics_matrix: nominal lengths l1n, l2n must be > 0 and finite, got " +
                            std::string(py::str(py::float_(a))) + ", " + std::string(py::str(py::float_(b))));
    return to_numpy(zero_dynamics_matrix(p, a, b));
  }, doc::zero_dynamics_matrix, py::arg("params"), py::arg("l1n") = py::none(), py::arg("l2n") = py::none());
}

void bind_plant(py::module_& m) {
  py::class_<Plant>(m, "Plant", doc::Plant)
      .def(py::init([](const ParamsArg& p, const py::object& q0, const py::object& qd0) {
        const CraneParams& params = params_arg(p, "Plant");
        State s;
        s.q = vector_arg<6>(q0, "Plant: q0");
        s.qd = vector_arg<6>(qd0, "Plant: qd0");
        Plant plant(params, s);
        throw_if(check_initial_state(s));  // a scenario's ranges
        return plant;
      }), py::arg("params"), py::arg("q0"), py::arg("qd0"))
      .def(py::pickle([](const Plant& p) { return py::make_tuple(p.params(), to_numpy(p.state().q), to_numpy(p.state().qd), p.time()); },
                      [](const py::tuple& t) {
                        if (t.size() != 4) throw py::value_error("Plant: pickle state must be (params, q, qd, t)");
                        State s;
                        s.q = vector_arg<6>(t[1], "Plant: q");
                        s.qd = vector_arg<6>(t[2], "Plant: qd");
                        return Plant(params_arg(ParamsArg{t[0]}, "Plant"), s, real_arg(t[3], "Plant: t"));
                      }))
      .def("__copy__", [](const Plant& p) { return Plant(p); }, "A copy (parameters, state, time).")
      .def("__deepcopy__", [](const Plant& p, const py::dict&) { return Plant(p); }, py::arg("memo"),
           "A copy (parameters, state, time).")
      .def("step", [](Plant& plant, const py::object& force, const py::object& disturbance, const Arg<double>& dt_arg) {
        const double dt = real_arg(dt_arg.obj, "Plant.step: dt");
        if (!(dt > 0.0) || !(dt <= kMaxPlantStep))
          throw py::value_error("Plant.step: dt must be in (0, " + std::string(py::str(py::float_(kMaxPlantStep))) +
                                "] s, got " + std::string(py::str(py::float_(dt))));
        const Vec6 d = disturbance.is_none() ? Vec6::Zero() : vector_arg<6>(disturbance, "Plant.step: disturbance");
        raise_for(plant.step(vector_arg<2>(force, "Plant.step: force"), d, dt), "Plant.step");
      }, py::arg("force"), py::arg("disturbance") = py::none(), py::arg("dt") = 1e-4, doc::Plant_step)
      .def_property_readonly("q", [](const Plant& p) { return to_numpy(p.state().q); },
                             "Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], shape (6,) (a copy).")
      .def_property_readonly("qd", [](const Plant& p) { return to_numpy(p.state().qd); },
                             "Rates of q [m/s, m/s, rad/s, rad/s, rad/s, rad/s], shape (6,) (a copy).")
      .def_property_readonly("t", &Plant::time, "Time since construction [s].")
      .def_property_readonly("params", &Plant::params, "The crane's parameters (CraneParams).")
      .def("energy", &Plant::energy, doc::Plant_energy);
}

}  // namespace

void bind_model(py::module_& m) {
  bind_dynamics_status(m);
  bind_plant(m);
}

}  // namespace antisway::bindings
