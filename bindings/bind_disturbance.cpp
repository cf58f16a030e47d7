// Binding of the external disturbance D(t) of eq. 2 (model/disturbance.hpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

#include "antisway/model/disturbance.hpp"
#include "convert.hpp"
#include "fields.hpp"

namespace py = pybind11;

namespace antisway::bindings {

namespace {

// The 6-vectors of a disturbance: its state's keys, its properties and their docstrings.
struct VectorMember {
  const char* name;
  Vec6 Disturbance::*member;
  const char* doc;
};
constexpr VectorMember kVectors[] = {
    {"amplitude", &Disturbance::amplitude, "Harmonic amplitudes [N, N, N m, N m, N m, N m], shape (6,)."},
    {"omega", &Disturbance::omega, "Harmonic angular frequencies [rad/s], shape (6,)."},
    {"phase", &Disturbance::phase, "Harmonic phases [rad], shape (6,)."},
    {"stddev", &Disturbance::stddev, "Standard deviations of the white noise [N, N, N m, N m, N m, N m], shape (6,)."}};

// The kind names, in the order of DisturbanceKind's values.
constexpr const char* kKindNames[] = {"none", "harmonic", "white_noise", "table"};

}  // namespace

bool same_disturbance(const Disturbance& a, const Disturbance& b) {
  if (a.kind != b.kind || a.seed != b.seed || a.times.size() != b.times.size() || a.values.size() != b.values.size())
    return false;
  for (const VectorMember& v : kVectors)
    if (!same_vector<6>(a.*v.member, b.*v.member)) return false;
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
using py_convert::repr_of;
using py_convert::shape_of;
using py_convert::string_arg;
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

const char* kind_name(DisturbanceKind k) { return kKindNames[static_cast<int>(k)]; }

Disturbance checked(Disturbance d) {
  throw_if(d.validate());  // ConfigError naming the field
  return d;
}

py::dict disturbance_state(const Disturbance& d) {
  py::dict s;
  s["kind"] = kind_name(d.kind);
  for (const VectorMember& v : kVectors) s[v.name] = to_numpy(d.*v.member);
  s["seed"] = d.seed;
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
  for (const char* k : {"kind", "amplitude", "omega", "phase", "stddev", "seed", "times", "values"})
    if (!s.contains(k)) throw py::value_error(std::string("Disturbance: pickle state lacks '") + k + "'");
  Disturbance d;
  const char* kinds = "'none', 'harmonic', 'white_noise' or 'table'";
  const std::string kind = string_arg(s["kind"], "Disturbance.kind", kinds);
  const auto* const end = std::end(kKindNames);
  const auto* const found = std::find_if(std::begin(kKindNames), end, [&](const char* k) { return kind == k; });
  if (found == end) throw py::value_error(std::string("Disturbance.kind must be ") + kinds + ", got " + repr_of(s["kind"]));
  d.kind = static_cast<DisturbanceKind>(found - std::begin(kKindNames));
  for (const VectorMember& v : kVectors) d.*v.member = vector_arg<6>(s[v.name], std::string("Disturbance.") + v.name);
  d.seed = uint64_arg(s["seed"], "Disturbance.seed");
  d.times = flat_arg(s["times"], "Disturbance.times");
  d.values = flat_arg(s["values"], "Disturbance.values");
  return checked(d);
}

// The keys of a disturbance table per kind, the arguments of its factory (Disturbance::harmonic,
// white_noise, table); the first `required` of them must be given.
struct DisturbanceKeys {
  const char* kind;
  std::vector<std::string> keys;
  std::size_t required;
};
const std::vector<DisturbanceKeys>& disturbance_keys() {
  static const std::vector<DisturbanceKeys> table = {{"none", {}, 0},
                                                     {"paper_harmonic", {}, 0},
                                                     {"harmonic", {"amplitude", "omega", "phase"}, 2},
                                                     {"white_noise", {"stddev", "seed"}, 1},
                                                     {"table", {"times", "values"}, 2}};
  return table;
}

// The kind of a disturbance table ("none" when not given) and its keys.
const DisturbanceKeys& disturbance_kind(const std::string& root, const py::dict& given, const std::string& path) {
  std::string kind = "none", names;
  if (given.contains("kind")) {
    if (!py::isinstance<py::str>(given["kind"]))
      path_error(root, joined(path, "kind"), "must be a string, got " + py_convert::repr_of(given["kind"]));
    kind = py::str(given["kind"]);
  }
  for (const DisturbanceKeys& k : disturbance_keys()) {
    if (kind == k.kind) return k;
    names += (names.empty() ? "'" : ", '") + std::string(k.kind) + "'";
  }
  path_error(root, joined(path, "kind"), "must be one of " + names + " (got '" + kind + "')");
}

// Every key of the table is one of its kind, the required ones given.
void check_disturbance_keys(const std::string& root, const py::dict& given, const DisturbanceKeys& k,
                            const std::string& path) {
  std::string known = "kind";
  for (const auto& key : k.keys) known += ", " + key;
  for (const auto& item : given) {
    const std::string key = py::str(item.first);
    if (key != "kind" && std::find(k.keys.begin(), k.keys.end(), key) == k.keys.end())
      path_error(root, joined(path, key), "unknown key for kind '" + std::string(k.kind) + "' (known: " + known + ")",
                 std::nan(""), "a key of its kind");
  }
  for (std::size_t i = 0; i < k.required; ++i)
    if (!given.contains(k.keys[i]))
      path_error(root, joined(path, k.keys[i]), "missing (required for kind '" + std::string(k.kind) + "')",
                 std::nan(""), "given");
}

// The rows of a table disturbance (one per time, 6 numbers each) as the flat values of its state.
py::list disturbance_rows(const std::string& root, const py::dict& given, const std::string& path) {
  const py::handle rows = given["values"], times = given["times"];
  const std::size_t n = py::isinstance<py::sequence>(times) ? py::len(times) : 0;
  if (n > static_cast<std::size_t>(kMaxTableRows))  // before converting a row
    path_error(root, joined(path, "times"), "at most " + std::to_string(kMaxTableRows) + " times (rows), got " +
                                                std::to_string(n), static_cast<double>(n),
               "at most " + std::to_string(kMaxTableRows) + " rows");
  const std::string key = joined(path, "values");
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
  path_error(root, joined(path, msg.substr(head.size(), space - head.size())),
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
    const DisturbanceKeys& kind = disturbance_kind(root, given, path);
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
  const std::string kind = kind_name(d.kind);
  py::dict out;
  out["kind"] = kind;
  for (const DisturbanceKeys& k : disturbance_keys()) {
    if (kind != k.kind) continue;
    for (const auto& key : k.keys) {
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

constexpr const char* kDisturbanceDoc = R"doc(External disturbance D(t) of eq. 2, immutable.

D has 6 entries, like q: forces on x, y [N] and generalised torques on th1 .. th4 [N m]. Build
one with the static constructors none(), harmonic(), white_noise(), table() or
paper_harmonic() (Table 1); there is no public constructor.
)doc";
constexpr const char* kNoneDoc = R"doc(Return the zero disturbance.

Returns
-------
Disturbance
    D(t) = 0, kind 'none'.
)doc";
constexpr const char* kHarmonicDoc = R"doc(Return a harmonic disturbance D_i = amplitude_i sin(omega_i t + phase_i).

Parameters
----------
amplitude : array_like, shape (6,)
    Amplitudes [N, N, N m, N m, N m, N m], finite.
omega : array_like, shape (6,)
    Angular frequencies [rad/s], finite.
phase : array_like, shape (6,)
    Phases [rad], finite.

Returns
-------
Disturbance
    Kind 'harmonic'.

Raises
------
ValueError
    If an argument does not have shape (6,) or has a non-finite entry (the message names it).
)doc";
constexpr const char* kWhiteNoiseDoc = R"doc(Return Gaussian white noise, one value per control period.

The value of control period k (the simulator's sample index: t in [k T, (k + 1) T)) is
N(0, stddev_i^2) from a seeded counter-based generator: the same seed gives the same numbers
on every platform, whatever T. Evaluate it with at(t, interval) or sample(times, intervals).

Parameters
----------
stddev : array_like, shape (6,)
    Standard deviation per coordinate [N, N, N m, N m, N m, N m], each >= 0 and finite.
seed : int
    Seed of the generator, in [0, 2**64).

Returns
-------
Disturbance
    Kind 'white_noise'.

Raises
------
ValueError
    If an argument has the wrong type or shape (the message names it).
ConfigError
    If a standard deviation is negative or not finite.
)doc";
constexpr const char* kTableDoc = R"doc(Return a sampled disturbance, linearly interpolated and held beyond the ends.

Parameters
----------
times : sequence of float, shape (n,)
    Sample times [s], strictly increasing and finite, n >= 1.
values : array_like, shape (n, 6)
    D at those times [N, N, N m, N m, N m, N m], finite.

Returns
-------
Disturbance
    Kind 'table'.

Raises
------
ValueError
    If times is not 1-D, values does not have shape (len(times), 6), times is empty or not
    increasing, or an entry is not finite (the message names the argument).
)doc";
constexpr const char* kPaperHarmonicDoc = R"doc(Return the harmonic disturbance of Table 1 of the paper.

Returns
-------
Disturbance
    D = [8 sin(105 pi t + pi/6), 8 sin(85 pi t + 2 pi/3), 0.4 sin(85 pi t), 0.4 sin(85 pi t),
    0.4 sin(100 pi t), 0.4 sin(100 pi t)] [N, N, N m, N m, N m, N m].
)doc";
constexpr const char* kAtDoc = R"doc(Evaluate D at one time.

Parameters
----------
t : float
    Time [s].
interval : int, optional
    The control period the time falls in (the simulator's sample index k, t in
    [k T, (k + 1) T)), in [0, 2**62]. Required for white noise, which is a function of it
    only; the other kinds ignore it (default None).

Returns
-------
numpy.ndarray, shape (6,)
    D [N, N, N m, N m, N m, N m].

Raises
------
ValueError
    If t is not a finite real number, or interval is missing (white noise) or not an integer in
    range.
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
  py::class_<Disturbance> dist(m, "Disturbance", kDisturbanceDoc);
  dist.def_static("none", &Disturbance::none, kNoneDoc)
      .def_static("harmonic", [](const py::object& a, const py::object& w, const py::object& ph) {
        return checked(Disturbance::harmonic(vector_arg<6>(a, "Disturbance.harmonic: amplitude"),
                                             vector_arg<6>(w, "Disturbance.harmonic: omega"),
                                             vector_arg<6>(ph, "Disturbance.harmonic: phase")));
      }, py::arg("amplitude"), py::arg("omega"), py::arg("phase"), kHarmonicDoc)
      .def_static("white_noise", [](const py::object& sd, const Arg<std::uint64_t>& seed) {
        return checked(Disturbance::white_noise(vector_arg<6>(sd, "Disturbance.white_noise: stddev", false),
                                                uint64_arg(seed.obj, "Disturbance.white_noise: seed")));
      }, py::arg("stddev"), py::arg("seed"),
         kWhiteNoiseDoc)
      .def_static("table", [](const Arg<std::vector<double>>& times, const Arg<DoubleArray>& values) {
        return checked(table_from(times.obj, values.obj, "Disturbance.table: "));
      }, py::arg("times"), py::arg("values"), kTableDoc)
      .def_static("paper_harmonic", &Disturbance::paper_harmonic, kPaperHarmonicDoc)
      .def_property_readonly("kind", [](const Disturbance& d) { return kind_name(d.kind); },
                             "Which constructor built it: 'none', 'harmonic', 'white_noise' or 'table'.")
      .def_property_readonly("seed", [](const Disturbance& d) { return d.seed; },
                             "Seed of the white noise (0 for other kinds).")
      .def("at", [](const Disturbance& d, const Arg<double>& t, const py::object& interval) {
        const double time = real_arg(t.obj, "Disturbance.at: t");
        if (!std::isfinite(time))
          throw py::value_error("Disturbance.at: t must be finite, got " + std::string(py::repr(py::float_(time))));
        return to_numpy(d.at(time, interval_arg(d, interval, "Disturbance.at: interval")));
      }, py::arg("t"), py::arg("interval") = py::none(), kAtDoc)
      .def("sample", &sample_many, py::arg("times"), py::arg("intervals") = py::none(), kDisturbanceSampleDoc)
      .def("__eq__", [](const Disturbance& a, const py::object& other) -> py::object {
        if (!py::isinstance<Disturbance>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        return py::bool_(same_disturbance(a, other.cast<const Disturbance&>()));
      })
      .def("to_dict", &disturbance_state, kToDictDoc)
      .def("__repr__", [](const Disturbance& d) { return "Disturbance(" + std::string(py::str(disturbance_state(d))) + ")"; })
      .def(py::pickle(&disturbance_state, &disturbance_from_state));
  dist.attr("__hash__") = py::none();
  for (const VectorMember& v : kVectors)
    dist.def_property_readonly(v.name, [m = v.member](const Disturbance& d) { return to_numpy(d.*m); }, v.doc);
  m.def("disturbance_keys", [] {
    py::dict out;
    for (const DisturbanceKeys& k : disturbance_keys()) out[k.kind] = py::make_tuple(k.keys, k.required);
    return out;
  }, kDisturbanceKeysDoc);

}

}  // namespace antisway::bindings
