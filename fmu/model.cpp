#include "model.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "antisway/version.hpp"

namespace antisway::fmu {

std::string Model::guid() const {
  // FNV-1a over everything that defines the interface (not cryptographic: a consistency check).
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xff) * 1099511628211ull;
  };
  mix(identifier);
  mix(ANTISWAY_VERSION_STRING);
  for (const Variable& v : variables) {
    mix(v.name);
    mix(std::to_string(static_cast<int>(v.type)) + std::to_string(static_cast<int>(v.causality)));
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "{%08x-%04x-%04x-%04x-%012llx}", static_cast<unsigned>(h >> 32),
                static_cast<unsigned>((h >> 16) & 0xffff), static_cast<unsigned>(h & 0xffff),
                static_cast<unsigned>(variables.size() & 0xffff), static_cast<unsigned long long>(h & 0xffffffffffffull));
  return buf;
}

void assign_value_references(Model& m) {
  const PinnedReferences pinned = pinned_references(m.identifier);
  m.rows.assign(pinned.count, -1);
  for (std::size_t row = 0; row < m.variables.size(); ++row) {
    Variable& v = m.variables[row];
    std::size_t r = 0;
    while (r < pinned.count && v.name != pinned.names[r]) ++r;
    if (r == pinned.count) {
      std::fprintf(stderr, "antisway fmu: %s of %s has no value reference: append it to its list in "
                   "fmu/value_references.cpp\n", v.name.c_str(), m.identifier);
      std::abort();
    }
    v.reference = static_cast<unsigned>(r);
    m.rows[r] = static_cast<long>(row);
  }
}

long row_of(const Model& m, unsigned vr) noexcept { return vr < m.rows.size() ? m.rows[vr] : -1; }

std::size_t vr_of(const Model& m, const std::string& name) {
  for (std::size_t vr = 0; vr < m.variables.size(); ++vr)
    if (m.variables[vr].name == name) return vr;
  std::fprintf(stderr, "antisway fmu: no variable %s\n", name.c_str());
  std::abort();  // a programming error in the model definition, found by every test
}

void add_config_parameters(Model& m, detail::ConfigKind kind, const std::string& prefix) {
  const detail::AnyConfig defaults(kind);
  const int slot = static_cast<int>(m.configs.size());
  m.configs.push_back(kind);
  for (int i = 0; i < defaults.field_count(); ++i) {
    const detail::FieldInfo f = defaults.field(i);
    for (int c = 0; c < f.size; ++c) {
      Variable v;
      v.name = prefix + "." + f.name + (f.size > 1 ? "[" + std::to_string(c) + "]" : "");
      v.type = f.kind == FieldKind::kReal ? VarType::kReal : f.kind == FieldKind::kFlag ? VarType::kBoolean
                                                                                            : VarType::kInteger;
      v.causality = Causality::kParameter;
      v.start = defaults.get(i, c);
      v.unit = f.unit;
      v.description = f.doc;
      v.range = f.range;
      v.rule = f.rule;
      v.config = slot;
      v.field = i;
      v.component = c;
      m.variables.push_back(std::move(v));
    }
  }
}

void add_vector(Model& m, const std::string& name, int n, Causality c, const std::string& unit,
                const std::string& description, double start) {
  for (int i = 0; i < n; ++i) {
    Variable v;
    v.name = name + "[" + std::to_string(i) + "]";
    v.causality = c;
    v.start = start;
    v.unit = unit;
    v.description = description;
    v.rule = "any value";
    m.variables.push_back(std::move(v));
  }
}

Variable& add_scalar(Model& m, const std::string& name, VarType type, Causality c, const std::string& unit,
                     const std::string& description, double start) {
  Variable v;
  v.name = name;
  v.type = type;
  v.causality = c;
  v.start = start;
  v.unit = unit;
  v.description = description;
  v.rule = "any value";
  m.variables.push_back(std::move(v));
  return m.variables.back();
}

void add_hoist_parameters(Model& m, const std::string& what_it_enables) {
  Variable& on = add_scalar(m, "hoist.enabled", VarType::kBoolean, Causality::kParameter, "", what_it_enables);
  on.range = Range::closed(0.0, 1.0);
  on.rule = "false or true";
  add_config_parameters(m, detail::ConfigKind::kHoist, "hoist");
}

std::string load_config(const Model& m, std::size_t index, const std::vector<double>& values, detail::AnyConfig& cfg) {
  for (std::size_t vr = 0; vr < m.variables.size(); ++vr) {
    const Variable& v = m.variables[vr];
    if (v.config != static_cast<int>(index)) continue;
    const ConfigStatus s = cfg.set(v.field, v.component, values[vr]);
    if (!s.ok()) return v.name + " must be " + v.rule + " (got " + format_value(values[vr]) + ")";
  }
  const ConfigStatus s = cfg.validate();
  return s.ok() ? std::string() : s.message;
}

}  // namespace antisway::fmu
