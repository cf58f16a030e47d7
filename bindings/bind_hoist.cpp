// Bindings of the crane with a hoist: HoistParams, the 7-DOF dynamics functions (hoist_*; the
// Python module antisway.hoist gives them their short names), HoistDriveConfig, its presets and
// HoistDrive, and the rope-length reference (HoistLimits, HoistReference).
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "antisway/config_tree.hpp"
#include "antisway/control/hoist_loop.hpp"
#include "antisway/control/hoist_reference.hpp"
#include "antisway/model/hoist_drive.hpp"
#include "antisway/model/hoist_dynamics.hpp"
#include "convert.hpp"
#include "value_type.hpp"
#include "fields.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using hoist::Vec3;
using hoist::Vec7;
using py_convert::def_checked;
using py_convert::to_numpy;

HoistParams hoist_or_default(const std::optional<HoistParams>& h) { return h.value_or(HoistParams{}); }

constexpr const char* kCommonParams = R"(params : CraneParams
    The crane (its l1 is not read: the rope length is q[6]).
q : array_like, shape (7,)
    Coordinates [x, y, th1, th2, th3, th4, l1] [m, m, rad, rad, rad, rad, m], finite.
)";
constexpr const char* kQdParam = R"(qd : array_like, shape (7,)
    Rates [xd, yd, th1d, th2d, th3d, th4d, l1d] (l1d > 0 lowers), finite.
)";
constexpr const char* kHoistParam = R"(hoist : HoistParams, optional
    The hoist; None (the default) means HoistParams().
)";
constexpr const char* kForceParams = R"(force : array_like, shape (3,)
    [Fx, Fy, Fh] [N]: the trolley forces and the hoist's force along l1 (positive lengthens
    the rope; the drum's pull that holds the load is negative), finite.
disturbance : array_like, shape (7,), optional
    D [N, N, N m, N m, N m, N m, N], finite; None (the default) means zero.
)";
constexpr const char* kRaises = R"(
Raises
------
ValueError
    If params is not a CraneParams, hoist not a HoistParams, or an array has the wrong shape or
    a non-finite entry; the message names the argument.
)";
constexpr const char* kForwardRaises = R"(
Raises
------
ValueError
    As the other functions, or if M(q) is singular (l1 <= 0, |th2| or |th4| at pi/2) or the
    result not finite.
)";

std::string doc(const std::string& summary, const std::string& params, const std::string& returns,
                const char* raises = kRaises) {
  return summary + "\n\nParameters\n----------\n" + params + "\nReturns\n-------\n" + returns + raises;
}

void raise_for(DynamicsStatus st) {
  if (st != DynamicsStatus::kOk) throw py::value_error(std::string("hoist_forward_dynamics: ") + to_string(st));
}

void bind_hoist_dynamics(py::module_& m) {
  const std::string pq = kCommonParams, pqqd = pq + kQdParam;
  def_checked(m, "hoist_mass_matrix", +[](const CraneParams& p, const Vec7& q, const std::optional<HoistParams>& h) {
    return to_numpy(hoist::mass_matrix(p, hoist_or_default(h), q));
  }, doc("Inertia matrix M(q) of the crane with a hoist.", pq + kHoistParam,
         "numpy.ndarray, shape (7, 7)\n    Symmetric positive definite for l1 > 0, |th2|, |th4| < pi/2.\n").c_str(),
     py::arg("params"), py::arg("q"), py::arg("hoist") = py::none());
  def_checked(m, "hoist_coriolis", +[](const CraneParams& p, const Vec7& q, const Vec7& qd) {
    return to_numpy(hoist::coriolis(p, q, qd));
  }, doc("Coriolis and centrifugal vector c = C(q, qd) qd, with the rope-speed terms.", pqqd,
         "numpy.ndarray, shape (7,)\n    c [N, N, N m, N m, N m, N m, N].\n").c_str(),
     py::arg("params"), py::arg("q"), py::arg("qd"));
  def_checked(m, "hoist_gravity", +[](const CraneParams& p, const Vec7& q) { return to_numpy(hoist::gravity(p, q)); },
              doc("Gravity vector G(q) = dV/dq.", pq,
                  "numpy.ndarray, shape (7,)\n    G; G[6] = -(m1 + m2) g C1 C2.\n").c_str(),
              py::arg("params"), py::arg("q"));
  def_checked(m, "hoist_resistance", +[](const CraneParams& p, const Vec7& qd, const std::optional<HoistParams>& h) {
    return to_numpy(hoist::resistance(p, hoist_or_default(h), qd));
  }, doc("Friction and air resistance U_f(qd): the fixed-length plant's, and the hoist's on row 7.",
         std::string("params : CraneParams\n    The crane.\n") + kQdParam + kHoistParam,
         "numpy.ndarray, shape (7,)\n    U_f; U_f[6] = f_rh tanh(l1d / eps_h) + d_h l1d [N].\n").c_str(),
     py::arg("params"), py::arg("qd"), py::arg("hoist") = py::none());
  def_checked(m, "hoist_forward_dynamics", +[](const CraneParams& p, const Vec7& q, const Vec7& qd, const Vec3& force,
                                                const std::optional<Vec7>& d, const std::optional<HoistParams>& h) {
    Vec7 qdd;
    raise_for(hoist::forward_dynamics(p, hoist_or_default(h), q, qd, force, d.value_or(Vec7::Zero()), qdd));
    return to_numpy(qdd);
  }, doc("Accelerations qdd = M^-1 (F - c - G - D - U_f) of the crane with a hoist.", pqqd + kForceParams + kHoistParam,
         "numpy.ndarray, shape (7,)\n    qdd.\n", kForwardRaises).c_str(),
     py::arg("params"), py::arg("q"), py::arg("qd"), py::arg("force"), py::arg("disturbance") = py::none(),
     py::arg("hoist") = py::none());
  def_checked(m, "hoist_total_energy", +[](const CraneParams& p, const Vec7& q, const Vec7& qd,
                                            const std::optional<HoistParams>& h) {
    return hoist::total_energy(p, hoist_or_default(h), q, qd);
  }, doc("Kinetic (with the drum's) plus potential energy E = T + V.", pqqd + kHoistParam,
         "float\n    E [J], potential energy measured from the trolley plane.\n").c_str(),
     py::arg("params"), py::arg("q"), py::arg("qd"), py::arg("hoist") = py::none());
}

constexpr const char* kPresetDoc = R"doc(Return a named hoist drive for the lab crane (Table 1, default HoistParams).

Parameters
----------
name : str
    'ideal' (the command reaches the plant unchanged, no brake), 'industrial' (force command,
    20 ms lag, 1,200 N/s, 196 N force limit, 157 N holding brake) or 'industrial_speed' (the same
    drive commanded by rope speed).

Returns
-------
HoistDriveConfig

Raises
------
ConfigError
    If the name is not a preset.
)doc";
constexpr const char* kCranePresetDoc = R"doc(Return a named hoist drive sized for a crane.

Forces, the speed gain and the brake's stiffness and damping scale with the hoisted mass
m1 + m2 + drum_inertia (force limit 2 and brake 1.6 times the load's weight); times stay.

Parameters
----------
name : str
    As for hoist_drive_preset.
crane : CraneParams
    The crane.
hoist : HoistParams, optional
    The hoist; None (the default) means HoistParams().

Returns
-------
HoistDriveConfig

Raises
------
ConfigError
    If the name is not a preset, or crane or hoist is invalid.
)doc";
constexpr const char* kDriveDoc = R"doc(The hoist drive: dead time, force or speed command, lag, rate and force limits, brake.

Parameters
----------
config : HoistDriveConfig
    The drive.
T : float
    The control period [s].
substeps : int
    RK4 steps of the plant per control period (step() is called once per RK4 step).

Raises
------
ConfigError
    A field out of range, a dead time that is not whole control periods, substeps < 1.
)doc";

void bind_hoist_configs(py::module_& m) {
  py_convert::def_checked(m, "hoist_drive_preset", &hoist_drive_preset, kPresetDoc, py::arg("name"));
  py_convert::def_checked(
      m, "crane_hoist_drive_preset",
      +[](const std::string& name, const CraneParams& crane, const std::optional<HoistParams>& hoist) {
        return crane_hoist_drive_preset(name, crane, hoist.value_or(HoistParams{}));
      },
      kCranePresetDoc, py::arg("name"), py::arg("crane"), py::arg("hoist") = py::none());
  m.def("hoist_drive_preset_names", &hoist_drive_preset_names,
        "Return the names of the hoist drive presets.\n\nReturns\n-------\nlist of str");
}

void bind_hoist_drive(py::module_& m) {
  py::native_enum<BrakeState>(m, "BrakeState", "enum.IntEnum", "The hoist brake's state.")
      .value("OPEN", BrakeState::kOpen, "Released: the motor alone moves the rope.")
      .value("HOLDING", BrakeState::kHolding, "Closed: the brake holds the rope; the motor's force goes to zero.")
      .value("RELEASING", BrakeState::kReleasing, "Closed while the motor takes the load over (release_time).")
      .finalize();
  py::class_<HoistDrive>(m, "HoistDrive", kDriveDoc)
      .def(py::init([](const py::object& config, const py_convert::Arg<double>& T, const py_convert::Arg<int>& n) {
             return HoistDrive(py_convert::instance_arg<HoistDriveConfig>(config, "HoistDrive: config", "a HoistDriveConfig"),
                               py_convert::real_arg(T.obj, "HoistDrive: T"),
                               static_cast<int>(py_convert::int_arg(n.obj, "HoistDrive: substeps", 1, 1000000)));
           }), py::arg("config"), py::arg("T"), py::arg("substeps"))
      .def("reset", &HoistDrive::reset, py::arg("rope_length") = 0.0, py::arg("hold") = false,
           "Zero force, brake open, counters cleared; with hold and a brake, the brake closed at rope_length.\n\n"
           "Parameters\n----------\nrope_length : float, optional\n    [m] (default 0).\n"
           "hold : bool, optional\n    Start with the brake holding (default False).")
      .def("command", &HoistDrive::command, py::arg("force"), py::arg("speed"),
           "Set this control period's command.\n\nParameters\n----------\nforce : float\n"
           "    Force mode: the hoist force [N] (positive lengthens the rope).\nspeed : float\n"
           "    Speed mode: the rope speed reference [m/s]; force mode: the intended rope speed (0: idle).")
      .def("step", &HoistDrive::step, py::arg("rope_length"), py::arg("rope_speed"),
           "Return the hoist force over the next RK4 step.\n\nParameters\n----------\nrope_length : float\n"
           "    [m] at the step's start.\nrope_speed : float\n    [m/s] at the step's start.\n\n"
           "Returns\n-------\nfloat\n    Fh = motor + brake [N].")
      .def_property_readonly("force", &HoistDrive::force, "Motor plus brake force [N].")
      .def_property_readonly("motor_force", &HoistDrive::motor_force, "The motor's force [N].")
      .def_property_readonly("brake_force", &HoistDrive::brake_force, "The brake's force [N].")
      .def_property_readonly("brake_state", &HoistDrive::brake_state, "The brake's state (BrakeState).")
      .def_property_readonly("limited_steps", &HoistDrive::limited_steps, "RK4 steps in which a limit acted.")
      .def_property_readonly("slip_steps", &HoistDrive::slip_steps, "RK4 steps in which the brake slipped.")
      .def_property_readonly("config", &HoistDrive::config, "The drive's configuration (HoistDriveConfig).");
}

constexpr const char* kHoistReferenceDoc = R"doc(The rope-length reference: the hoist's motion plan, independent of the trolley's.

It holds a rope length, plans a quintic from the current length, speed and acceleration to a
goal length at rest (set_goal), or follows a jog speed (set_velocity) that changes with at most
max_hoist_acceleration and brakes to rest at the rope limit ahead. Every command starts from
the current motion, so length, speed and acceleration stay continuous; its start time and
duration are its own, so hoisting may overlap the travel. A refused command leaves the plan as
it was and says why (HoistReferenceResult); a goal outside [min_rope_length, max_rope_length]
is refused, never clipped.

Parameters
----------
hoist : HoistParams
    The hoist; its min_rope_length and max_rope_length bound every goal and jog.
limits : HoistLimits, optional
    max_hoist_velocity and max_hoist_acceleration (default HoistLimits(): unlimited, so every
    move needs a duration and a jog is refused).

Raises
------
ValueError
    If hoist is not a HoistParams or limits not a HoistLimits.
ConfigError
    If hoist is invalid.
)doc";
constexpr const char* kHoistResultDoc = R"doc(
Returns
-------
HoistReferenceResult
    OK or LIMITED when the command took effect; NON_FINITE, BAD_DURATION, NO_LIMITS,
    OUT_OF_RANGE or LEAVES_RANGE when it was refused (the plan is then unchanged).
)doc";
constexpr const char* kHoistSetGoalDoc = R"doc(Plan a quintic to rest at `rope_length` from the reference's state at time t.

Parameters
----------
rope_length : float
    Goal [m], in [min_rope_length, max_rope_length] (outside, OUT_OF_RANGE).
t : float
    Time the move starts [s] (at or after the latest sample time).
duration : float, optional
    [s], > 0; None (the default) derives the shortest within the limits.
)doc";
constexpr const char* kHoistJogDoc = R"doc(Jog the hoist at `rate` from time t on.

The speed changes as a cubic in time with the acceleration at most max_hoist_acceleration,
is held, and brakes to rest at the rope limit ahead. A rate beyond max_hoist_velocity is
commanded at it (LIMITED); a jog into a limit with no room to reach its speed becomes a move to
the limit (LIMITED).

Parameters
----------
rate : float
    Rope speed [m/s], positive lowers, |rate| <= 100.
t : float
    Time the jog starts [s].
)doc";

void bind_hoist_reference_types(py::module_& m) {
  bind_fields<HoistLimits>(m, {[] { return HoistLimits{}; },
                               "inf means unlimited. A hoist move whose duration is derived needs a finite velocity\n"
                               "or acceleration limit; a hoist jog needs a finite acceleration limit."});
  py::native_enum<HoistReferenceResult>(m, "HoistReferenceResult", "enum.IntEnum",
                                        "Outcome of a HoistReference command (OK and LIMITED took effect).")
      .value("OK", HoistReferenceResult::kOk, "Took effect.")
      .value("LIMITED", HoistReferenceResult::kLimited,
             "Took effect, but a limit is not met (a given duration too short, a jog beyond max_hoist_velocity, a "
             "jog with no room before the rope limit).")
      .value("NON_FINITE", HoistReferenceResult::kNonFinite, "NaN or infinity in the length, rate or time: refused.")
      .value("BAD_DURATION", HoistReferenceResult::kBadDuration, "A given duration is not > 0 and finite: refused.")
      .value("NO_LIMITS", HoistReferenceResult::kNoLimits,
             "A duration to derive, or a jog, without the finite limits it needs: refused.")
      .value("OUT_OF_RANGE", HoistReferenceResult::kOutOfRange,
             "A rope length outside [min_rope_length, max_rope_length] or a rate beyond 100 m/s: refused.")
      .value("LEAVES_RANGE", HoistReferenceResult::kLeavesRange,
             "From the current motion the plan would pass a rope-length limit on its way: refused.")
      .finalize();
  bind_value<HoistSample>(m, "HoistSample", "The rope-length reference at one instant, immutable.", [] {
    return std::vector<ValueField>{member_field("length", "Rope length [m].", &HoistSample::length),
                                   member_field("rate", "Rope speed [m/s] (positive lowers).", &HoistSample::rate),
                                   member_field("acc", "Rope acceleration [m/s^2].", &HoistSample::acc)};
  });
}

double hoist_time(const py::object& t, const std::string& where) {
  const double v = py_convert::real_arg(t, where);
  if (!std::isfinite(v)) throw py::value_error(where + " must be finite, got " + std::string(py::repr(t)));
  return v;
}

void bind_hoist_reference(py::module_& m) {
  py::class_<HoistReference> cls(m, "HoistReference", kHoistReferenceDoc);
  py_convert::def_method(cls, "set_velocity", &HoistReference::set_velocity,
                         (std::string(kHoistJogDoc) + kHoistResultDoc).c_str(), py::arg("rate"), py::arg("t"));
  cls.def(py::init([](const py::object& hoist, const py::object& limits) {
        return HoistReference(
            py_convert::instance_arg<HoistParams>(hoist, "HoistReference: hoist", "a HoistParams"),
            limits.is_none() ? HoistLimits{}
                             : py_convert::instance_arg<HoistLimits>(limits, "HoistReference: limits", "a HoistLimits"));
      }), py::arg("hoist"), py::arg("limits") = py::none())
      .def("reset", [](HoistReference& r, const py::object& length, const py::object& t) {
        const double l = py_convert::real_arg(length, "HoistReference.reset: length");
        if (r.reset(l, hoist_time(t, "HoistReference.reset: t")) != HoistReferenceResult::kOk)
          throw py::value_error("HoistReference.reset: length must be finite and in [min_rope_length, "
                                "max_rope_length], got " + std::string(py::repr(length)));
      }, py::arg("length"), py::arg("t"),
         "Hold `length` [m] at rest from time t on.\n\nParameters\n----------\nlength : float\n"
         "    [m], in [min_rope_length, max_rope_length].\nt : float\n    Time [s], finite.\n\n"
         "Raises\n------\nValueError\n    If length is outside the rope range or not finite, or t not finite.")
      .def("set_goal", [](HoistReference& r, const py::object& goal, const py::object& t, const py::object& duration) {
        const double d = duration.is_none() ? std::numeric_limits<double>::quiet_NaN()
                                            : py_convert::real_arg(duration, "HoistReference.set_goal: duration");
        return r.set_goal(py_convert::real_arg(goal, "HoistReference.set_goal: rope_length"),
                          py_convert::real_arg(t, "HoistReference.set_goal: t"), d);
      }, py::arg("rope_length"), py::arg("t"), py::arg("duration") = py::none(),
         (std::string(kHoistSetGoalDoc) + kHoistResultDoc).c_str())
      .def("sample", [](HoistReference& r, const py::object& t) { return r.sample(hoist_time(t, "HoistReference.sample: t")); },
           py::arg("t"), "Return the reference at time t (non-decreasing; an earlier t returns the latest state).\n\n"
           "Parameters\n----------\nt : float\n    Time [s], finite.\n\nReturns\n-------\nHoistSample")
      .def_property_readonly("mode", [](const HoistReference& r) {
        return std::string(r.mode() == ReferenceMode::kMove ? "move" : r.mode() == ReferenceMode::kJog ? "jog" : "hold");
      }, "'hold', 'move' or 'jog'.")
      .def_property_readonly("move_end", &HoistReference::move_end,
                             "When the current move ends [s]; -inf when holding, +inf when jogging.")
      .def_property_readonly("limits", &HoistReference::limits, "The limits (HoistLimits).");
}

}  // namespace

// The hoist's records, before SimulationConfig (whose child `hoist` they are).
void bind_hoist_records(py::module_& m) {
  bind_fields<HoistParams>(m, {[] { return HoistParams{}; },
                               "With CraneParams, the parameters of the crane with a hoist (docs/hoisting.md).\n"
                               "The defaults are assumptions for the lab crane of Table 1."});
  bind_fields<HoistDriveConfig>(m, {[] { return HoistDriveConfig{}; },
                                    "The defaults are the ideal drive without a brake (docs/hoisting.md)."});
  bind_fields<HoistLoopConfig>(m, {[] { return HoistLoopConfig{}; },
                                   "Force mode: a PID on the rope length with the load's weight and the reference\n"
                                   "acceleration fed forward; speed mode: the reference rate plus a proportional\n"
                                   "correction (docs/hoisting.md)."});
  bind_fields<SimulationHoist>(m, {[] { return SimulationHoist{}; },
                                   "A run hoists when enabled or when a move carries a rope_length; the rope starts\n"
                                   "at rest at plant.l1 (docs/hoisting.md)."});
}

void bind_hoist(py::module_& m) {
  bind_hoist_configs(m);
  bind_hoist_dynamics(m);
  bind_hoist_drive(m);
  bind_hoist_reference_types(m);
  bind_hoist_reference(m);
}

}  // namespace antisway::bindings
