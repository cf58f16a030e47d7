// Bindings of the disturbances and the closed-loop simulator. The log is a set of numpy arrays
// allocated here with the GIL held; the loop then runs in C++ with the GIL released and writes
// straight into them, so the result is never copied.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "antisway/controller.hpp"
#include "antisway/disturbance.hpp"
#include "antisway/simulation.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::to_numpy;
using py_convert::vector_arg;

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

Disturbance disturbance_from_state(const py::dict& s) {
  Disturbance d;
  const std::string kind = py::cast<std::string>(s["kind"]);
  if (kind == "none") d.kind = DisturbanceKind::kNone;
  else if (kind == "harmonic") d.kind = DisturbanceKind::kHarmonic;
  else if (kind == "white_noise") d.kind = DisturbanceKind::kWhiteNoise;
  else if (kind == "table") d.kind = DisturbanceKind::kTable;
  else throw py::value_error("Disturbance.kind must be none, harmonic, white_noise or table, got '" + kind + "'");
  d.amplitude = vector_arg<6>(s["amplitude"], "amplitude");
  d.omega = vector_arg<6>(s["omega"], "omega");
  d.phase = vector_arg<6>(s["phase"], "phase");
  d.stddev = vector_arg<6>(s["stddev"], "stddev");
  d.seed = py::cast<std::uint64_t>(s["seed"]);
  d.hold_period = py::cast<double>(s["hold_period"]);
  d.times = py::cast<std::vector<double>>(s["times"]);
  d.values = py::cast<std::vector<double>>(s["values"]);
  return checked(d);
}

template <class T>
py::array_t<T> new_array(std::int64_t rows, int cols) {
  if (cols == 1) return py::array_t<T>(static_cast<py::ssize_t>(rows));
  return py::array_t<T>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
}

py::dict run(const CraneParams& plant, const py::object& q0, const py::object& qd0, double duration, double T,
             int substeps, const Disturbance& disturbance, Controller& controller, double divergence_angle) {
  SimulationConfig cfg;
  cfg.plant = plant;
  cfg.initial.q = vector_arg<6>(q0, "q0");
  cfg.initial.qd = vector_arg<6>(qd0, "qd0");
  cfg.duration = duration;
  cfg.T = T;
  cfg.substeps = substeps;
  cfg.disturbance = disturbance;
  cfg.divergence_angle = divergence_angle;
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
    py::gil_scoped_release release;
    sum = simulate(cfg, controller, v);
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
      .value("COMPLETED", SimulationStatus::kCompleted)
      .value("DIVERGED", SimulationStatus::kDiverged)
      .value("PLANT_FAILURE", SimulationStatus::kPlantFailure);

  py::class_<Disturbance>(m, "Disturbance", R"doc(
External disturbance D(t) of eq. 2 (6 entries: Fx, Fy [N] and the four angle torques [N m]).

Build one with the static constructors ``none()``, ``harmonic()``, ``white_noise()``,
``table()`` or ``paper_harmonic()`` (Table 1).
)doc")
      .def_static("none", &Disturbance::none)
      .def_static("harmonic", [](const py::object& a, const py::object& w, const py::object& ph) {
        return checked(Disturbance::harmonic(vector_arg<6>(a, "amplitude"), vector_arg<6>(w, "omega"),
                                             vector_arg<6>(ph, "phase")));
      }, py::arg("amplitude"), py::arg("omega"), py::arg("phase"), "D_i = amplitude_i sin(omega_i t + phase_i).")
      .def_static("white_noise", [](const py::object& sd, std::uint64_t seed, double hold) {
        return checked(Disturbance::white_noise(vector_arg<6>(sd, "stddev", false), seed, hold));
      }, py::arg("stddev"), py::arg("seed"), py::arg("hold_period") = 0.002,
         "Gaussian white noise, standard deviation per coordinate, a new value every hold_period.")
      .def_static("table", [](const std::vector<double>& times, const py::array_t<double, py::array::c_style | py::array::forcecast>& values) {
        if (values.ndim() != 2 || values.shape(1) != 6)
          throw py::value_error("values must have shape (len(times), 6)");
        std::vector<double> v(values.data(), values.data() + values.size());
        return checked(Disturbance::table(times, std::move(v)));
      }, py::arg("times"), py::arg("values"), "Linear interpolation of sampled values (n, 6) at increasing times (n,).")
      .def_static("paper_harmonic", &Disturbance::paper_harmonic, "The harmonic disturbance of Table 1.")
      .def_property_readonly("kind", [](const Disturbance& d) { return kind_name(d.kind); })
      .def_property_readonly("seed", [](const Disturbance& d) { return d.seed; })
      .def_property_readonly("stddev", [](const Disturbance& d) { return to_numpy(d.stddev); })
      .def_property_readonly("amplitude", [](const Disturbance& d) { return to_numpy(d.amplitude); })
      .def_property_readonly("omega", [](const Disturbance& d) { return to_numpy(d.omega); })
      .def_property_readonly("phase", [](const Disturbance& d) { return to_numpy(d.phase); })
      .def_property_readonly("hold_period", [](const Disturbance& d) { return d.hold_period; })
      .def("at", [](const Disturbance& d, double t) { return to_numpy(d.at(t)); }, py::arg("t"), "D(t), shape (6,).")
      .def("sample", [](const Disturbance& d, const py::array_t<double, py::array::c_style | py::array::forcecast>& times) {
        const py::ssize_t n = times.size();
        py::array_t<double> out({n, static_cast<py::ssize_t>(6)});
        auto r = out.mutable_unchecked<2>();
        for (py::ssize_t k = 0; k < n; ++k) {
          const Vec6 v = d.at(times.data()[k]);
          for (int i = 0; i < 6; ++i) r(k, i) = v[i];
        }
        return out;
      }, py::arg("times"), "D at each time, shape (n, 6).")
      .def("to_dict", &disturbance_state)
      .def("__repr__", [](const Disturbance& d) { return "Disturbance(" + std::string(py::str(disturbance_state(d))) + ")"; })
      .def(py::pickle(&disturbance_state, &disturbance_from_state));

  m.def("_simulate", &run, py::arg("plant"), py::arg("q0"), py::arg("qd0"), py::arg("duration"), py::arg("T"),
        py::arg("substeps"), py::arg("disturbance"), py::arg("controller"), py::arg("divergence_angle") = 1.5707963267948966,
        "Run the closed loop in C++ (GIL released); returns the log arrays and a summary. Use antisway.simulate().");
}

}  // namespace antisway::bindings
