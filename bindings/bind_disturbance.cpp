// Binding of the external disturbance D(t) of eq. 2 (model/disturbance.hpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "antisway/model/disturbance.hpp"
#include "antisway_docstrings.hpp"
#include "convert.hpp"
#include "fields.hpp"

namespace py = pybind11;

namespace antisway::bindings {

bool same_disturbance(const Disturbance& a, const Disturbance& b) {
  if (!same_fields(a, b) || a.times.size() != b.times.size() || a.values.size() != b.values.size()) return false;
  for (std::size_t k = 0; k < a.times.size(); ++k)
    if (!same_value(a.times[k], b.times[k])) return false;
  for (std::size_t k = 0; k < a.values.size(); ++k)
    if (!same_value(a.values[k], b.values[k])) return false;
  return true;
}

namespace {

using py_convert::Arg;
using py_convert::array_arg;
using py_convert::DoubleArray;
using py_convert::int_arg;
using py_convert::real_arg;
using py_convert::shape_of;
using py_convert::to_numpy;
using py_convert::uint64_arg;
using py_convert::vector_arg;

constexpr long long kMaxInterval = 1LL << 62;

// The control period of an evaluation: required for white noise, ignored otherwise.
std::int64_t interval_arg(const Disturbance& d, const py::object& interval, const std::string& name) {
  if (interval.is_none()) {
    if (d.kind == DisturbanceKind::kWhiteNoise)
      throw py::value_error(name + " is required for white noise (one value per control period: pass the sample "
                                   "index k of t in [k T, (k + 1) T))");
    return 0;
  }
  return int_arg(interval, name, 0, kMaxInterval);
}

// times (n,) and values (n, 6) of a table disturbance, checked against each other.
Disturbance table_from(const py::handle& times_obj, const py::handle& values_obj, const std::string& where) {
  const DoubleArray times = array_arg(times_obj, where + "times");
  if (times.ndim() != 1) throw py::value_error(where + "times must have shape (n,), got " + shape_of(times));
  const DoubleArray values = array_arg(values_obj, where + "values");
  const py::ssize_t n = times.shape(0);
  if (values.ndim() != 2 || values.shape(0) != n || values.shape(1) != 6)
    throw py::value_error(where + "values must have shape (len(times), 6) = (" + std::to_string(n) + ", 6), got " +
                          shape_of(values));
  return Disturbance::table(std::vector<double>(times.data(), times.data() + n),
                            std::vector<double>(values.data(), values.data() + values.size()));
}

Disturbance checked(Disturbance d) {
  throw_if(d.validate());  // ConfigError naming the field
  return d;
}

// The fields of the table, then the columns times and values.
py::dict disturbance_state(const Disturbance& d) {
  py::dict s;
  for (const auto& f : fields<Disturbance>().fields) s[f.name] = field_value(f, d);
  s["times"] = d.times;
  s["values"] = d.values;
  return s;
}

std::vector<double> flat_arg(const py::handle& obj, const std::string& name) {
  const DoubleArray a = array_arg(obj, name);
  if (a.ndim() != 1) throw py::value_error(name + " must have shape (n,), got " + shape_of(a));
  return std::vector<double>(a.data(), a.data() + a.size());
}

Disturbance disturbance_from_state(const py::dict& s) {
  const FieldTable<Disturbance>& t = fields<Disturbance>();
  for (const auto& k : disturbance_state(Disturbance{}))
    if (!s.contains(k.first))
      throw py::value_error("Disturbance: pickle state lacks '" + std::string(py::str(k.first)) + "'");
  Disturbance d;
  for (const auto& f : t.fields) {
    if (f.kind != FieldKind::kReal) {
      set_field(t.owner, f, d, s[f.name]);
      continue;
    }
    const Vec6 v = vector_arg<6>(s[f.name], std::string("Disturbance.") + f.name);  // its kind's ranges: validate()
    for (int i = 0; i < 6; ++i) f.set(d, i, v[i]);
  }
  d.times = flat_arg(s["times"], "Disturbance.times");
  d.values = flat_arg(s["values"], "Disturbance.values");
  return checked(d);
}

// The kind of a disturbance table ("none" when not given) and its keys.
const DisturbanceKindKeys& disturbance_kind(const std::string& root, const py::dict& given, const std::string& path) {
  std::string kind = "none", names;
  if (given.contains("kind")) {
    if (!py::isinstance<py::str>(given["kind"]))
      path_error(root, joined_path(path, "kind"), "must be a string, got " + py_convert::repr_of(given["kind"]));
    kind = py::str(given["kind"]);
  }
  for (const DisturbanceKindKeys& k : disturbance_kind_keys()) {
    if (kind == k.kind) return k;
    names += (names.empty() ? "'" : ", '") + std::string(k.kind) + "'";
  }
  path_error(root, joined_path(path, "kind"), "must be one of " + names + " (got '" + kind + "')");
}

// Every key of the table is one of its kind, the required ones given.
void check_disturbance_keys(const std::string& root, const py::dict& given, const DisturbanceKindKeys& k,
                            const std::string& path) {
  std::string known = "kind";
  for (const char* key : k.keys) known += std::string(", ") + key;
  for (const auto& item : given) {
    const std::string key = py::str(item.first);
    if (key != "kind" && std::none_of(k.keys.begin(), k.keys.end(), [&](const char* x) { return key == x; }))
      path_error(root, joined_path(path, key), "unknown key for kind '" + std::string(k.kind) + "' (known: " + known + ")",
                 std::nan(""), "a key of its kind");
  }
  for (std::size_t i = 0; i < k.required; ++i)
    if (!given.contains(k.keys[i]))
      path_error(root, joined_path(path, k.keys[i]), "missing (required for kind '" + std::string(k.kind) + "')",
                 std::nan(""), "given");
}

// The rows of a table disturbance (one per time, 6 numbers each) as the flat values of its state.
py::list disturbance_rows(const std::string& root, const py::dict& given, const std::string& path) {
  const py::handle rows = given["values"], times = given["times"];
  const std::size_t n = py::isinstance<py::sequence>(times) ? py::len(times) : 0;
  if (n > static_cast<std::size_t>(kMaxTableRows))  // before converting a row
    path_error(root, joined_path(path, "times"), "at most " + std::to_string(kMaxTableRows) + " times (rows), got " +
                                                std::to_string(n), static_cast<double>(n),
               "at most " + std::to_string(kMaxTableRows) + " rows");
  const std::string key = joined_path(path, "values");
  if (!py::isinstance<py::list>(rows) || py::len(rows) != n)
    path_error(root, key, "must be an array of " + std::to_string(n) + " rows (one per time) of 6 numbers");
  py::list flat;
  for (std::size_t i = 0; i < n; ++i) {
    const py::handle row = rows[py::int_(i)];
    if (!py::isinstance<py::list>(row) || py::len(row) != 6)
      path_error(root, key + "[" + std::to_string(i) + "]", "must be an array of 6 numbers, got " + py_convert::repr_of(row));
    for (const auto& x : row) flat.append(x);
  }
  return flat;
}

// A refusal of the Disturbance state ("Disturbance.stddev[5] must be ...") at the table's key.
[[noreturn]] void disturbance_error(const std::string& root, const std::string& path, const std::string& msg) {
  const std::string head = "Disturbance.";
  if (msg.rfind(head, 0) != 0) path_error(root, path, msg);
  const std::size_t space = msg.find(' ', head.size());
  path_error(root, joined_path(path, msg.substr(head.size(), space - head.size())),
             space == std::string::npos ? msg : msg.substr(space + 1));
}

// Reads a disturbance from the tree: a Disturbance, its whole state (to_dict()) or a table of
// its kind and that kind's keys (a table's values as rows of 6); every error names the key
// below `path`.
Disturbance read_table(const std::string& root, const py::dict& given, const std::string& path) {
  py::dict state = disturbance_state(Disturbance{});  // the keys not given: no disturbance
  bool whole = true;  // every key of the state: Disturbance.to_dict() as it is
  for (const auto& item : state) whole = whole && given.contains(item.first);
  if (!whole) {
    const DisturbanceKindKeys& kind = disturbance_kind(root, given, path);
    check_disturbance_keys(root, given, kind, path);
    if (std::string(kind.kind) == "paper_harmonic") return Disturbance::paper_harmonic();
  }
  for (const auto& item : given) state[item.first] = item.second;
  if (!whole && given.contains("values")) state["values"] = disturbance_rows(root, given, path);
  try {
    return disturbance_from_state(state);
  } catch (const ConfigError& e) {
    rethrow_at(root, path, e.status(), "");
  } catch (const py::builtin_exception& e) {  // a value of the wrong type or shape
    disturbance_error(root, path, e.what());
  } catch (py::error_already_set& e) {  // raised by a value's own conversion
    if (!e.matches(PyExc_ValueError) && !e.matches(PyExc_TypeError) && !e.matches(PyExc_KeyError)) throw;
    disturbance_error(root, path, std::string(py::str(e.value())));
  }
}

}  // namespace

Disturbance read_disturbance(const std::string& root, const py::handle& v, const std::string& path) {
  if (py::isinstance<Disturbance>(v)) return v.cast<Disturbance>();
  if (!py::isinstance<py::dict>(v))
    path_error(root, path, "must be a Disturbance or a table of its fields, got " + py_convert::repr_of(v));
  return read_table(root, py::reinterpret_borrow<py::dict>(v), path);
}

// The kind and its keys (a table's values as rows of 6), as read_disturbance reads them.
py::dict disturbance_table(const Disturbance& d) {
  const py::dict all = disturbance_state(d);
  const std::string kind = py::str(all["kind"]);
  py::dict out;
  out["kind"] = kind;
  for (const DisturbanceKindKeys& k : disturbance_kind_keys()) {
    if (kind != k.kind) continue;
    for (const char* key : k.keys) {
      const py::object x = all[py::str(key)];
      out[py::str(key)] = py::isinstance<py::array>(x) ? x.attr("tolist")() : x;
    }
  }
  if (kind == "table") {
    py::list rows, flat = out["values"];
    for (std::size_t i = 0; i + 6 <= flat.size(); i += 6) rows.append(flat[py::slice(i, i + 6, 1)]);
    out["values"] = rows;
  }
  return out;
}

namespace {

constexpr const char* kDisturbanceKeysDoc = R"doc(Return the keys of a disturbance table per kind (what from_dict reads).

Returns
-------
dict
    kind name -> (list of keys, number of them that are required: the first ones).
)doc";

constexpr const char* kDisturbanceSampleDoc = R"doc(Evaluate D at many times.

Parameters
----------
times : array_like, shape (n,)
    Times [s] (an array of another shape is read in C order).
intervals : array_like of int, shape (n,), optional
    The control period of each time (see at()); required for white noise (default None).

Returns
-------
numpy.ndarray, shape (n, 6)
    D at each time [N, N, N m, N m, N m, N m].

Raises
------
ValueError
    If times is not an array of numbers, or intervals is missing (white noise), of another
    length or not integers in [0, 2**62].
)doc";
constexpr const char* kDisturbanceFieldsDoc = R"doc(Return the field table of a disturbance: its fixed fields.

Returns
-------
list of dict
    One dict per field (kind, amplitude, omega, phase, stddev, seed), as
    CraneParams.fields() lists them; a table's times and values are columns beside them.
)doc";
constexpr const char* kToDictDoc = R"doc(Return all fields as a dict (also the pickle state).

Returns
-------
dict
    kind (str), amplitude, omega, phase, stddev (numpy.ndarray, shape (6,)), seed (int),
    times (list of float, n) and values (list of float, 6 n, row by row).
)doc";

// The control period of each of the n times of Disturbance.sample(); none (kind other than white
// noise, no intervals given) evaluates every time at period 0, which those kinds ignore.
std::vector<std::int64_t> sample_intervals(const Disturbance& d, const py::object& intervals_arg, py::ssize_t n) {
  std::vector<std::int64_t> intervals;
  if (!intervals_arg.is_none()) {
    const DoubleArray raw = array_arg(intervals_arg, "Disturbance.sample: intervals");
    if (raw.size() != n)
      throw py::value_error("Disturbance.sample: intervals must have the length of times (" + std::to_string(n) +
                            "), got " + shape_of(raw));
    for (py::ssize_t k = 0; k < n; ++k)
      if (!(raw.data()[k] >= 0.0 && raw.data()[k] <= kMaxInterval) || std::floor(raw.data()[k]) != raw.data()[k])
        throw py::value_error("Disturbance.sample: intervals must be integers in [0, 2**62], got " +
                              std::to_string(raw.data()[k]) + " at index " + std::to_string(k));
    intervals.assign(raw.data(), raw.data() + n);
  } else if (d.kind == DisturbanceKind::kWhiteNoise) {
    throw py::value_error("Disturbance.sample: intervals is required for white noise (one value per control "
                          "period: pass the sample index of each time)");
  }
  return intervals;
}

// Disturbance.sample(): D at each of many times, shape (n, 6).
py::array_t<double> sample_many(const Disturbance& d, const Arg<DoubleArray>& times_arg, const py::object& intervals_arg) {
  const DoubleArray times = array_arg(times_arg.obj, "Disturbance.sample: times");
  const py::ssize_t n = times.size();
  for (py::ssize_t k = 0; k < n; ++k)
    if (!std::isfinite(times.data()[k]))
      throw py::value_error("Disturbance.sample: times must be finite, got " +
                            std::string(py::repr(py::float_(times.data()[k]))) + " at index " + std::to_string(k));
  const std::vector<std::int64_t> intervals = sample_intervals(d, intervals_arg, n);
  py::array_t<double> out({n, static_cast<py::ssize_t>(6)});
  auto r = out.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < n; ++k) {
    const Vec6 v = d.at(times.data()[k], intervals.empty() ? 0 : intervals[static_cast<std::size_t>(k)]);
    for (int i = 0; i < 6; ++i) r(k, i) = v[i];
  }
  return out;
}

}  // namespace

void bind_disturbance(py::module_& m) {
  py::class_<Disturbance> dist(m, "Disturbance", doc::Disturbance);
  dist.def_static("none", &Disturbance::none, doc::Disturbance_none)
      .def_static("harmonic", [](const py::object& a, const py::object& w, const py::object& ph) {
        return checked(Disturbance::harmonic(vector_arg<6>(a, "Disturbance.harmonic: amplitude"),
                                             vector_arg<6>(w, "Disturbance.harmonic: omega"),
                                             vector_arg<6>(ph, "Disturbance.harmonic: phase")));
      }, py::arg("amplitude"), py::arg("omega"), py::arg("phase"), doc::Disturbance_harmonic)
      .def_static("white_noise", [](const py::object& sd, const Arg<std::uint64_t>& seed) {
        return checked(Disturbance::white_noise(vector_arg<6>(sd, "Disturbance.white_noise: stddev", false),
                                                uint64_arg(seed.obj, "Disturbance.white_noise: seed")));
      }, py::arg("stddev"), py::arg("seed"),
         doc::Disturbance_white_noise)
      .def_static("table", [](const Arg<std::vector<double>>& times, const Arg<DoubleArray>& values) {
        return checked(table_from(times.obj, values.obj, "Disturbance.table: "));
      }, py::arg("times"), py::arg("values"), doc::Disturbance_table)
      .def_static("paper_harmonic", &Disturbance::paper_harmonic, doc::Disturbance_paper_harmonic)
      .def("at", [](const Disturbance& d, const Arg<double>& t, const py::object& interval) {
        const double time = real_arg(t.obj, "Disturbance.at: t");
        if (!std::isfinite(time))
          throw py::value_error("Disturbance.at: t must be finite, got " + std::string(py::repr(py::float_(time))));
        return to_numpy(d.at(time, interval_arg(d, interval, "Disturbance.at: interval")));
      }, py::arg("t"), py::arg("interval") = py::none(), doc::Disturbance_at)
      .def("sample", &sample_many, py::arg("times"), py::arg("intervals") = py::none(), kDisturbanceSampleDoc)
      .def("__eq__", [](const Disturbance& a, const py::object& other) -> py::object {
        if (!py::isinstance<Disturbance>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        return py::bool_(same_disturbance(a, other.cast<const Disturbance&>()));
      })
      .def("to_dict", &disturbance_state, kToDictDoc)
      .def("__repr__", [](const Disturbance& d) { return "Disturbance(" + std::string(py::str(disturbance_state(d))) + ")"; })
      .def(py::pickle(&disturbance_state, &disturbance_from_state));
  dist.attr("__hash__") = py::none();
  const FieldTable<Disturbance>& t = fields<Disturbance>();
  for (const auto& f : t.fields) bind_field_property(dist, &f, field_doc(f, Disturbance{}));
  dist.def_static("fields", &fields_list<Disturbance>, kDisturbanceFieldsDoc);
  m.def("disturbance_keys", [] {
    py::dict out;
    for (const DisturbanceKindKeys& k : disturbance_kind_keys())
      out[k.kind] = py::make_tuple(std::vector<std::string>(k.keys.begin(), k.keys.end()), k.required);
    return out;
  }, kDisturbanceKeysDoc);

}

}  // namespace antisway::bindings
