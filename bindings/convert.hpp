// Argument conversion for the bindings: numpy in, fixed-size Eigen out, and checked scalars and
// objects. Every bad argument value (wrong type, shape, range or a non-finite entry) raises a
// ValueError that names the argument and says what is allowed; TypeError is left to pybind11
// for a wrong number of arguments and to the keyword constructors for an unknown keyword.
// Names: "Owner.field" for the fields of CraneParams, SlidingModeConfig, TdeLqrConfig,
// QuinticReference and the controllers' config / reading; "callable: argument" otherwise
// (e.g. "Disturbance.white_noise: seed", "Plant: q0"). tests/python/test_binding_errors.py
// pins the rule. Runs with the GIL held.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <unordered_set>
#include <utility>
#include <vector>

#include "antisway/core/types.hpp"

namespace antisway::py_convert {

namespace py = pybind11;

// A parameter that pybind11 hands over unconverted, so that the binding converts it itself and
// raises a ValueError naming it instead of pybind11's "incompatible function arguments"
// TypeError. The signature line still shows T's Python type (see the type_caster below).
template <class T>
struct Arg {
  py::object obj;
};

// type(obj).__name__, for messages.
inline std::string type_name(const py::handle& obj) {
  return py::str(py::type::handle_of(obj).attr("__name__"));
}

inline std::string repr_of(const py::handle& obj) {
  std::string r = py::str(py::repr(obj));
  if (r.size() > 80) r = r.substr(0, 77) + "...";
  return r;
}

// bool and numpy.bool_ convert to numbers in Python; as an argument they are a mistake.
inline bool is_boolean(const py::handle& obj) {
  if (PyBool_Check(obj.ptr())) return true;
  const py::handle t = py::type::handle_of(obj);
  return py::str(t.attr("__module__")).cast<std::string>() == "numpy" &&
         py::str(t.attr("__name__")).cast<std::string>().rfind("bool", 0) == 0;
}

// Whether obj is one real number: an int or float, or a numbers.Real such as a numpy integer
// or floating scalar; never a bool, numpy.bool_, string, bytes, complex number (numpy's complex
// scalars convert to float by dropping the imaginary part) or array (a one-element array
// converts too). Then out holds its value.
inline bool real_scalar(const py::handle& obj, double& out) {
  PyObject* p = obj.ptr();
  if (PyFloat_Check(p)) {
    out = PyFloat_AS_DOUBLE(p);
    return true;
  }
  if (p == nullptr || obj.is_none() || is_boolean(obj)) return false;
  static const py::handle real_type = py::object(py::module_::import("numbers").attr("Real")).release();  // for life
  if (PyObject_IsInstance(p, real_type.ptr()) != 1) {
    PyErr_Clear();
    return false;
  }
  out = PyFloat_AsDouble(p);  // a huge int raises OverflowError: not a double
  if (PyErr_Occurred()) {
    PyErr_Clear();
    return false;
  }
  return true;
}

// A real number (see real_scalar). Finiteness is left to the validation of the receiving
// object.
inline double real_arg(const py::handle& obj, const std::string& name) {
  double v = 0.0;
  if (!real_scalar(obj, v)) throw py::value_error(name + " must be a real number, got " + repr_of(obj));
  return v;
}

// obj as a Python int when it is one integer (an int or a numpy integer; not None, a bool or a
// float); a null object otherwise.
inline py::object integer_of(const py::handle& obj) {
  if (obj.is_none() || is_boolean(obj) || PyFloat_Check(obj.ptr()) || !PyIndex_Check(obj.ptr())) return py::object();
  py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(obj.ptr()));
  if (!index) PyErr_Clear();  // e.g. an array of integers: not one integer
  return index;
}

// An integer (see integer_of) in [lo, hi].
inline long long int_arg(const py::handle& obj, const std::string& name, long long lo, long long hi) {
  const py::object index = integer_of(obj);
  int overflow = 0;
  const long long v = index ? PyLong_AsLongLongAndOverflow(index.ptr(), &overflow) : -1;
  if (!index || overflow != 0 || v < lo || v > hi)
    throw py::value_error(name + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          "], got " + repr_of(obj));
  return v;
}

// An unsigned 64-bit integer, [0, 2**64).
inline std::uint64_t uint64_arg(const py::handle& obj, const std::string& name) {
  const py::object index = integer_of(obj);
  const unsigned long long v = index ? PyLong_AsUnsignedLongLong(index.ptr()) : 0;
  if (!index || PyErr_Occurred()) {
    PyErr_Clear();  // negative or >= 2**64
    throw py::value_error(name + " must be an integer in [0, 2**64), got " + repr_of(obj));
  }
  return static_cast<std::uint64_t>(v);
}

inline std::string string_arg(const py::handle& obj, const std::string& name, const std::string& allowed) {
  if (!py::isinstance<py::str>(obj)) throw py::value_error(name + " must be " + allowed + ", got " + repr_of(obj));
  return obj.cast<std::string>();
}

// A name (of a preset, of a controller): a str only. pybind11's own std::string conversion also
// takes bytes (decoded as UTF-8), so a name parameter is an Arg<std::string> read through here.
inline std::string name_arg(const Arg<std::string>& arg, const std::string& name) {
  return string_arg(arg.obj, name, "a str");
}

// An instance of the bound class T (a subclass is fine); the reference lives as long as obj.
template <class T>
T& instance_arg(const py::handle& obj, const std::string& name, const std::string& expected) {
  if (!py::isinstance<T>(obj))
    throw py::value_error(name + " must be " + expected + ", got " + (obj.is_none() ? std::string("None") : type_name(obj)));
  return obj.cast<T&>();
}

inline std::string shape_of(const py::array& arr) {
  std::string shape = "(";
  for (py::ssize_t i = 0; i < arr.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(arr.shape(i));
  shape += arr.ndim() == 1 ? ",)" : ")";
  return shape;
}

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Whether a list or tuple (or one of its rows) holds a boolean: numpy makes [True, 1.0] floats.
inline bool holds_boolean(const py::handle& obj, int depth = 0) {
  if (!PyList_Check(obj.ptr()) && !PyTuple_Check(obj.ptr())) return false;
  for (const py::handle item : obj) {
    if (PyFloat_CheckExact(item.ptr()) || PyLong_CheckExact(item.ptr())) continue;
    if (is_boolean(item) || (depth == 0 && holds_boolean(item, 1))) return true;
  }
  return false;
}

// The array_like as float64 when its numbers are real (integers or floats); a null handle
// otherwise. forcecast alone would parse strings ("1.5") and drop imaginary parts of complex
// numbers, and numpy would turn a list mixing booleans and numbers into floats.
inline DoubleArray real_array(const py::handle& obj) {
  const DoubleArray none = py::reinterpret_steal<DoubleArray>(py::handle());
  if (obj.is_none() || py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) || holds_boolean(obj)) return none;
  const py::array raw = py::array::ensure(obj);
  if (!raw) return none;
  const char kind = raw.dtype().kind();
  if (kind != 'i' && kind != 'u' && kind != 'f') return none;
  return DoubleArray::ensure(raw);
}

// Any array_like of numbers as a C-contiguous float64 array (no shape check).
inline DoubleArray array_arg(const py::handle& obj, const std::string& name) {
  DoubleArray arr = real_array(obj);
  if (!arr) throw py::value_error(name + " must be an array of real numbers, got " + repr_of(obj));
  return arr;
}

template <int N>
Eigen::Matrix<double, N, 1> vector_arg(const py::handle& obj, const std::string& name, bool require_finite = true) {
  DoubleArray arr = real_array(obj);
  if (!arr) throw py::value_error(name + " must be a sequence of " + std::to_string(N) + " real numbers, got " + repr_of(obj));
  if (arr.ndim() != 1 || arr.shape(0) != N)
    throw py::value_error(name + " must have shape (" + std::to_string(N) + ",), got " + shape_of(arr));
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = arr.at(i);
  if (require_finite && !v.allFinite()) throw py::value_error(name + " must be finite, got a non-finite entry");
  return v;
}

// A finite real matrix: a 2-D array_like, or a 1-D one as a column.
inline Eigen::MatrixXd matrix_arg(const py::handle& obj, const std::string& name) {
  DoubleArray arr = real_array(obj);
  if (!arr) throw py::value_error(name + " must be a matrix of real numbers, got " + repr_of(obj));
  if (arr.ndim() != 1 && arr.ndim() != 2)
    throw py::value_error(name + " must have shape (n, m) or (n,), got " + shape_of(arr));
  const Eigen::Index rows = arr.shape(0), cols = arr.ndim() == 2 ? arr.shape(1) : 1;
  Eigen::MatrixXd out(rows, cols);
  const double* d = arr.data();
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) out(i, j) = d[i * cols + j];
  if (!out.allFinite()) throw py::value_error(name + " must be finite, got a non-finite entry");
  return out;
}

// A 1-D array_like of integers (no bools, floats or strings) in [lo, hi], lo >= 0, as int64.
inline std::vector<std::int64_t> integer_array_arg(const py::handle& obj, const std::string& name, long long lo,
                                                   long long hi) {
  const std::string allowed =
      " must be an array of integers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got ";
  if (obj.is_none() || py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj))
    throw py::value_error(name + allowed + repr_of(obj));
  const py::array raw = py::array::ensure(obj);
  if (!raw || (raw.dtype().kind() != 'i' && raw.dtype().kind() != 'u') || raw.ndim() != 1)
    throw py::value_error(name + allowed + repr_of(obj));
  // A uint64 beyond int64 wraps to a negative number here, refused below (lo >= 0).
  const auto ints = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(raw);
  if (!ints) throw py::value_error(name + allowed + repr_of(obj));
  std::vector<std::int64_t> out(ints.data(), ints.data() + ints.size());
  for (std::size_t k = 0; k < out.size(); ++k)
    if (out[k] < lo || out[k] > hi)
      throw py::value_error(name + allowed + std::to_string(out[k]) + " at index " + std::to_string(k));
  return out;
}

// One argument from Python by its C++ type, named in the message by the rule above: a bound
// class (by reference), a real number, a bool, a str, a finite fixed vector or matrix, or an
// optional one of these (None: empty). Shown is the Python type the signature line shows for it.
template <class T>
struct FromPy {
  using Shown = T;
  static T& get(const py::handle& v, const std::string& name) {
    const std::string type = py::str(py::type::of<T>().attr("__name__"));
    return instance_arg<T>(v, name, (std::string("AEIOU").find(type[0]) == std::string::npos ? "a " : "an ") + type);
  }
};
template <>
struct FromPy<double> {
  using Shown = double;
  static double get(const py::handle& v, const std::string& name) { return real_arg(v, name); }
};
// A flag, as pybind11 converts a bool (True, False, numpy.bool_, None, an object with __bool__).
template <>
struct FromPy<bool> {
  using Shown = bool;
  static bool get(const py::handle& v, const std::string& name) {
    py::detail::make_caster<bool> c;
    if (!c.load(v, true)) throw py::value_error(name + " must be a bool, got " + repr_of(v));
    return static_cast<bool>(c);
  }
};
// A name (of a preset): a str only, see name_arg.
template <>
struct FromPy<std::string> {
  using Shown = std::string;
  static std::string get(const py::handle& v, const std::string& name) { return string_arg(v, name, "a str"); }
};
template <int N>
struct FromPy<Eigen::Matrix<double, N, 1>> {
  using Shown = DoubleArray;
  static Eigen::Matrix<double, N, 1> get(const py::handle& v, const std::string& name) { return vector_arg<N>(v, name); }
};
template <>
struct FromPy<Eigen::MatrixXd> {
  using Shown = Eigen::MatrixXd;  // needs pybind11/eigen.h where it is used
  static Eigen::MatrixXd get(const py::handle& v, const std::string& name) { return matrix_arg(v, name); }
};
template <class T>
struct FromPy<std::optional<T>> {
  using Shown = std::optional<typename FromPy<T>::Shown>;
  static std::optional<T> get(const py::handle& v, const std::string& name) {
    if (v.is_none()) return std::nullopt;
    return FromPy<T>::get(v, name);
  }
};

// A method's argument: as FromPy, but a vector may hold NaN or infinity (a runtime command
// reports a non-finite value through its result, never by raising).
template <class T>
struct MethodArg : FromPy<T> {};
template <int N>
struct MethodArg<Eigen::Matrix<double, N, 1>> {
  using Shown = DoubleArray;
  static Eigen::Matrix<double, N, 1> get(const py::handle& v, const std::string& name) {
    return vector_arg<N>(v, name, false);
  }
};

template <class T>
using Plain = std::remove_cv_t<std::remove_reference_t<T>>;
// The parameter the binding declares for a C++ parameter of type A converted by Conv.
template <template <class> class Conv, class A>
using ArgOf = Arg<typename Conv<Plain<A>>::Shown>;

// The arguments a of the C++ parameters A..., converted by Conv and named "where: names[I]";
// braces: converted left to right, so the first bad argument is the one named.
template <template <class> class Conv, class... A, std::size_t... I, class... O>
auto convert_all(const std::string& where, const std::array<const char*, sizeof...(A)>& names,
                 std::index_sequence<I...>, const O&... a) {
  return std::tuple<decltype(Conv<Plain<A>>::get(a.obj, where))...>{Conv<Plain<A>>::get(a.obj, where + ": " + names[I])...};
}

template <class R, class... A>
auto checked(std::string where, std::array<const char*, sizeof...(A)> names, R (*f)(A...)) {
  return [where, names, f](const ArgOf<FromPy, A>&... a) -> R {
    return std::apply(f, convert_all<FromPy, A...>(where, names, std::index_sequence_for<A...>{}, a...));
  };
}

// Defines the function `name` of scope on f, whose arguments are converted by FromPy and named
// "name: argument" in a message; args are its py::arg()s, one per parameter of f.
template <class Scope, class R, class... A, class... Args>
void def_checked(Scope& scope, const char* name, R (*f)(A...), const char* doc, Args... args) {
  static_assert(sizeof...(Args) == sizeof...(A), "one py::arg per parameter");
  scope.def(name, checked(name, {args.name...}, f), args..., doc);
}

// The constructor of cls's class from the arguments A... of one of its C++ constructors,
// converted by FromPy and named "Class: argument" in a message; args are its py::arg()s.
template <class... A, class Cls, class... Args>
void def_init(Cls& cls, Args... args) {
  static_assert(sizeof...(Args) == sizeof...(A), "one py::arg per parameter");
  using T = typename Cls::type;
  const std::string where = py::str(cls.attr("__name__"));
  const std::array<const char*, sizeof...(A)> names{args.name...};
  cls.def(py::init([where, names](const ArgOf<FromPy, A>&... a) {
    return std::make_from_tuple<T>(convert_all<FromPy, A...>(where, names, std::index_sequence_for<A...>{}, a...));
  }), args...);
}

// A member function of Self taking A..., as a Python method whose arguments are converted by
// MethodArg and named "where: argument" in a message.
template <class Self, class R, class... A>
struct Method {
  static constexpr std::size_t arity = sizeof...(A);
  template <class F>
  static auto wrap(std::string where, std::array<const char*, arity> names, F f) {
    return [where, names, f](Self& self, const ArgOf<MethodArg, A>&... a) -> R {
      return std::apply([&self, f](auto&&... x) -> R { return (self.*f)(std::forward<decltype(x)>(x)...); },
                        convert_all<MethodArg, A...>(where, names, std::index_sequence_for<A...>{}, a...));
    };
  }
};
template <class C, class R, class... A>
Method<C, R, A...> method_of(R (C::*)(A...));
template <class C, class R, class... A>
Method<C, R, A...> method_of(R (C::*)(A...) const);
template <class C, class R, class... A>
Method<C, R, A...> method_of(R (C::*)(A...) noexcept);
template <class C, class R, class... A>
Method<C, R, A...> method_of(R (C::*)(A...) const noexcept);

// Defines the method `name` of cls on the member function f, whose arguments are converted by
// MethodArg and named "where: argument" in a message (where: "Class.name" unless given);
// args are its py::arg()s.
template <class Cls, class F, class... Args>
void def_method_as(Cls& cls, const std::string& where, const char* name, F f, const char* doc, Args... args) {
  using M = decltype(method_of(f));
  static_assert(sizeof...(Args) == M::arity, "one py::arg per parameter");
  cls.def(name, M::wrap(where, {args.name...}, f), args..., doc);
}
template <class Cls, class F, class... Args>
void def_method(Cls& cls, const char* name, F f, const char* doc, Args... args) {
  def_method_as(cls, py::str(cls.attr("__name__")).template cast<std::string>() + "." + name, name, f, doc, args...);
}

// A fixed-size Eigen matrix as a numpy array (a copy; these are small): 1-D for a column vector.
template <int R, int C>
py::array_t<double> to_numpy(const Eigen::Matrix<double, R, C>& m) {
  py::array_t<double> out = C == 1 ? py::array_t<double>(R) : py::array_t<double>({R, C});
  Eigen::Map<Eigen::Matrix<double, R, C, C == 1 ? Eigen::ColMajor : Eigen::RowMajor>>(out.mutable_data()) = m;
  return out;
}

// Controllers a simulation is running right now with the GIL released. Read and written only
// with the GIL held, so a plain set is race-free. A controller is not thread-safe: while it
// runs, any other use from Python (update, reset, a second simulation) is refused.
inline std::unordered_set<const void*>& busy_controllers() {
  static std::unordered_set<const void*> busy;
  return busy;
}

inline void ensure_not_busy(const void* controller, const std::string& where) {
  if (busy_controllers().count(controller))
    throw std::runtime_error(where + ": this controller is running in a simulation on another thread; "
                             "give each thread its own controller (copy.deepcopy)");
}

// Marks a controller busy for its lifetime; construct and destroy it with the GIL held.
class BusyScope {
 public:
  BusyScope(const void* controller, const std::string& where) : controller_(controller) {
    ensure_not_busy(controller, where);
    busy_controllers().insert(controller);
  }
  ~BusyScope() { busy_controllers().erase(controller_); }
  BusyScope(const BusyScope&) = delete;
  BusyScope& operator=(const BusyScope&) = delete;

 private:
  const void* controller_;
};

}  // namespace antisway::py_convert

namespace pybind11::detail {

// Arg<T> accepts any object and shows as T in the signature.
template <class T>
struct type_caster<antisway::py_convert::Arg<T>> {
  PYBIND11_TYPE_CASTER(antisway::py_convert::Arg<T>, make_caster<T>::name);
  bool load(handle src, bool) {
    if (!src) return false;
    value.obj = reinterpret_borrow<object>(src);
    return true;
  }
  static handle cast(const antisway::py_convert::Arg<T>& a, return_value_policy, handle) { return a.obj.inc_ref(); }
};

}  // namespace pybind11::detail
