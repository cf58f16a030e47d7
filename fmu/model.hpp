// An FMU's model: its variables (built from the library's field tables plus its own inputs and
// outputs) and its behaviour. The same definition serves the FMI 2.0 entry points (fmi2.cpp)
// and the generator of modelDescription.xml and of the variable table in docs (describe.cpp),
// so a variable is written down once.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "antisway/detail/any_config.hpp"

namespace antisway::fmu {

enum class VarType { kReal, kInteger, kBoolean };
enum class Causality { kParameter, kInput, kOutput };

struct Variable {
  std::string name;  // structured: "asmc_tde.Gamma[0]"
  VarType type = VarType::kReal;
  Causality causality = Causality::kParameter;
  double start = 0.0;
  std::string unit;  // "" when dimensionless
  std::string description;
  Range range;  // a parameter's allowed values, checked on every set (inputs are not checked)
  std::string rule;            // the range as an error states it
  // A parameter of a library configuration: which configuration, field and component.
  int config = -1, field = -1, component = 0;
  // Its FMI valueReference, fixed in fmu/value_references.cpp (the row in `variables` is the
  // storage index, which a new variable may shift; the reference never changes).
  unsigned reference = 0;
};

// The per-instance behaviour; values[vr] holds every variable (vr = index in the model's list).
class Instance {
 public:
  virtual ~Instance() = default;
  // From the parameters: build the controller or plant and write the initial outputs. "" when
  // it worked, else the message.
  virtual std::string initialize(std::vector<double>& values, double start_time) = 0;
  // One communication step from t of size h; writes the outputs. "" or the message of an
  // error; `warning` gets the message of an input that was refused while the step went on.
  virtual std::string do_step(std::vector<double>& values, double t, double h, std::string& warning) = 0;
};

struct Model {
  const char* identifier;  // also the shared library's name
  const char* description;
  std::vector<Variable> variables;
  std::vector<detail::ConfigKind> configs;  // the configurations the parameters belong to
  double default_step;                      // the DefaultExperiment's step size [s]
  std::unique_ptr<Instance> (*make)();
  // The row of each value reference (-1: a retired reference), from assign_value_references().
  std::vector<long> rows;

  // FMI's guid: a hash of the identifier, the library version and every variable, so that a
  // modelDescription.xml and a binary of different builds do not mix.
  std::string guid() const;
};

// The storage row of the variable called name (the model is built to have it).
std::size_t vr_of(const Model& m, const std::string& name);

// A model's pinned value references: names[r] is the variable whose reference is r.
struct PinnedReferences {
  const char* const* names;
  std::size_t count;
};
// The list of the model with this identifier (fmu/value_references.cpp); {nullptr, 0} if none.
PinnedReferences pinned_references(const char* identifier);
// Gives every variable its pinned reference and fills m.rows; aborts, naming the variable, when
// one is not in the list (a programming error: append it there).
void assign_value_references(Model& m);
// The row of value reference vr, or -1 when the model has no such reference.
long row_of(const Model& m, unsigned vr) noexcept;

// Adds one parameter per component of every field of `kind`, named "prefix.field[i]".
void add_config_parameters(Model& m, detail::ConfigKind kind, const std::string& prefix);
// Adds a vector of n variables "name[0]" .. "name[n-1]".
void add_vector(Model& m, const std::string& name, int n, Causality c, const std::string& unit,
                const std::string& description, double start = 0.0);

// Adds one variable called name.
Variable& add_scalar(Model& m, const std::string& name, VarType type, Causality c, const std::string& unit,
                     const std::string& description, double start = 0.0);
// Adds the parameter "hoist.enabled" (Boolean, off) and the hoist's HoistParams ("hoist.*").
void add_hoist_parameters(Model& m, const std::string& what_it_enables);

// Copies the parameters of configuration slot `index` of the model from values into cfg; the
// first range violation as "variable must be RULE (got VALUE)".
std::string load_config(const Model& m, std::size_t index, const std::vector<double>& values,
                        detail::AnyConfig& cfg);

const Model& controller_model();
const Model& crane_model();
const Model& sway_filter_model();

}  // namespace antisway::fmu
