// antisway._core: one module, one init function per concept (bind_*.cpp).
#include <pybind11/pybind11.h>

namespace py = pybind11;

namespace antisway::bindings {
void bind_model(py::module_& m);
void bind_control(py::module_& m);
void bind_simulation(py::module_& m);
}

PYBIND11_MODULE(_core, m) {
  m.doc() = "C++ core of antisway: crane dynamics, controllers and the closed-loop simulator.";
  m.attr("__version__") = ANTISWAY_VERSION;
  antisway::bindings::bind_model(m);
  antisway::bindings::bind_control(m);
  antisway::bindings::bind_simulation(m);
}
