// Bindings of the disturbances and the closed-loop simulator. The log is a set of numpy arrays
// allocated here with the GIL held; the loop then runs in C++ with the GIL released and writes
// straight into them, so the result is never copied.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>
#include <string>
#include <vector>

#include "antisway/control/controller.hpp"
#include "antisway/model/disturbance.hpp"
#include "antisway/sim/simulation.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::Arg;
using py_convert::array_arg;
using py_convert::DoubleArray;
using py_convert::instance_arg;
using py_convert::int_arg;
using py_convert::real_arg;
using py_convert::repr_of;
using py_convert::shape_of;
using py_convert::string_arg;
using py_convert::to_numpy;
using py_convert::uint64_arg;
using py_convert::vector_arg;

// SimulationConfig::validate() accepts substeps in [1, kMaxSubsteps]; checked here too so that
// an integer beyond the range of int gets the same message.
constexpr long long kMaxSubsteps = 100000;

// times (n,) and values (n, 6) of a table disturbance, checked against each other.
Disturbance table_from(const py::handle& times_obj, const py::handle& values_obj, const std::string& where) {
  const DoubleArray times = array_arg(times_obj, where + "times");
  if (times.ndim() != 1) throw py::value_error(where + "times must have shape (n,), got " + shape_of(times));
  const DoubleArray values = array_arg(values_obj, where + "values");
  const py::ssize_t n = times.shape(0);
  if (values.ndim() != 2 || values.shape(0) != n || values.shape(1) != 6)
    throw py::value_error(where + "values must have shape (len(times), 6) = (" + std::to_string(n) + ", 6), got " +
                          shape_of(values));
  return Disturbance::table(std::vector<double>(times.data(), times.data() + n),
                            std::vector<double>(values.data(), values.data() + values.size()));
}

const char* kind_name(DisturbanceKind k) {
  switch (k) {
    case DisturbanceKind::kNone: return "none";
    case DisturbanceKind::kHarmonic: return "harmonic";
    case DisturbanceKind::kWhiteNoise: return "white_noise";
    case DisturbanceKind::kTable: return "table";
  }
  return "unknown";
}

Disturbance checked(Disturbance d) {
  const ConfigStatus st = d.validate();
  if (!st.ok()) throw py::value_error(st.message);
  return d;
}

py::dict disturbance_state(const Disturbance& d) {
  py::dict s;
  s["kind"] = kind_name(d.kind);
  s["amplitude"] = to_numpy(d.amplitude);
  s["omega"] = to_numpy(d.omega);
  s["phase"] = to_numpy(d.phase);
  s["stddev"] = to_numpy(d.stddev);
  s["seed"] = d.seed;
  s["hold_period"] = d.hold_period;
  s["times"] = d.times;
  s["values"] = d.values;
  return s;
}

std::vector<double> flat_arg(const py::handle& obj, const std::string& name) {
  const DoubleArray a = array_arg(obj, name);
  if (a.ndim() != 1) throw py::value_error(name + " must have shape (n,), got " + shape_of(a));
  return std::vector<double>(a.data(), a.data() + a.size());
}

Disturbance disturbance_from_state(const py::dict& s) {
  for (const char* k : {"kind", "amplitude", "omega", "phase", "stddev", "seed", "hold_period", "times", "values"})
    if (!s.contains(k)) throw py::value_error(std::string("Disturbance: pickle state lacks '") + k + "'");
  Disturbance d;
  const char* kinds = "'none', 'harmonic', 'white_noise' or 'table'";
  const std::string kind = string_arg(s["kind"], "Disturbance.kind", kinds);
  if (kind == "none") d.kind = DisturbanceKind::kNone;
  else if (kind == "harmonic") d.kind = DisturbanceKind::kHarmonic;
  else if (kind == "white_noise") d.kind = DisturbanceKind::kWhiteNoise;
  else if (kind == "table") d.kind = DisturbanceKind::kTable;
  else throw py::value_error(std::string("Disturbance.kind must be ") + kinds + ", got " + repr_of(s["kind"]));
  d.amplitude = vector_arg<6>(s["amplitude"], "Disturbance.amplitude");
  d.omega = vector_arg<6>(s["omega"], "Disturbance.omega");
  d.phase = vector_arg<6>(s["phase"], "Disturbance.phase");
  d.stddev = vector_arg<6>(s["stddev"], "Disturbance.stddev");
  d.seed = uint64_arg(s["seed"], "Disturbance.seed");
  d.hold_period = real_arg(s["hold_period"], "Disturbance.hold_period");
  d.times = flat_arg(s["times"], "Disturbance.times");
  d.values = flat_arg(s["values"], "Disturbance.values");
  return checked(d);
}

template <class T>
py::array_t<T> new_array(std::int64_t rows, int cols) {
  if (cols == 1) return py::array_t<T>(static_cast<py::ssize_t>(rows));
  return py::array_t<T>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
}

py::dict run(const Arg<CraneParams>& plant, const py::object& q0, const py::object& qd0, const Arg<double>& duration,
             const Arg<double>& T, const Arg<int>& substeps, const Arg<Disturbance>& disturbance,
             const Arg<Controller>& controller_arg, const Arg<double>& divergence_angle) {
  SimulationConfig cfg;
  cfg.plant = instance_arg<CraneParams>(plant.obj, "_simulate: plant", "a CraneParams");
  cfg.initial.q = vector_arg<6>(q0, "_simulate: q0");
  cfg.initial.qd = vector_arg<6>(qd0, "_simulate: qd0");
  cfg.duration = real_arg(duration.obj, "_simulate: duration");
  cfg.T = real_arg(T.obj, "_simulate: T");
  cfg.substeps = static_cast<int>(int_arg(substeps.obj, "_simulate: substeps", 1, kMaxSubsteps));
  cfg.disturbance = instance_arg<Disturbance>(disturbance.obj, "_simulate: disturbance", "a Disturbance");
  cfg.divergence_angle = real_arg(divergence_angle.obj, "_simulate: divergence_angle");
  Controller& controller = instance_arg<Controller>(controller_arg.obj, "_simulate: controller",
                                                    "a Controller (AsmcTde, SmcSac or TdeLqr)");
  // Validate before allocating anything, so a bad duration cannot ask for a huge log.
  if (auto st = cfg.validate(); !st.ok()) throw py::value_error(st.message);
  const std::int64_t n = cfg.num_samples();

  py::dict arrays;
  auto t = new_array<double>(n, 1), q = new_array<double>(n, 6), qd = new_array<double>(n, 6),
       q_ref = new_array<double>(n, 2), qd_ref = new_array<double>(n, 2), qdd_ref = new_array<double>(n, 2),
       force = new_array<double>(n, 2), s = new_array<double>(n, 2), e = new_array<double>(n, 2),
       f_hat = new_array<double>(n, 2), dist = new_array<double>(n, 6), qdd = new_array<double>(n, 6);
  auto status = new_array<std::uint8_t>(n, 1), fault = new_array<std::uint8_t>(n, 1);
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
  if (auto st = check_simulation(cfg, controller, v); !st.ok()) throw py::value_error(st.message);

  SimulationSummary sum;
  {
    const py_convert::BusyScope busy(&controller, "_simulate");  // GIL held here and at its end
    py::gil_scoped_release release;
    sum = simulate(cfg, controller, v);
  }
  // Rows after a divergence were never written: NaN, not uninitialised memory.
  for (std::int64_t k = sum.samples; k < n; ++k) {
    for (double* a : {v.t}) a[k] = std::numeric_limits<double>::quiet_NaN();
    for (double* a : {v.q, v.qd, v.disturbance, v.qdd})
      for (int i = 0; i < 6; ++i) a[6 * k + i] = std::numeric_limits<double>::quiet_NaN();
    for (double* a : {v.q_ref, v.qd_ref, v.qdd_ref, v.force, v.s, v.e, v.f_hat})
      for (int i = 0; i < 2; ++i) a[2 * k + i] = std::numeric_limits<double>::quiet_NaN();
    v.status[k] = 0;
    v.fault[k] = 0;
  }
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
  py::dict out;
  out["arrays"] = arrays;
  out["samples"] = sum.samples;
  out["status"] = sum.status;
  out["reason"] = std::string(sum.reason);
  out["t_end"] = sum.t_end;
  out["faulty_samples"] = sum.faulty_samples;
  out["saturated_samples"] = sum.saturated_samples;
  return out;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::enum_<SimulationStatus>(m, "SimulationStatus", "How a closed-loop run ended.")
      .value("COMPLETED", SimulationStatus::kCompleted, "The whole duration was simulated.")
      .value("DIVERGED", SimulationStatus::kDiverged, "A non-finite state or an angle beyond divergence_angle.")
      .value("PLANT_FAILURE", SimulationStatus::kPlantFailure, "The dynamics could not be solved (singular mass matrix).");

  py::class_<Disturbance>(m, "Disturbance", R"doc(External disturbance D(t) of eq. 2, immutable.

D has 6 entries, like q: forces on x, y [N] and generalised torques on th1 .. th4 [N m]. Build
one with the static constructors none(), harmonic(), white_noise(), table() or
paper_harmonic() (Table 1); there is no public constructor.
)doc")
      .def_static("none", &Disturbance::none, R"doc(Return the zero disturbance.

Returns
-------
Disturbance
    D(t) = 0, kind 'none'.
)doc")
      .def_static("harmonic", [](const py::object& a, const py::object& w, const py::object& ph) {
        return checked(Disturbance::harmonic(vector_arg<6>(a, "Disturbance.harmonic: amplitude"),
                                             vector_arg<6>(w, "Disturbance.harmonic: omega"),
                                             vector_arg<6>(ph, "Disturbance.harmonic: phase")));
      }, py::arg("amplitude"), py::arg("omega"), py::arg("phase"), R"doc(Return a harmonic disturbance D_i = amplitude_i sin(omega_i t + phase_i).

Parameters
----------
amplitude : array_like, shape (6,)
    Amplitudes [N, N, N m, N m, N m, N m], finite.
omega : array_like, shape (6,)
    Angular frequencies [rad/s], finite.
phase : array_like, shape (6,)
    Phases [rad], finite.

Returns
-------
Disturbance
    Kind 'harmonic'.

Raises
------
ValueError
    If an argument does not have shape (6,) or has a non-finite entry (the message names it).
)doc")
      .def_static("white_noise", [](const py::object& sd, const Arg<std::uint64_t>& seed, const Arg<double>& hold) {
        return checked(Disturbance::white_noise(vector_arg<6>(sd, "Disturbance.white_noise: stddev", false),
                                                uint64_arg(seed.obj, "Disturbance.white_noise: seed"),
                                                real_arg(hold.obj, "Disturbance.white_noise: hold_period")));
      }, py::arg("stddev"), py::arg("seed"), py::arg("hold_period") = 0.002,
         R"doc(Return Gaussian white noise, a new value every hold_period.

The value of hold interval k = floor(t / hold_period) is N(0, stddev_i^2) from a seeded
counter-based generator: the same seed gives the same numbers on every platform.

Parameters
----------
stddev : array_like, shape (6,)
    Standard deviation per coordinate [N, N, N m, N m, N m, N m], each >= 0 and finite.
seed : int
    Seed of the generator, in [0, 2**64).
hold_period : float, optional
    Hold time [s], > 0 (default 0.002); the simulator requires it to equal the control period T.

Returns
-------
Disturbance
    Kind 'white_noise'.

Raises
------
ValueError
    If an argument has the wrong type, shape or range (the message names it).
)doc")
      .def_static("table", [](const Arg<std::vector<double>>& times, const Arg<DoubleArray>& values) {
        return checked(table_from(times.obj, values.obj, "Disturbance.table: "));
      }, py::arg("times"), py::arg("values"), R"doc(Return a sampled disturbance, linearly interpolated and held beyond the ends.

Parameters
----------
times : sequence of float, shape (n,)
    Sample times [s], strictly increasing and finite, n >= 1.
values : array_like, shape (n, 6)
    D at those times [N, N, N m, N m, N m, N m], finite.

Returns
-------
Disturbance
    Kind 'table'.

Raises
------
ValueError
    If times is not 1-D, values does not have shape (len(times), 6), times is empty or not
    increasing, or an entry is not finite (the message names the argument).
)doc")
      .def_static("paper_harmonic", &Disturbance::paper_harmonic, R"doc(Return the harmonic disturbance of Table 1 of the paper.

Returns
-------
Disturbance
    D = [8 sin(105 pi t + pi/6), 8 sin(85 pi t + 2 pi/3), 0.4 sin(85 pi t), 0.4 sin(85 pi t),
    0.4 sin(100 pi t), 0.4 sin(100 pi t)] [N, N, N m, N m, N m, N m].
)doc")
      .def_property_readonly("kind", [](const Disturbance& d) { return kind_name(d.kind); },
                             "Which constructor built it: 'none', 'harmonic', 'white_noise' or 'table'.")
      .def_property_readonly("seed", [](const Disturbance& d) { return d.seed; },
                             "Seed of the white noise (0 for other kinds).")
      .def_property_readonly("stddev", [](const Disturbance& d) { return to_numpy(d.stddev); },
                             "Standard deviations of the white noise [N, N, N m, N m, N m, N m], shape (6,).")
      .def_property_readonly("amplitude", [](const Disturbance& d) { return to_numpy(d.amplitude); },
                             "Harmonic amplitudes [N, N, N m, N m, N m, N m], shape (6,).")
      .def_property_readonly("omega", [](const Disturbance& d) { return to_numpy(d.omega); },
                             "Harmonic angular frequencies [rad/s], shape (6,).")
      .def_property_readonly("phase", [](const Disturbance& d) { return to_numpy(d.phase); },
                             "Harmonic phases [rad], shape (6,).")
      .def_property_readonly("hold_period", [](const Disturbance& d) { return d.hold_period; },
                             "Hold time of the white noise [s].")
      .def("at", [](const Disturbance& d, const Arg<double>& t) {
        return to_numpy(d.at(real_arg(t.obj, "Disturbance.at: t")));
      }, py::arg("t"), R"doc(Evaluate D at one time.

Parameters
----------
t : float
    Time [s].

Returns
-------
numpy.ndarray, shape (6,)
    D(t) [N, N, N m, N m, N m, N m].

Raises
------
ValueError
    If t is not a real number.
)doc")
      .def("sample", [](const Disturbance& d, const Arg<DoubleArray>& times_arg) {
        const DoubleArray times = array_arg(times_arg.obj, "Disturbance.sample: times");
        const py::ssize_t n = times.size();
        py::array_t<double> out({n, static_cast<py::ssize_t>(6)});
        auto r = out.mutable_unchecked<2>();
        for (py::ssize_t k = 0; k < n; ++k) {
          const Vec6 v = d.at(times.data()[k]);
          for (int i = 0; i < 6; ++i) r(k, i) = v[i];
        }
        return out;
      }, py::arg("times"), R"doc(Evaluate D at many times.

Parameters
----------
times : array_like, shape (n,)
    Times [s] (an array of another shape is read in C order).

Returns
-------
numpy.ndarray, shape (n, 6)
    D at each time [N, N, N m, N m, N m, N m].

Raises
------
ValueError
    If times is not an array of numbers.
)doc")
      .def("to_dict", &disturbance_state, R"doc(Return all fields as a dict (also the pickle state).

Returns
-------
dict
    kind (str), amplitude, omega, phase, stddev (numpy.ndarray, shape (6,)), seed (int),
    hold_period (float), times (list of float, n) and values (list of float, 6 n, row by row).
)doc")
      .def("__repr__", [](const Disturbance& d) { return "Disturbance(" + std::string(py::str(disturbance_state(d))) + ")"; })
      .def(py::pickle(&disturbance_state, &disturbance_from_state));

  m.def("_simulate", &run, py::arg("plant"), py::arg("q0"), py::arg("qd0"), py::arg("duration"), py::arg("T"),
        py::arg("substeps"), py::arg("disturbance"), py::arg("controller"), py::arg("divergence_angle") = 1.5707963267948966,
        R"doc(Run the closed loop in C++ (GIL released); use antisway.simulate() instead.

The controller is reset and then sampled at t_k = k T; the plant is integrated by RK4 with
substeps steps per period, the force held over each period.

Parameters
----------
plant : CraneParams
    The true plant (may differ from the controller's nominal one).
q0 : array_like, shape (6,)
    Initial coordinates [m, m, rad, rad, rad, rad], finite; angles below divergence_angle.
qd0 : array_like, shape (6,)
    Initial rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite.
duration : float
    Simulated time [s], > 0, at most 1e9 T.
T : float
    Control period [s], > 0; must equal the controller's period.
substeps : int
    RK4 steps per control period, in [1, 100000].
disturbance : Disturbance
    D(t); white noise must have hold_period equal to T.
controller : Controller
    AsmcTde, SmcSac or TdeLqr.
divergence_angle : float, optional
    The run stops when an angle exceeds this [rad], in (0, pi/2] (default pi/2).

Returns
-------
dict
    arrays : dict of numpy.ndarray
        One row per control sample k: t (n,) [s]; q, qd (n, 6); q_ref, qd_ref, qdd_ref, force,
        s, e, f_hat (n, 2); disturbance (n, 6), D(t_k); qdd (n, 6), the true plant acceleration
        under F_k; status, fault (n,), uint8 codes of ControlStatus and MeasurementFault.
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

Raises
------
ValueError
    If an argument has the wrong type or value (the message names it) or the configuration is
    inconsistent (T differs from the controller's period, noise hold period, initial angles).
)doc");
}

}  // namespace antisway::bindings
