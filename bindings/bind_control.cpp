// Bindings of the controllers: the interface Controller (subclassable in Python through the
// trampoline of python_controller.hpp), ControlOutput, the built-in controllers (one template,
// bind_controller, for all of them) and their status enums. Their configurations are bound in
// bind_config.cpp.
#include <pybind11/numpy.h>
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <limits>
#include <string>
#include <tuple>
#include <utility>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/controller.hpp"
#include "antisway/control/input_shaper.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "convert.hpp"
#include "python_controller.hpp"
#include "value_type.hpp"

namespace py = pybind11;

namespace pybind11::detail {
// SmcSac's reading is the str 'model' or 'plain' in Python.
template <>
struct type_caster<antisway::SmcSacReading> {
  PYBIND11_TYPE_CASTER(antisway::SmcSacReading, const_name("str"));
  bool load(handle src, bool) {
    if (!isinstance<str>(src)) return false;
    const std::string s = src.cast<std::string>();
    if (s != "model" && s != "plain") return false;
    value = s == "model" ? antisway::SmcSacReading::kModel : antisway::SmcSacReading::kPlain;
    return true;
  }
  static handle cast(antisway::SmcSacReading r, return_value_policy, handle) {
    return str(r == antisway::SmcSacReading::kModel ? "model" : "plain").release();
  }
};
}  // namespace pybind11::detail

namespace antisway::py_convert {
template <>
struct FromPy<SmcSacReading> {
  using Shown = SmcSacReading;
  static SmcSacReading get(const py::handle& v, const std::string& name) {
    py::detail::make_caster<SmcSacReading> c;
    if (!c.load(v, false)) throw py::value_error(name + " must be 'model' or 'plain', got " + repr_of(v));
    return py::detail::cast_op<SmcSacReading>(c);
  }
};
}  // namespace antisway::py_convert

namespace antisway::bindings {
namespace {

using py_convert::Arg;
using py_convert::def_checked;
using py_convert::FromPy;
using py_convert::instance_arg;
using py_convert::real_arg;
using py_convert::repr_of;
using py_convert::to_numpy;
using py_convert::vector_arg;
using ArrayArg = Arg<py_convert::DoubleArray>;

constexpr const char* kControllerDoc = R"doc(Real-time controller interface; subclass it to write a controller in Python.

The base class of AsmcTde, SmcSac and TdeLqr. A Python subclass defines
update(self, q, qd, reference, t) returning the force [Fx, Fy] [N] (a length-2 sequence, or a
dict with key "force"), optionally reset(self), and its period (here, or as a class attribute
or property `period`); it then runs in _simulate like the built-in controllers, behind the same
fault policy: an invalid measurement or a non-finite force holds the last force, then latches
zero force; an exception in update stops the run and is raised by _simulate.

Parameters
----------
period : float, optional
    Sampling period T [s] (default None: the subclass defines `period`).
name : str, optional
    Name of the controller (default 'python'; a subclass may define `name` instead).
faults : FaultPolicy, optional
    Plausibility bounds and the hold-then-latch policy (default FaultPolicy()).
limit : ActuatorLimit, optional
    Actuator limit applied to the force returned by update (default ActuatorLimit(): none).

Raises
------
ValueError
    If an argument has the wrong type.
)doc";

constexpr const char* kAsmcTdeDoc = R"doc(ASMC-TDE controller of the paper (eq. 7-12).

F = f_hat + M_const (qdd_ac - Lambda sw(s) - K s), f_hat = F(t - T) - M_const qdd_a(t - T).

Parameters
----------
config : SlidingModeConfig, optional
    Gains and options (default: Table 1's gains, SlidingModeConfig()).

Raises
------
ValueError
    If config is not a SlidingModeConfig.
ConfigError
    If the configuration is invalid.
)doc";

constexpr const char* kSmcSacDoc = R"doc(SMC-SAC baseline (eq. 25) in one of its two readings.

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
)doc";

constexpr const char* kTdeLqrDoc = R"doc(TDE-LQR: the TDE inner loop of ASMC-TDE with an LQR outer loop on error and swing.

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
    If config is not a TdeLqrConfig.
ConfigError
    If the configuration is invalid, or no stabilising LQR gain exists for it.
)doc";

constexpr const char* kShapedPdDoc = R"doc(Input-shaping baseline: the shaped reference tracked by a PID trolley loop.

F = m_a a_s + F_r(v_s) + Kp (x_s - x) + Kd (v_s - xd) + Ki int (x_s - x) dt per axis, where
(x_s, v_s, a_s) is the cycle's reference through a ZV, ZVD or EI shaper designed on the two
swing modes of the nominal double pendulum (docs/input_shaping.md).

Parameters
----------
config : ShapedPdConfig, optional
    Gains, the shaper and options (default ShapedPdConfig()); the shaper is designed at
    construction.

Raises
------
ValueError
    If config is not a ShapedPdConfig.
ConfigError
    If the configuration is invalid, or the nominal plant has no two under-damped swing modes.
)doc";

constexpr const char* kShapedAsmcTdeDoc = R"doc(ASMC-TDE fed the shaped reference: input shaping into the paper's controller.

The cycle's reference goes through a ZV, ZVD or EI shaper designed on the two swing modes of
the nominal double pendulum (docs/input_shaping.md), then into AsmcTde unchanged.

Parameters
----------
config : SlidingModeConfig, optional
    ASMC-TDE's gains (default: Table 1's, SlidingModeConfig.asmc_tde_defaults()).
shaper : ShaperConfig, optional
    The shaper (default ShaperConfig(): ZVD).

Raises
------
ValueError
    If config is not a SlidingModeConfig or shaper not a ShaperConfig.
ConfigError
    If a configuration is invalid.
)doc";

constexpr const char* kSwingModesDoc = R"doc(The two swing modes of each axis of the linearised double pendulum at rest.

The eigenvalues of the swing part of pendulum_axis_model (trolley acceleration as input), x
with d_1, d_3 and y with d_2, d_4: what the input shapers are designed on.

Parameters
----------
params : CraneParams
    The (nominal) crane.

Returns
-------
numpy.ndarray, shape (2, 2, 2)
    [axis x/y][mode slow/fast][natural frequency omega rad/s, damping ratio zeta].

Raises
------
ValueError
    If params is not a CraneParams.
ConfigError
    If the parameters give no two under-damped swing modes.
)doc";

constexpr const char* kResidualVibrationDoc = R"doc(Residual vibration of a damped mode after an impulse sequence, relative to one unit impulse.

exp(-zeta omega t_N) |sum_i A_i exp(zeta omega t_i) exp(j omega_d t_i)|, omega_d =
omega sqrt(1 - zeta^2): 0 for a ZV or ZVD shaper at its design frequency.

Parameters
----------
times, amplitudes : array_like, shape (n,)
    Impulse times [s] (increasing, the last t_N) and amplitudes, 1 <= n <= 9.
omega : float
    Natural frequency of the mode [rad/s].
zeta : float
    Damping ratio of the mode, in [0, 1).

Returns
-------
float
    The residual vibration (1 for a single unit impulse).

Raises
------
ValueError
    If the arrays have different or unsupported lengths, or omega, zeta are not numbers.
)doc";

constexpr const char* kPendulumAxisModelDoc = R"doc(Linearised swing of one axis at rest, driven by the trolley acceleration.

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
)doc";

constexpr const char* kControlOutputDoc = R"doc(What one update() of a controller gives, immutable.

On a rejected sample (status HOLDING_FORCE or FAULT) only force, status, fault and reference
are meaningful: s, e, e_a, f_hat and qdd_est are NaN (not computed) and unclipped = force.
What s, e and f_hat hold depends on the controller (see its update()).

Attributes
----------
force, unclipped, s, e, e_a, f_hat : numpy.ndarray, shape (2,)
    The command after and before the actuator limit [N], the sliding surface, the combined
    error, the tracking error q_a - q_r [m] and the lumped-term estimate [N].
qdd_est : numpy.ndarray, shape (6,)
    Acceleration estimate of the TDE buffer.
speed : numpy.ndarray, shape (2,)
    Trolley speed command of a speed-commanded drive [m/s] (NaN from a force-only controller).
reference : ReferenceSample
    The reference sample update() was given.
status : ControlStatus
fault : MeasurementFault
)doc";

template <class V, V ControlOutput::*member>
ValueField output_array(const char* name, const char* doc) {
  return value_field<ControlOutput>(name, doc, [](const ControlOutput& o) { return to_numpy(o.*member); });
}

ControlOutput output_from_dict(const py::dict& d) {
  ControlOutput o;
  for (auto [name, v] : {std::pair{"force", &o.force}, {"unclipped", &o.unclipped}, {"s", &o.s}, {"e", &o.e},
                         {"e_a", &o.e_a}, {"f_hat", &o.f_hat}, {"speed", &o.speed}})
    *v = vector_arg<2>(d[name], std::string("ControlOutput.") + name, false);
  o.qdd_est = vector_arg<6>(d["qdd_est"], "ControlOutput.qdd_est", false);
  o.reference = d["reference"].cast<ReferenceSample>();
  o.status = d["status"].cast<ControlStatus>();
  o.fault = d["fault"].cast<MeasurementFault>();
  return o;
}

std::vector<ValueField> output_fields() {
  return {
      output_array<Vec2, &ControlOutput::force>("force", "Command to apply, [Fx, Fy] [N] (after the actuator limit)."),
      output_array<Vec2, &ControlOutput::unclipped>("unclipped", "The law's command before the actuator limit [N]."),
      output_array<Vec2, &ControlOutput::s>("s", "Sliding surface (the controller's update() says what it holds)."),
      output_array<Vec2, &ControlOutput::e>("e", "Combined error (the controller's update() says what it holds)."),
      output_array<Vec2, &ControlOutput::e_a>("e_a", "Tracking error q_a - q_r [m]."),
      output_array<Vec2, &ControlOutput::f_hat>("f_hat", "Lumped-term estimate [N] (see the controller's update())."),
      output_array<Vec6, &ControlOutput::qdd_est>("qdd_est", "Acceleration estimate of the TDE buffer, shape (6,)."),
      output_array<Vec2, &ControlOutput::speed>("speed", "Trolley speed command [m/s]; NaN from a force-only controller."),
      value_field<ControlOutput>("reference", "The reference sample update() was given.",
                                 [](const ControlOutput& o) { return o.reference; }),
      value_field<ControlOutput>("status", "OK, SATURATED, HOLDING_FORCE or FAULT.",
                                 [](const ControlOutput& o) { return o.status; }),
      value_field<ControlOutput>("fault", "Why the sample was rejected (NONE if it was accepted).",
                                 [](const ControlOutput& o) { return o.fault; }),
  };
}

// update() for Python: measurements are checked for shape only, never for finiteness, so the
// controller's own fault policy can be exercised from Python. A Python subclass's exception
// (recorded by its trampoline) is raised here.
ControlOutput py_update(Controller& ctrl, const py::object& q, const py::object& qd, const py::object& reference,
                        const Arg<double>& t, const std::string& where, const py::object& applied_force) {
  Measurement m;
  m.q = vector_arg<6>(q, where + ": q", false);
  m.qd = vector_arg<6>(qd, where + ": qd", false);
  if (!applied_force.is_none()) m.applied_force = vector_arg<2>(applied_force, where + ": applied_force", false);
  const ReferenceSample& r = instance_arg<ReferenceSample>(reference, where + ": reference", "a ReferenceSample");
  const double time = real_arg(t.obj, where + ": t");
  py_convert::ensure_not_busy(&ctrl, where);
  ControlOutput out;
  ctrl.update(m, r, time, out);
  if (auto* pc = dynamic_cast<PyController*>(&ctrl)) pc->law().rethrow_if_failed();
  return out;
}

std::string update_doc(const char* s_meaning, const char* e_meaning, const char* f_hat_meaning) {
  return std::string(R"doc(Compute the force of one control sample.

Call it once every period T with the sample's time; samples that never arrive are
accounted for from the time stamps. An invalid sample (non-finite, outside the plausibility bounds, time not increasing,
a non-finite reference) is handled by the fault policy (status and fault), never raised.

Parameters
----------
q : array_like, shape (6,)
    Measured coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad].
qd : array_like, shape (6,)
    Measured rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s].
reference : ReferenceSample
    The reference of this instant (e.g. OnlineReference.sample(t)); a non-finite entry is
    rejected as NON_FINITE_REFERENCE.
t : float
    Sample time [s].
applied_force : array_like, shape (2,), optional
    The force the drives report they applied, per axis the mean over the last period [N]; NaN
    (or omitted) where not reported: the TDE-based laws then use the force they commanded.

Returns
-------
ControlOutput
    force, unclipped, e_a, qdd_est, status and fault as ControlOutput describes them; here
    s is )doc") + s_meaning + "\n    e is " + e_meaning + "\n    f_hat is " + f_hat_meaning + R"doc(

Raises
------
ValueError
    If q or qd does not have shape (6,), reference is not a ReferenceSample, or t is not a real
    number.
)doc";
}

constexpr const char* kSurface = "the sliding surface s = ed + Gamma e (eq. 8) [m/s].";
constexpr const char* kCombined = "the combined error e = q_a - q_r - q_lu (eq. 7) [m].";
constexpr const char* kTdeEstimate = "the lumped-term estimate f_hat = F(t - T) - M_const qdd_a(t - T) (eq. 12) [N].";


// What sets one controller apart: its Python name and docs, and its constructor arguments,
// which are also its read-only properties and its pickle state.
template <class C, class... A>
struct ControllerSpec {
  const char* name;
  const char* doc;
  std::array<const char*, sizeof...(A)> args;
  std::tuple<A...> defaults;
  std::tuple<A...> (*state)(const C&);
  std::string update_doc;
};

template <class C, class = void>
struct HasPristine : std::false_type {};
template <class C>
struct HasPristine<C, std::void_t<decltype(std::declval<const C&>().pristine())>> : std::true_type {};

// A pickle carries the constructor arguments only; the state of a controller that has run (TDE
// history, held force, latch) is refused rather than dropped. copy.deepcopy copies the full state.
template <class C>
void refuse_pickle_if_used(const C& c, const std::string& cls) {
  if constexpr (HasPristine<C>::value)
    if (!c.pristine())
      throw py::type_error(cls + ": cannot pickle a controller that has run (its TDE history and fault state are "
                           "not picklable); call reset() first, or copy.deepcopy() it in this process");
}

template <class C, class... A, std::size_t... I>
py::class_<C, Controller> bind_controller(py::module_& m, const ControllerSpec<C, A...>& s, std::index_sequence<I...>) {
  const std::string owner = s.name;
  const auto args = s.args;
  const auto make = [owner, args](const auto&... obj) { return C{FromPy<A>::get(obj, owner + "." + args[I])...}; };
  std::string names;
  for (const char* a : args) names += (names.empty() ? "" : ", ") + std::string(a);
  const std::string shape = "(" + names + (sizeof...(A) == 1 ? ",)" : ")");
  py::class_<C, Controller> cls(m, s.name, s.doc);
  cls.def(py::init([make](const Arg<A>&... a) { return make(a.obj...); }), py::arg_v(args[I], std::get<I>(s.defaults))...);
  (cls.def_property_readonly(args[I], [state = s.state](const C& c) { return std::get<I>(state(c)); },
                             ("The " + std::string(args[I]) + " it was built with.").c_str()), ...);
  constexpr const char* kCopyDoc = "A copy with the full state (TDE history, held force, latch).";
  cls.def("update", [owner](C& c, const ArrayArg& q, const ArrayArg& qd, const Arg<ReferenceSample>& r,
                            const Arg<double>& t, const py::object& applied_force) {
            return py_update(c, q.obj, qd.obj, r.obj, t, owner + ".update", applied_force);
          },
          py::arg("q"), py::arg("qd"), py::arg("reference"), py::arg("t"), py::arg("applied_force") = py::none(),
          s.update_doc.c_str())
      .def("__copy__", [](const C& c) { return C(c); }, kCopyDoc)
      .def("__deepcopy__", [](const C& c, const py::dict&) { return C(c); }, py::arg("memo"), kCopyDoc)
      .def(py::pickle([owner, state = s.state](const C& c) { refuse_pickle_if_used(c, owner); return py::tuple(py::cast(state(c))); },
                      [owner, shape, make](const py::tuple& t) {
                        if (t.size() != sizeof...(A)) throw py::value_error(owner + ": pickle state must be " + shape);
                        return make(t[I]...);
                      }));
  return cls;
}

template <class C, class... A>
py::class_<C, Controller> bind_controller(py::module_& m, const ControllerSpec<C, A...>& s) {
  return bind_controller(m, s, std::index_sequence_for<A...>{});
}

py::dict impulses_dict(const InputShaper& s) {
  py::dict d;
  for (int axis = 0; axis < 2; ++axis) {
    const ImpulseSequence& q = s.impulses(axis);
    py::array_t<double> t(q.count), a(q.count);
    for (int i = 0; i < q.count; ++i) {
      t.mutable_at(i) = q.time[i];
      a.mutable_at(i) = q.amplitude[i];
    }
    d[axis == 0 ? "x" : "y"] = py::make_tuple(t, a);
  }
  return d;
}

py::array_t<double> modes_array(const std::array<SwingMode, 2>& x, const std::array<SwingMode, 2>& y) {
  py::array_t<double> out({2, 2, 2});
  auto r = out.mutable_unchecked<3>();
  for (int i = 0; i < 2; ++i) {
    r(0, i, 0) = x[i].omega;
    r(0, i, 1) = x[i].zeta;
    r(1, i, 0) = y[i].omega;
    r(1, i, 1) = y[i].zeta;
  }
  return out;
}

// The shaper's impulses, modes and delay, properties of both shaped controllers.
template <class C>
void add_shaper_properties(py::class_<C, Controller>& cls) {
  cls.def_property_readonly("impulses", [](const C& c) { return impulses_dict(c.shaper()); },
                            "The impulse sequence of each axis: {'x': (times [s], amplitudes), 'y': ...}, the two "
                            "modes' shapers convolved.")
      .def_property_readonly("modes", [](const C& c) { return modes_array(c.shaper().modes(0), c.shaper().modes(1)); },
                             "The swing modes the shaper was designed on, shape (2, 2, 2): [axis x/y][mode "
                             "slow/fast][omega rad/s, zeta].")
      .def_property_readonly("delay", [](const C& c) { return c.shaper().delay(); },
                             "The shaper's delay, its last impulse time over both axes [s].");
}

void bind_tde_lqr(py::module_& m) {
  bind_controller(m, ControllerSpec<TdeLqr, TdeLqrConfig>{
      "TdeLqr", kTdeLqrDoc, {"config"}, {TdeLqrConfig{}}, [](const TdeLqr& c) { return std::tuple(c.config()); },
      update_doc("the outer loop's correction K z, logged in place of a surface [m/s^2].",
                 "the tracking error q_a - q_r, as e_a [m].", kTdeEstimate)})
      .def_property_readonly("gain", [](const TdeLqr& c) { return to_numpy(c.gain()); },
                             "Discrete state-feedback gains K, shape (2, 7): rows x, y; columns the entries of z (see "
                             "TdeLqrConfig.Q), then w = qdd_est_a - qdd_r.")
      .def_property_readonly("inertia", [](const TdeLqr& c) { return to_numpy(c.inertia()); },
                             "The TDE's nominal inertia at T, M_const (T / 2 ms) tde_lqr_period_scale(T) [kg], shape (2,).")
      .def_property_readonly("design_weights", [](const TdeLqr& c) { return to_numpy(c.design_weights()); },
                             "The weights on z the DARE was solved with at T: TdeLqrConfig.Q with its four swing "
                             "entries times tde_lqr_period_scale(T), shape (6,).")
      .def_property_readonly("lag_gain", [](const TdeLqr& c) { return to_numpy(c.lag_gain()); },
                             "Lag gain gamma = inertia / moving mass of the inner-loop model, shape (2,).")
      .def_property_readonly("riccati_residual", [](const TdeLqr& c) { return to_numpy(c.riccati_residual()); },
                             "Relative DARE residual of each axis' solve (checked <= 1e-9 at construction), shape (2,).");
}

void bind_builtin_controllers(py::module_& m) {
  bind_controller(m, ControllerSpec<AsmcTde, SlidingModeConfig>{
      "AsmcTde", kAsmcTdeDoc, {"config"}, {asmc_tde_defaults()}, [](const AsmcTde& c) { return std::tuple(c.config()); },
      update_doc(kSurface, kCombined, kTdeEstimate)});
  bind_controller(m, ControllerSpec<SmcSac, SmcSacReading, SlidingModeConfig>{
      "SmcSac", kSmcSacDoc, {"reading", "config"}, {SmcSacReading::kModel, smc_sac_defaults()},
      [](const SmcSac& c) { return std::tuple(c.reading(), c.config()); },
      update_doc(kSurface, kCombined, "f_a as the nominal model sees it ('model'), zero ('plain') [N].")});
  bind_tde_lqr(m);
  auto pd = bind_controller(m, ControllerSpec<ShapedPd, ShapedPdConfig>{
      "ShapedPd", kShapedPdDoc, {"config"}, {ShapedPdConfig{}}, [](const ShapedPd& c) { return std::tuple(c.config()); },
      update_doc("NaN (no sliding surface).", "the tracking error against the shaped reference, q_a - q_s [m].",
                 "NaN (no estimate).")});
  add_shaper_properties(pd);
  auto asmc = bind_controller(m, ControllerSpec<ShapedAsmcTde, SlidingModeConfig, ShaperConfig>{
      "ShapedAsmcTde", kShapedAsmcTdeDoc, {"config", "shaper"}, {asmc_tde_defaults(), ShaperConfig{}},
      [](const ShapedAsmcTde& c) { return std::tuple(c.config(), c.shaper().config()); },
      update_doc(kSurface, kCombined, kTdeEstimate)});
  add_shaper_properties(asmc);
}

void bind_status_enums(py::module_& m) {
  py::native_enum<ControlStatus>(m, "ControlStatus", "enum.IntEnum", "Result of one controller update (ordered by severity).")
      .value("OK", ControlStatus::kOk, "The law's force is applied.")
      .value("SATURATED", ControlStatus::kSaturated, "The force was clipped to max_force (see 'unclipped').")
      .value("HOLDING_FORCE", ControlStatus::kHoldingForce, "Invalid sample: the last valid force is held.")
      .value("FAULT", ControlStatus::kFault, "Too many invalid samples: zero force, latched until reset().")
      .finalize();
  py::native_enum<MeasurementFault>(m, "MeasurementFault", "enum.IntEnum", "Why a sample was rejected (NONE if it was accepted).")
      .value("NONE", MeasurementFault::kNone, "Accepted.")
      .value("NON_FINITE", MeasurementFault::kNonFinite, "NaN or infinity in q, qd or the time.")
      .value("OUT_OF_RANGE", MeasurementFault::kOutOfRange,
             "The measurement or the reference outside the plausibility bounds (max_abs_*).")
      .value("TIME_NOT_INCREASING", MeasurementFault::kTimeNotIncreasing, "The time did not increase.")
      .value("NON_FINITE_FORCE", MeasurementFault::kNonFiniteForce,
             "The control law produced a non-finite force (or, from Python, not a length-2 force).")
      .value("MODEL_SINGULAR", MeasurementFault::kModelSingular, "A model-based law met a singular matrix.")
      .value("LATCHED", MeasurementFault::kLatched, "A fault is latched: the sample is ignored until reset().")
      .value("NON_FINITE_REFERENCE", MeasurementFault::kNonFiniteReference,
             "The reference sample of this cycle holds NaN or infinity.")
      .value("TIME_JUMP", MeasurementFault::kTimeJump,
             "The time is ahead of the last accepted sample by more than FaultPolicy.max_time_step periods.")
      .finalize();
}

void bind_controller_base(py::module_& m) {
  py::class_<Controller, PyController>(m, "Controller", kControllerDoc)
      .def(py::init([](const py::object& period, const Arg<std::string>& name_obj, const Arg<FaultPolicy>& faults,
                       const Arg<ActuatorLimit>& limit) {
        const std::string name = py_convert::name_arg(name_obj, "Controller: name");
        const double T = period.is_none() ? std::numeric_limits<double>::quiet_NaN()
                                          : real_arg(period, "Controller: period");
        return new PyController(T, name, FromPy<FaultPolicy>::get(faults.obj, "Controller: faults"),
                                FromPy<ActuatorLimit>::get(limit.obj, "Controller: limit"));
      }), py::arg("period") = py::none(), py::arg("name") = "python", py::arg("faults") = FaultPolicy{},
           py::arg("limit") = ActuatorLimit{})
      .def_property_readonly("name", &Controller::name,
                             "Controller name: 'asmc_tde', 'smc_sac_model', 'smc_sac_plain', 'tde_lqr' or a subclass's.")
      .def_property_readonly("period", &Controller::period, "Sampling period T the controller was designed for [s].")
      .def("update", [](Controller& c, const ArrayArg& q, const ArrayArg& qd, const Arg<ReferenceSample>& r,
                        const Arg<double>& t, const py::object& applied_force) {
             return py_update(c, q.obj, qd.obj, r.obj, t, "Controller.update", applied_force);
           },
           py::arg("q"), py::arg("qd"), py::arg("reference"), py::arg("t"), py::arg("applied_force") = py::none(),
           update_doc("NaN for a controller without a sliding surface.", "NaN if not computed.",
                      "NaN if not computed.").c_str())
      .def("reset", [](Controller& c) {
        py_convert::ensure_not_busy(&c, "Controller.reset");
        c.reset();
        if (auto* pc = dynamic_cast<PyController*>(&c)) pc->law().rethrow_if_failed();
      }, "Clear the history and a latched fault; the next update() is treated as the first sample.");
}

void bind_swing_functions(py::module_& m) {
  def_checked(m, "swing_modes", +[](const CraneParams& p) { return modes_array(swing_modes(p, 0), swing_modes(p, 1)); },
              kSwingModesDoc, py::arg("params"));
  m.def("residual_vibration", [](const ArrayArg& times, const ArrayArg& amplitudes, const Arg<double>& omega,
                                 const Arg<double>& zeta) {
    using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
    const Doubles t = Doubles::ensure(times.obj), a = Doubles::ensure(amplitudes.obj);
    if (!t || !a) PyErr_Clear();
    if (!t || !a || t.ndim() != 1 || a.ndim() != 1 || t.shape(0) != a.shape(0) || t.shape(0) < 1 || t.shape(0) > kMaxImpulses)
      throw py::value_error("residual_vibration: times and amplitudes must be 1-D of the same length, 1 to 9");
    ImpulseSequence s;
    s.count = static_cast<int>(t.shape(0));
    for (int i = 0; i < s.count; ++i) {
      s.time[i] = t.at(i);
      s.amplitude[i] = a.at(i);
    }
    return residual_vibration(s, SwingMode{real_arg(omega.obj, "residual_vibration: omega"),
                                           real_arg(zeta.obj, "residual_vibration: zeta")});
  }, py::arg("times"), py::arg("amplitudes"), py::arg("omega"), py::arg("zeta"), kResidualVibrationDoc);
  def_checked(m, "pendulum_axis_model", +[](const CraneParams& p) {
    Mat6x6 A;
    Vec6 B;
    pendulum_axis_model(p, A, B);
    return py::make_tuple(to_numpy(A), to_numpy(B));
  }, kPendulumAxisModelDoc, py::arg("params"));
}

}  // namespace

void bind_control(py::module_& m) {
  bind_status_enums(m);
  bind_value<ControlOutput>(m, "ControlOutput", kControlOutputDoc, &output_fields, &output_from_dict);
  bind_controller_base(m);
  bind_builtin_controllers(m);
  bind_swing_functions(m);
}

}  // namespace antisway::bindings
