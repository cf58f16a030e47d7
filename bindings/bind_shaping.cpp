// Bindings of input shaping: the shaped controllers (ShapedPd, ShapedAsmcTde, bound by the
// controller template) with their impulses and modes, and the swing-mode functions the shapers
// are designed with (swing_modes, residual_vibration, pendulum_axis_model).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <tuple>

#include "antisway/control/input_shaper.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "controller_binding.hpp"
#include "antisway_docstrings.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace antisway::bindings {
namespace {

using py_convert::Arg;
using py_convert::def_checked;
using py_convert::real_arg;
using py_convert::to_numpy;
using ArrayArg = Arg<py_convert::DoubleArray>;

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

void bind_swing_functions(py::module_& m) {
  def_checked(m, "swing_modes", +[](const CraneParams& p) { return modes_array(swing_modes(p, 0), swing_modes(p, 1)); },
              doc::swing_modes, py::arg("params"));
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
  }, py::arg("times"), py::arg("amplitudes"), py::arg("omega"), py::arg("zeta"), doc::residual_vibration);
  def_checked(m, "pendulum_axis_model", +[](const CraneParams& p) {
    Mat6x6 A;
    Vec6 B;
    pendulum_axis_model(p, A, B);
    return py::make_tuple(to_numpy(A), to_numpy(B));
  }, doc::pendulum_axis_model, py::arg("params"));
}

}  // namespace

void bind_shaped_controllers(py::module_& m) {
  auto pd = bind_controller(m, ControllerSpec<ShapedPd, ShapedPdConfig>{
      "ShapedPd", doc::ShapedPd, {"config"}, {"ShapedPdConfig(); the shaper is designed at construction"},
      "the configuration is invalid, or the nominal plant has no two under-damped swing modes", {ShapedPdConfig{}}, [](const ShapedPd& c) { return std::tuple(c.config()); },
      update_doc("NaN (no sliding surface).", "the tracking error against the shaped reference, q_a - q_s [m].",
                 "NaN (no estimate).")});
  add_shaper_properties(pd);
  auto asmc = bind_controller(m, ControllerSpec<ShapedAsmcTde, SlidingModeConfig, ShaperConfig>{
      "ShapedAsmcTde", doc::ShapedAsmcTde, {"config", "shaper"},
      {"Table 1's, SlidingModeConfig.asmc_tde_defaults()", "ShaperConfig(): ZVD"}, "a configuration is invalid",
      {asmc_tde_defaults(), ShaperConfig{}},
      [](const ShapedAsmcTde& c) { return std::tuple(c.config(), c.shaper().config()); },
      update_doc(kSurface, kCombined, kTdeEstimate)});
  add_shaper_properties(asmc);
  bind_swing_functions(m);
}

}  // namespace antisway::bindings
