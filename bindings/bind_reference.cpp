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
#include "antisway_docstrings.hpp"
#include "convert.hpp"
#include "value_type.hpp"
#include "fields.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::Arg;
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

  bind_value<ReferenceSample>(m, "ReferenceSample", doc::ReferenceSample, &sample_fields)
      .def(py::init(&sample_from), py::kw_only(), py::arg("pos") = std::vector<double>{0.0, 0.0},
           py::arg("vel") = std::vector<double>{0.0, 0.0}, py::arg("acc") = std::vector<double>{0.0, 0.0});

}

void bind_quintic_reference(py::module_& m) {
  py::class_<QuinticReference> quintic(m, "QuinticReference", doc::QuinticReference);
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
      }, py::arg("t"), doc::QuinticReference_sample)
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
  py::class_<OnlineReference> cls(m, "OnlineReference", doc::OnlineReference);
  py_convert::def_method(cls, "set_velocity", &OnlineReference::set_velocity,
                         doc::OnlineReference_set_velocity, py::arg("velocity"),
                         py::arg("t"));
  py_convert::def_init<const ReferenceLimits&>(cls, py::arg("limits") = ReferenceLimits{});
  cls.def("reset", [](OnlineReference& r, const py::object& position, const Arg<double>& t) {
        const Vec2 p = vector_arg<2>(position, "OnlineReference.reset: position");
        const double time = finite_time(t, "OnlineReference.reset: t");
        if (r.reset(p, time) == ReferenceResult::kOutOfRange)
          throw py::value_error("OnlineReference.reset: position must be in [-" + format_value(kMaxAbsPosition) + ", " +
                                format_value(kMaxAbsPosition) + "] m, got " + list2(p));
      }, py::arg("position"), py::arg("t"), doc::OnlineReference_reset)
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
         doc::OnlineReference_set_goal)
      .def("sample", [](OnlineReference& r, const Arg<double>& t) {
        return r.sample(finite_time(t, "OnlineReference.sample: t"));
      }, py::arg("t"), doc::OnlineReference_sample)
      .def("mode", [](const OnlineReference& r, const py::object& axis) {
        return std::string(mode_name(r.mode(axis_arg(axis, "OnlineReference.mode"))));
      }, py::arg("axis"), doc::OnlineReference_mode)
      .def("move_end", [](const OnlineReference& r, const py::object& axis) {
        return r.move_end(axis_arg(axis, "OnlineReference.move_end"));
      }, py::arg("axis"), doc::OnlineReference_move_end)
      .def_property_readonly("limits", &OnlineReference::limits, "The limits of the generated motion (ReferenceLimits).");
}

}  // namespace

void bind_reference(py::module_& m) {
  bind_reference_result(m);
  bind_quintic_reference(m);
  bind_online_reference(m);
}

}  // namespace antisway::bindings
