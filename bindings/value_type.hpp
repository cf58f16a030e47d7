// Read-only value types of the bindings (ControlOutput, SimulationSummary): one table of fields
// gives the typed properties, to_dict(), __repr__, __eq__ and pickle, so a new field is one row.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <string>
#include <vector>

namespace antisway::bindings {

namespace py = pybind11;

// One field: its name, the property's docstring and the typed getter (a bound function of T).
struct ValueField {
  const char* name;
  const char* doc;
  py::cpp_function get;
};

template <class T, class F>
ValueField value_field(const char* name, const char* doc, F get) {
  return {name, doc, py::cpp_function([get](const T& v) { return get(v); })};
}

inline py::dict value_dict(const std::vector<ValueField>& fields, const py::handle& self) {
  py::dict d;
  for (const auto& f : fields) d[f.name] = f.get(self);
  return d;
}

inline py::object value_item(const std::vector<ValueField>& fields, const py::handle& self, const std::string& key) {
  for (const auto& f : fields)
    if (key == f.name) return f.get(self);
  throw py::key_error(key);
}

// Equal field by field; arrays entry by entry; NaN equal to NaN (a field not computed).
inline bool same_values(const std::vector<ValueField>& fields, const py::handle& a, const py::handle& b) {
  static const py::handle array_equal = py::object(py::module_::import("numpy").attr("array_equal")).release();
  for (const auto& f : fields) {
    const py::object x = f.get(a), y = f.get(b);
    const bool both_nan = PyFloat_Check(x.ptr()) && PyFloat_Check(y.ptr()) && std::isnan(PyFloat_AS_DOUBLE(x.ptr())) &&
                          std::isnan(PyFloat_AS_DOUBLE(y.ptr()));
    const bool same = py::isinstance<py::array>(x) ? array_equal(x, y, py::arg("equal_nan") = true).cast<bool>()
                                                   : both_nan || x.equal(y);
    if (!same) return false;
  }
  return true;
}

inline std::string value_repr(const std::string& owner, const std::vector<ValueField>& fields, const py::handle& self) {
  std::string s = owner + "(";
  for (const auto& f : fields) {
    py::object x = f.get(self);
    if (py::isinstance<py::array>(x)) x = x.attr("tolist")();
    s += (&f == &fields.front() ? "" : ", ") + std::string(f.name) + "=" + std::string(py::repr(x));
  }
  return s + ")";
}

// Binds T with the fields table() gives as read-only properties (table is called once the class
// is registered, so the getters' signatures name it); from_dict builds a T from to_dict()'s keys
// (the pickle state).
template <class T>
py::class_<T> bind_value(py::module_& m, const char* name, const char* doc, std::vector<ValueField> (*table)(),
                         T (*from_dict)(const py::dict&)) {
  py::class_<T> cls(m, name, doc);
  const auto* fields = new std::vector<ValueField>(table());  // lives as long as the module
  for (const auto& f : *fields) cls.def_property_readonly(f.name, f.get, f.doc);
  const std::string owner = name;
  // Each method takes a T (not the bare object), so that one made by __new__ alone is refused.
  cls.def("to_dict", [fields](const T& v) { return value_dict(*fields, py::cast(v)); },
          "Return the fields as a dict (also the pickle state).\n\nReturns\n-------\ndict\n    One entry per "
          "field, by name.\n")
      .def("__repr__", [fields, owner](const T& v) { return value_repr(owner, *fields, py::cast(v)); })
      .def("__getitem__", [fields](const T& v, const std::string& key) { return value_item(*fields, py::cast(v), key); },
           py::arg("key"), "The field `key`, as to_dict()[key].")
      .def("__eq__", [fields](const T& v, const py::object& other) -> py::object {
        if (!py::isinstance<T>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        return py::bool_(same_values(*fields, py::cast(v), py::cast(other.cast<const T&>())));
      })
      .def(py::pickle([fields](const T& v) { return value_dict(*fields, py::cast(v)); }, from_dict));
  cls.attr("__hash__") = py::none();
  return cls;
}

}  // namespace antisway::bindings
