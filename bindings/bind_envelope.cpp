// Bindings of the operator's envelope pieces: the envelope's configuration records
// (SimulationConfig.envelope and its zones, docs/operator.md), the controlled stop of a reference
// (controlled_stop, predict_stop) and the envelope planner (EnvelopePlanner with its result and
// phase enums). The Python module antisway.operator re-exports them.
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <vector>

#include "antisway/control/controlled_stop.hpp"
#include "antisway/control/envelope.hpp"
#include "antisway/control/motion_blocks.hpp"
#include "config_reader.hpp"
#include "antisway_docstrings.hpp"
#include "convert.hpp"
#include "fields.hpp"
#include "value_type.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::Arg;
using py_convert::def_method;
using py_convert::real_arg;
using py_convert::to_numpy;
using py_convert::vector_arg;

std::vector<ValueField> stop_fields() {
  using P = StopPrediction;
  return {member_field("rest", "Where each axis comes to rest [m] (NaN without finite limits).", &P::rest),
          member_field("distance", "rest minus the position at t, signed [m].", &P::distance),
          member_field("low", "The lowest position each axis passes on its way to rest [m].", &P::low),
          member_field("high", "The highest position each axis passes on its way to rest [m].", &P::high)};
}

void bind_controlled_stop(py::module_& m) {
  m.def("controlled_stop", [](OnlineReference& ref, const Arg<double>& t) {
    return controlled_stop(ref, real_arg(t.obj, "controlled_stop: t"));
  }, py::arg("reference"), py::arg("t"), doc::controlled_stop);
  m.def("predict_stop", [](const OnlineReference& ref, const Arg<double>& t) {
    return predict_stop(ref, real_arg(t.obj, "predict_stop: t"));
  }, py::arg("reference"), py::arg("t"), doc::predict_stop);
}

// The envelope from a dict of EnvelopeConfig's keys ({'x': [min, max], ..., 'zones': [{'x': ...,
// 'y': ..., 'z_top': ...}]}) or from an object whose to_dict(deep=True) gives one. Errors name the
// key below "envelope".
EnvelopeConfig envelope_arg(const py::handle& obj) {
  py::object d = py::reinterpret_borrow<py::object>(obj);
  if (py::hasattr(d, "to_dict") && !py::isinstance<py::dict>(d)) d = d.attr("to_dict")(py::arg("deep") = true);
  if (!py::isinstance<py::dict>(d))
    throw py::type_error("EnvelopePlanner: envelope must be a dict of EnvelopeConfig's keys, got " + py_convert::repr_of(d));
  py::dict rest = py::dict(py::reinterpret_borrow<py::dict>(d));
  std::vector<EnvelopeZone> zones;
  if (rest.contains("zones")) {
    const py::object list = rest.attr("pop")("zones");
    if (!py::isinstance<py::list>(list) && !py::isinstance<py::tuple>(list))
      throw py::type_error("EnvelopePlanner: envelope.zones must be a list of zone tables, got " + py_convert::repr_of(list));
    std::size_t i = 0;
    for (const py::handle z : list) {
      const std::string path = "zones[" + std::to_string(i++) + "]";
      zones.push_back(read_tree<EnvelopeZone>("envelope", EnvelopeZone{}, z, path));
    }
  }
  EnvelopeConfig c;
  c.zones = zones;  // read with the zones, so that validate() sees them
  c = read_tree<EnvelopeConfig>("envelope", c, rest, "");
  return c;
}

}  // namespace
}  // namespace antisway::bindings

// The envelope argument of EnvelopePlanner (see envelope_arg).
template <>
struct antisway::py_convert::FromPy<antisway::EnvelopeConfig> {
  using Shown = py::object;
  static EnvelopeConfig get(const py::handle& v, const std::string&) { return bindings::envelope_arg(v); }
};

namespace antisway::bindings {
namespace {

py::dict envelope_dict(const EnvelopeConfig& c) {
  py::dict d;
  d["x"] = to_numpy(c.x);
  d["y"] = to_numpy(c.y);
  d["rope_length"] = to_numpy(c.rope_length);
  d["margin"] = c.margin;
  d["swing_allowance"] = c.swing_allowance;
  py::list zones;
  for (const EnvelopeZone& z : c.zones) {
    py::dict zd;
    zd["x"] = to_numpy(z.x);
    zd["y"] = to_numpy(z.y);
    zd["z_top"] = z.z_top;
    zones.append(zd);
  }
  d["zones"] = zones;
  return d;
}

void bind_envelope_enums(py::module_& m) {
  py::native_enum<EnvelopeResult>(m, "EnvelopeResult", "enum.IntEnum",
                                  "Outcome of an EnvelopePlanner command: OK took effect, anything else was refused.")
      .value("OK", EnvelopeResult::kOk, "The command took effect.")
      .value("NON_FINITE", EnvelopeResult::kNonFinite, "NaN or infinity in the goal, speed, rope length or time.")
      .value("OUTSIDE_TRAVEL", EnvelopeResult::kOutsideTravel, "The goal beyond the travel limits.")
      .value("OUTSIDE_ROPE", EnvelopeResult::kOutsideRope, "The rope length outside the rope range.")
      .value("GOAL_IN_ZONE", EnvelopeResult::kGoalInZone, "At the goal the payload is within a zone's margin.")
      .value("CANNOT_CLEAR", EnvelopeResult::kCannotClear, "The path crosses a zone the hoist cannot lift over.")
      .value("HOIST_MOVING", EnvelopeResult::kHoistMoving, "A lift or lowering is in progress.")
      .value("NOT_AT_REST", EnvelopeResult::kNotAtRest, "A move that lifts over a zone starts with the trolley at rest.")
      .value("GENERATOR_REFUSED", EnvelopeResult::kGeneratorRefused, "The reference generator refused the command.")
      .finalize();
  py::native_enum<EnvelopePhase>(m, "EnvelopePhase", "enum.IntEnum", "What the envelope planner is doing.")
      .value("IDLE", EnvelopePhase::kIdle, "At rest or holding.")
      .value("LIFT", EnvelopePhase::kLift, "Lifting the payload before a travel over a zone.")
      .value("TRAVEL", EnvelopePhase::kTravel, "Travelling to the goal.")
      .value("LOWER", EnvelopePhase::kLower, "Lowering to the goal's rope length.")
      .value("JOG", EnvelopePhase::kJog, "Following the operator's speed.")
      .value("STOPPING", EnvelopePhase::kStopping, "A controlled stop (commanded or by the guard).")
      .finalize();
}

std::vector<ValueField> plan_fields() {
  using P = EnvelopePlan;
  return {member_field("result", "OK, or why the move was refused (EnvelopeResult).", &P::result),
          member_field("zone", "The zone behind a refusal, or the highest one lifted over; -1 if none.", &P::zone),
          member_field("rope_length", "The rope length the travel runs at (for CANNOT_CLEAR the one the zone would "
                       "need) [m].", &P::rope_length)};
}

std::vector<ValueField> envelope_sample_fields() {
  using S = EnvelopeSample;
  return {member_field("trolley", "The trolley's reference (ReferenceSample).", &S::trolley),
          member_field("hoist", "The rope length's reference (HoistSample).", &S::hoist),
          member_field("phase", "What the planner is doing (EnvelopePhase).", &S::phase),
          member_field("guard_stop", "The guard stopped the reference in this call.", &S::guard_stop)};
}

void bind_envelope_planner(py::module_& m) {
  py::class_<EnvelopePlanner> cls(m, "EnvelopePlanner", doc::EnvelopePlanner);
  py_convert::def_init<const EnvelopeConfig&, double, const ReferenceLimits&, const HoistLimits&, double>(
      cls, py::arg("envelope"), py::arg("rigging"), py::arg("trolley_limits"), py::arg("hoist_limits"), py::arg("period"));
  def_method(cls, "reset", &EnvelopePlanner::reset,
           doc::EnvelopePlanner_reset, py::arg("position"), py::arg("rope_length"), py::arg("t") = 0.0);
  cls.def("move_to", [](EnvelopePlanner& p, const py::object& goal, const Arg<double>& t, const py::object& rope_length) {
        const double l = rope_length.is_none() ? std::nan("") : real_arg(rope_length, "EnvelopePlanner.move_to: rope_length");
        return p.move_to(vector_arg<2>(goal, "EnvelopePlanner.move_to: goal", false), l,
                         real_arg(t.obj, "EnvelopePlanner.move_to: t"));
      }, py::arg("goal"), py::arg("t"), py::arg("rope_length") = py::none(),
           doc::EnvelopePlanner_move_to);
  def_method(cls, "jog", &EnvelopePlanner::jog,
           doc::EnvelopePlanner_jog, py::arg("velocity"), py::arg("t"));
  def_method(cls, "stop", &EnvelopePlanner::stop,
           doc::EnvelopePlanner_stop, py::arg("t"));
  def_method(cls, "sample", &EnvelopePlanner::sample, doc::EnvelopePlanner_sample, py::arg("t"));
  def_method(cls, "zone_at", &EnvelopePlanner::zone_at,
           doc::EnvelopePlanner_zone_at, py::arg("trolley"), py::arg("rope_length"), py::arg("clearance"));
  cls.def_property_readonly("phase", &EnvelopePlanner::phase, "What the planner is doing (EnvelopePhase).")
      .def_property_readonly("guard_stops", &EnvelopePlanner::guard_stops, "Stops the guard made since construction.")
      .def_property_readonly("envelope", [](const EnvelopePlanner& p) { return envelope_dict(p.envelope()); },
                             "The envelope it keeps, as a dict of EnvelopeConfig's keys.");
}

}  // namespace

// The envelope's records, bound before SimulationConfig, whose child they are.
void bind_envelope_records(py::module_& m) {
  bind_fields<EnvelopeZone>(m, {[] { return EnvelopeZone{}; }, doc::EnvelopeZone});
  bind_fields<EnvelopeConfig>(m, {[] { return EnvelopeConfig{}; }, doc::EnvelopeConfig});
}

void bind_operator_envelope(py::module_& m) {
  bind_value<StopPrediction>(m, "StopPrediction", "Where a controlled stop would bring a reference to rest "
                             "(predict_stop), immutable.", &stop_fields);
  bind_controlled_stop(m);
  bind_envelope_enums(m);
  bind_value<EnvelopePlan>(m, "EnvelopePlan", "What EnvelopePlanner.move_to() planned, immutable.", &plan_fields);
  bind_value<EnvelopeSample>(m, "EnvelopeSample", "One period of EnvelopePlanner.sample(), immutable.",
                             &envelope_sample_fields);
  bind_envelope_planner(m);
}

}  // namespace antisway::bindings
