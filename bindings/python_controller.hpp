// Controllers written in Python, run by the C++ simulator: the law is a Python callable
// update(q, qd, reference, t) -> force, called with the GIL held (never released for them),
// wrapped in the SampleGuard of the built-in controllers:
//   - the measurement is checked by the fault policy before the law is called;
//   - a force that is not a finite length-2 sequence (or a dict whose "force" is one) is a
//     NON_FINITE_FORCE fault: the last valid force is held, then zero force is latched;
//   - an exception raised by the Python code is recorded and stops the run: this and every
//     later sample command a NaN force with status FAULT (so the simulator ends the run at that
//     sample: the plant step fails), and _simulate re-raises the exception after the loop.
// Two front ends: PyController, the pybind11 trampoline of a Python subclass of
// _core.Controller, and ObjectController, the adapter of any object with an update method.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "antisway/control/controller.hpp"
#include "antisway/control/sample_guard.hpp"
#include "convert.hpp"

namespace antisway::bindings {

namespace py = pybind11;

// The law part shared by both front ends. All calls with the GIL held.
class PythonLaw {
 public:
  PythonLaw(const FaultPolicy& faults, const ActuatorLimit& limit, double period) : guard_(faults, limit, period) {}

  ControlStatus run(const py::handle& update, const Measurement& m, const ReferenceSample& r, double t,
                    ControlOutput& out) noexcept {
    out.reference = r;
    if (error_) return stopped(out);
    if (!guard_.admit(m, r, t, out)) return not_computed(out);
    try {
      const py::object result = update(py_convert::to_numpy(m.q), py_convert::to_numpy(m.qd), py::cast(r), t);
      Vec2 force;
      if (!parse_force(result, force)) {
        guard_.reject(MeasurementFault::kNonFiniteForce, out);
        return not_computed(out);
      }
      if (!guard_.accept(force, out)) return not_computed(out);
      out.unclipped = force;
      out.e_a = m.q.head<2>() - r.pos;
      out.s = out.e = out.f_hat = Vec2::Constant(kNaN);
      out.qdd_est = Vec6::Constant(kNaN);
      return out.status;
    } catch (py::error_already_set& e) {
      error_ = std::move(e);
    } catch (const std::exception& e) {  // a C++ exception of a conversion: as a Python RuntimeError
      PyErr_SetString(PyExc_RuntimeError, e.what());
      error_ = py::error_already_set();
    }
    return stopped(out);
  }

  // Clears the guard and a recorded exception (the controller starts afresh).
  void reset() noexcept {
    guard_.reset();
    error_.reset();
  }
  // Records an exception raised outside update (e.g. by the Python reset()); the GIL is held.
  void fail(py::error_already_set&& e) noexcept { error_ = std::move(e); }
  bool failed() const noexcept { return error_.has_value(); }
  // Raises the recorded exception (the original Python one), clearing it.
  void rethrow_if_failed() {
    if (!error_) return;
    py::error_already_set e = std::move(*error_);
    error_.reset();
    throw e;
  }

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  // The force a Python law returned, when it is two real numbers: a length-2 list, tuple or
  // array of ints or floats (or a dict whose "force" is one, or the ControlOutput of a wrapped
  // controller). Strings, bytes, booleans, complex numbers and objects are refused, never
  // converted (real_array).
  static bool parse_force(const py::handle& result, Vec2& f) {
    py::handle v = result;
    if (py::isinstance<ControlOutput>(v)) {
      f = v.cast<const ControlOutput&>().force;
      return true;
    }
    if (PyDict_Check(v.ptr()) && !(v = PyDict_GetItemString(v.ptr(), "force"))) return false;  // borrowed
    const py_convert::DoubleArray a = py_convert::real_array(v);
    if (!a || a.ndim() != 1 || a.shape(0) != 2) return false;
    f = Vec2(a.at(0), a.at(1));
    return true;
  }

  static ControlStatus not_computed(ControlOutput& out) noexcept {
    out.unclipped = out.force;
    out.s = out.e = out.e_a = out.f_hat = Vec2::Constant(kNaN);
    out.qdd_est = Vec6::Constant(kNaN);
    return out.status;
  }

  // After an exception: NaN force, so that the simulator's plant step fails and the run ends.
  static ControlStatus stopped(ControlOutput& out) noexcept {
    out.force = Vec2::Constant(kNaN);
    out.status = ControlStatus::kFault;
    out.fault = MeasurementFault::kNonFiniteForce;
    return not_computed(out);
  }

  SampleGuard guard_;
  std::optional<py::error_already_set> error_;
};

// The trampoline of a Python subclass of _core.Controller. update and reset are the subclass's
// methods; period and name are its attributes (a class attribute or a property) if it defines
// them, else the values given to Controller.__init__.
class PyController : public Controller {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

 public:
  PyController(double period, std::string name, const FaultPolicy& faults, const ActuatorLimit& limit)
      : law_(faults, limit, period), period_(period), name_(std::move(name)) {}

  ControlStatus update(const Measurement& m, const ReferenceSample& r, double time, ControlOutput& out) noexcept override {
    py::gil_scoped_acquire gil;
    py::function fn;
    try {
      fn = py::get_override(static_cast<const Controller*>(this), "update");
      if (!fn) throw py::type_error(type_name() + " derives from Controller but does not define update(q, qd, reference, t)");
    } catch (py::error_already_set& e) {
      law_.fail(std::move(e));
    } catch (const std::exception& e) {
      PyErr_SetString(PyExc_TypeError, e.what());
      law_.fail(py::error_already_set());
    }
    return law_.run(fn, m, r, time, out);
  }

  void reset() noexcept override {
    py::gil_scoped_acquire gil;
    law_.reset();
    try {
      if (py::function fn = py::get_override(static_cast<const Controller*>(this), "reset")) fn();
    } catch (py::error_already_set& e) {
      law_.fail(std::move(e));
    }
  }

  // The subclass's period; NaN (refused as not > 0) when it is not a real number or raises.
  double period() const noexcept override {
    py::gil_scoped_acquire gil;
    try {
      const py::object p = overridden("period");
      double T = 0.0;
      return !p ? period_ : py_convert::real_scalar(p, T) ? T : kNaN;
    } catch (...) {  // error_already_set has taken the Python error
      return kNaN;
    }
  }

  const char* name() const noexcept override {
    py::gil_scoped_acquire gil;
    try {
      if (py::object n = overridden("name")) shown_name_ = py::str(n);
      else shown_name_ = name_;
    } catch (...) {
      shown_name_ = name_;
    }
    return shown_name_.c_str();
  }

  PythonLaw& law() noexcept { return law_; }

 private:
  py::handle self() const {
    return py::detail::get_object_handle(static_cast<const Controller*>(this), py::detail::get_type_info(typeid(Controller)));
  }
  std::string type_name() const { return py_convert::type_name(self()); }
  // The subclass's own attribute `attr`, or None when it inherits the base property.
  py::object overridden(const char* attr) const {
    const py::handle s = self();
    if (!s) return py::object();
    const py::object mine = py::getattr(py::type::handle_of(s), attr, py::none());
    const py::object base = py::type::of<Controller>().attr(attr);
    if (mine.is(base)) return py::object();
    return s.attr(attr);
  }

  PythonLaw law_;
  double period_;
  std::string name_;
  mutable std::string shown_name_;
};

// Any Python object with update(q, qd, reference, t) (and optionally reset()) as a Controller,
// for the duration of one _simulate call (GIL held throughout).
class ObjectController : public Controller {
 public:
  ObjectController(py::object obj, double period)
      : obj_(std::move(obj)), update_(obj_.attr("update")), law_(FaultPolicy{}, ActuatorLimit{}, period), period_(period),
        name_(py_convert::type_name(obj_)) {}

  ControlStatus update(const Measurement& m, const ReferenceSample& r, double time, ControlOutput& out) noexcept override {
    return law_.run(update_, m, r, time, out);
  }
  void reset() noexcept override {
    law_.reset();
    try {
      if (py::hasattr(obj_, "reset")) obj_.attr("reset")();
    } catch (py::error_already_set& e) {
      law_.fail(std::move(e));
    }
  }
  double period() const noexcept override { return period_; }
  const char* name() const noexcept override { return name_.c_str(); }
  PythonLaw& law() noexcept { return law_; }

 private:
  py::object obj_;
  py::object update_;
  PythonLaw law_;
  double period_;
  std::string name_;
};

}  // namespace antisway::bindings
