// Bindings of the reference: one sample (the input of every controller's update), the paper's
// quintic move as a closed form, and the online reference generator.
#include <pybind11/numpy.h>
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "antisway/control/online_reference.hpp"
#include "antisway/control/reference.hpp"
#include "convert.hpp"
#include "value_type.hpp"
#include "fields.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::Arg;
using py_convert::instance_arg;
using py_convert::int_arg;
using py_convert::real_arg;
using py_convert::to_numpy;
using py_convert::vector_arg;

QuinticReference checked_reference(const py::handle& start, const py::handle& goal, const py::handle& duration) {
  QuinticReference r;
  r.start = vector_arg<2>(start, "QuinticReference.start", false);
  r.goal = vector_arg<2>(goal, "QuinticReference.goal", false);
  r.duration = vector_arg<2>(duration, "QuinticReference.duration", false);
  throw_if(r.validate());
  return r;
}

double time_arg(const Arg<double>& t, const std::string& name) {
  const double v = real_arg(t.obj, name);
  if (std::isnan(v)) throw py::value_error(name + " must not be NaN");
  return v;
}

double finite_time(const Arg<double>& t, const std::string& name) {
  const double v = real_arg(t.obj, name);
  if (!std::isfinite(v)) throw py::value_error(name + " must be finite, got " + std::string(py::repr(py::float_(v))));
  return v;
}

ReferenceSample sample_from(const py::handle& pos, const py::handle& vel, const py::handle& acc) {
  ReferenceSample r;  // non-finite entries are allowed: the controllers treat them as a fault
  r.pos = vector_arg<2>(pos, "ReferenceSample.pos", false);
  r.vel = vector_arg<2>(vel, "ReferenceSample.vel", false);
  r.acc = vector_arg<2>(acc, "ReferenceSample.acc", false);
  return r;
}

std::vector<ValueField> sample_fields() {
  return {member_field("pos", "Position [x_r, y_r] [m], shape (2,) (a copy).", &ReferenceSample::pos),
          member_field("vel", "Velocity [m/s], shape (2,) (a copy).", &ReferenceSample::vel),
          member_field("acc", "Acceleration [m/s^2], shape (2,) (a copy).", &ReferenceSample::acc)};
}

std::string list2(const Vec2& v) { return py::repr(to_numpy(v).attr("tolist")()); }

const char* mode_name(ReferenceMode m) {
  switch (m) {
    case ReferenceMode::kHold: return "hold";
    case ReferenceMode::kMove: return "move";
    case ReferenceMode::kJog: return "jog";
  }
  return "hold";
}

int axis_arg(const py::object& axis, const char* where) {
  return static_cast<int>(int_arg(axis, std::string(where) + ": axis", 0, 1));
}

constexpr const char* kResultDoc = R"doc(
Returns
-------
ReferenceResult
    OK or LIMITED when the command took effect; NON_FINITE, BAD_DURATION, NO_LIMITS or
    OUT_OF_RANGE when it was refused (the plan is then unchanged).
)doc";

}  // namespace

namespace {

constexpr const char* kReferenceSampleDoc = R"doc(The reference of the two trolley axes at one instant, immutable.

The input of every controller's update(); OnlineReference.sample() returns one.

Parameters
----------
pos : array_like, shape (2,), optional
    Position [x_r, y_r] [m] (default [0, 0]).
vel : array_like, shape (2,), optional
    Velocity [m/s] (default [0, 0]).
acc : array_like, shape (2,), optional
    Acceleration [m/s^2] (default [0, 0]).

Non-finite entries are accepted: a controller given one rejects that sample
(MeasurementFault.NON_FINITE_REFERENCE).

Raises
------
ValueError
    If an argument does not have shape (2,) (the message names it).
)doc";
constexpr const char* kQuinticReferenceDoc = R"doc(Quintic rest-to-rest reference per trolley axis (eq. 23-24), immutable.

x_r(t) = x0 + (xd - x0) (10 tau^3 - 15 tau^4 + 6 tau^5), tau = t / T_x, with zero velocity and
acceleration at both ends; the start is held before t = 0, the goal after t = T_x (likewise y).

Parameters
----------
start : array_like, shape (2,), optional
    Start position [x0, y0] [m], each in [-1000, 1000] (default [0, 0]).
goal : array_like, shape (2,), optional
    Goal position [m], each in [-1000, 1000] (default [3, 3]).
duration : array_like, shape (2,), optional
    Travel times [T_x, T_y] [s], each > 0 and finite (default [30, 20]).

Raises
------
ValueError
    If an argument has the wrong shape; the message names it, e.g. "QuinticReference.start".
ConfigError
    If a value is out of range (owner 'QuinticReference').
)doc";
constexpr const char* kSampleDoc = R"doc(Evaluate the reference at one time.

Parameters
----------
t : float
    Time [s], not NaN; before 0 the start is held, after the travel time the goal.

Returns
-------
tuple of numpy.ndarray
    (position [m], velocity [m/s], acceleration [m/s^2]), each shape (2,).

Raises
------
ValueError
    If t is not a real number or is NaN.
)doc";
constexpr const char* kOnlineReferenceDoc = R"doc(The online reference generator of the two trolley axes.

Per axis it holds a position, plans the paper's quintic move (eq. 23-24) to a goal, or follows
a jog velocity with acceleration and jerk limits. A new command may come at any time, in the
middle of a move or a jog: the new plan starts from the current position, velocity and
acceleration, so all three stay continuous. A refused command leaves the plan as it was and
says why (ReferenceResult); only a wrong argument type or shape raises.

Parameters
----------
limits : ReferenceLimits, optional
    Limits of the generated motion (default ReferenceLimits(): unlimited, so every move needs
    a duration).

Raises
------
ValueError
    If limits is not a ReferenceLimits.
)doc";
constexpr const char* kResetDoc = R"doc(Hold `position` from time t on (both axes at rest).

Parameters
----------
position : array_like, shape (2,)
    [x, y] [m], finite, each in [-1000, 1000] (a scenario's range).
t : float
    Time [s], finite.

Raises
------
ValueError
    If position does not have shape (2,), is not finite or out of range, or t is not finite.
)doc";
constexpr const char* kSetGoalDoc = R"doc(Plan a quintic move to `goal` from the reference's state at time t.

Parameters
----------
goal : array_like, shape (2,)
    [x, y] [m], each in [-1000, 1000] (a scenario's range; beyond, OUT_OF_RANGE).
t : float
    Time the move starts [s] (at or after the latest sample time).
duration : float or array_like of shape (2,), optional
    Duration of each axis' move [s]; a float serves both axes. None (the default) or a NaN
    entry derives the shortest duration within max_velocity and max_acceleration.
)doc";
constexpr const char* kSetGoalRaises = R"doc(
Raises
------
ValueError
    If goal or duration has the wrong shape, or t is not a real number.
)doc";
constexpr const char* kSetVelocityDoc = R"doc(Jog: reach `velocity` with the acceleration and jerk limits, then hold it.

Parameters
----------
velocity : array_like, shape (2,)
    [xd, yd] [m/s]; beyond max_velocity it is commanded at max_velocity (LIMITED); beyond
    100 m/s it is refused (OUT_OF_RANGE).
t : float
    Time the jog starts [s].
)doc";
constexpr const char* kSetVelocityRaises = R"doc(
Raises
------
ValueError
    If velocity does not have shape (2,), or t is not a real number.
)doc";
constexpr const char* kOnlineSampleDoc = R"doc(Return the reference at time t.

Call it with non-decreasing t (once per control period); an earlier t returns the state at
the latest time seen.

Parameters
----------
t : float
    Time [s], finite.

Returns
-------
ReferenceSample
    Position, velocity and acceleration of both axes.

Raises
------
ValueError
    If t is not a finite real number.
)doc";
constexpr const char* kModeDoc = R"doc(Return what an axis is doing.

Parameters
----------
axis : int
    0 (x) or 1 (y).

Returns
-------
str
    'hold', 'move' or 'jog'.

Raises
------
ValueError
    If axis is not 0 or 1.
)doc";
constexpr const char* kMoveEndDoc = R"doc(Return when the current move of an axis ends.

Parameters
----------
axis : int
    0 (x) or 1 (y).

Returns
-------
float
    The time the move was planned plus its duration [s]; -inf when holding, +inf when jogging.

Raises
------
ValueError
    If axis is not 0 or 1.
)doc";

void bind_reference_result(py::module_& m) {
  py::native_enum<ReferenceResult>(m, "ReferenceResult", "enum.IntEnum", "Outcome of an OnlineReference command (OK and LIMITED took effect).")
      .value("OK", ReferenceResult::kOk, "Took effect.")
      .value("LIMITED", ReferenceResult::kLimited,
             "Took effect, but a limit could not be met (a jog beyond max_velocity, a derived move from a state "
             "that already breaks a limit).")
      .value("NON_FINITE", ReferenceResult::kNonFinite, "NaN or infinity in the goal, velocity or time: refused.")
      .value("BAD_DURATION", ReferenceResult::kBadDuration, "A given duration is not > 0 and finite: refused.")
      .value("NO_LIMITS", ReferenceResult::kNoLimits,
             "A duration to derive, or a jog, without the finite limits it needs: refused.")
      .value("OUT_OF_RANGE", ReferenceResult::kOutOfRange,
             "A goal beyond +-1000 m (a scenario's range) or a jog speed beyond 100 m/s: refused.")
      .finalize();

  bind_value<ReferenceSample>(m, "ReferenceSample", kReferenceSampleDoc, &sample_fields)
      .def(py::init(&sample_from), py::kw_only(), py::arg("pos") = std::vector<double>{0.0, 0.0},
           py::arg("vel") = std::vector<double>{0.0, 0.0}, py::arg("acc") = std::vector<double>{0.0, 0.0});

}

void bind_quintic_reference(py::module_& m) {
  py::class_<QuinticReference> quintic(m, "QuinticReference", kQuinticReferenceDoc);
  quintic.def(py::init([](const py::object& start, const py::object& goal, const py::object& duration) {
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
        const ReferenceSample s = r.sample(time_arg(t, "QuinticReference.sample: t"));
        return py::make_tuple(to_numpy(s.pos), to_numpy(s.vel), to_numpy(s.acc));
      }, py::arg("t"), kSampleDoc)
      .def("__repr__", [](const QuinticReference& r) {
        std::ostringstream os;
        os << "QuinticReference(start=[" << r.start[0] << ", " << r.start[1] << "], goal=[" << r.goal[0] << ", "
           << r.goal[1] << "], duration=[" << r.duration[0] << ", " << r.duration[1] << "])";
        return os.str();
      })
      .def("__eq__", [](const QuinticReference& a, const py::object& other) -> py::object {
        if (!py::isinstance<QuinticReference>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        const QuinticReference& b = other.cast<const QuinticReference&>();
        return py::bool_(same_vector<2>(a.start, b.start) && same_vector<2>(a.goal, b.goal) &&
                         same_vector<2>(a.duration, b.duration));
      })
      .def(py::pickle([](const QuinticReference& r) { return py::make_tuple(to_numpy(r.start), to_numpy(r.goal), to_numpy(r.duration)); },
                      [](const py::tuple& t) {
                        if (t.size() != 3)
                          throw py::value_error("QuinticReference: pickle state must be (start, goal, duration)");
                        return checked_reference(t[0], t[1], t[2]);
                      }));
  quintic.attr("__hash__") = py::none();

}

void bind_online_reference(py::module_& m) {
  py::class_<OnlineReference> cls(m, "OnlineReference", kOnlineReferenceDoc);
  py_convert::def_method(cls, "set_velocity", &OnlineReference::set_velocity,
                         (std::string(kSetVelocityDoc) + kResultDoc + kSetVelocityRaises).c_str(), py::arg("velocity"),
                         py::arg("t"));
  cls.def(py::init([](const Arg<ReferenceLimits>& limits) {
        return OnlineReference(instance_arg<ReferenceLimits>(limits.obj, "OnlineReference: limits", "a ReferenceLimits"));
      }), py::arg("limits") = ReferenceLimits{})
      .def("reset", [](OnlineReference& r, const py::object& position, const Arg<double>& t) {
        const Vec2 p = vector_arg<2>(position, "OnlineReference.reset: position");
        const double time = finite_time(t, "OnlineReference.reset: t");
        if (r.reset(p, time) == ReferenceResult::kOutOfRange)
          throw py::value_error("OnlineReference.reset: position must be in [-" + format_value(kMaxAbsPosition) + ", " +
                                format_value(kMaxAbsPosition) + "] m, got " + list2(p));
      }, py::arg("position"), py::arg("t"), kResetDoc)
      .def("set_goal", [](OnlineReference& r, const py::object& goal, const Arg<double>& t, const py::object& duration) {
        const Vec2 g = vector_arg<2>(goal, "OnlineReference.set_goal: goal", false);
        const double time = real_arg(t.obj, "OnlineReference.set_goal: t");
        if (duration.is_none()) return r.set_goal(g, time);
        double both = 0.0;
        const Vec2 d = py_convert::real_scalar(duration, both)
                           ? Vec2::Constant(both)
                           : vector_arg<2>(duration, "OnlineReference.set_goal: duration", false);
        return r.set_goal(g, time, d);
      }, py::arg("goal"), py::arg("t"), py::arg("duration") = py::none(),
         (std::string(kSetGoalDoc) + kResultDoc + kSetGoalRaises).c_str())
      .def("sample", [](OnlineReference& r, const Arg<double>& t) {
        return r.sample(finite_time(t, "OnlineReference.sample: t"));
      }, py::arg("t"), kOnlineSampleDoc)
      .def("mode", [](const OnlineReference& r, const py::object& axis) {
        return std::string(mode_name(r.mode(axis_arg(axis, "OnlineReference.mode"))));
      }, py::arg("axis"), kModeDoc)
      .def("move_end", [](const OnlineReference& r, const py::object& axis) {
        return r.move_end(axis_arg(axis, "OnlineReference.move_end"));
      }, py::arg("axis"), kMoveEndDoc)
      .def_property_readonly("limits", &OnlineReference::limits, "The limits of the generated motion (ReferenceLimits).");
}

}  // namespace

void bind_reference(py::module_& m) {
  bind_reference_result(m);
  bind_quintic_reference(m);
  bind_online_reference(m);
}

}  // namespace antisway::bindings
