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
#include "antisway_docstrings.hpp"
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

void raise_for(DynamicsStatus st) {
  if (st != DynamicsStatus::kOk) throw py::value_error(std::string("hoist_forward_dynamics: ") + to_string(st));
}

void bind_hoist_dynamics(py::module_& m) {
  def_checked(m, "hoist_mass_matrix", +[](const CraneParams& p, const Vec7& q, const std::optional<HoistParams>& h) {
    return to_numpy(hoist::mass_matrix(p, hoist_or_default(h), q));
  }, doc::hoist_mass_matrix, py::arg("params"), py::arg("q"), py::arg("hoist") = py::none());
  def_checked(m, "hoist_coriolis", +[](const CraneParams& p, const Vec7& q, const Vec7& qd) {
    return to_numpy(hoist::coriolis(p, q, qd));
  }, doc::hoist_coriolis, py::arg("params"), py::arg("q"), py::arg("qd"));
  def_checked(m, "hoist_gravity", +[](const CraneParams& p, const Vec7& q) { return to_numpy(hoist::gravity(p, q)); },
              doc::hoist_gravity, py::arg("params"), py::arg("q"));
  def_checked(m, "hoist_resistance", +[](const CraneParams& p, const Vec7& qd, const std::optional<HoistParams>& h) {
    return to_numpy(hoist::resistance(p, hoist_or_default(h), qd));
  }, doc::hoist_resistance, py::arg("params"), py::arg("qd"), py::arg("hoist") = py::none());
  def_checked(m, "hoist_forward_dynamics", +[](const CraneParams& p, const Vec7& q, const Vec7& qd, const Vec3& force,
                                                const std::optional<Vec7>& d, const std::optional<HoistParams>& h) {
    Vec7 qdd;
    raise_for(hoist::forward_dynamics(p, hoist_or_default(h), q, qd, force, d.value_or(Vec7::Zero()), qdd));
    return to_numpy(qdd);
  }, doc::hoist_forward_dynamics,
     py::arg("params"), py::arg("q"), py::arg("qd"), py::arg("force"), py::arg("disturbance") = py::none(),
     py::arg("hoist") = py::none());
  def_checked(m, "hoist_total_energy", +[](const CraneParams& p, const Vec7& q, const Vec7& qd,
                                            const std::optional<HoistParams>& h) {
    return hoist::total_energy(p, hoist_or_default(h), q, qd);
  }, doc::hoist_total_energy, py::arg("params"), py::arg("q"), py::arg("qd"), py::arg("hoist") = py::none());
}

void bind_hoist_configs(py::module_& m) {
  py_convert::def_checked(m, "hoist_drive_preset", &hoist_drive_preset, doc::hoist_drive_preset, py::arg("name"));
  py_convert::def_checked(
      m, "crane_hoist_drive_preset",
      +[](const std::string& name, const CraneParams& crane, const std::optional<HoistParams>& hoist) {
        return crane_hoist_drive_preset(name, crane, hoist.value_or(HoistParams{}));
      },
      doc::crane_hoist_drive_preset, py::arg("name"), py::arg("crane"), py::arg("hoist") = py::none());
  m.def("hoist_drive_preset_names", &hoist_drive_preset_names, doc::hoist_drive_preset_names);
}

void bind_hoist_drive(py::module_& m) {
  py::native_enum<BrakeState>(m, "BrakeState", "enum.IntEnum", "The hoist brake's state.")
      .value("OPEN", BrakeState::kOpen, "Released: the motor alone moves the rope.")
      .value("HOLDING", BrakeState::kHolding, "Closed: the brake holds the rope; the motor's force goes to zero.")
      .value("RELEASING", BrakeState::kReleasing, "Closed while the motor takes the load over (release_time).")
      .finalize();
  py::class_<HoistDrive>(m, "HoistDrive", doc::HoistDrive)
      .def(py::init([](const py::object& config, const py_convert::Arg<double>& T, const py_convert::Arg<int>& n) {
             return HoistDrive(py_convert::instance_arg<HoistDriveConfig>(config, "HoistDrive: config", "a HoistDriveConfig"),
                               py_convert::real_arg(T.obj, "HoistDrive: T"),
                               static_cast<int>(py_convert::int_arg(n.obj, "HoistDrive: substeps", 1, 1000000)));
           }), py::arg("config"), py::arg("T"), py::arg("substeps"))
      .def("reset", &HoistDrive::reset, py::arg("rope_length") = 0.0, py::arg("hold") = false,
           doc::HoistDrive_reset)
      .def("command", &HoistDrive::command, py::arg("force"), py::arg("speed"),
           doc::HoistDrive_command)
      .def("step", &HoistDrive::step, py::arg("rope_length"), py::arg("rope_speed"),
           doc::HoistDrive_step)
      .def_property_readonly("force", &HoistDrive::force, "Motor plus brake force [N].")
      .def_property_readonly("motor_force", &HoistDrive::motor_force, "The motor's force [N].")
      .def_property_readonly("brake_force", &HoistDrive::brake_force, "The brake's force [N].")
      .def_property_readonly("brake_state", &HoistDrive::brake_state, "The brake's state (BrakeState).")
      .def_property_readonly("limited_steps", &HoistDrive::limited_steps, "RK4 steps in which a limit acted.")
      .def_property_readonly("slip_steps", &HoistDrive::slip_steps, "RK4 steps in which the brake slipped.")
      .def_property_readonly("config", &HoistDrive::config, "The drive's configuration (HoistDriveConfig).");
}

void bind_hoist_reference_types(py::module_& m) {
  bind_fields<HoistLimits>(m, {[] { return HoistLimits{}; }, doc::HoistLimits});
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
  py::class_<HoistReference> cls(m, "HoistReference", doc::HoistReference);
  py_convert::def_method(cls, "set_velocity", &HoistReference::set_velocity,
                         doc::HoistReference_set_velocity, py::arg("rate"), py::arg("t"));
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
         doc::HoistReference_reset)
      .def("set_goal", [](HoistReference& r, const py::object& goal, const py::object& t, const py::object& duration) {
        const double d = duration.is_none() ? std::numeric_limits<double>::quiet_NaN()
                                            : py_convert::real_arg(duration, "HoistReference.set_goal: duration");
        return r.set_goal(py_convert::real_arg(goal, "HoistReference.set_goal: rope_length"),
                          py_convert::real_arg(t, "HoistReference.set_goal: t"), d);
      }, py::arg("rope_length"), py::arg("t"), py::arg("duration") = py::none(),
         doc::HoistReference_set_goal)
      .def("sample", [](HoistReference& r, const py::object& t) { return r.sample(hoist_time(t, "HoistReference.sample: t")); },
           py::arg("t"), doc::HoistReference_sample)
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
  bind_fields<HoistParams>(m, {[] { return HoistParams{}; }, doc::HoistParams});
  bind_fields<HoistDriveConfig>(m, {[] { return HoistDriveConfig{}; }, doc::HoistDriveConfig});
  bind_fields<HoistLoopConfig>(m, {[] { return HoistLoopConfig{}; }, doc::HoistLoopConfig});
  bind_fields<SimulationHoist>(m, {[] { return SimulationHoist{}; }, doc::SimulationHoist});
}

void bind_hoist(py::module_& m) {
  bind_hoist_configs(m);
  bind_hoist_dynamics(m);
  bind_hoist_drive(m);
  bind_hoist_reference_types(m);
  bind_hoist_reference(m);
}

}  // namespace antisway::bindings
