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
// a value read from a dict its full path ("reference.moves[1].duration[0]: must be > 0 and finite (got
// 0)"), an unknown key the closest known one.
// The leaf values are in field_values.hpp, the reader of the tree from dicts in config_reader.hpp.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "config_reader.hpp"

namespace antisway::bindings {

namespace py = pybind11;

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
py::list fields_list() {
  const Owner o{};
  py::list out;
  for (const auto& f : fields<Owner>().fields) {
    py::dict d;
    d["name"] = f.name;
    d["unit"] = f.unit;
    d["doc"] = f.doc;
    d["kind"] = field_kind_name(f.kind);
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
    Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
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
        for (const std::string& k : known_keys<Owner>()) out.append(k);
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
    cls.def_property_readonly(f->name, [f](const Owner& o) { return py::int_(field_value(*f, o)); }, d.c_str());
  else if (f->kind == FieldKind::kFlag)
    cls.def_property_readonly(f->name, [f](const Owner& o) { return f->get(o, 0) != 0.0; }, d.c_str());
  else if (f->kind == FieldKind::kChoice)
    cls.def_property_readonly(f->name, [f](const Owner& o) { return std::string(f->choices[static_cast<std::size_t>(f->get(o, 0))]); },
                              d.c_str());
  else if (f->size == 1)
    cls.def_property_readonly(f->name, [f](const Owner& o) { return f->get(o, 0); }, d.c_str());
  else  // typed as an array in the signature; the array is field_value's
    cls.def_property_readonly(f->name, [f](const Owner& o) { return py::array_t<double>(field_value(*f, o)); }, d.c_str());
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
