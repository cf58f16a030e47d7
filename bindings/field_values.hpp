// The values of one configuration's leaf fields as Python sees them: conversion with range
// checks (set_field), the Python value and repr of a field, equality with NaN equal to NaN, and
// the owner's own checks (validate_of). Used by the tree reader (config_reader.hpp) and the
// class binder (fields.hpp).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"
#include "convert.hpp"

namespace antisway::bindings {

namespace py = pybind11;

// NaN equals NaN here: a value type compares its contents, and NaN is a legal content (a
// Move's derived duration).
inline bool same_value(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

template <int N>
bool same_vector(const Eigen::Matrix<double, N, 1>& a, const Eigen::Matrix<double, N, 1>& b) {
  for (int i = 0; i < N; ++i)
    if (!same_value(a[i], b[i])) return false;
  return true;
}

// Throws ConfigError for a value of the wrong type; `got` is the Python repr of the value.
[[noreturn]] inline void wrong_type(const std::string& owner, const std::string& field, const std::string& rule,
                                    const py::handle& got) {
  ConfigStatus s = ConfigStatus::violation(owner, field, std::nan(""), rule);
  s.message = owner + "." + field + " must be " + rule + ", got " + py_convert::repr_of(got);
  throw ConfigError(s);
}

// The rule of a field as Python sees it: choices by name, flags as booleans.
template <class Owner>
std::string field_rule(const Field<Owner>& f) {
  return (f.kind == FieldKind::kReal && f.size > 1 ? "each " : "") + rule_of(f);  // the core's wording
}

// The value of a field as Python sees it.
template <class Owner>
py::object field_value(const Field<Owner>& f, const Owner& o) {
  switch (f.kind) {
    case FieldKind::kInteger: {
      const std::uint64_t bits = f.get_integer(o);
      return f.is_signed ? py::int_(static_cast<long long>(static_cast<std::int64_t>(bits)))
                         : py::int_(static_cast<unsigned long long>(bits));
    }
    case FieldKind::kChoice: return py::str(f.choices[static_cast<std::size_t>(f.get(o, 0))]);
    case FieldKind::kFlag: return py::bool_(f.get(o, 0) != 0.0);
    case FieldKind::kReal: break;
  }
  if (f.size == 1) return py::float_(f.get(o, 0));
  py::array_t<double> a(f.size);
  for (int i = 0; i < f.size; ++i) a.mutable_at(i) = f.get(o, i);
  return std::move(a);
}

// The Python repr of a default (for the docstrings and the signature line).
inline std::string python_repr(const py::handle& v) {
  if (py::isinstance<py::array>(v)) return py::repr(v.attr("tolist")());
  return py::repr(v);
}

// The value of an integer field, exact: an int, a numpy integer or an integral float (5.0, as
// TOML or JSON may give it); not a bool. Out of the field's range (compared exactly, as Python
// ints): ConfigError with the value as the nearest double.
template <class Owner>
std::uint64_t integer_value(const char* owner, const Field<Owner>& f, const py::handle& v) {
  py::object i = py_convert::integer_of(v);
  if (!i) {
    static const py::handle real_type = py::object(py::module_::import("numbers").attr("Real")).release();  // for life
    if (v.is_none() || py_convert::is_boolean(v) || PyIndex_Check(v.ptr()) ||
        (!PyFloat_Check(v.ptr()) && !py::isinstance(v, real_type)))
      wrong_type(owner, f.name, "an integer", v);
    const double x = py::cast<double>(v);
    if (!(std::floor(x) == x)) wrong_type(owner, f.name, "an integer (not a fraction)", v);
    i = py::reinterpret_steal<py::object>(PyLong_FromDouble(x));
  }
  const py::int_ lo(static_cast<long long>(f.integer_lo)), hi(static_cast<unsigned long long>(f.integer_hi));
  if (PyObject_RichCompareBool(i.ptr(), lo.ptr(), Py_LT) == 1 || PyObject_RichCompareBool(i.ptr(), hi.ptr(), Py_GT) == 1) {
    double x = PyLong_AsDouble(i.ptr());
    if (PyErr_Occurred()) {  // beyond the range of a double
      PyErr_Clear();
      x = PyObject_RichCompareBool(i.ptr(), lo.ptr(), Py_LT) == 1 ? -HUGE_VAL : HUGE_VAL;
    }
    ConfigStatus s = ConfigStatus::violation(owner, f.name, x, rule_of(f));
    s.message = std::string(owner) + "." + f.name + " must be " + s.rule + " (got " + std::string(py::str(i)) + ")";
    throw ConfigError(s);  // the exact value, not its double
  }
  return f.is_signed ? static_cast<std::uint64_t>(PyLong_AsLongLong(i.ptr())) : PyLong_AsUnsignedLongLong(i.ptr());
}

// Converts and range-checks one value and stores it; ConfigError when it does not fit.
template <class Owner>
void set_field(const char* owner, const Field<Owner>& f, Owner& o, const py::handle& v) {
  using py_convert::is_boolean;
  double x[16];
  if (f.kind == FieldKind::kFlag) {
    if (!is_boolean(v)) wrong_type(owner, f.name, "True or False", v);
    x[0] = py::cast<bool>(v) ? 1.0 : 0.0;
  } else if (f.kind == FieldKind::kChoice) {
    const std::string rule = field_rule(f);
    if (!py::isinstance<py::str>(v)) wrong_type(owner, f.name, rule, v);
    const std::string s = py::cast<std::string>(v);
    int index = -1;
    for (std::size_t i = 0; i < f.choices.size(); ++i)
      if (s == f.choices[i]) index = static_cast<int>(i);
    if (index < 0) wrong_type(owner, f.name, rule, v);
    x[0] = index;
  } else if (f.kind == FieldKind::kInteger) {
    f.set_integer(o, integer_value(owner, f, v));
    return;
  } else if (f.size == 1) {
    if (!py_convert::real_scalar(v, x[0])) wrong_type(owner, f.name, "a real number", v);
  } else {
    const std::string rule = "a sequence of " + std::to_string(f.size) + " real numbers";
    // No booleans, strings or complex numbers. (A default-built array is an empty array, not a
    // null handle: the refusal must be a null handle for the test below to see it.)
    const py_convert::DoubleArray a = is_boolean(v) ? py::reinterpret_steal<py_convert::DoubleArray>(py::handle())
                                                    : py_convert::real_array(v);
    if (!a) {
      PyErr_Clear();
      wrong_type(owner, f.name, rule, v);
    }
    if (a.ndim() != 1 || a.shape(0) != f.size) wrong_type(owner, f.name, rule + " (shape (" + std::to_string(f.size) + ",))", v);
    for (int i = 0; i < f.size; ++i) x[i] = a.at(i);
  }
  for (int i = 0; i < f.size; ++i)
    if (!f.range.contains(x[i]))
      throw ConfigError(ConfigStatus::violation(owner, f.size > 1 ? std::string(f.name) + "[" + std::to_string(i) + "]" : f.name,
                                                x[i], rule_of(f)));
  for (int i = 0; i < f.size; ++i) f.set(o, i, x[i]);
}

template <class T, class = void>
struct HasValidate : std::false_type {};
template <class T>
struct HasValidate<T, std::void_t<decltype(std::declval<const T&>().validate())>> : std::true_type {};

// Owner::validate() (cross-field checks included) where it exists, else the table's ranges.
template <class Owner>
ConfigStatus validate_of(const Owner& o) {
  if constexpr (HasValidate<Owner>::value) return o.validate();
  else return check_fields(o);
}

template <class Owner>
bool same_fields(const Owner& a, const Owner& b) {
  for (const auto& f : fields<Owner>().fields) {
    if (f.kind == FieldKind::kInteger && f.get_integer(a) != f.get_integer(b)) return false;
    for (int i = 0; i < f.size; ++i)
      if (!same_value(f.get(a, i), f.get(b, i))) return false;
  }
  return true;
}

}  // namespace antisway::bindings
