// Bindings of the plant: CraneParams, the dynamics functions and Plant.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>
#include <string>

#include "antisway/analysis.hpp"
#include "antisway/dynamics.hpp"
#include "antisway/integrator.hpp"
#include "antisway/params.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::to_numpy;
using py_convert::vector_arg;

const ParamField* find_field(const std::string& name) {
  for (const ParamField& f : param_fields())
    if (name == f.name) return &f;
  return nullptr;
}

// Applies keyword overrides to base; unknown names raise TypeError, bad values ValueError.
CraneParams with_overrides(CraneParams base, const py::kwargs& kw) {
  for (const auto& item : kw) {
    const std::string key = py::str(item.first);
    const ParamField* f = find_field(key);
    if (!f) {
      std::string known;
      for (const ParamField& g : param_fields()) known += std::string(known.empty() ? "" : ", ") + g.name;
      throw py::type_error("CraneParams got an unexpected keyword '" + key + "' (known: " + known + ")");
    }
    double v;
    try {
      v = py::cast<double>(item.second);
    } catch (const py::cast_error&) {
      throw py::value_error("CraneParams." + key + " must be a real number, got " +
                            std::string(py::str(py::repr(item.second))));
    }
    base.*(f->member) = v;
  }
  base.throw_if_invalid();
  return base;
}

std::string repr_of(const CraneParams& p) {
  std::ostringstream os;
  os.precision(12);
  os << "CraneParams(";
  bool first = true;
  for (const ParamField& f : param_fields()) {
    os << (first ? "" : ", ") << f.name << '=' << p.*(f.member);
    first = false;
  }
  os << ')';
  return os.str();
}

py::dict to_dict(const CraneParams& p) {
  py::dict d;
  for (const ParamField& f : param_fields()) d[f.name] = p.*(f.member);
  return d;
}

void raise_for(DynamicsStatus st, const char* where) {
  if (st == DynamicsStatus::kOk) return;
  throw py::value_error(std::string(where) + ": " + to_string(st));
}

}  // namespace

void bind_model(py::module_& m) {
  py::enum_<DynamicsStatus>(m, "DynamicsStatus", "Outcome of a dynamics evaluation or plant step.")
      .value("OK", DynamicsStatus::kOk)
      .value("SINGULAR_MASS_MATRIX", DynamicsStatus::kSingularMassMatrix)
      .value("NON_FINITE", DynamicsStatus::kNonFinite)
      .value("INVALID_STEP", DynamicsStatus::kInvalidStep);

  py::class_<CraneParams> params(m, "CraneParams", R"doc(
Physical parameters of the 6-DOF crane, immutable.

Parameters
----------
**overrides : float
    Any of M1, M2, m1, m2, l1, l2, g, f_rx, eps_x, k_rx, f_ry, eps_y, k_ry, d_x, d_y, d_1, d_2,
    d_3, d_4. Defaults are Table 1 of the paper plus the assumed friction and damping values of
    docs/model.md.

Raises
------
ValueError
    If a value is out of range (masses, lengths, g and eps must be > 0, coefficients >= 0, all
    finite); the message names the field.
TypeError
    For an unknown keyword.
)doc");
  params.def(py::init([](const py::kwargs& kw) { return with_overrides(CraneParams{}, kw); }))
      .def("replace", [](const CraneParams& p, const py::kwargs& kw) { return with_overrides(p, kw); },
           "Return a copy with the given fields changed (validated like the constructor).")
      .def("to_dict", &to_dict, "All fields as a dict of floats.")
      .def_static("field_names", []() {
        py::list names;
        for (const ParamField& f : param_fields()) names.append(f.name);
        return names;
      }, "Names of all fields, in declaration order.")
      .def("__repr__", &repr_of)
      .def("__eq__", [](const CraneParams& a, const CraneParams& b) {
        for (const ParamField& f : param_fields())
          if (!(a.*(f.member) == b.*(f.member))) return false;
        return true;
      })
      .def(py::pickle([](const CraneParams& p) { return to_dict(p); },
                      [](const py::dict& d) {
                        py::kwargs kw;
                        for (const auto& it : d) kw[it.first] = it.second;
                        return with_overrides(CraneParams{}, kw);
                      }));
  params.attr("__hash__") = py::none();
  for (const ParamField& f : param_fields()) {
    const auto member = f.member;
    params.def_property_readonly(f.name, [member](const CraneParams& p) { return p.*member; },
                                 (std::string(f.name) + " [" + f.unit + "]").c_str());
  }

  m.def("mass_matrix", [](const CraneParams& p, const py::object& q) {
    return to_numpy(mass_matrix(p, vector_arg<6>(q, "q")));
  }, py::arg("params"), py::arg("q"), "Inertia matrix M(q), shape (6, 6).");
  m.def("coriolis", [](const CraneParams& p, const py::object& q, const py::object& qd) {
    return to_numpy(coriolis(p, vector_arg<6>(q, "q"), vector_arg<6>(qd, "qd")));
  }, py::arg("params"), py::arg("q"), py::arg("qd"), "Coriolis/centrifugal vector C(q, qd) qd, shape (6,).");
  m.def("gravity", [](const CraneParams& p, const py::object& q) {
    return to_numpy(gravity(p, vector_arg<6>(q, "q")));
  }, py::arg("params"), py::arg("q"), "Gravity vector G(q), shape (6,).");
  m.def("resistance", [](const CraneParams& p, const py::object& qd) {
    return to_numpy(resistance(p, vector_arg<6>(qd, "qd")));
  }, py::arg("params"), py::arg("qd"), "Friction and air resistance U_f(qd), shape (6,).");
  m.def("forward_dynamics", [](const CraneParams& p, const py::object& q, const py::object& qd,
                               const py::object& force, const py::object& disturbance) {
    const Vec6 d = disturbance.is_none() ? Vec6::Zero() : vector_arg<6>(disturbance, "disturbance");
    Vec6 qdd;
    raise_for(forward_dynamics(p, vector_arg<6>(q, "q"), vector_arg<6>(qd, "qd"), vector_arg<2>(force, "force"), d, qdd),
              "forward_dynamics");
    return to_numpy(qdd);
  }, py::arg("params"), py::arg("q"), py::arg("qd"), py::arg("force"), py::arg("disturbance") = py::none(),
     "Accelerations qdd = M^-1 (F - c - G - D - U_f); force has 2 entries, disturbance 6.");
  m.def("total_energy", [](const CraneParams& p, const py::object& q, const py::object& qd) {
    return total_energy(p, vector_arg<6>(q, "q"), vector_arg<6>(qd, "qd"));
  }, py::arg("params"), py::arg("q"), py::arg("qd"), "Kinetic plus potential energy [J].");
  m.def("potential_energy", [](const CraneParams& p, const py::object& q) {
    return potential_energy(p, vector_arg<6>(q, "q"));
  }, py::arg("params"), py::arg("q"), "Potential energy [J], zero at the trolley plane.");
  m.def("minimum_potential_energy", &minimum_potential_energy, py::arg("params"),
        "Potential energy with both pendulums hanging straight down [J].");

  m.def("zero_dynamics_matrix", [](const CraneParams& p, const py::object& l1n, const py::object& l2n) {
    const double a = l1n.is_none() ? p.l1 : py::cast<double>(l1n);
    const double b = l2n.is_none() ? p.l2 : py::cast<double>(l2n);
    if (!(a > 0.0) || !(b > 0.0)) throw py::value_error("nominal lengths l1n, l2n must be > 0");
    return to_numpy(zero_dynamics_matrix(p, a, b));
  }, py::arg("params"), py::arg("l1n") = py::none(), py::arg("l2n") = py::none(),
     "The 8x8 matrix B of eq. 16-20 (swing dynamics on the sliding surface, linearised at rest); "
     "l1n, l2n are the controller's nominal lengths in K_u (default: the plant's).");

  py::class_<Plant>(m, "Plant", R"doc(
The simulated crane: parameters, state (q, qd) and time, advanced by fixed-step RK4.

Parameters
----------
params : CraneParams
q0, qd0 : array_like, shape (6,)
    Initial coordinates [x, y, th1, th2, th3, th4] and their rates.
)doc")
      .def(py::init([](const CraneParams& p, const py::object& q0, const py::object& qd0) {
        State s;
        s.q = vector_arg<6>(q0, "q0");
        s.qd = vector_arg<6>(qd0, "qd0");
        return Plant(p, s);
      }), py::arg("params"), py::arg("q0"), py::arg("qd0"))
      .def("step", [](Plant& plant, const py::object& force, const py::object& disturbance, double dt) {
        if (!(dt > 0.0) || !std::isfinite(dt)) throw py::value_error("dt must be > 0 and finite");
        const Vec6 d = disturbance.is_none() ? Vec6::Zero() : vector_arg<6>(disturbance, "disturbance");
        raise_for(plant.step(vector_arg<2>(force, "force"), d, dt), "Plant.step");
      }, py::arg("force"), py::arg("disturbance") = py::none(), py::arg("dt") = 1e-4,
         "Advance by dt with force (2,) and disturbance (6,) held; raises ValueError on failure, state unchanged.")
      .def_property_readonly("q", [](const Plant& p) { return to_numpy(p.state().q); })
      .def_property_readonly("qd", [](const Plant& p) { return to_numpy(p.state().qd); })
      .def_property_readonly("t", &Plant::time)
      .def_property_readonly("params", &Plant::params)
      .def("energy", &Plant::energy, "Total mechanical energy of the current state [J].");
}

}  // namespace antisway::bindings
