// The field tables against the committed docs/configuration.md. That page is generated from the
// tables through the Python binding (docs/gen_configuration.py, checked by pytest's
// test_generated.py); this is the same check from ctest alone, so that a changed unit, range or
// doc of any field fails the C++ suite too (a C++ user who never builds the binding, and the C++
// mutation run, see it). When it fails after an intended change: make docs-config, and commit.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "antisway/antisway.hpp"
#include "antisway/config_tree.hpp"
#include "antisway/control/hoist_reference.hpp"
#include "antisway/control/sway_filter.hpp"
#include "antisway/control/sway_filter_controller.hpp"
#include "antisway/model/hoist_drive.hpp"

namespace antisway {
namespace {

#ifndef ANTISWAY_DOCS_DIR
#error "tests/cpp/CMakeLists.txt defines ANTISWAY_DOCS_DIR"
#endif

struct Row {
  std::string unit, rule, doc;
};
using Owners = std::map<std::string, std::map<std::string, Row>>;  // owner -> field cell -> row
// owner -> the "| `child` | type | doc |" rows of its member table, in order
using Members = std::map<std::string, std::vector<std::vector<std::string>>>;

// The cells of a Markdown table row, split at the '|' not escaped as "\|" (kept escaped).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|' && line[i - 1] != '\\') {
      const auto b = cur.find_first_not_of(' '), e = cur.find_last_not_of(' ');
      out.push_back(b == std::string::npos ? "" : cur.substr(b, e - b + 1));
      cur.clear();
    } else {
      cur += line[i];
    }
  }
  return out;
}

// Every "| `field` | unit | default | rule | doc |" row under each "## Owner" heading, and
// every row of its "| member | type | doc |" table.
Owners read_reference(Members* members = nullptr) {
  std::ifstream in(std::string(ANTISWAY_DOCS_DIR) + "/configuration.md");
  EXPECT_TRUE(in.good()) << ANTISWAY_DOCS_DIR "/configuration.md";
  Owners out;
  std::string line, owner;
  enum { kNone, kFields, kMembers } table = kNone;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      owner = line.substr(3);
      table = kNone;
    } else if (line.rfind("| field |", 0) == 0) {
      table = kFields;
    } else if (line.rfind("| member |", 0) == 0) {
      table = kMembers;
    } else if (line.empty()) {
      table = kNone;
    } else if (line.rfind("| `", 0) == 0) {
      const std::vector<std::string> c = cells(line);
      if (table == kFields && c.size() == 5) out[owner][c[0]] = Row{c[1], c[3], c[4]};
      if (table == kMembers && c.size() == 3 && members) (*members)[owner].push_back(c);
    }
  }
  return out;
}

std::string escaped(const std::string& s) {
  std::string out;
  for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

// What the page says of a field, from the table alone (the wording of bindings/fields.hpp's
// field_rule and of gen_configuration.py's section()).
template <class Owner>
void expect_owner_matches(const Owners& reference, std::set<std::string>& seen) {
  const FieldTable<Owner>& t = fields<Owner>();
  seen.insert(t.owner);
  const auto it = reference.find(t.owner);
  ASSERT_NE(it, reference.end()) << t.owner << " has no section in docs/configuration.md";
  std::set<std::string> cells_of_table;
  for (const Field<Owner>& f : t.fields) {
    std::string cell = std::string("`") + f.name + (f.size > 1 ? " (" + std::to_string(f.size) + ")" : "") + "`";
    cells_of_table.insert(cell);
    const auto row = it->second.find(cell);
    ASSERT_NE(row, it->second.end()) << t.owner << "." << f.name << " is missing from docs/configuration.md";
    const std::string rule = (f.kind == FieldKind::kReal && f.size > 1 ? "each " : "") + rule_of(f);
    EXPECT_EQ(row->second.unit, *f.unit ? escaped(f.unit) : "-") << t.owner << "." << f.name;
    EXPECT_EQ(row->second.rule, escaped(rule)) << t.owner << "." << f.name;
    EXPECT_EQ(row->second.doc, escaped(f.doc)) << t.owner << "." << f.name;
    if (f.kind == FieldKind::kInteger || f.kind == FieldKind::kChoice) {
      // The rule prints integer bounds: a fractional bound would be a rule the text does not state.
      EXPECT_EQ(f.range.lo, std::floor(f.range.lo)) << t.owner << "." << f.name;
      EXPECT_EQ(f.range.hi, std::floor(f.range.hi)) << t.owner << "." << f.name;
    }
  }
  for (const auto& [cell, row] : it->second)
    EXPECT_TRUE(cells_of_table.count(cell)) << t.owner << ": docs/configuration.md lists " << cell << ", the table does not";
}

TEST(ConfigurationReference, EveryFieldTableMatchesTheCommittedPage) {
  const Owners reference = read_reference();
  std::set<std::string> seen;
  expect_owner_matches<CraneParams>(reference, seen);
  expect_owner_matches<FaultPolicy>(reference, seen);
  expect_owner_matches<ActuatorLimit>(reference, seen);
  expect_owner_matches<ReferenceLimits>(reference, seen);
  expect_owner_matches<RealtimeLoopConfig>(reference, seen);
  expect_owner_matches<SlidingModeConfig>(reference, seen);
  expect_owner_matches<TdeLqrConfig>(reference, seen);
  expect_owner_matches<ShaperConfig>(reference, seen);
  expect_owner_matches<ShapedPdConfig>(reference, seen);
  expect_owner_matches<SensorConfig>(reference, seen);
  expect_owner_matches<ActuatorConfig>(reference, seen);
  expect_owner_matches<EstimatorConfig>(reference, seen);
  expect_owner_matches<Move>(reference, seen);
  expect_owner_matches<ReferenceConfig>(reference, seen);
  expect_owner_matches<SimulationConfig>(reference, seen);
  expect_owner_matches<State>(reference, seen);
  expect_owner_matches<HoistParams>(reference, seen);
  expect_owner_matches<HoistDriveConfig>(reference, seen);
  expect_owner_matches<HoistLimits>(reference, seen);
  expect_owner_matches<HoistLoopConfig>(reference, seen);
  expect_owner_matches<SimulationHoist>(reference, seen);
  expect_owner_matches<SwayFilterConfig>(reference, seen);
  expect_owner_matches<OperatorCommand>(reference, seen);
  expect_owner_matches<OperatorConfig>(reference, seen);
  expect_owner_matches<EnvelopeZone>(reference, seen);
  expect_owner_matches<EnvelopeConfig>(reference, seen);
  expect_owner_matches<SwayFilterControllerConfig>(reference, seen);
  // Every section of the page with a field table is checked above: a new configuration type
  // must be added here.
  for (const auto& [owner, rows] : reference)
    EXPECT_TRUE(seen.count(owner)) << "docs/configuration.md has " << owner << ", which this test does not check";
}

// The children of a configuration (antisway/config_tree.hpp) as the page lists them: name and
// doc, in order; the type is the binding's name for it.
template <class Owner>
void expect_children_match(const Members& members) {
  const std::string owner = fields<Owner>().owner;
  std::vector<std::pair<std::string, std::string>> children;
  std::apply([&](const auto&... c) { (children.emplace_back(c.name, c.doc), ...); }, Children<Owner>::list());
  const auto it = members.find(owner);
  const std::size_t listed = it == members.end() ? 0 : it->second.size();
  ASSERT_EQ(listed, children.size()) << owner << ": the page lists " << listed << " members";
  for (std::size_t k = 0; k < children.size(); ++k) {
    EXPECT_EQ(it->second[k][0], "`" + children[k].first + "`") << owner;
    EXPECT_EQ(it->second[k][2], escaped(children[k].second)) << owner << "." << children[k].first;
  }
}

TEST(ConfigurationReference, EveryChildOfTheTreeMatchesTheCommittedPage) {
  Members members;
  read_reference(&members);
  expect_children_match<SlidingModeConfig>(members);
  expect_children_match<TdeLqrConfig>(members);
  expect_children_match<ShapedPdConfig>(members);
  expect_children_match<EstimatorConfig>(members);
  expect_children_match<SimulationConfig>(members);
  expect_children_match<ReferenceConfig>(members);
  expect_children_match<SimulationHoist>(members);
  expect_children_match<OperatorConfig>(members);
  expect_children_match<EnvelopeConfig>(members);
  expect_children_match<SwayFilterControllerConfig>(members);
  expect_children_match<CraneParams>(members);  // a leaf: no members
  ASSERT_EQ(members.at("SimulationConfig").size(), 10u);
  EXPECT_EQ(members.at("SimulationConfig")[3][1], "ReferenceConfig");
  EXPECT_EQ(members.at("SimulationConfig")[7][1], "SimulationHoist");
  EXPECT_EQ(members.at("SimulationConfig")[8][1], "OperatorConfig");
  EXPECT_EQ(members.at("SimulationConfig")[9][1], "EnvelopeConfig");
  EXPECT_EQ(members.at("EnvelopeConfig")[0][1], "sequence of EnvelopeZone");
  ASSERT_EQ(members.at("ReferenceConfig").size(), 2u);
  EXPECT_EQ(members.at("ReferenceConfig")[0][1], "sequence of Move");
}

// The reader itself, on the rows it must take apart: an escaped '|' stays in its cell.
TEST(ConfigurationReference, RowsSplitOnlyAtUnescapedBars) {
  const std::vector<std::string> c = cells("| `a (2)` | m | `1.0` | > 0 and finite | largest \\|x\\| |");
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0], "`a (2)`");
  EXPECT_EQ(c[3], "> 0 and finite");
  EXPECT_EQ(c[4], "largest \\|x\\|");
}

}  // namespace
}  // namespace antisway
