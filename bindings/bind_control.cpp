// Bindings of the reference, the controllers and their configuration.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/controller.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/control/reference.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::Arg;
using py_convert::instance_arg;
using py_convert::int_arg;
using py_convert::real_arg;
using py_convert::repr_of;
using py_convert::string_arg;
using py_convert::to_numpy;
using py_convert::vector_arg;

// FaultPolicy::validate() accepts max_hold_samples in [0, kMaxHoldSamples]; checked here too so
// that an integer beyond the range of int gets the same message.
constexpr long long kMaxHoldSamples = 1000000;

const char* switching_name(Switching s) { return s == Switching::kSign ? "sign" : "saturation"; }
const char* accel_name(AccelerationEstimate a) {
  return a == AccelerationEstimate::kVelocityDifference ? "velocity_difference" : "position_second_difference";
}

Switching parse_switching(const py::handle& v, const std::string& name) {
  const char* allowed = "'sign' or 'saturation'";
  const std::string s = string_arg(v, name, allowed);
  if (s == "sign") return Switching::kSign;
  if (s == "saturation") return Switching::kSaturation;
  throw py::value_error(name + " must be " + allowed + ", got " + repr_of(v));
}

AccelerationEstimate parse_accel(const py::handle& v, const std::string& name) {
  const char* allowed = "'velocity_difference' or 'position_second_difference'";
  const std::string s = string_arg(v, name, allowed);
  if (s == "velocity_difference") return AccelerationEstimate::kVelocityDifference;
  if (s == "position_second_difference") return AccelerationEstimate::kPositionSecondDifference;
  throw py::value_error(name + " must be " + allowed + ", got " + repr_of(v));
}

// Keyword fields of a controller configuration: one table per type for the constructor,
// replace(), to_dict() and the properties. The fields every TDE-based controller shares come
// from add_common_fields().
template <class Cfg>
struct ConfigField {
  std::function<void(Cfg&, const py::handle&)> set;
  std::function<py::object(const Cfg&)> get;
  std::string doc;  // the property's docstring
};
template <class Cfg>
using FieldTable = std::vector<std::pair<std::string, ConfigField<Cfg>>>;

template <class Cfg>
struct ConfigTraits;
template <>
struct ConfigTraits<SlidingModeConfig> {
  static constexpr const char* name = "SlidingModeConfig";
  static constexpr const char* nominal_doc =
      "The controller's nominal plant (CraneParams): l1, l2 enter q_lu; SMC-SAC 'model' uses all of it.";
};
template <>
struct ConfigTraits<TdeLqrConfig> {
  static constexpr const char* name = "TdeLqrConfig";
  static constexpr const char* nominal_doc =
      "The controller's nominal plant (CraneParams): m1, m2, l1, l2, g, d_1 .. d_4 set the LQR gain.";
};

template <class Cfg>
std::string qualified(const char* field) {
  return std::string(ConfigTraits<Cfg>::name) + "." + field;
}

// The core reports the fault policy and the actuator limit under their own struct names; in
// Python they are fields of the configuration.
template <class Cfg>
std::string requalify(const std::string& message) {
  for (const std::string owner : {"FaultPolicy.", "ActuatorLimit."})
    if (message.rfind(owner, 0) == 0) return std::string(ConfigTraits<Cfg>::name) + "." + message.substr(owner.size());
  return message;
}

template <class Cfg, int N>
void add_vector(FieldTable<Cfg>& f, const char* name, Eigen::Matrix<double, N, 1> Cfg::*member, const char* doc) {
  const std::string full = qualified<Cfg>(name);
  f.push_back({name, {[member, full](Cfg& c, const py::handle& v) { c.*member = vector_arg<N>(v, full, false); },
                      [member](const Cfg& c) -> py::object { return to_numpy(c.*member); }, doc}});
}

template <class Cfg>
void add_real(FieldTable<Cfg>& f, const char* name, double Cfg::*member, const char* doc) {
  const std::string full = qualified<Cfg>(name);
  f.push_back({name, {[member, full](Cfg& c, const py::handle& v) { c.*member = real_arg(v, full); },
                      [member](const Cfg& c) -> py::object { return py::float_(c.*member); }, doc}});
}

template <class Cfg>
void add_common_fields(FieldTable<Cfg>& f) {
  add_real<Cfg>(f, "T", &Cfg::T, "Sampling period, also the delay of the time-delay estimation [s], > 0.");
  add_vector<Cfg, 2>(f, "M_const", &Cfg::M_const,
                     "Nominal mass matrix of the trolley axes (diagonal) [kg], shape (2,), each > 0.");
  const std::string accel = qualified<Cfg>("acceleration");
  f.push_back({"acceleration", {[accel](Cfg& c, const py::handle& v) { c.acceleration = parse_accel(v, accel); },
                                [](const Cfg& c) -> py::object { return py::str(accel_name(c.acceleration)); },
                                "Acceleration estimate of the TDE buffer: 'velocity_difference' or "
                                "'position_second_difference'."}});
  const std::string max_force = qualified<Cfg>("max_force");
  f.push_back({"max_force", {[max_force](Cfg& c, const py::handle& v) {
                               c.limit.max_force = vector_arg<2>(v, max_force, false);
                             },
                             [](const Cfg& c) -> py::object { return to_numpy(c.limit.max_force); },
                             "Actuator limit per axis [N], shape (2,), each > 0; inf (the default) disables it."}});
  auto fault_real = [&f](const char* name, double FaultPolicy::*member, const char* doc) {
    const std::string full = qualified<Cfg>(name);
    f.push_back({name, {[member, full](Cfg& c, const py::handle& v) { c.faults.*member = real_arg(v, full); },
                        [member](const Cfg& c) -> py::object { return py::float_(c.faults.*member); }, doc}});
  };
  fault_real("max_abs_position", &FaultPolicy::max_abs_position,
             "Plausibility bound on |x|, |y| [m], > 0; a sample beyond it is rejected.");
  fault_real("max_abs_angle", &FaultPolicy::max_abs_angle,
             "Plausibility bound on |th1| .. |th4| [rad], in (0, pi/2); a sample beyond it is rejected.");
  fault_real("max_abs_velocity", &FaultPolicy::max_abs_velocity,
             "Plausibility bound on |xd|, |yd| [m/s], > 0; a sample beyond it is rejected.");
  fault_real("max_abs_rate", &FaultPolicy::max_abs_rate,
             "Plausibility bound on the angular rates [rad/s], > 0; a sample beyond it is rejected.");
  const std::string hold = qualified<Cfg>("max_hold_samples");
  f.push_back({"max_hold_samples",
               {[hold](Cfg& c, const py::handle& v) {
                  c.faults.max_hold_samples = static_cast<int>(int_arg(v, hold, 0, kMaxHoldSamples));
                },
                [](const Cfg& c) -> py::object { return py::int_(c.faults.max_hold_samples); },
                "Invalid samples in a row bridged by holding the force before the fault latches, in "
                "[0, 1000000]."}});
  const std::string reference = qualified<Cfg>("reference");
  f.push_back({"reference",
               {[reference](Cfg& c, const py::handle& v) {
                  c.reference = instance_arg<QuinticReference>(v, reference, "a QuinticReference");
                },
                [](const Cfg& c) -> py::object { return py::cast(c.reference); },
                "The trolley reference the controller tracks (QuinticReference)."}});
  const std::string nominal = qualified<Cfg>("nominal");
  f.push_back({"nominal",
               {[nominal](Cfg& c, const py::handle& v) {
                  c.nominal = instance_arg<CraneParams>(v, nominal, "a CraneParams");
                },
                [](const Cfg& c) -> py::object { return py::cast(c.nominal); },
                ConfigTraits<Cfg>::nominal_doc}});
}

template <class Cfg>
const FieldTable<Cfg>& config_fields();

template <>
const FieldTable<SlidingModeConfig>& config_fields<SlidingModeConfig>() {
  static const FieldTable<SlidingModeConfig> fields = [] {
    using C = SlidingModeConfig;
    FieldTable<C> f;
    add_vector<C, 2>(f, "Gamma", &C::Gamma,
                     "Sliding surface matrix of s = ed + Gamma e (diagonal) [1/s], shape (2,), each > 0.");
    add_vector<C, 2>(f, "Lambda", &C::Lambda, "Switching gain Lambda (diagonal) [m/s^2], shape (2,), each > 0.");
    add_vector<C, 2>(f, "K", &C::K, "Linear gain K on s (diagonal) [1/s], shape (2,), each > 0.");
    add_vector<C, 2>(f, "boundary_layer", &C::boundary_layer,
                     "Width phi of the 'saturation' switching sat(s / phi) [m/s], shape (2,), each > 0.");
    const std::string switching = qualified<C>("switching");
    f.push_back({"switching", {[switching](C& c, const py::handle& v) { c.switching = parse_switching(v, switching); },
                               [](const C& c) -> py::object { return py::str(switching_name(c.switching)); },
                               "Switching function: 'sign' (the paper's) or 'saturation' (sat(s / boundary_layer))."}});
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
    add_vector<C, 6>(f, "Q", &C::Q,
                     "LQR weights on z = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload], each > 0.");
    add_real<C>(f, "R", &C::R, "LQR weight on the commanded trolley acceleration v, > 0.");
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
  const ConfigStatus st = c.validate();
  if (!st.ok()) throw py::value_error(requalify<Cfg>(st.message));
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
  const std::string name = ConfigTraits<Cfg>::name;
  py::class_<Cfg> cls(m, ConfigTraits<Cfg>::name, doc);
  const std::string replace_doc = R"doc(Return a copy with the given fields changed.

Parameters
----------
**kwargs
    Fields to change, validated like the constructor's.

Returns
-------
)doc" + name + R"doc(
    The new configuration; this object is unchanged.

Raises
------
ValueError
    If a value has the wrong type or is out of range (the message names the field).
TypeError
    For an unknown keyword.
)doc";
  cls.def(py::init([defaults](const py::kwargs& kw) { return config_with(defaults(), kw); }))
      .def("replace", [](const Cfg& c, const py::kwargs& kw) { return config_with(c, kw); }, replace_doc.c_str())
      .def("to_dict", &config_dict<Cfg>, R"doc(Return all fields as a dict.

Returns
-------
dict
    Field name to value (numpy arrays for the vectors, str for the options, QuinticReference and
    CraneParams for reference and nominal), in the order of the properties; also the pickle state.
)doc")
      .def("__repr__", [](const Cfg& c) {
        return std::string(ConfigTraits<Cfg>::name) + "(" + std::string(py::str(config_dict(c))) + ")";
      })
      .def(py::pickle([](const Cfg& c) { return config_dict(c); },
                      [defaults](const py::dict& d) {
                        py::kwargs kw;
                        for (const auto& it : d) kw[it.first] = it.second;
                        return config_with(defaults(), kw);
                      }));
  for (const auto& [field, f] : config_fields<Cfg>()) {
    const auto getter = f.get;
    cls.def_property_readonly(field.c_str(), [getter](const Cfg& c) { return getter(c); }, f.doc.c_str());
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
py::dict py_update(C& ctrl, const py::object& q, const py::object& qd, const Arg<double>& t, const std::string& where) {
  Measurement m;
  m.q = vector_arg<6>(q, where + ": q", false);
  m.qd = vector_arg<6>(qd, where + ": qd", false);
  const double time = real_arg(t.obj, where + ": t");
  py_convert::ensure_not_busy(&ctrl, where);
  ControlOutput out;
  ctrl.update(m, time, out);
  return output_dict(out);
}

std::string update_doc(const char* s_meaning, const char* e_meaning, const char* f_hat_meaning) {
  return std::string(R"doc(Compute the force of one control sample.

Call it once every period T with the sample's time; samples that never arrive are
accounted for from the time stamps. An invalid sample (non-finite, outside the plausibility bounds, time not increasing)
is handled by the fault policy (status and fault), never raised.

Parameters
----------
q : array_like, shape (6,)
    Measured coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad].
qd : array_like, shape (6,)
    Measured rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s].
t : float
    Sample time [s].

Returns
-------
dict
    force : numpy.ndarray, shape (2,)
        Command to apply, [Fx, Fy] [N] (after the actuator limit).
    unclipped : numpy.ndarray, shape (2,)
        The law's command before the actuator limit [N].
    s : numpy.ndarray, shape (2,)
        )doc") + s_meaning + R"doc(
    e : numpy.ndarray, shape (2,)
        )doc" + e_meaning + R"doc(
    e_a : numpy.ndarray, shape (2,)
        Tracking error q_a - q_r [m].
    f_hat : numpy.ndarray, shape (2,)
        )doc" + f_hat_meaning + R"doc(
    qdd_est : numpy.ndarray, shape (6,)
        Acceleration estimate of the TDE buffer [m/s^2, m/s^2, rad/s^2 x 4].
    status : ControlStatus
        OK, SATURATED, HOLDING_FORCE or FAULT.
    fault : MeasurementFault
        Why the sample was rejected (NONE if it was accepted).

Raises
------
ValueError
    If q or qd does not have shape (6,), or t is not a real number.
)doc";
}

constexpr const char* kSurface = "Sliding surface s = ed + Gamma e (eq. 8) [m/s].";
constexpr const char* kCombined = "Combined error e = q_a - q_r - q_lu (eq. 7) [m].";
constexpr const char* kTdeEstimate = "Lumped-term estimate f_hat = F(t - T) - M_const qdd_a(t - T) (eq. 12) [N].";

template <class Cfg>
const Cfg& config_arg(const Arg<Cfg>& c, const char* owner) {
  const std::string type = ConfigTraits<Cfg>::name;
  return instance_arg<Cfg>(c.obj, std::string(owner) + ".config", "a " + type);
}

const char* reading_name(SmcSacReading r) { return r == SmcSacReading::kModel ? "model" : "plain"; }

SmcSacReading reading_arg(const py::handle& v) {
  const std::string r = string_arg(v, "SmcSac.reading", "'model' or 'plain'");
  if (r != "model" && r != "plain") throw py::value_error("SmcSac.reading must be 'model' or 'plain', got " + repr_of(v));
  return r == "model" ? SmcSacReading::kModel : SmcSacReading::kPlain;
}

QuinticReference checked_reference(const py::handle& start, const py::handle& goal, const py::handle& duration) {
  QuinticReference r;
  r.start = vector_arg<2>(start, "QuinticReference.start");
  r.goal = vector_arg<2>(goal, "QuinticReference.goal");
  r.duration = vector_arg<2>(duration, "QuinticReference.duration", false);
  const ConfigStatus st = r.validate();
  if (!st.ok()) throw py::value_error(st.message);
  return r;
}

}  // namespace

void bind_control(py::module_& m) {
  py::enum_<ControlStatus>(m, "ControlStatus", "Result of one controller update (ordered by severity).")
      .value("OK", ControlStatus::kOk, "The law's force is applied.")
      .value("SATURATED", ControlStatus::kSaturated, "The force was clipped to max_force (see 'unclipped').")
      .value("HOLDING_FORCE", ControlStatus::kHoldingForce, "Invalid sample: the last valid force is held.")
      .value("FAULT", ControlStatus::kFault, "Too many invalid samples: zero force, latched until reset().");
  py::enum_<MeasurementFault>(m, "MeasurementFault", "Why a sample was rejected (NONE if it was accepted).")
      .value("NONE", MeasurementFault::kNone, "Accepted.")
      .value("NON_FINITE", MeasurementFault::kNonFinite, "NaN or infinity in q, qd or the time.")
      .value("OUT_OF_RANGE", MeasurementFault::kOutOfRange, "Outside the plausibility bounds (max_abs_*).")
      .value("TIME_NOT_INCREASING", MeasurementFault::kTimeNotIncreasing, "The time did not increase.")
      .value("NON_FINITE_FORCE", MeasurementFault::kNonFiniteForce, "The control law produced a non-finite force.")
      .value("MODEL_SINGULAR", MeasurementFault::kModelSingular, "A model-based law met a singular matrix.")
      .value("LATCHED", MeasurementFault::kLatched, "A fault is latched: the sample is ignored until reset().");

  py::class_<QuinticReference>(m, "QuinticReference", R"doc(Quintic rest-to-rest reference per trolley axis (eq. 23-24), immutable.

x_r(t) = x0 + (xd - x0) (10 tau^3 - 15 tau^4 + 6 tau^5), tau = t / T_x, with zero velocity and
acceleration at both ends; the start is held before t = 0, the goal after t = T_x (likewise y).

Parameters
----------
start : array_like, shape (2,), optional
    Start position [x0, y0] [m], finite (default [0, 0]).
goal : array_like, shape (2,), optional
    Goal position [m], finite (default [3, 3]).
duration : array_like, shape (2,), optional
    Travel times [T_x, T_y] [s], each > 0 and finite (default [30, 20]).

Raises
------
ValueError
    If an argument has the wrong shape or a value out of range; the message names it, e.g.
    "QuinticReference.start".
)doc")
      .def(py::init([](const py::object& start, const py::object& goal, const py::object& duration) {
        return checked_reference(start, goal, duration);
      }), py::arg("start") = std::vector<double>{0.0, 0.0}, py::arg("goal") = std::vector<double>{3.0, 3.0},
           py::arg("duration") = std::vector<double>{30.0, 20.0})
      .def_property_readonly("start", [](const QuinticReference& r) { return to_numpy(r.start); },
                             "Start position [x0, y0] [m], shape (2,).")
      .def_property_readonly("goal", [](const QuinticReference& r) { return to_numpy(r.goal); },
                             "Goal position [m], shape (2,).")
      .def_property_readonly("duration", [](const QuinticReference& r) { return to_numpy(r.duration); },
                             "Travel times [T_x, T_y] [s], shape (2,).")
      .def("sample", [](const QuinticReference& r, const Arg<double>& t) {
        const ReferenceSample s = r.sample(real_arg(t.obj, "QuinticReference.sample: t"));
        return py::make_tuple(to_numpy(s.pos), to_numpy(s.vel), to_numpy(s.acc));
      }, py::arg("t"), R"doc(Evaluate the reference at one time.

Parameters
----------
t : float
    Time [s]; before 0 the start is held, after the travel time the goal (NaN: the start).

Returns
-------
tuple of numpy.ndarray
    (position [m], velocity [m/s], acceleration [m/s^2]), each shape (2,).

Raises
------
ValueError
    If t is not a real number.
)doc")
      .def("__repr__", [](const QuinticReference& r) {
        std::ostringstream os;
        os << "QuinticReference(start=[" << r.start[0] << ", " << r.start[1] << "], goal=[" << r.goal[0] << ", "
           << r.goal[1] << "], duration=[" << r.duration[0] << ", " << r.duration[1] << "])";
        return os.str();
      })
      .def(py::pickle([](const QuinticReference& r) { return py::make_tuple(to_numpy(r.start), to_numpy(r.goal), to_numpy(r.duration)); },
                      [](const py::tuple& t) {
                        if (t.size() != 3)
                          throw py::value_error("QuinticReference: pickle state must be (start, goal, duration)");
                        return checked_reference(t[0], t[1], t[2]);
                      }));

  bind_config<SlidingModeConfig>(m, R"doc(Gains and options of the sliding-mode controllers, immutable.

Used by AsmcTde and SmcSac. The defaults are Table 1's ASMC-TDE gains; smc_sac_defaults()
gives the baseline's. Every field is also a read-only property of the same name (see there for
its unit).

Parameters
----------
**kwargs
    Fields to set; the others keep their defaults:

    Gamma, Lambda, K, boundary_layer, M_const, max_force : array_like, shape (2,)
        Per-axis gains and limits, each > 0 (max_force may be inf). Defaults: Gamma (12, 15)
        [1/s], Lambda (1.5, 2.5) [m/s^2], K (5, 10) [1/s], boundary_layer (0.05, 0.05) [m/s],
        M_const (0.7, 0.7) [kg], max_force (inf, inf) [N].
    T : float
        Sampling period [s], > 0 (default 0.002).
    switching : {'sign', 'saturation'}
        Switching function (default 'sign').
    acceleration : {'velocity_difference', 'position_second_difference'}
        Acceleration estimate of the TDE buffer (default 'velocity_difference').
    max_abs_position, max_abs_angle, max_abs_velocity, max_abs_rate : float
        Plausibility bounds, > 0, max_abs_angle < pi/2. Defaults: 1e3 [m], 1.5 [rad],
        1e2 [m/s], 1e2 [rad/s].
    max_hold_samples : int
        Invalid samples bridged before the fault latches, in [0, 1000000] (default 5).
    reference : QuinticReference
        The trolley reference (default QuinticReference()).
    nominal : CraneParams
        The controller's nominal plant (default CraneParams()).

Raises
------
ValueError
    If a value has the wrong type or is out of range; the message names the field, e.g.
    "SlidingModeConfig.max_hold_samples", and what it allows.
TypeError
    For an unknown keyword.
)doc", &asmc_defaults_fn)
      .def_static("asmc_tde_defaults", [](const py::kwargs& kw) { return config_with(asmc_tde_defaults(), kw); },
                  R"doc(Return Table 1's ASMC-TDE gains, with overrides (the same as the constructor).

Parameters
----------
**kwargs
    Fields to change, as for the constructor.

Returns
-------
SlidingModeConfig
    Gamma = (12, 15), Lambda = (1.5, 2.5), K = (5, 10), M_const = (0.7, 0.7), T = 0.002 s, with
    the overrides applied.

Raises
------
ValueError
    If a value has the wrong type or is out of range (the message names the field).
TypeError
    For an unknown keyword.
)doc")
      .def_static("smc_sac_defaults", [](const py::kwargs& kw) { return config_with(smc_sac_defaults(), kw); },
                  R"doc(Return the SMC-SAC baseline's gains (eq. 25), with overrides.

Parameters
----------
**kwargs
    Fields to change, as for the constructor.

Returns
-------
SlidingModeConfig
    Lambda_s = (10, 13), K_s = (5, 10), the other fields as for ASMC-TDE, with the overrides
    applied.

Raises
------
ValueError
    If a value has the wrong type or is out of range (the message names the field).
TypeError
    For an unknown keyword.
)doc");

  bind_config<TdeLqrConfig>(m, R"doc(Configuration of the TDE-LQR swing-damping controller, immutable.

Every field is also a read-only property of the same name (see there for its unit).

Parameters
----------
**kwargs
    Fields to set; the others keep their defaults:

    Q : array_like, shape (6,)
        LQR weights on z = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload], each > 0
        (default (400, 40, 200, 200, 20, 20)).
    R : float
        LQR weight on the commanded trolley acceleration, > 0 (default 1).
    T, M_const, acceleration, max_force, max_abs_position, max_abs_angle, max_abs_velocity,
    max_abs_rate, max_hold_samples, reference, nominal
        As for SlidingModeConfig, with the same defaults.

Raises
------
ValueError
    If a value has the wrong type or is out of range; the message names the field, e.g.
    "TdeLqrConfig.R", and what it allows.
TypeError
    For an unknown keyword.
)doc", &tde_lqr_defaults_fn);

  py::class_<Controller>(m, "Controller", R"doc(Real-time controller interface (noexcept, allocation-free update).

The base class of AsmcTde, SmcSac and TdeLqr; it has no constructor of its own.
)doc")
      .def_property_readonly("name", &Controller::name,
                             "Controller name: 'asmc_tde', 'smc_sac_model', 'smc_sac_plain' or 'tde_lqr'.")
      .def_property_readonly("period", &Controller::period, "Sampling period T the controller was designed for [s].")
      .def("reset", [](Controller& c) {
        py_convert::ensure_not_busy(&c, "Controller.reset");
        c.reset();
      },
           "Clear the history and a latched fault; the next update() is treated as the first sample.");

  py::class_<AsmcTde, Controller>(m, "AsmcTde", R"doc(ASMC-TDE controller of the paper (eq. 7-12).

F = f_hat + M_const (qdd_ac - Lambda sw(s) - K s), f_hat = F(t - T) - M_const qdd_a(t - T).

Parameters
----------
config : SlidingModeConfig, optional
    Gains and options (default: Table 1's gains, SlidingModeConfig()).

Raises
------
ValueError
    If config is not a SlidingModeConfig.
)doc")
      .def(py::init([](const Arg<SlidingModeConfig>& c) { return AsmcTde(config_arg(c, "AsmcTde")); }),
           py::arg("config") = asmc_tde_defaults())
      .def_property_readonly("config", &AsmcTde::config, "The configuration (SlidingModeConfig).")
      .def("update", [](AsmcTde& c, const py::object& q, const py::object& qd, const Arg<double>& t) {
        return py_update(c, q, qd, t, "AsmcTde.update");
      }, py::arg("q"), py::arg("qd"), py::arg("t"), update_doc(kSurface, kCombined, kTdeEstimate).c_str())
      .def(py::pickle([](const AsmcTde& c) { return py::make_tuple(c.config()); },
                      [](const py::tuple& t) {
                        if (t.size() != 1) throw py::value_error("AsmcTde: pickle state must be (config,)");
                        return AsmcTde(instance_arg<SlidingModeConfig>(t[0], "AsmcTde.config", "a SlidingModeConfig"));
                      }));

  py::class_<SmcSac, Controller>(m, "SmcSac", R"doc(SMC-SAC baseline (eq. 25) in one of its two readings.

F = f_a + M_const (qdd_ac - Lambda_s sw(s) - K_s s); the paper does not say where f_a comes
from (docs/controllers.md).

Parameters
----------
reading : {'model', 'plain'}, optional
    'model' (the default): f_a from the nominal model, F = M_a(q) u + h_a(q, qd);
    'plain': f_a = 0, F = M_const u.
config : SlidingModeConfig, optional
    Gains and options (default: the baseline's, SlidingModeConfig.smc_sac_defaults()).

Raises
------
ValueError
    If reading is not 'model' or 'plain', or config is not a SlidingModeConfig.
)doc")
      .def(py::init([](const Arg<std::string>& reading, const Arg<SlidingModeConfig>& c) {
        const SmcSacReading r = reading_arg(reading.obj);
        return SmcSac(r, config_arg(c, "SmcSac"));
      }), py::arg("reading") = "model", py::arg("config") = smc_sac_defaults())
      .def_property_readonly("config", &SmcSac::config, "The configuration (SlidingModeConfig).")
      .def_property_readonly("reading", [](const SmcSac& c) { return reading_name(c.reading()); },
                             "The reading of f_a: 'model' or 'plain'.")
      .def("update", [](SmcSac& c, const py::object& q, const py::object& qd, const Arg<double>& t) {
        return py_update(c, q, qd, t, "SmcSac.update");
      }, py::arg("q"), py::arg("qd"), py::arg("t"),
         update_doc(kSurface, kCombined,
                    "f_a as the nominal model sees it ('model'), zero ('plain') [N].").c_str())
      .def(py::pickle([](const SmcSac& c) { return py::make_tuple(reading_name(c.reading()), c.config()); },
                      [](const py::tuple& t) {
                        if (t.size() != 2) throw py::value_error("SmcSac: pickle state must be (reading, config)");
                        return SmcSac(reading_arg(t[0]),
                                      instance_arg<SlidingModeConfig>(t[1], "SmcSac.config", "a SlidingModeConfig"));
                      }));
  py::class_<TdeLqr, Controller>(m, "TdeLqr", R"doc(TDE-LQR: the TDE inner loop of ASMC-TDE with an LQR outer loop on error and swing.

F = f_hat + M_const v, v = qdd_r - K z per axis, z = [e_a, ed_a, th_hook, th_payload,
thd_hook, thd_payload] (docs/controllers.md, "TDE-LQR").

Parameters
----------
config : TdeLqrConfig, optional
    Weights and options (default TdeLqrConfig()); the gains are computed from the nominal
    model at construction.

Raises
------
ValueError
    If config is not a TdeLqrConfig, or no stabilising LQR gain exists for it.
)doc")
      .def(py::init([](const Arg<TdeLqrConfig>& c) { return TdeLqr(config_arg(c, "TdeLqr")); }),
           py::arg("config") = TdeLqrConfig{})
      .def_property_readonly("config", &TdeLqr::config, "The configuration (TdeLqrConfig).")
      .def_property_readonly("gain", [](const TdeLqr& c) {
        py::array_t<double> out({2, 6});
        auto r = out.mutable_unchecked<2>();
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 6; ++j) r(i, j) = c.gain()(i, j);
        return out;
      }, "State-feedback gains K, shape (2, 6): rows x, y; columns the entries of z (see TdeLqrConfig.Q).")
      .def("update", [](TdeLqr& c, const py::object& q, const py::object& qd, const Arg<double>& t) {
        return py_update(c, q, qd, t, "TdeLqr.update");
      }, py::arg("q"), py::arg("qd"), py::arg("t"),
         update_doc("The outer loop's correction K z, logged in place of a surface [m/s^2].",
                    "Tracking error q_a - q_r, as e_a [m].", kTdeEstimate).c_str())
      .def(py::pickle([](const TdeLqr& c) { return py::make_tuple(c.config()); },
                      [](const py::tuple& t) {
                        if (t.size() != 1) throw py::value_error("TdeLqr: pickle state must be (config,)");
                        return TdeLqr(instance_arg<TdeLqrConfig>(t[0], "TdeLqr.config", "a TdeLqrConfig"));
                      }));

  m.def("pendulum_axis_model", [](const Arg<CraneParams>& pa) {
    const CraneParams& p = instance_arg<CraneParams>(pa.obj, "pendulum_axis_model: params", "a CraneParams");
    Mat6x6 A;
    Vec6 B;
    pendulum_axis_model(p, A, B);
    return py::make_tuple(to_numpy(A), to_numpy(B));
  }, py::arg("params"), R"doc(Linearised swing of one axis at rest, driven by the trolley acceleration.

zdot = A z + B a for z = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload] and the
trolley acceleration a: the design model of TDE-LQR. It uses the x-plane damping d_1, d_3.

Parameters
----------
params : CraneParams
    The (nominal) crane.

Returns
-------
tuple of numpy.ndarray
    (A, B), shapes (6, 6) and (6,).

Raises
------
ValueError
    If params is not a CraneParams.
)doc");
}

}  // namespace antisway::bindings
