// Bindings of the reference, the controllers and their configuration.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "antisway/asmc_tde.hpp"
#include "antisway/controller.hpp"
#include "antisway/sliding_mode.hpp"
#include "antisway/smc_sac.hpp"
#include "antisway/tde_lqr.hpp"
#include "antisway/trajectory.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::to_numpy;
using py_convert::vector_arg;

const char* switching_name(Switching s) { return s == Switching::kSign ? "sign" : "saturation"; }
const char* accel_name(AccelerationEstimate a) {
  return a == AccelerationEstimate::kVelocityDifference ? "velocity_difference" : "position_second_difference";
}

Switching parse_switching(const py::handle& v) {
  const std::string s = py::cast<std::string>(v);
  if (s == "sign") return Switching::kSign;
  if (s == "saturation") return Switching::kSaturation;
  throw py::value_error("SlidingModeConfig.switching must be 'sign' or 'saturation', got '" + s + "'");
}

AccelerationEstimate parse_accel(const py::handle& v) {
  const std::string s = py::cast<std::string>(v);
  if (s == "velocity_difference") return AccelerationEstimate::kVelocityDifference;
  if (s == "position_second_difference") return AccelerationEstimate::kPositionSecondDifference;
  throw py::value_error(
      "SlidingModeConfig.acceleration must be 'velocity_difference' or 'position_second_difference', got '" + s + "'");
}

double real_arg(const py::handle& v, const std::string& name) {
  try {
    return py::cast<double>(v);
  } catch (const py::cast_error&) {
    throw py::value_error(name + " must be a real number, got " + std::string(py::str(py::repr(v))));
  }
}

// Keyword fields of a controller configuration: one table per type for the constructor,
// replace() and to_dict(). The fields every TDE-based controller shares come from
// add_common_fields().
template <class Cfg>
struct ConfigField {
  std::function<void(Cfg&, const py::handle&)> set;
  std::function<py::object(const Cfg&)> get;
};
template <class Cfg>
using FieldTable = std::vector<std::pair<std::string, ConfigField<Cfg>>>;

template <class Cfg>
struct ConfigTraits;
template <>
struct ConfigTraits<SlidingModeConfig> {
  static constexpr const char* name = "SlidingModeConfig";
};
template <>
struct ConfigTraits<TdeLqrConfig> {
  static constexpr const char* name = "TdeLqrConfig";
};

template <class Cfg>
std::string qualified(const char* field) {
  return std::string(ConfigTraits<Cfg>::name) + "." + field;
}

template <class Cfg, int N>
void add_vector(FieldTable<Cfg>& f, const char* name, Eigen::Matrix<double, N, 1> Cfg::*member) {
  const std::string full = qualified<Cfg>(name);
  f.push_back({name, {[member, full](Cfg& c, const py::handle& v) { c.*member = vector_arg<N>(v, full.c_str(), false); },
                      [member](const Cfg& c) -> py::object { return to_numpy(c.*member); }}});
}

template <class Cfg>
void add_real(FieldTable<Cfg>& f, const char* name, double Cfg::*member) {
  const std::string full = qualified<Cfg>(name);
  f.push_back({name, {[member, full](Cfg& c, const py::handle& v) { c.*member = real_arg(v, full); },
                      [member](const Cfg& c) -> py::object { return py::float_(c.*member); }}});
}

template <class Cfg>
void add_common_fields(FieldTable<Cfg>& f) {
  add_real<Cfg>(f, "T", &Cfg::T);
  add_vector<Cfg, 2>(f, "M_const", &Cfg::M_const);
  f.push_back({"acceleration", {[](Cfg& c, const py::handle& v) { c.acceleration = parse_accel(v); },
                                [](const Cfg& c) -> py::object { return py::str(accel_name(c.acceleration)); }}});
  const std::string max_force = qualified<Cfg>("max_force");
  f.push_back({"max_force", {[max_force](Cfg& c, const py::handle& v) {
                               c.limit.max_force = vector_arg<2>(v, max_force.c_str(), false);
                             },
                             [](const Cfg& c) -> py::object { return to_numpy(c.limit.max_force); }}});
  auto fault_real = [&f](const char* name, double FaultPolicy::*member) {
    const std::string full = qualified<Cfg>(name);
    f.push_back({name, {[member, full](Cfg& c, const py::handle& v) { c.faults.*member = real_arg(v, full); },
                        [member](const Cfg& c) -> py::object { return py::float_(c.faults.*member); }}});
  };
  fault_real("max_abs_position", &FaultPolicy::max_abs_position);
  fault_real("max_abs_angle", &FaultPolicy::max_abs_angle);
  fault_real("max_abs_velocity", &FaultPolicy::max_abs_velocity);
  fault_real("max_abs_rate", &FaultPolicy::max_abs_rate);
  f.push_back({"max_hold_samples", {[](Cfg& c, const py::handle& v) { c.faults.max_hold_samples = py::cast<int>(v); },
                                    [](const Cfg& c) -> py::object { return py::int_(c.faults.max_hold_samples); }}});
  f.push_back({"reference", {[](Cfg& c, const py::handle& v) { c.reference = py::cast<QuinticReference>(v); },
                             [](const Cfg& c) -> py::object { return py::cast(c.reference); }}});
  f.push_back({"nominal", {[](Cfg& c, const py::handle& v) { c.nominal = py::cast<CraneParams>(v); },
                           [](const Cfg& c) -> py::object { return py::cast(c.nominal); }}});
}

template <class Cfg>
const FieldTable<Cfg>& config_fields();

template <>
const FieldTable<SlidingModeConfig>& config_fields<SlidingModeConfig>() {
  static const FieldTable<SlidingModeConfig> fields = [] {
    using C = SlidingModeConfig;
    FieldTable<C> f;
    add_vector<C, 2>(f, "Gamma", &C::Gamma);
    add_vector<C, 2>(f, "Lambda", &C::Lambda);
    add_vector<C, 2>(f, "K", &C::K);
    add_vector<C, 2>(f, "boundary_layer", &C::boundary_layer);
    f.push_back({"switching", {[](C& c, const py::handle& v) { c.switching = parse_switching(v); },
                               [](const C& c) -> py::object { return py::str(switching_name(c.switching)); }}});
    add_common_fields(f);
    return f;
  }();
  return fields;
}

template <>
const FieldTable<TdeLqrConfig>& config_fields<TdeLqrConfig>() {
  static const FieldTable<TdeLqrConfig> fields = [] {
    using C = TdeLqrConfig;
    FieldTable<C> f;
    add_vector<C, 6>(f, "Q", &C::Q);
    add_real<C>(f, "R", &C::R);
    add_common_fields(f);
    return f;
  }();
  return fields;
}

template <class Cfg>
Cfg config_with(Cfg c, const py::kwargs& kw) {
  const auto& table = config_fields<Cfg>();
  for (const auto& item : kw) {
    const std::string key = py::str(item.first);
    const ConfigField<Cfg>* field = nullptr;
    for (const auto& [name, f] : table)
      if (name == key) field = &f;
    if (!field) {
      std::string known;
      for (const auto& nf : table) known += (known.empty() ? "" : ", ") + nf.first;
      throw py::type_error(std::string(ConfigTraits<Cfg>::name) + " got an unexpected keyword '" + key +
                           "' (known: " + known + ")");
    }
    field->set(c, item.second);
  }
  c.throw_if_invalid();
  return c;
}

template <class Cfg>
py::dict config_dict(const Cfg& c) {
  py::dict d;
  for (const auto& [name, f] : config_fields<Cfg>()) d[name.c_str()] = f.get(c);
  return d;
}

// Binds a configuration class: keyword constructor, read-only fields, replace, to_dict, pickle.
template <class Cfg>
py::class_<Cfg> bind_config(py::module_& m, const char* doc, Cfg (*defaults)()) {
  py::class_<Cfg> cls(m, ConfigTraits<Cfg>::name, doc);
  cls.def(py::init([defaults](const py::kwargs& kw) { return config_with(defaults(), kw); }))
      .def("replace", [](const Cfg& c, const py::kwargs& kw) { return config_with(c, kw); },
           "A copy with the given fields changed (validated like the constructor).")
      .def("to_dict", &config_dict<Cfg>, "All fields as a dict.")
      .def("__repr__", [](const Cfg& c) {
        return std::string(ConfigTraits<Cfg>::name) + "(" + std::string(py::str(config_dict(c))) + ")";
      })
      .def(py::pickle([](const Cfg& c) { return config_dict(c); },
                      [defaults](const py::dict& d) {
                        py::kwargs kw;
                        for (const auto& it : d) kw[it.first] = it.second;
                        return config_with(defaults(), kw);
                      }));
  for (const auto& [name, f] : config_fields<Cfg>()) {
    const auto getter = f.get;
    cls.def_property_readonly(name.c_str(), [getter](const Cfg& c) { return getter(c); });
  }
  return cls;
}

SlidingModeConfig asmc_defaults_fn() { return asmc_tde_defaults(); }
TdeLqrConfig tde_lqr_defaults_fn() { return TdeLqrConfig{}; }

py::dict output_dict(const ControlOutput& o) {
  py::dict d;
  d["force"] = to_numpy(o.force);
  d["unclipped"] = to_numpy(o.unclipped);
  d["s"] = to_numpy(o.s);
  d["e"] = to_numpy(o.e);
  d["e_a"] = to_numpy(o.e_a);
  d["f_hat"] = to_numpy(o.f_hat);
  d["qdd_est"] = to_numpy(o.qdd_est);
  d["status"] = o.status;
  d["fault"] = o.fault;
  return d;
}

// update() for Python: measurements are checked for shape only, never for finiteness, so the
// controller's own fault policy can be exercised from Python.
template <class C>
py::dict py_update(C& ctrl, const py::object& q, const py::object& qd, double t) {
  Measurement m;
  m.q = vector_arg<6>(q, "q", false);
  m.qd = vector_arg<6>(qd, "qd", false);
  ControlOutput out;
  ctrl.update(m, t, out);
  return output_dict(out);
}

}  // namespace

void bind_control(py::module_& m) {
  py::enum_<ControlStatus>(m, "ControlStatus", "Result of one controller update.")
      .value("OK", ControlStatus::kOk)
      .value("SATURATED", ControlStatus::kSaturated)
      .value("HOLDING_FORCE", ControlStatus::kHoldingForce)
      .value("FAULT", ControlStatus::kFault);
  py::enum_<MeasurementFault>(m, "MeasurementFault", "Why a sample was rejected.")
      .value("NONE", MeasurementFault::kNone)
      .value("NON_FINITE", MeasurementFault::kNonFinite)
      .value("OUT_OF_RANGE", MeasurementFault::kOutOfRange)
      .value("TIME_NOT_INCREASING", MeasurementFault::kTimeNotIncreasing)
      .value("NON_FINITE_FORCE", MeasurementFault::kNonFiniteForce)
      .value("MODEL_SINGULAR", MeasurementFault::kModelSingular)
      .value("LATCHED", MeasurementFault::kLatched);

  py::class_<QuinticReference>(m, "QuinticReference", R"doc(
Quintic rest-to-rest reference per trolley axis (eq. 23-24).

Parameters
----------
start, goal : array_like, shape (2,)
    Start and goal positions [m].
duration : array_like, shape (2,)
    Travel times T_x, T_y [s], > 0.
)doc")
      .def(py::init([](const py::object& start, const py::object& goal, const py::object& duration) {
        QuinticReference r;
        r.start = vector_arg<2>(start, "start");
        r.goal = vector_arg<2>(goal, "goal");
        r.duration = vector_arg<2>(duration, "duration", false);
        const ConfigStatus st = r.validate();
        if (!st.ok()) throw py::value_error(st.message);
        return r;
      }), py::arg("start") = std::vector<double>{0.0, 0.0}, py::arg("goal") = std::vector<double>{3.0, 3.0},
           py::arg("duration") = std::vector<double>{30.0, 20.0})
      .def_property_readonly("start", [](const QuinticReference& r) { return to_numpy(r.start); })
      .def_property_readonly("goal", [](const QuinticReference& r) { return to_numpy(r.goal); })
      .def_property_readonly("duration", [](const QuinticReference& r) { return to_numpy(r.duration); })
      .def("sample", [](const QuinticReference& r, double t) {
        const ReferenceSample s = r.sample(t);
        return py::make_tuple(to_numpy(s.pos), to_numpy(s.vel), to_numpy(s.acc));
      }, py::arg("t"), "(position, velocity, acceleration) at time t, each shape (2,).")
      .def("__repr__", [](const QuinticReference& r) {
        std::ostringstream os;
        os << "QuinticReference(start=[" << r.start[0] << ", " << r.start[1] << "], goal=[" << r.goal[0] << ", "
           << r.goal[1] << "], duration=[" << r.duration[0] << ", " << r.duration[1] << "])";
        return os.str();
      })
      .def(py::pickle([](const QuinticReference& r) { return py::make_tuple(to_numpy(r.start), to_numpy(r.goal), to_numpy(r.duration)); },
                      [](const py::tuple& t) {
                        QuinticReference r;
                        r.start = vector_arg<2>(t[0], "start");
                        r.goal = vector_arg<2>(t[1], "goal");
                        r.duration = vector_arg<2>(t[2], "duration");
                        return r;
                      }));

  bind_config<SlidingModeConfig>(m, R"doc(
Gains and options of the sliding-mode controllers, immutable.

Parameters
----------
**overrides
    Gamma, M_const, Lambda, K, boundary_layer, max_force (each 2 numbers); T (float);
    switching ('sign' | 'saturation'); acceleration ('velocity_difference' |
    'position_second_difference'); max_abs_position, max_abs_angle, max_abs_velocity,
    max_abs_rate (float), max_hold_samples (int); reference (QuinticReference); nominal
    (CraneParams). Defaults: Table 1's ASMC-TDE gains.

Raises
------
ValueError
    A value out of range; the message names the field.
)doc", &asmc_defaults_fn)
      .def_static("asmc_tde_defaults", [](const py::kwargs& kw) { return config_with(asmc_tde_defaults(), kw); },
                  "Table 1's ASMC-TDE gains, with overrides.")
      .def_static("smc_sac_defaults", [](const py::kwargs& kw) { return config_with(smc_sac_defaults(), kw); },
                  "The SMC-SAC baseline's gains (Lambda_s = diag(10, 13), K_s = diag(5, 10)), with overrides.");

  bind_config<TdeLqrConfig>(m, R"doc(
Configuration of the TDE-LQR swing-damping controller, immutable.

Parameters
----------
**overrides
    Q (6 weights on [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload]), R (weight on the
    commanded acceleration), T, M_const, acceleration, max_force, the fault-policy fields,
    reference, nominal: as for SlidingModeConfig.

Raises
------
ValueError
    A value out of range; the message names the field.
)doc", &tde_lqr_defaults_fn);

  py::class_<Controller>(m, "Controller", "Real-time controller interface (noexcept, allocation-free update).")
      .def_property_readonly("name", &Controller::name)
      .def_property_readonly("period", &Controller::period)
      .def("reset", &Controller::reset, "Clear the history and a latched fault.");

  py::class_<AsmcTde, Controller>(m, "AsmcTde", R"doc(
ASMC-TDE controller of the paper (eq. 7-12).

Parameters
----------
config : SlidingModeConfig, optional
    Defaults to Table 1's gains.
)doc")
      .def(py::init<const SlidingModeConfig&>(), py::arg("config") = asmc_tde_defaults())
      .def_property_readonly("config", &AsmcTde::config)
      .def("update", &py_update<AsmcTde>, py::arg("q"), py::arg("qd"), py::arg("t"),
           "One control sample; returns a dict with force, s, e, e_a, f_hat, qdd_est, status, fault.")
      .def(py::pickle([](const AsmcTde& c) { return py::make_tuple(c.config()); },
                      [](const py::tuple& t) { return AsmcTde(py::cast<SlidingModeConfig>(t[0])); }));

  py::class_<SmcSac, Controller>(m, "SmcSac", R"doc(
SMC-SAC baseline (eq. 25) in one of its two readings.

Parameters
----------
reading : {'model', 'plain'}
    'model': f_a from the nominal model; 'plain': f_a = 0.
config : SlidingModeConfig, optional
    Defaults to the baseline's gains.
)doc")
      .def(py::init([](const std::string& reading, const SlidingModeConfig& c) {
        if (reading != "model" && reading != "plain")
          throw py::value_error("SmcSac.reading must be 'model' or 'plain', got '" + reading + "'");
        return SmcSac(reading == "model" ? SmcSacReading::kModel : SmcSacReading::kPlain, c);
      }), py::arg("reading") = "model", py::arg("config") = smc_sac_defaults())
      .def_property_readonly("config", &SmcSac::config)
      .def_property_readonly("reading", [](const SmcSac& c) { return c.reading() == SmcSacReading::kModel ? "model" : "plain"; })
      .def("update", &py_update<SmcSac>, py::arg("q"), py::arg("qd"), py::arg("t"),
           "One control sample; returns a dict with force, s, e, e_a, f_hat, qdd_est, status, fault.")
      .def(py::pickle([](const SmcSac& c) { return py::make_tuple(c.reading() == SmcSacReading::kModel ? "model" : "plain", c.config()); },
                      [](const py::tuple& t) {
                        const std::string r = py::cast<std::string>(t[0]);
                        return SmcSac(r == "model" ? SmcSacReading::kModel : SmcSacReading::kPlain,
                                      py::cast<SlidingModeConfig>(t[1]));
                      }));
  py::class_<TdeLqr, Controller>(m, "TdeLqr", R"doc(
TDE-LQR: the TDE inner loop of ASMC-TDE with an LQR outer loop on tracking error and swing.

Parameters
----------
config : TdeLqrConfig, optional
    Weights and options; the gains are computed from the nominal model at construction.
)doc")
      .def(py::init<const TdeLqrConfig&>(), py::arg("config") = TdeLqrConfig{})
      .def_property_readonly("config", &TdeLqr::config)
      .def_property_readonly("gain", [](const TdeLqr& c) {
        py::array_t<double> out({2, 6});
        auto r = out.mutable_unchecked<2>();
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 6; ++j) r(i, j) = c.gain()(i, j);
        return out;
      }, "State-feedback gains, shape (2, 6): rows x, y; columns e_a, ed_a, th_hook, th_payload, rates.")
      .def("update", &py_update<TdeLqr>, py::arg("q"), py::arg("qd"), py::arg("t"),
           "One control sample; returns a dict with force, s (the outer-loop correction), e, e_a, f_hat, qdd_est, status, fault.")
      .def(py::pickle([](const TdeLqr& c) { return py::make_tuple(c.config()); },
                      [](const py::tuple& t) { return TdeLqr(py::cast<TdeLqrConfig>(t[0])); }));

  m.def("pendulum_axis_model", [](const CraneParams& p) {
    Mat6x6 A;
    Vec6 B;
    pendulum_axis_model(p, A, B);
    return py::make_tuple(to_numpy(A), to_numpy(B));
  }, py::arg("params"),
     "Linearised swing of one axis at rest driven by the trolley acceleration: (A (6, 6), B (6,)) "
     "for z = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload].");
}

}  // namespace antisway::bindings
