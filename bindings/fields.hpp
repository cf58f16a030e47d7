// The generic binder of a configuration: any Owner with a field table fields<Owner>()
// (antisway/core/fields.hpp) and its children Children<Owner> (antisway/config_tree.hpp: the
// nested configurations and lists of records) becomes an immutable Python value type with
//   - a keyword constructor over every field and child, replace(**kw), to_dict(deep),
//     from_dict() (the recursive reader of plain dicts and lists), __repr__, __eq__ and pickle;
//   - read-only typed properties (float / int / bool / str for a choice / numpy array for a
//     vector; the child's class or a list of them) whose docstrings are derived from the
//     tables: "doc [unit]; range: RULE; default: X";
//   - a static fields() that returns the table as a list of dicts, members() the children
//     (docs/gen_configuration.py and the tests read them), and the class docstring: the
//     table's doc plus a numpydoc Parameters section generated from the fields and children.
// A bad value raises antisway._core.ConfigError (a ValueError): a keyword names owner and field,
// a value read from a dict its full path ("moves[1].duration[0]: must be > 0 and finite (got
// 0)"), an unknown key the closest known one.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <memory>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "antisway/core/config.hpp"
#include "antisway/config_tree.hpp"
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

inline const char* kind_name(FieldKind k) {
  switch (k) {
    case FieldKind::kReal: return "real";
    case FieldKind::kInteger: return "integer";
    case FieldKind::kChoice: return "choice";
    case FieldKind::kFlag: return "flag";
  }
  return "real";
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
    case FieldKind::kInteger: return py::int_(static_cast<long long>(f.get(o, 0)));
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
    // An int, a numpy integer or an integral float (5.0, as TOML or JSON may give it); not bool.
    const char* rule = "an integer";
    if (v.is_none() || is_boolean(v)) wrong_type(owner, f.name, rule, v);
    if (PyIndex_Check(v.ptr())) {
      const py::int_ i = py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr()));
      if (!i) {  // e.g. an array of integers: not one integer
        PyErr_Clear();
        wrong_type(owner, f.name, rule, v);
      }
      x[0] = PyLong_AsDouble(i.ptr());
      if (PyErr_Occurred()) {  // beyond the range of a double: out of every range
        PyErr_Clear();
        x[0] = PyObject_RichCompareBool(i.ptr(), py::int_(0).ptr(), Py_GT) == 1 ? HUGE_VAL : -HUGE_VAL;
      }
    } else {
      if (!PyFloat_Check(v.ptr()) && !py::isinstance(v, py::module_::import("numbers").attr("Real")))
        wrong_type(owner, f.name, rule, v);
      x[0] = py::cast<double>(v);
      if (!(std::floor(x[0]) == x[0])) wrong_type(owner, f.name, "an integer (not a fraction)", v);
    }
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
  for (const auto& f : fields<Owner>().fields)
    for (int i = 0; i < f.size; ++i)
      if (!same_value(f.get(a, i), f.get(b, i))) return false;
  return true;
}

bool same_disturbance(const Disturbance& a, const Disturbance& b);  // bind_disturbance.cpp

// "a.b" / "b" / "a[1]": the path of a key below `path`.
inline std::string joined(const std::string& path, const std::string& key) {
  if (path.empty() || key.empty()) return path + key;
  return key.rfind('[', 0) == 0 ? path + key : path + "." + key;
}

// A ConfigError naming the full path of the bad value: "moves[1].duration[0]: must be > 0 and
// finite (got 0)". `reason` starts with the verb ("must be ...", "unknown key ...").
[[noreturn]] inline void path_error(const std::string& root, const std::string& path, const std::string& reason,
                                    double value = std::nan(""), const std::string& rule = "") {
  ConfigStatus s;
  s.owner = root;
  s.field = path;
  s.value = value;
  s.rule = rule.empty() ? reason : rule;
  s.message = path + ": " + reason;
  throw ConfigError(s);
}

// A refusal of Owner (its own field, or a cross-field check of validate()) moved to `path`:
// the message's "Owner.field " prefix becomes "path.field: ".
[[noreturn]] inline void rethrow_at(const std::string& root, const std::string& path, const ConfigStatus& s,
                                    const std::string& child) {
  const std::string head = s.owner + "." + s.field + " ";
  const std::string reason = s.message.rfind(head, 0) == 0 ? s.message.substr(head.size()) : s.message;
  path_error(root, joined(joined(path, child), s.field), reason, s.value, s.rule);
}

// "plant.m22: unknown key; did you mean m2?" (difflib's closest known key), or the list of the
// known keys when none is close.
[[noreturn]] inline void unknown_key(const std::string& root, const std::string& path, const std::string& key,
                                     const std::vector<std::string>& known) {
  py::list names;
  for (const auto& k : known) names.append(k);
  const py::list close = py::module_::import("difflib").attr("get_close_matches")(key, names, 1, 0.6);
  std::string reason = "unknown key";
  if (!close.empty()) {
    reason += "; did you mean " + std::string(py::str(close[0])) + "?";
  } else {
    std::string all;
    for (const auto& k : known) all += (all.empty() ? "" : ", ") + k;
    reason += " (known: " + all + ")";
  }
  path_error(root, joined(path, key), reason, std::nan(""), "a known key");
}

template <class Owner>
Owner read_tree(const std::string& root, Owner o, const py::handle& v, const std::string& path);
template <class Owner>
py::dict tree_dict(const Owner& o, bool deep);
template <class Owner>
bool same_tree(const Owner& a, const Owner& b);

// How the binder treats the value of a child: a configuration with a table of its own (the
// default) or a value type bound elsewhere (Disturbance).
template <class T>
struct ChildValue {
  static std::string type() { return fields<T>().owner; }
  static bool equal(const T& a, const T& b) { return same_tree(a, b); }
  static T read(const std::string& root, const py::handle& v, const std::string& path) {
    if (py::isinstance<T>(v)) return v.cast<T>();
    return read_tree<T>(root, T{}, v, path);
  }
  static py::object plain(const T& o) { return tree_dict(o, true); }
};

template <>
struct ChildValue<Disturbance> {
  static std::string type() { return "Disturbance"; }
  static bool equal(const Disturbance& a, const Disturbance& b) { return same_disturbance(a, b); }
  static Disturbance read(const std::string& root, const py::handle& v, const std::string& path) {
    if (py::isinstance<Disturbance>(v)) return v.cast<Disturbance>();
    if (!py::isinstance<py::dict>(v))
      path_error(root, path, "must be a Disturbance or a table of its fields, got " + py_convert::repr_of(v));
    py::object obj = py::type::of<Disturbance>().attr("__new__")(py::type::of<Disturbance>());
    py::dict state = plain(Disturbance{});  // the keys not given: those of no disturbance
    for (const auto& item : py::reinterpret_borrow<py::dict>(v)) state[item.first] = item.second;
    try {
      obj.attr("__setstate__")(state);
    } catch (const ConfigError& e) {
      rethrow_at(root, path, e.status(), "");
    } catch (py::error_already_set& e) {
      if (!e.matches(PyExc_ValueError) && !e.matches(PyExc_TypeError) && !e.matches(PyExc_KeyError)) throw;
      path_error(root, path, std::string(py::str(e.value())));
    }
    return obj.cast<Disturbance>();
  }
  static py::dict plain(const Disturbance& d) {
    py::dict out;
    for (const auto& item : py::cast(d).attr("to_dict")().cast<py::dict>())
      out[item.first] = py::isinstance<py::array>(item.second) ? item.second.attr("tolist")()
                                                               : py::reinterpret_borrow<py::object>(item.second);
    return out;
  }
};

// The operations on one child, for a nested value and for a list of records.
template <class Owner, class T>
std::string child_type(const Child<Owner, T>&) { return ChildValue<T>::type(); }
template <class Owner, class T>
std::string child_type(const ChildList<Owner, T>&) { return "sequence of " + ChildValue<T>::type(); }

template <class Owner, class T>
py::object child_get(const Child<Owner, T>& c, const Owner& o) { return py::cast(o.*(c.member)); }
template <class Owner, class T>
py::object child_get(const ChildList<Owner, T>& c, const Owner& o) {
  py::list l;
  for (const T& x : o.*(c.member)) l.append(py::cast(x));
  return std::move(l);
}

template <class Owner, class T>
py::object child_plain(const Child<Owner, T>& c, const Owner& o) { return ChildValue<T>::plain(o.*(c.member)); }
template <class Owner, class T>
py::object child_plain(const ChildList<Owner, T>& c, const Owner& o) {
  py::list l;
  for (const T& x : o.*(c.member)) l.append(ChildValue<T>::plain(x));
  return std::move(l);
}

template <class Owner, class T>
bool child_equal(const Child<Owner, T>& c, const Owner& a, const Owner& b) {
  return ChildValue<T>::equal(a.*(c.member), b.*(c.member));
}
template <class Owner, class T>
bool child_equal(const ChildList<Owner, T>& c, const Owner& a, const Owner& b) {
  const auto &x = a.*(c.member), &y = b.*(c.member);
  if (x.size() != y.size()) return false;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (!ChildValue<T>::equal(x[k], y[k])) return false;
  return true;
}

template <class Owner, class T>
void child_read(const Child<Owner, T>& c, Owner& o, const std::string& root, const py::handle& v,
                const std::string& path) {
  o.*(c.member) = ChildValue<T>::read(root, v, path);
}
template <class Owner, class T>
void child_read(const ChildList<Owner, T>& c, Owner& o, const std::string& root, const py::handle& v,
                const std::string& path) {
  if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v) || py::isinstance<py::dict>(v))
    path_error(root, path, "must be a sequence of " + ChildValue<T>::type() + " (or of tables of its fields), got " +
                               py_convert::repr_of(v));
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(v);
  const std::size_t n = seq.size();
  if (n > c.max)  // before converting anything
    path_error(root, path, "must hold at most " + std::to_string(c.max) + " " + c.name + " (got " + std::to_string(n) + ")",
               static_cast<double>(n), "at most " + std::to_string(c.max) + " " + c.name);
  std::vector<T> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) out.push_back(ChildValue<T>::read(root, seq[k], path + "[" + std::to_string(k) + "]"));
  o.*(c.member) = std::move(out);
}

// A child given as a keyword: an instance, or a dict of its type's keywords (a list of them),
// built by that type's constructor, so an error names that type and field.
template <class T>
T keyword_value(const std::string& owner, const std::string& name, const py::handle& v) {
  if (py::isinstance<T>(v)) return v.cast<T>();
  if (!py::isinstance<py::dict>(v))
    wrong_type(owner, name, "a " + ChildValue<T>::type() + " (or a dict of its fields)", v);
  if constexpr (std::is_same_v<T, Disturbance>) {  // read as Disturbance.to_dict() gives it
    py::object obj = py::type::of<T>().attr("__new__")(py::type::of<T>());
    obj.attr("__setstate__")(v);
    return obj.cast<T>();
  } else {
    return py::type::of<T>()(**py::reinterpret_borrow<py::dict>(v)).template cast<T>();
  }
}

template <class Owner, class T>
void child_set(const Child<Owner, T>& c, Owner& o, const py::handle& v) {
  o.*(c.member) = keyword_value<T>(fields<Owner>().owner, c.name, v);
}
template <class Owner, class T>
void child_set(const ChildList<Owner, T>& c, Owner& o, const py::handle& v) {
  const std::string owner = fields<Owner>().owner, type = ChildValue<T>::type();
  if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v)) wrong_type(owner, c.name, "a sequence of " + type, v);
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(v);
  const std::size_t n = seq.size();
  if (n > c.max)  // before converting anything
    throw ConfigError(ConfigStatus::violation(owner, c.name, static_cast<double>(n),
                                              "at most " + std::to_string(c.max) + " " + c.name));
  std::vector<T> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const py::object item = seq[k];
    if (!py::isinstance<T>(item) && !py::isinstance<py::dict>(item))
      wrong_type(owner, std::string(c.name) + "[" + std::to_string(k) + "]", "a " + type + " (or a dict of its fields)", item);
    out.push_back(keyword_value<T>(owner, std::string(c.name) + "[" + std::to_string(k) + "]", item));
  }
  o.*(c.member) = std::move(out);
}

template <class Owner, class T>
void child_property(const Child<Owner, T>& c, py::class_<Owner>& cls, const std::string& d) {
  const auto m = c.member;
  cls.def_property_readonly(c.name, [m](const Owner& o) -> T { return o.*m; }, d.c_str());
}
template <class Owner, class T>
void child_property(const ChildList<Owner, T>& c, py::class_<Owner>& cls, const std::string& d) {
  const auto m = c.member;
  cls.def_property_readonly(c.name, [m](const Owner& o) -> std::vector<T> { return o.*m; }, d.c_str());
}

// Calls f(child) for every child of Owner, in order.
template <class Owner, class F>
void for_each_child(F&& f) {
  std::apply([&](const auto&... c) { (f(c), ...); }, Children<Owner>::list());
}

template <class Owner>
std::vector<std::string> known_keys() {
  std::vector<std::string> known;
  for (const auto& f : fields<Owner>().fields) known.emplace_back(f.name);
  for_each_child<Owner>([&](const auto& c) { known.emplace_back(c.name); });
  return known;
}

// Sets one key of Owner from a plain value; false when Owner has no such key.
template <class Owner>
bool read_key(const std::string& root, Owner& o, const std::string& key, const py::handle& v, const std::string& path) {
  const FieldTable<Owner>& t = fields<Owner>();
  if (const Field<Owner>* f = t.find(key)) {
    try {
      set_field(t.owner, *f, o, v);
    } catch (const ConfigError& e) {
      rethrow_at(root, path, e.status(), "");
    }
    return true;
  }
  bool found = false;
  for_each_child<Owner>([&](const auto& c) {
    if (!found && key == c.name) {
      child_read(c, o, root, v, joined(path, key));
      found = true;
    }
  });
  return found;
}

// The recursive reader: Owner from `o` and a dict of its keys (what tomllib gives), each
// nested table and list read the same way; then Owner's own checks (validate()). Every error
// names the full path of the bad value below `root`.
template <class Owner>
Owner read_tree(const std::string& root, Owner o, const py::handle& v, const std::string& path) {
  if (!py::isinstance<py::dict>(v))
    path_error(root, path.empty() ? std::string(fields<Owner>().owner) : path,
               "must be a " + std::string(fields<Owner>().owner) + " or a table of its fields, got " +
                   py_convert::repr_of(v));
  for (const auto& item : py::reinterpret_borrow<py::dict>(v)) {
    if (!py::isinstance<py::str>(item.first))
      path_error(root, path.empty() ? "-" : path, "keys must be strings, got " + py_convert::repr_of(item.first));
    const std::string key = py::str(item.first);
    if (!read_key(root, o, key, item.second, path)) unknown_key(root, path, key, known_keys<Owner>());
  }
  const ConfigStatus st = validate_of(o);
  if (!st.ok()) {
    std::string child;  // a check of a child's type reported by Owner's validate(): under the child's name
    for_each_child<Owner>([&](const auto& c) {
      if (child.empty() && st.owner != fields<Owner>().owner && child_type(c) == st.owner) child = c.name;
    });
    rethrow_at(root, path, st, child);
  }
  return o;
}

template <class Owner>
bool same_tree(const Owner& a, const Owner& b) {
  bool eq = same_fields(a, b);
  for_each_child<Owner>([&](const auto& c) { eq = eq && child_equal(c, a, b); });
  return eq;
}

template <class Owner>
struct Binding {
  Owner (*defaults)() = [] { return Owner{}; };
  std::string notes;  // appended to the class docstring after the summary
};

// The keyword constructor and replace(): the table's fields and children as keywords (errors
// name Owner.field, or the child's type and field).
template <class Owner>
Owner with_fields(const Binding<Owner>&, Owner o, const py::dict& kw) {
  const FieldTable<Owner>& t = fields<Owner>();
  for (const auto& item : kw) {
    const std::string key = py::str(item.first);
    if (const Field<Owner>* f = t.find(key)) {
      set_field(t.owner, *f, o, item.second);
      continue;
    }
    bool known = false;
    for_each_child<Owner>([&](const auto& c) {
      if (!known && key == c.name) {
        child_set(c, o, item.second);
        known = true;
      }
    });
    if (!known) {
      std::string known;
      for (const auto& k : known_keys<Owner>()) known += (known.empty() ? "" : ", ") + k;
      throw ConfigError(ConfigStatus::sentence(t.owner, key, std::string("is not a field of ") + t.owner +
                                                                 " (the fields are " + known + ")"));
    }
  }
  throw_if(validate_of(o));
  return o;
}

template <class Owner>
py::dict tree_dict(const Owner& o, bool deep) {
  py::dict d;
  for (const auto& f : fields<Owner>().fields) {
    py::object v = field_value(f, o);
    if (deep && py::isinstance<py::array>(v)) v = v.attr("tolist")();
    d[f.name] = v;
  }
  for_each_child<Owner>([&](const auto& c) { d[c.name] = deep ? child_plain(c, o) : child_get(c, o); });
  return d;
}

template <class Owner>
py::list fields_list() {
  const Owner o{};
  py::list out;
  for (const auto& f : fields<Owner>().fields) {
    py::dict d;
    d["name"] = f.name;
    d["unit"] = f.unit;
    d["doc"] = f.doc;
    d["kind"] = kind_name(f.kind);
    d["size"] = f.size;
    py::object def = field_value(f, o);
    d["default"] = py::isinstance<py::array>(def) ? def.attr("tolist")() : def;
    d["rule"] = field_rule(f);
    d["lo"] = f.range.lo;
    d["hi"] = f.range.hi;
    d["lo_closed"] = f.range.lo_closed;
    d["hi_closed"] = f.range.hi_closed;
    d["allow_inf"] = f.range.allow_inf;
    d["allow_nan"] = f.range.allow_nan;
    py::list choices;
    for (const char* c : f.choices) choices.append(c);
    d["choices"] = choices;
    out.append(d);
  }
  return out;
}

template <class Owner>
std::string python_type(const Field<Owner>& f, bool for_signature) {
  switch (f.kind) {
    case FieldKind::kInteger: return "int";
    case FieldKind::kFlag: return "bool";
    case FieldKind::kChoice: {
      if (!for_signature) return "{" + field_rule(f).substr(7) + "}";
      std::string s = "typing.Literal[";
      for (std::size_t i = 0; i < f.choices.size(); ++i) s += (i ? ", '" : "'") + std::string(f.choices[i]) + "'";
      return s + "]";
    }
    case FieldKind::kReal: break;
  }
  if (f.size == 1) return "float";
  return for_signature ? "numpy.typing.ArrayLike" : "array_like, shape (" + std::to_string(f.size) + ",)";
}

// Wraps a paragraph at `width` columns, each line starting with `indent`.
inline std::string wrapped(const std::string& text, const std::string& indent, std::size_t width = 96) {
  std::string out, line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && indent.size() + line.size() + 1 + word.size() > width) {
      out += indent + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  if (!line.empty()) out += indent + line + "\n";
  return out;
}

inline std::string capitalised(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

// "doc [unit]; range: RULE; default: X"
template <class Owner>
std::string field_doc(const Field<Owner>& f, const Owner& defaults) {
  std::string d = capitalised(f.doc);
  if (*f.unit) d += std::string(" [") + f.unit + "]";
  return d + "; range: " + field_rule(f) + "; default: " + python_repr(field_value(f, defaults)) + ".";
}

template <class C, class Owner>
std::string child_doc(const C& c, const Owner& defaults) {
  std::string def = python_repr(child_get(c, defaults));
  if (def.size() > 60) def = child_type(c) + "()";
  return capitalised(c.doc) + "; default: " + def + ".";
}

// The signature line pybind11-stubgen reads: keyword-only, typed, defaults (or ...).
template <class Owner>
std::string signature(const Binding<Owner>& b, const std::string& name, const std::string& ret, bool defaults) {
  const Owner o = b.defaults();
  std::string s = name + "(self, *";
  for (const auto& f : fields<Owner>().fields) {
    const std::string def = (f.size == 1 && defaults) ? python_repr(field_value(f, o)) : "...";
    s += ", " + std::string(f.name) + ": " + python_type(f, true) + " = " + def;
  }
  for_each_child<Owner>([&](const auto& c) {
    std::string type = child_type(c);
    if (type.rfind("sequence of ", 0) == 0) type = "typing.Sequence[" + type.substr(12) + " | dict]";
    else type += " | dict";
    s += ", " + std::string(c.name) + ": " + type + " = ...";
  });
  return s + ") -> " + ret + "\n\n";
}

template <class Owner>
std::string parameters_doc(const Binding<Owner>& b) {
  const Owner o = b.defaults();
  std::string s = "Parameters\n----------\n";
  for (const auto& f : fields<Owner>().fields)
    s += std::string(f.name) + " : " + python_type(f, false) + ", optional\n" + wrapped(field_doc(f, o), "    ");
  for_each_child<Owner>([&](const auto& c) {
    s += std::string(c.name) + " : " + child_type(c) + ", optional\n" + wrapped(child_doc(c, o), "    ");
  });
  return s;
}

constexpr const char* kConfigRaises = R"(
Raises
------
ConfigError
    If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
    field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
    finite').
)";

constexpr const char* kConfigToDictDoc = R"doc(Return every field as a dict (the keyword arguments that rebuild this object).

Parameters
----------
deep : bool, optional
    Plain data all the way down (default False): the nested configurations and lists of them
    as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.

Returns
-------
dict
    Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
    when deep), then the children (nested configurations, or their dicts when deep).
)doc";

constexpr const char* kConfigFromDictHead = R"doc(Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).

Every key is a field or a child of this configuration; a nested table or a list of tables is
read the same way, from the defaults of its type. The keys not given keep the defaults.

Parameters
----------
data : dict
    Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
    a list of records) and dicts (a nested configuration).

Returns
-------
)doc";

constexpr const char* kConfigFromDictTail = R"doc(
    The configuration, checked as the constructor checks it.

Raises
------
ConfigError
    Naming the full path of the bad value, e.g. "moves[1].duration[0]: must be > 0 and finite
    (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
    did you mean m2?" (its field is the path).
)doc";

constexpr const char* kConfigFieldsDoc = R"doc(Return the field table of this configuration.

Returns
-------
list of dict
    One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
    'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
    hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
    choice). The members beyond the table are listed by members().
)doc";

constexpr const char* kConfigFieldNamesDoc = R"doc(Return the names of every keyword: the fields of the table, then the other members.

Returns
-------
list of str
    The keywords of the constructor, in the order of to_dict().
)doc";

constexpr const char* kConfigMembersDoc = R"doc(Return the members beyond the field table (nested configurations and the like).

Returns
-------
list of dict
    One dict per member: name, type (numpydoc type) and doc.
)doc";

// The class docstring: the table's doc, the notes, then the Parameters and Raises sections.
template <class Owner>
std::string class_doc(const Binding<Owner>& b) {
  return capitalised(fields<Owner>().doc) + "\n\n" + (b.notes.empty() ? "" : b.notes + "\n\n") +
         "An immutable value: replace() returns a changed copy; every field is also a read-only\n"
         "property (see there for its unit and range).\n\n" + parameters_doc(b) + kConfigRaises;
}

// The keyword constructor and replace(). They take **kwargs in C++; their docstrings carry the
// typed keyword-only signature (for help() and pybind11-stubgen) instead of pybind11's.
template <class Owner>
void bind_constructors(py::class_<Owner>& cls, const std::shared_ptr<const Binding<Owner>>& b) {
  const std::string owner = fields<Owner>().owner;
  py::options opts;
  opts.disable_function_signatures();
  const std::string init_doc = signature(*b, "__init__", "None", true) + "Build the configuration from keyword fields.\n\n" +
                               "Parameters\n----------\n**kwargs\n    Any of the fields (see the class docstring); "
                               "the others keep their defaults.\n" + kConfigRaises;
  cls.def(py::init([b](const py::kwargs& kw) { return with_fields(*b, b->defaults(), kw); }), init_doc.c_str());
  const std::string replace_doc = signature(*b, "replace", owner, false) + "Return a copy with the given fields changed.\n\n" +
                                  "Parameters\n----------\n**kwargs\n    Fields to change, validated like the "
                                  "constructor's.\n\nReturns\n-------\n" + owner +
                                  "\n    The new configuration; this object is unchanged.\n" + kConfigRaises;
  cls.def("replace", [b](const Owner& o, const py::kwargs& kw) { return with_fields(*b, o, kw); }, replace_doc.c_str());
}

// to_dict() and from_dict(): the conversion to and from plain dicts and lists.
template <class Owner>
void bind_dict_conversion(py::class_<Owner>& cls, const std::shared_ptr<const Binding<Owner>>& b) {
  const std::string from_dict_doc = kConfigFromDictHead + std::string(fields<Owner>().owner) + kConfigFromDictTail;
  cls.def("to_dict", [](const Owner& o, bool deep) { return tree_dict(o, deep); }, py::arg("deep") = false, kConfigToDictDoc)
      .def_static("from_dict", [b](const py::handle& d) { return read_tree<Owner>(fields<Owner>().owner, b->defaults(), d, ""); },
                  py::arg("data"), from_dict_doc.c_str());
}

// fields(), field_names() and members(): the table and the children as plain data.
template <class Owner>
void bind_table_queries(py::class_<Owner>& cls) {
  cls.def_static("fields", &fields_list<Owner>, kConfigFieldsDoc)
      .def_static("field_names", []() {
        py::list out;
        for (const auto& f : fields<Owner>().fields) out.append(f.name);
        for_each_child<Owner>([&](const auto& c) { out.append(c.name); });
        return out;
      }, kConfigFieldNamesDoc)
      .def_static("members", []() {
        py::list out;
        for_each_child<Owner>([&](const auto& c) {
          py::dict d;
          d["name"] = c.name;
          d["type"] = child_type(c);
          d["doc"] = c.doc;
          out.append(d);
        });
        return out;
      }, kConfigMembersDoc);
}

// __repr__, __eq__ (no __hash__: equal values may differ in identity only) and pickle.
template <class Owner>
void bind_value_semantics(py::class_<Owner>& cls, const std::shared_ptr<const Binding<Owner>>& b) {
  const std::string owner = fields<Owner>().owner;
  cls.def("__repr__", [owner](const Owner& o) {
       std::string s = owner + "(";
       bool first = true;
       for (const auto& item : tree_dict(o, false)) {
         s += (first ? "" : ", ") + std::string(py::str(item.first)) + "=" + python_repr(item.second);
         first = false;
       }
       return s + ")";
     })
      .def("__eq__", [](const Owner& x, const py::object& other) -> py::object {
        if (!py::isinstance<Owner>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        const Owner& y = other.cast<const Owner&>();
        return py::bool_(same_tree(x, y));
      })
      .def(py::pickle([](const Owner& o) { return tree_dict(o, false); },
                      [b](const py::dict& d) { return with_fields(*b, b->defaults(), d); }));
  cls.attr("__hash__") = py::none();
}

// One read-only typed property per field of the table.
template <class Owner>
void bind_field_property(py::class_<Owner>& cls, const Field<Owner>* f, const std::string& d) {
  if (f->kind == FieldKind::kInteger)
    cls.def_property_readonly(f->name, [f](const Owner& o) { return static_cast<long long>(f->get(o, 0)); }, d.c_str());
  else if (f->kind == FieldKind::kFlag)
    cls.def_property_readonly(f->name, [f](const Owner& o) { return f->get(o, 0) != 0.0; }, d.c_str());
  else if (f->kind == FieldKind::kChoice)
    cls.def_property_readonly(f->name, [f](const Owner& o) { return std::string(f->choices[static_cast<std::size_t>(f->get(o, 0))]); },
                              d.c_str());
  else if (f->size == 1)
    cls.def_property_readonly(f->name, [f](const Owner& o) { return f->get(o, 0); }, d.c_str());
  else
    cls.def_property_readonly(f->name, [f](const Owner& o) {
      py::array_t<double> a(f->size);
      for (int i = 0; i < f->size; ++i) a.mutable_at(i) = f->get(o, i);
      return a;
    }, d.c_str());
}

// The properties: the fields of the table, then the children.
template <class Owner>
void bind_properties(py::class_<Owner>& cls, const Binding<Owner>& b) {
  const FieldTable<Owner>& t = fields<Owner>();
  const Owner defaults = b.defaults();
  for (std::size_t k = 0; k < t.fields.size(); ++k) bind_field_property(cls, &t.fields[k], field_doc(t.fields[k], defaults));
  for_each_child<Owner>([&](const auto& c) { child_property(c, cls, child_doc(c, defaults)); });
}

// Binds Owner as described at the top of this file; returns the class for further methods.
template <class Owner>
py::class_<Owner> bind_fields(py::module_& mod, Binding<Owner> binding) {
  const auto b = std::make_shared<const Binding<Owner>>(std::move(binding));
  const std::string doc = class_doc(*b);
  py::class_<Owner> cls(mod, fields<Owner>().owner, doc.c_str());
  bind_constructors(cls, b);
  bind_dict_conversion(cls, b);
  bind_table_queries(cls);
  bind_value_semantics(cls, b);
  bind_properties(cls, *b);
  return cls;
}

}  // namespace antisway::bindings
