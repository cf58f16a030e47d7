// Field tables: every configuration of the library is described once, here in C++, as a table
// of its fields (name, unit, allowed range, one-line doc, and an accessor). Validation, the
// Python binding (keyword constructors, properties, docstrings), the generated .pyi, the TOML
// schema, the Python defaults and docs/configuration.md are all derived from these tables; the
// default of a field is the value of a default-constructed struct, so it too is written once.
//
//   const FieldTable<FaultPolicy>& t = fields<FaultPolicy>();
//   for (const Field<FaultPolicy>& f : t.fields) f.get(policy, 0);
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "antisway/core/config.hpp"
#include "antisway/core/types.hpp"

namespace antisway {

enum class FieldKind : std::uint8_t {
  kReal = 0,     // double, or a fixed-size Eigen vector of doubles (size components)
  kInteger = 1,  // an integer member, exact through get_integer / set_integer (a 64-bit seed too)
  kChoice = 2,   // an enum; its names are `choices`, in the order of the enum's values 0, 1, ...
  kFlag = 3,     // bool (0 or 1)
};

// "real", "integer", "choice", "flag": the kind as the field tables are listed to Python and the docs.
inline const char* field_kind_name(FieldKind k) noexcept {
  constexpr const char* names[] = {"real", "integer", "choice", "flag"};
  return names[static_cast<int>(k)];
}

template <class Owner>
struct Field {
  const char* name;
  const char* unit;  // "" when dimensionless
  const char* doc;   // one line
  FieldKind kind;
  int size;          // components: 1, or the length of the vector
  Range range;       // for every component; for kChoice the index range
  std::vector<const char*> choices;
  double (*get)(const Owner&, int component);
  void (*set)(Owner&, int component, double value);
  // kInteger: the value as the two's-complement bits of a 64-bit integer (a double is exact only
  // to 2^53, a white noise's seed is any 64-bit number), signed or not, and its exact range.
  std::uint64_t (*get_integer)(const Owner&) = nullptr;
  void (*set_integer)(Owner&, std::uint64_t bits) = nullptr;
  bool is_signed = true;
  std::int64_t integer_lo = 0;
  std::uint64_t integer_hi = 0;
};

// The integer value of a field in its range (kInteger), compared exactly as signed or unsigned.
template <class Owner>
bool integer_in_range(const Field<Owner>& f, std::uint64_t bits) noexcept {
  if (f.is_signed) {
    const auto v = static_cast<std::int64_t>(bits);
    return v >= f.integer_lo && (v < 0 || static_cast<std::uint64_t>(v) <= f.integer_hi);
  }
  return (f.integer_lo <= 0 || bits >= static_cast<std::uint64_t>(f.integer_lo)) && bits <= f.integer_hi;
}

// The decimal text of an integer value of f.
template <class Owner>
std::string integer_text(const Field<Owner>& f, std::uint64_t bits) {
  return f.is_signed ? std::to_string(static_cast<long long>(static_cast<std::int64_t>(bits)))
                     : std::to_string(static_cast<unsigned long long>(bits));
}

template <class Owner>
struct FieldTable {
  const char* owner;  // the C++ type name, also the Python class name
  const char* doc;    // one line on what the configuration is for
  std::vector<Field<Owner>> fields;

  const Field<Owner>* find(const std::string& name) const noexcept {
    for (const auto& f : fields)
      if (name == f.name) return &f;
    return nullptr;
  }
};

// The table of a configuration type; specialised (declared here, defined beside the type) for
// every configuration of the library.
template <class Owner>
const FieldTable<Owner>& fields();

// The state of the plant (the initial state of a run): its table lives in core/config.cpp.
template <>
ANTISWAY_API const FieldTable<State>& fields<State>();

// The closest of `known` to `key`, as Python's difflib.get_close_matches(key, known, 1, 0.6)
// picks it (the ratio of matching characters, ties to the greater name), or "" when none is
// that close: the "did you mean" of an unknown key, the same in every layer.
ANTISWAY_API std::string closest_key(const std::string& key, const std::vector<std::string>& known);

// "a.b" / "b" / "a[1]": the path of `key` below `path` in the configuration tree.
inline std::string joined_path(const std::string& path, const std::string& key) {
  if (path.empty() || key.empty()) return path + key;
  return key.rfind('[', 0) == 0 ? path + key : path + "." + key;
}

// A refusal at `path` in the tree below the configuration `root`: its message is "path: reason"
// ("reference.moves[1].duration[0]: must be > 0 and finite (got 0)"), its rule `rule` or, when
// empty, the reason.
ANTISWAY_API ConfigStatus path_status(const std::string& root, const std::string& path, const std::string& reason,
                                      double value, const std::string& rule);

// A refusal of a configuration (its own field, or a cross-field check) moved below `path`: the
// message's "Owner.field " prefix becomes "path.field: ".
ANTISWAY_API ConfigStatus moved_status(const std::string& root, const std::string& path, const ConfigStatus& s);

// The rule a field's values obey, as an error states it: "> 0 and finite", "an integer in
// [1, 10000]", "one of 'sign', 'saturation'", "true or false".
template <class Owner>
std::string rule_of(const Field<Owner>& f) {
  switch (f.kind) {
    case FieldKind::kFlag: return "true or false";
    case FieldKind::kChoice: {
      std::string s = "one of ";
      for (std::size_t i = 0; i < f.choices.size(); ++i) s += (i ? ", '" : "'") + std::string(f.choices[i]) + "'";
      return s;
    }
    case FieldKind::kInteger:
      return "an integer in [" + std::to_string(static_cast<long long>(f.integer_lo)) + ", " +
             std::to_string(static_cast<unsigned long long>(f.integer_hi)) + "]";
    case FieldKind::kReal: break;
  }
  return f.range.describe();
}

// Checks every component of every field of `value` against its range; the first violation.
template <class Owner>
ConfigStatus check_fields(const Owner& value) {
  const FieldTable<Owner>& t = fields<Owner>();
  for (const auto& f : t.fields) {
    if (f.kind == FieldKind::kInteger) {
      if (!integer_in_range(f, f.get_integer(value)))
        return ConfigStatus::violation(t.owner, f.name, f.get(value, 0), rule_of(f));
      continue;
    }
    for (int i = 0; i < f.size; ++i) {
      const double v = f.get(value, i);
      if (!f.range.contains(v)) {
        std::string name = f.name;
        if (f.size > 1) name += "[" + std::to_string(i) + "]";
        return ConfigStatus::violation(t.owner, name, v, rule_of(f));
      }
    }
  }
  return {};
}

namespace detail {

template <class M>
struct MemberOf;
template <class O, class T>
struct MemberOf<T O::*> {
  using Owner = O;
  using Type = T;
};

template <class T, class = void>
struct VectorSize {
  static constexpr int value = 1;
};
template <class T>
struct VectorSize<T, std::void_t<decltype(T::RowsAtCompileTime)>> {
  static constexpr int value = T::RowsAtCompileTime;
};

template <auto M>
double get_member(const typename MemberOf<decltype(M)>::Owner& o, int i) {
  using T = typename MemberOf<decltype(M)>::Type;
  if constexpr (std::is_enum_v<T>) return static_cast<double>(static_cast<int>(o.*M));
  else if constexpr (std::is_arithmetic_v<T>) return static_cast<double>(o.*M);
  else return (o.*M)[i];
}

template <auto M>
void set_member(typename MemberOf<decltype(M)>::Owner& o, int i, double v) {
  using T = typename MemberOf<decltype(M)>::Type;
  if constexpr (std::is_enum_v<T>) o.*M = static_cast<T>(static_cast<int>(v));
  else if constexpr (std::is_arithmetic_v<T>) o.*M = static_cast<T>(v);
  else (o.*M)[i] = v;
}

template <auto M>
std::uint64_t get_integer(const typename MemberOf<decltype(M)>::Owner& o) {
  using T = typename MemberOf<decltype(M)>::Type;
  if constexpr (std::is_signed_v<T>) return static_cast<std::uint64_t>(static_cast<std::int64_t>(o.*M));
  else return static_cast<std::uint64_t>(o.*M);
}

template <auto M>
void set_integer(typename MemberOf<decltype(M)>::Owner& o, std::uint64_t bits) {
  using T = typename MemberOf<decltype(M)>::Type;
  if constexpr (std::is_signed_v<T>) o.*M = static_cast<T>(static_cast<std::int64_t>(bits));
  else o.*M = static_cast<T>(bits);
}

}  // namespace detail

// A real field (double or a vector of doubles) of member M.
template <auto M>
Field<typename detail::MemberOf<decltype(M)>::Owner> real_field(const char* name, const char* unit, Range range,
                                                               const char* doc) {
  using T = typename detail::MemberOf<decltype(M)>::Type;
  return {name, unit, doc, FieldKind::kReal, detail::VectorSize<T>::value, range, {},
          &detail::get_member<M>, &detail::set_member<M>};
}

// An integer field of member M (any integer type), exact over [lo, hi] (the range's bounds, or
// every value of a 64-bit member with integer_field<M>(name, unit, lo, hi, doc)).
template <auto M>
Field<typename detail::MemberOf<decltype(M)>::Owner> integer_field(const char* name, const char* unit, std::int64_t lo,
                                                                  std::uint64_t hi, const char* doc) {
  using T = typename detail::MemberOf<decltype(M)>::Type;
  static_assert(std::is_integral_v<T>, "an integer field needs an integer member");
  Field<typename detail::MemberOf<decltype(M)>::Owner> f{
      name, unit, doc, FieldKind::kInteger, 1, Range::closed(static_cast<double>(lo), static_cast<double>(hi)), {},
      &detail::get_member<M>, &detail::set_member<M>};
  f.get_integer = &detail::get_integer<M>;
  f.set_integer = &detail::set_integer<M>;
  f.is_signed = std::is_signed_v<T>;
  f.integer_lo = lo;
  f.integer_hi = hi;
  return f;
}

template <auto M>
Field<typename detail::MemberOf<decltype(M)>::Owner> integer_field(const char* name, const char* unit, Range range,
                                                                  const char* doc) {
  return integer_field<M>(name, unit, static_cast<std::int64_t>(range.lo), static_cast<std::uint64_t>(range.hi), doc);
}
template <auto M>
Field<typename detail::MemberOf<decltype(M)>::Owner> choice_field(const char* name, std::vector<const char*> choices,
                                                                 const char* doc) {
  const double last = static_cast<double>(choices.size()) - 1.0;
  return {name, "", doc, FieldKind::kChoice, 1, Range::closed(0.0, last), std::move(choices),
          &detail::get_member<M>, &detail::set_member<M>};
}

// The branches of the configuration tree beside the leaf fields: a nested configuration (a
// struct with a table of its own, or a value type such as Disturbance) and a list of records
// (the moves). children<Owner>() lists them in order; a leaf configuration has none.
template <class Owner, class T>
struct Child {
  const char* name;
  const char* doc;  // one line
  T Owner::*member;
};

template <class Owner, class T>
struct ChildList {
  const char* name;
  const char* doc;  // one line
  std::vector<T> Owner::*member;
  std::size_t max;  // the most records the list may hold
};

// The children of Owner, as a tuple of Child / ChildList; specialised in antisway/config_tree.hpp.
template <class Owner>
struct Children {
  static std::tuple<> list() { return {}; }
};

template <auto M>
Field<typename detail::MemberOf<decltype(M)>::Owner> flag_field(const char* name, const char* doc) {
  return {name, "", doc, FieldKind::kFlag, 1, Range::closed(0.0, 1.0), {}, &detail::get_member<M>,
          &detail::set_member<M>};
}

}  // namespace antisway
