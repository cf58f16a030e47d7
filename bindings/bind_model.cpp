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

// The shared Parameters entries of the dynamics functions.
constexpr const char* kParamsDoc = R"(params : CraneParams
    The crane.
)";
constexpr const char* kQDoc = R"(q : array_like, shape (6,)
    Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.
)";
constexpr const char* kQdDoc = R"(qd : array_like, shape (6,)
    Rates [xd, yd, th1d, th2d, th3d, th4d] [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite.
)";
constexpr const char* kRaisesShapeDoc = R"(
Raises
------
ValueError
    If params is not a CraneParams, or an array has the wrong shape or a non-finite entry; the
    message names the argument.
)";

std::string doc(const std::string& summary, const std::string& params, const std::string& returns,
                const std::string& raises = kRaisesShapeDoc) {
  return summary + "\n\nParameters\n----------\n" + params + "\nReturns\n-------\n" + returns + raises;
}

}  // namespace

namespace {

constexpr const char* kMassMatrixReturns = R"(numpy.ndarray, shape (6, 6)
    M(q) [kg, kg m, kg m^2 by entry], symmetric positive definite for |th2|, |th4| < pi/2.
)";
constexpr const char* kCoriolisReturns = R"(numpy.ndarray, shape (6,)
    c [N, N, N m, N m, N m, N m], quadratic in qd (the matrix C is never formed).
)";
constexpr const char* kGravityReturns = R"(numpy.ndarray, shape (6,)
    G [N, N, N m, N m, N m, N m]; the first two entries are 0.
)";
constexpr const char* kResistanceReturns = R"(numpy.ndarray, shape (6,)
    U_f = [F_rx + d_x xd, F_ry + d_y yd, d_1 th1d, d_2 th2d, d_3 th3d, d_4 th4d]
    [N, N, N m, N m, N m, N m], with F_r = f_r tanh(v / eps) + k_r |v| v.
)";
constexpr const char* kForwardDynamicsParams = R"(force : array_like, shape (2,)
    Trolley forces [Fx, Fy] [N], finite.
disturbance : array_like, shape (6,), optional
    D [N, N, N m, N m, N m, N m], finite; None (the default) means zero.
)";
constexpr const char* kForwardDynamicsReturns = R"(numpy.ndarray, shape (6,)
    qdd [m/s^2, m/s^2, rad/s^2, rad/s^2, rad/s^2, rad/s^2].
)";
constexpr const char* kForwardDynamicsRaises = R"(
Raises
------
ValueError
    If params is not a CraneParams, an array has the wrong shape or a non-finite entry (the
    message names the argument), or M(q) is singular or the result not finite.
)";
constexpr const char* kTotalEnergyReturns = R"(float
    E [J], potential energy measured from the trolley plane.
)";
constexpr const char* kPotentialEnergyReturns = R"(float
    V = -(m1 + m2) g l1 C1 C2 - m2 g l2 C3 C4 [J], Ci = cos(th_i).
)";
constexpr const char* kMinimumPotentialEnergyReturns = R"(float
    E_min = -(m1 + m2) g l1 - m2 g l2 [J] (-107.8 J for the defaults).
)";
constexpr const char* kMinimumPotentialEnergyRaises = R"(
Raises
------
ValueError
    If params is not a CraneParams.
)";
constexpr const char* kZeroDynamicsMatrixParams = R"(params : CraneParams
    The true plant.
l1n, l2n : float, optional
    The controller's nominal lengths [m] in K_u, > 0; None (the default) takes the plant's l1, l2.
)";
constexpr const char* kZeroDynamicsMatrixReturns = R"(numpy.ndarray, shape (8, 8)
    B = [[0, I], [-H_a K_G, -H_a d]] for z = [q_u, qd_u] = [th1..th4, th1d..th4d],
    H_a = (M_ua K_u + M_uu)^-1; its eigenvalues are the zero dynamics of ASMC-TDE.
)";
constexpr const char* kZeroDynamicsMatrixRaises = R"(
Raises
------
ValueError
    If params is not a CraneParams, or l1n or l2n is not a real number > 0.
)";
constexpr const char* kPlantDoc = R"doc(The simulated crane: parameters, state and time, advanced by fixed-step RK4.

The time starts at 0 and advances with each step().

Parameters
----------
params : CraneParams
    The crane.
q0 : array_like, shape (6,)
    Initial coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite; x, y in
    [-1000, 1000], the swing angles below pi/2 in magnitude (a scenario's ranges).
qd0 : array_like, shape (6,)
    Initial rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite, each in [-100, 100].

Raises
------
ValueError
    If params is not a CraneParams, or q0 or qd0 has the wrong shape or a non-finite entry, or
    a swing angle of q0 is not below pi/2 in magnitude; the message names the argument.
ConfigError
    If x, y or a rate is out of its range (e.g. "Plant.qd0[4] must be in [-100, 100]").

Notes
-----
A Plant pickles and copies with its parameters, state and time.
)doc";
constexpr const char* kStepDoc = R"doc(Advance the state and time by one RK4 step with force and disturbance held.

Parameters
----------
force : array_like, shape (2,)
    Trolley forces [Fx, Fy] [N], finite.
disturbance : array_like, shape (6,), optional
    D [N, N, N m, N m, N m, N m], finite; None (the default) means zero.
dt : float, optional
    Step [s], in (0, 0.01] (default 1e-4; longer steps miss the swing).

Raises
------
ValueError
    If an argument is invalid (the message names it) or the step fails (singular mass matrix,
    non-finite result); the state and time are then unchanged.
)doc";
constexpr const char* kEnergyDoc = R"doc(Return the total mechanical energy of the current state.

Returns
-------
float
    E = T + V [J] (see total_energy).
)doc";

void bind_dynamics_status(py::module_& m) {
  py::native_enum<DynamicsStatus>(m, "DynamicsStatus", "enum.IntEnum", "Outcome of a dynamics evaluation or plant step.")
      .value("OK", DynamicsStatus::kOk, "Evaluated.")
      .value("SINGULAR_MASS_MATRIX", DynamicsStatus::kSingularMassMatrix,
             "|th2| or |th4| at pi/2, where the angle chart and M(q) are singular.")
      .value("NON_FINITE", DynamicsStatus::kNonFinite, "A non-finite input or result.")
      .value("INVALID_STEP", DynamicsStatus::kInvalidStep, "The integration step is not > 0 and finite.")
      .finalize();

  const std::string pq = std::string(kParamsDoc) + kQDoc, pqqd = pq + kQdDoc;
  def_checked(m, "mass_matrix", +[](const CraneParams& p, const Vec6& q) { return to_numpy(mass_matrix(p, q)); },
              doc("Inertia matrix M(q) of eq. 2.", pq, kMassMatrixReturns).c_str(), py::arg("params"), py::arg("q"));
  def_checked(m, "coriolis", +[](const CraneParams& p, const Vec6& q, const Vec6& qd) { return to_numpy(coriolis(p, q, qd)); },
              doc("Coriolis and centrifugal vector c = C(q, qd) qd of eq. 2.", pqqd, kCoriolisReturns).c_str(),
              py::arg("params"), py::arg("q"), py::arg("qd"));
  def_checked(m, "gravity", +[](const CraneParams& p, const Vec6& q) { return to_numpy(gravity(p, q)); },
              doc("Gravity vector G(q) = dV/dq of eq. 2.", pq, kGravityReturns).c_str(), py::arg("params"), py::arg("q"));
  def_checked(m, "resistance", +[](const CraneParams& p, const Vec6& qd) { return to_numpy(resistance(p, qd)); },
              doc("Friction and air resistance U_f(qd) of eq. 1-2.", std::string(kParamsDoc) + kQdDoc,
                  kResistanceReturns).c_str(), py::arg("params"), py::arg("qd"));
  def_checked(m, "forward_dynamics", +[](const CraneParams& p, const Vec6& q, const Vec6& qd, const Vec2& force,
                                          const std::optional<Vec6>& disturbance) {
    Vec6 qdd;
    raise_for(forward_dynamics(p, q, qd, force, disturbance.value_or(Vec6::Zero()), qdd), "forward_dynamics");
    return to_numpy(qdd);
  }, doc("Accelerations qdd = M^-1 (F - c - G - D - U_f) of eq. 2.", pqqd + kForwardDynamicsParams,
         kForwardDynamicsReturns, kForwardDynamicsRaises).c_str(),
     py::arg("params"), py::arg("q"), py::arg("qd"), py::arg("force"), py::arg("disturbance") = py::none());
  def_checked(m, "total_energy", +[](const CraneParams& p, const Vec6& q, const Vec6& qd) { return total_energy(p, q, qd); },
              doc("Kinetic plus potential energy E = T + V.", pqqd, kTotalEnergyReturns).c_str(), py::arg("params"),
              py::arg("q"), py::arg("qd"));
  def_checked(m, "potential_energy", +[](const CraneParams& p, const Vec6& q) { return potential_energy(p, q); },
              doc("Potential energy V, zero at the trolley plane.", pq, kPotentialEnergyReturns).c_str(),
              py::arg("params"), py::arg("q"));
  def_checked(m, "minimum_potential_energy", +[](const CraneParams& p) { return minimum_potential_energy(p); },
              doc("Potential energy with both pendulums hanging straight down.", kParamsDoc,
                  kMinimumPotentialEnergyReturns, kMinimumPotentialEnergyRaises).c_str(), py::arg("params"));
  def_checked(m, "zero_dynamics_matrix", +[](const CraneParams& p, const std::optional<double>& l1n,
                                              const std::optional<double>& l2n) {
    const double a = l1n.value_or(p.l1), b = l2n.value_or(p.l2);
    if (!(a > 0.0) || !std::isfinite(a) || !(b > 0.0) || !std::isfinite(b))
      throw py::value_error("zero_dynamics_matrix: nominal lengths l1n, l2n must be > 0 and finite, got " +
                            std::string(py::str(py::float_(a))) + ", " + std::string(py::str(py::float_(b))));
    return to_numpy(zero_dynamics_matrix(p, a, b));
  }, doc("Matrix B of eq. 16-20: swing dynamics on the sliding surface, linearised at rest.",
         kZeroDynamicsMatrixParams, kZeroDynamicsMatrixReturns, kZeroDynamicsMatrixRaises).c_str(),
     py::arg("params"), py::arg("l1n") = py::none(), py::arg("l2n") = py::none());
}

void bind_plant(py::module_& m) {
  py::class_<Plant>(m, "Plant", kPlantDoc)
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
      }, py::arg("force"), py::arg("disturbance") = py::none(), py::arg("dt") = 1e-4,
         kStepDoc)
      .def_property_readonly("q", [](const Plant& p) { return to_numpy(p.state().q); },
                             "Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], shape (6,) (a copy).")
      .def_property_readonly("qd", [](const Plant& p) { return to_numpy(p.state().qd); },
                             "Rates of q [m/s, m/s, rad/s, rad/s, rad/s, rad/s], shape (6,) (a copy).")
      .def_property_readonly("t", &Plant::time, "Time since construction [s].")
      .def_property_readonly("params", &Plant::params, "The crane's parameters (CraneParams).")
      .def("energy", &Plant::energy, kEnergyDoc);
}

}  // namespace

void bind_model(py::module_& m) {
  bind_dynamics_status(m);
  bind_plant(m);
}

}  // namespace antisway::bindings
