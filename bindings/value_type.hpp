// Read-only value types of the bindings (ControlOutput, SimulationSummary, the results of
// predict_stop, EnvelopePlanner and StateEstimator): one table of fields gives the typed
// properties, the Attributes section of the class docstring, to_dict(), __getitem__, __repr__,
// __eq__ and pickle, so a new field is one row.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "convert.hpp"

namespace antisway::bindings {

namespace py = pybind11;

// One field: its name, the property's docstring, the typed getter (a bound function of T) and,
// for a field made from a data member, the setter from_dict uses (on a T*).
struct ValueField {
  const char* name;
  const char* doc;
  py::cpp_function get;
  std::function<void(void*, const py::handle&, const std::string&)> set = nullptr;
};

template <class T, class F>
ValueField value_field(const char* name, const char* doc, F get) {
  return {name, doc, py::cpp_function([get](const T& v) { return get(v); })};
}

template <class M>
struct IsFixedVector : std::false_type {};
template <int N>
struct IsFixedVector<Eigen::Matrix<double, N, 1>> : std::true_type {};

// A data member as a field: a fixed-size vector as a numpy array (a copy), anything else as
// pybind11 converts it; from_dict reads it back the same way (errors name "where: name").
template <class T, class M>
ValueField member_field(const char* name, const char* doc, M T::*member) {
  ValueField f = value_field<T>(name, doc, [member](const T& v) {
    if constexpr (IsFixedVector<M>::value) return py_convert::to_numpy(v.*member);
    else return v.*member;
  });
  f.set = [member](void* obj, const py::handle& value, const std::string& where) {
    if constexpr (IsFixedVector<M>::value)
      static_cast<T*>(obj)->*member = py_convert::vector_arg<M::RowsAtCompileTime>(value, where, false);
    else
      static_cast<T*>(obj)->*member = value.cast<M>();
  };
  return f;
}

// numpydoc's type of a field: its value's Python type on a default T, with an array's shape.
inline std::string value_type_name(const py::object& v) {
  if (py::isinstance<py::array>(v)) return "numpy.ndarray, shape " + std::string(py::str(v.attr("shape")));
  return py::str(py::type::of(v).attr("__qualname__"));
}

// The Attributes section of a value type's docstring, from its fields.
inline std::string attributes_doc(const std::vector<ValueField>& fields, const py::handle& defaults) {
  std::string s = "\n\nAttributes\n----------\n";
  for (const auto& f : fields) s += std::string(f.name) + " : " + value_type_name(f.get(defaults)) + "\n    " + f.doc + "\n";
  return s;
}

// A T from a dict with every field of a table of member fields (what to_dict() gives).
template <class T>
T value_from_dict(const std::string& owner, const std::vector<ValueField>& fields, const py::dict& d) {
  T v{};
  for (const auto& f : fields) {
    if (!d.contains(f.name)) throw py::value_error(owner + ": pickle state lacks '" + f.name + "'");
    f.set(&v, d[f.name], owner + "." + f.name);
  }
  return v;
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
// is registered, so the getters' signatures name it); the class docstring is `doc` followed by
// the fields' Attributes section. from_dict builds a T from to_dict()'s keys (the pickle state);
// without it the fields must all be member fields, whose setters rebuild the T.
template <class T>
py::class_<T> bind_value(py::module_& m, const char* name, const char* doc, std::vector<ValueField> (*table)(),
                         T (*from_dict)(const py::dict&) = nullptr) {
  py::class_<T> cls(m, name);
  const auto* fields = new std::vector<ValueField>(table());  // lives as long as the module
  for (const auto& f : *fields) cls.def_property_readonly(f.name, f.get, f.doc);
  std::string summary = doc;
  summary.erase(summary.find_last_not_of('\n') + 1);
  cls.attr("__doc__") = summary + attributes_doc(*fields, py::cast(T{}));
  const std::string owner = name;
  const auto restore = [from_dict, fields, owner](const py::dict& d) {
    return from_dict ? from_dict(d) : value_from_dict<T>(owner, *fields, d);
  };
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
      .def(py::pickle([fields](const T& v) { return value_dict(*fields, py::cast(v)); }, restore));
  cls.attr("__hash__") = py::none();
  return cls;
}

}  // namespace antisway::bindings
