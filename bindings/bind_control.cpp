// Bindings of the controllers: the interface Controller (subclassable in Python through the
// trampoline of python_controller.hpp), ControlOutput, the built-in controllers (one template,
// bind_controller, for all of them) and their status enums. Their configurations are bound in
// bind_config.cpp.
#include <pybind11/numpy.h>
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cstring>
#include <limits>
#include <string>
#include <tuple>
#include <utility>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/controller.hpp"
#include "antisway/control/sliding_mode.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "controller_binding.hpp"
#include "antisway_docstrings.hpp"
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

constexpr const char* kSmcSacReadingDoc = R"doc(reading : {'model', 'plain'}, optional
    'model' (the default): f_a from the nominal model, F = M_a(q) u + h_a(q, qd);
    'plain': f_a = 0, F = M_const u.
)doc";

std::vector<ValueField> output_fields() {
  using O = ControlOutput;
  return {
      member_field("force", "Command to apply, [Fx, Fy] [N] (after the actuator limit).", &O::force),
      member_field("unclipped", "The law's command before the actuator limit [N].", &O::unclipped),
      member_field("s", "Sliding surface (the controller's update() says what it holds).", &O::s),
      member_field("e", "Combined error (the controller's update() says what it holds).", &O::e),
      member_field("e_a", "Tracking error q_a - q_r [m].", &O::e_a),
      member_field("f_hat", "Lumped-term estimate [N] (see the controller's update()).", &O::f_hat),
      member_field("qdd_est", "Acceleration estimate of the TDE buffer, shape (6,).", &O::qdd_est),
      member_field("speed", "Trolley speed command [m/s]; NaN from a force-only controller.", &O::speed),
      member_field("reference", "The reference sample update() was given.", &O::reference),
      member_field("status", "OK, SATURATED, HOLDING_FORCE or FAULT.", &O::status),
      member_field("fault", "Why the sample was rejected (NONE if it was accepted).", &O::fault),
  };
}

void bind_tde_lqr(py::module_& m) {
  bind_controller(m, ControllerSpec<TdeLqr, TdeLqrConfig>{
      "TdeLqr", doc::TdeLqr, {"config"}, {"TdeLqrConfig(); the gains are computed from the nominal model at construction"},
      "the configuration is invalid, or no stabilising LQR gain exists for it", {TdeLqrConfig{}}, [](const TdeLqr& c) { return std::tuple(c.config()); },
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
      "AsmcTde", doc::AsmcTde, {"config"}, {"Table 1's gains, SlidingModeConfig()"}, "the configuration is invalid",
      {asmc_tde_defaults()}, [](const AsmcTde& c) { return std::tuple(c.config()); },
      update_doc(kSurface, kCombined, kTdeEstimate)});
  bind_controller(m, ControllerSpec<SmcSac, SmcSacReading, SlidingModeConfig>{
      "SmcSac", doc::SmcSac, {"reading", "config"}, {kSmcSacReadingDoc, "the baseline's gains, SlidingModeConfig.smc_sac_defaults()"},
      "the configuration is invalid", {SmcSacReading::kModel, smc_sac_defaults()},
      [](const SmcSac& c) { return std::tuple(c.reading(), c.config()); },
      update_doc(kSurface, kCombined, "f_a as the nominal model sees it ('model'), zero ('plain') [N].")});
  bind_tde_lqr(m);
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
  py::class_<Controller, PyController> cls(m, "Controller", doc::Controller);
  cls.def(py::init([](const py::object& period, const Arg<std::string>& name_obj, const Arg<FaultPolicy>& faults,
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
      .def("reset", [](Controller& c) {
        py_convert::ensure_not_busy(&c, "Controller.reset");
        c.reset();
        if (auto* pc = dynamic_cast<PyController*>(&c)) pc->law().rethrow_if_failed();
      }, "Clear the history and a latched fault; the next update() is treated as the first sample.");
  def_update(cls, "Controller.update",
             update_doc("NaN for a controller without a sliding surface.", "NaN if not computed.", "NaN if not computed."));
}

}  // namespace

ControlOutput py_update(Controller& ctrl, const py::object& q, const py::object& qd, const py::object& reference,
                        const py::object& t, const std::string& where, const py::object& applied_force) {
  Measurement m;
  m.q = vector_arg<6>(q, where + ": q", false);
  m.qd = vector_arg<6>(qd, where + ": qd", false);
  if (!applied_force.is_none()) m.applied_force = vector_arg<2>(applied_force, where + ": applied_force", false);
  const ReferenceSample& r = instance_arg<ReferenceSample>(reference, where + ": reference", "a ReferenceSample");
  const double time = real_arg(t, where + ": t");
  py_convert::ensure_not_busy(&ctrl, where);
  ControlOutput out;
  ctrl.update(m, r, time, out);
  if (auto* pc = dynamic_cast<PyController*>(&ctrl)) pc->law().rethrow_if_failed();
  return out;
}

std::string update_doc(const char* s_meaning, const char* e_meaning, const char* f_hat_meaning) {
  // The placeholders {s}, {e} and {f_hat} of the header's text take what this law logs there.
  std::string text = doc::Controller_update;
  const std::pair<const char*, const char*> meanings[] = {{"{s}", s_meaning}, {"{e}", e_meaning}, {"{f_hat}", f_hat_meaning}};
  for (const auto& [key, meaning] : meanings) text.replace(text.find(key), std::strlen(key), meaning);
  return text;
}

void bind_shaped_controllers(py::module_& m);

void bind_control(py::module_& m) {
  bind_status_enums(m);
  bind_value<ControlOutput>(m, "ControlOutput", doc::ControlOutput, &output_fields);
  bind_controller_base(m);
  bind_builtin_controllers(m);
  bind_shaped_controllers(m);
}

}  // namespace antisway::bindings
