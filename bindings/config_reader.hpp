// The configuration tree read from and written to plain dicts and lists (what tomllib gives):
// the children of each configuration (antisway/config_tree.hpp), read_tree with errors naming
// the full path of a bad value and the closest known key, tree_dict, same_tree.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "antisway/config_tree.hpp"
#include "convert.hpp"
#include "field_values.hpp"

namespace antisway::bindings {

namespace py = pybind11;

// The disturbance in the tree (bind_disturbance.cpp): equality, the reader of its table (its kind
// and that kind's keys, or every key of its state) and the table it writes (the kind's keys).
bool same_disturbance(const Disturbance& a, const Disturbance& b);
Disturbance read_disturbance(const std::string& root, const py::handle& v, const std::string& path);
py::dict disturbance_table(const Disturbance& d);

// A ConfigError naming the full path of the bad value (path_status); `reason` starts with the
// verb ("must be ...", "unknown key ...").
[[noreturn]] inline void path_error(const std::string& root, const std::string& path, const std::string& reason,
                                    double value = std::nan(""), const std::string& rule = "") {
  throw ConfigError(path_status(root, path, reason, value, rule));
}

// A refusal of Owner moved below `path` (and its child `child`, if any): moved_status.
[[noreturn]] inline void rethrow_at(const std::string& root, const std::string& path, const ConfigStatus& s,
                                    const std::string& child) {
  throw ConfigError(moved_status(root, joined_path(path, child), s));
}

// "plant.m22: unknown key; did you mean m2?" (the closest known key), or the list of the known
// keys when none is close.
[[noreturn]] inline void unknown_key(const std::string& root, const std::string& path, const std::string& key,
                                     const std::vector<std::string>& known) {
  const std::string close = closest_key(key, known);
  std::string all;
  for (const auto& k : known) all += (all.empty() ? "" : ", ") + k;
  const std::string reason = close.empty() ? "unknown key (known: " + all + ")" : "unknown key; did you mean " + close + "?";
  path_error(root, joined_path(path, key), reason, std::nan(""), "a known key");
}

template <class Owner>
Owner read_tree(const std::string& root, Owner o, const py::handle& v, const std::string& path);
template <class Owner>
py::dict tree_dict(const Owner& o, bool deep);
template <class Owner>
bool same_tree(const Owner& a, const Owner& b);

// The keys a table of T must give (its defaults mean nothing alone): a move's time and goal.
template <class T>
struct RequiredKeys {
  static std::vector<std::string> list() { return {}; }
};
template <>
struct RequiredKeys<Move> {
  static std::vector<std::string> list() { return {"at", "goal"}; }
};

// How the binder treats the value of a child: a configuration with a table of its own (the
// default) or a value type bound elsewhere (Disturbance).
template <class T>
struct ChildValue {
  static std::string type() { return fields<T>().owner; }
  static bool equal(const T& a, const T& b) { return same_tree(a, b); }
  static T read(const std::string& root, const py::handle& v, const std::string& path) {
    if (py::isinstance<T>(v)) return v.cast<T>();
    T out = read_tree<T>(root, T{}, v, path);  // a dict of known keys, each in range
    const std::vector<std::string> required = RequiredKeys<T>::list();
    std::string all;
    for (const auto& k : required) all += (all.empty() ? "" : ", ") + k;
    for (const auto& k : required)
      if (!py::reinterpret_borrow<py::dict>(v).contains(k))
        path_error(root, joined_path(path, k), "missing (required: " + all + ")", std::nan(""), "given");
    return out;
  }
  static py::object plain(const T& o) { return tree_dict(o, true); }
};

template <>
struct ChildValue<Disturbance> {
  static std::string type() { return "Disturbance"; }
  static bool equal(const Disturbance& a, const Disturbance& b) { return same_disturbance(a, b); }
  static Disturbance read(const std::string& root, const py::handle& v, const std::string& path) {
    return read_disturbance(root, v, path);
  }
  static py::dict plain(const Disturbance& d) { return disturbance_table(d); }
};

// The operations on one child, for a nested value and for a list of records.
template <class Owner, class T>
std::string child_type(const Child<Owner, T>&) { return ChildValue<T>::type(); }
template <class Owner, class T>
std::string child_type(const ChildList<Owner, T>&) { return "sequence of " + ChildValue<T>::type(); }

// f(x) for every record x of a list, as a Python list.
template <class T, class F>
py::list listed(const std::vector<T>& records, F f) {
  py::list l;
  for (const T& x : records) l.append(f(x));
  return l;
}

template <class Owner, class T>
py::object child_get(const Child<Owner, T>& c, const Owner& o) { return py::cast(o.*(c.member)); }
template <class Owner, class T>
py::object child_get(const ChildList<Owner, T>& c, const Owner& o) {
  return listed(o.*(c.member), [](const T& x) { return py::cast(x); });
}

template <class Owner, class T>
py::object child_plain(const Child<Owner, T>& c, const Owner& o) { return ChildValue<T>::plain(o.*(c.member)); }
template <class Owner, class T>
py::object child_plain(const ChildList<Owner, T>& c, const Owner& o) {
  return listed(o.*(c.member), &ChildValue<T>::plain);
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
  if constexpr (std::is_same_v<T, Disturbance>) {  // its kind and that kind's keys, as from_dict reads it
    return ChildValue<Disturbance>::read(owner, v, name);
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
      child_read(c, o, root, v, joined_path(path, key));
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
}  // namespace antisway::bindings
