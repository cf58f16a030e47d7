// Writes an FMU's modelDescription.xml, or the variable tables of docs/fmu_variables.md, from
// the models of model.hpp (the same definitions the FMU binaries run on).
//   antisway_fmu_describe xml controller|crane FILE
//   antisway_fmu_describe markdown FILE
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>

#include "antisway/version.hpp"
#include "model.hpp"

namespace {

using namespace antisway::fmu;

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "INF" : "-INF";
  return antisway::format_value(v);  // the shortest decimal that reads back exactly
}

std::string start_of(const Variable& v) {
  if (v.type == VarType::kBoolean) return v.start != 0.0 ? "true" : "false";
  if (v.type == VarType::kInteger) return std::to_string(static_cast<long long>(v.start));
  return number(v.start);
}

const char* causality(const Variable& v) {
  return v.causality == Causality::kParameter ? "parameter" : v.causality == Causality::kInput ? "input" : "output";
}

std::string variability(const Model& m, const Variable& v) {
  if (v.causality == Causality::kParameter) return "fixed";
  if (v.type != VarType::kReal) return "discrete";
  // The controller's outputs change only at its steps; the crane's are continuous in time.
  return (v.causality == Causality::kOutput && std::string(m.identifier) == "antisway_controller") ? "discrete"
                                                                                                     : "continuous";
}

std::string xml(const Model& m) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"" << m.identifier << "\" guid=\"" << m.guid()
    << "\" description=\"" << escape(m.description) << "\" generationTool=\"antisway " << ANTISWAY_VERSION_STRING
    << "\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">\n";
  const bool controller = std::string(m.identifier) == "antisway_controller";
  o << "  <CoSimulation modelIdentifier=\"" << m.identifier << "\" canHandleVariableCommunicationStepSize=\""
    << (controller ? "false" : "true") << "\" canNotUseMemoryManagementFunctions=\"true\"/>\n";
  std::set<std::string> units;
  for (const Variable& v : m.variables)
    if (!v.unit.empty() && v.type == VarType::kReal) units.insert(v.unit);
  o << "  <UnitDefinitions>\n";
  for (const std::string& u : units) o << "    <Unit name=\"" << escape(u) << "\"/>\n";
  o << "  </UnitDefinitions>\n"
    << "  <LogCategories>\n    <Category name=\"logStatusError\"/>\n    <Category name=\"logAll\"/>\n"
    << "  </LogCategories>\n"
    << "  <DefaultExperiment startTime=\"0\" stopTime=\"50\" stepSize=\"" << number(m.default_step) << "\"/>\n"
    << "  <ModelVariables>\n";
  for (std::size_t vr = 0; vr < m.variables.size(); ++vr) {
    const Variable& v = m.variables[vr];
    o << "    <ScalarVariable name=\"" << escape(v.name) << "\" valueReference=\"" << v.reference << "\" causality=\""
      << causality(v) << "\" variability=\"" << variability(m, v) << "\"";
    if (v.causality == Causality::kParameter) o << " initial=\"exact\"";
    if (!v.description.empty()) o << " description=\"" << escape(v.description) << "\"";
    o << ">\n      <" << (v.type == VarType::kReal ? "Real" : v.type == VarType::kInteger ? "Integer" : "Boolean");
    if (v.causality != Causality::kOutput) o << " start=\"" << start_of(v) << "\"";
    if (v.type == VarType::kReal && !v.unit.empty()) o << " unit=\"" << escape(v.unit) << "\"";
    if (v.causality == Causality::kParameter && v.type != VarType::kBoolean) {
      if (std::isfinite(v.range.lo)) o << " min=\"" << (v.type == VarType::kInteger ? std::to_string(static_cast<long long>(v.range.lo)) : number(v.range.lo)) << "\"";
      if (std::isfinite(v.range.hi)) o << " max=\"" << (v.type == VarType::kInteger ? std::to_string(static_cast<long long>(v.range.hi)) : number(v.range.hi)) << "\"";
    }
    o << "/>\n    </ScalarVariable>\n";
  }
  o << "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n";
  for (std::size_t vr = 0; vr < m.variables.size(); ++vr)
    if (m.variables[vr].causality == Causality::kOutput) o << "      <Unknown index=\"" << vr + 1 << "\"/>\n";
  o << "    </Outputs>\n    <InitialUnknowns>\n";
  for (std::size_t vr = 0; vr < m.variables.size(); ++vr)
    if (m.variables[vr].causality == Causality::kOutput) o << "      <Unknown index=\"" << vr + 1 << "\"/>\n";
  o << "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
  return o.str();
}

std::string markdown_table(const Model& m) {
  std::ostringstream o;
  o << "## `" << m.identifier << ".fmu`\n\n" << m.description << ". " << m.variables.size()
    << " variables; guid `" << m.guid() << "`.\n\n"
    << "| vr | name | causality | type | unit | start | allowed | description |\n"
    << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Variable& v : m.variables) {
    o << "| " << v.reference << " | `" << v.name << "` | " << causality(v) << " | "
      << (v.type == VarType::kReal ? "Real" : v.type == VarType::kInteger ? "Integer" : "Boolean") << " | " << v.unit
      << " | " << (v.causality == Causality::kOutput ? "" : start_of(v)) << " | "
      << (v.causality == Causality::kParameter ? v.rule : "") << " | " << v.description << " |\n";
  }
  return o.str();
}

int write(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f) {
    std::cerr << "antisway_fmu_describe: cannot write " << path << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "";
  if (what == "xml" && argc == 4) {
    const std::string which = argv[2];
    if (which != "controller" && which != "crane" && which != "sway_filter") {
      std::cerr << "antisway_fmu_describe: the model is 'controller', 'crane' or 'sway_filter' (got '" << which << "')\n";
      return 2;
    }
    return write(argv[3], xml(which == "controller" ? controller_model()
                              : which == "crane"    ? crane_model()
                                                    : sway_filter_model()));
  }
  if (what == "markdown" && argc == 3) {
    const std::string text =
        "# FMU variables\n\n<!-- Generated by antisway_fmu_describe (make docs-fmu) from fmu/*_model.cpp and the "
        "field tables; do not edit. -->\n\nThe value reference of each variable (vr) is fixed in "
        "fmu/value_references.cpp: a new variable gets a new number, and no number is reused. Vector "
        "components are numbered from 0, as in the library's messages.\n\n" +
        markdown_table(controller_model()) + "\n" + markdown_table(crane_model()) + "\n" +
        markdown_table(sway_filter_model());
    return write(argv[2], text);
  }
  std::cerr << "usage: antisway_fmu_describe xml controller|crane|sway_filter FILE | markdown FILE\n";
  return 2;
}
