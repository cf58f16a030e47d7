// Runs the golden cases through the C++ simulator alone (no Python) and writes every logged array
// as raw bytes, in the layout of the Python binding's log (row-major, native doubles and uint8),
// so that the host can hash them and compare each platform's logs with the same golden digests
// (tests/cpp/golden/compare_golden.py; docs/platforms.md).
//
//   antisway_golden_log CASES_DIR OUT_DIR
//
// Each CASES_DIR/<scenario>__<controller>.case (written by export_cases.py from the Python
// presets) holds one line per configuration value: `section field component value`, the value
// in C99 hexadecimal floating point (exact), e.g. `sim.plant m1 0 0x1.4p+0`. The arrays of a case
// go to OUT_DIR/<scenario>/<controller>/<array>.bin (OUT_DIR is emptied first, so no array of an
// earlier run is left). Exit code 0 when every case ran (a run that stops early, e.g. diverges, is
// a golden log like any other: its rows are compared), 2 on a bad case file.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/sim/simulation.hpp"

namespace fs = std::filesystem;
using namespace antisway;

namespace {

struct Case {
  std::string controller;
  SimulationConfig sim;
  SlidingModeConfig sliding = asmc_tde_defaults();
  TdeLqrConfig lqr;
};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::runtime_error(where + ": " + what);
}

// Sets `field[component]` of a configuration through its field table; false for an unknown field.
template <class Owner>
bool set_field(Owner& o, const std::string& field, int component, double value) {
  const Field<Owner>* f = fields<Owner>().find(field);
  if (f == nullptr || component < 0 || component >= f->size) return false;
  f->set(o, component, value);
  return true;
}

void grow_and_set(std::vector<double>& v, int component, double value) {
  if (static_cast<std::size_t>(component) >= v.size()) v.resize(static_cast<std::size_t>(component) + 1, 0.0);
  v[static_cast<std::size_t>(component)] = value;
}

bool set_disturbance(Disturbance& d, const std::string& field, int i, double value) {
  if (field == "kind") d.kind = static_cast<DisturbanceKind>(static_cast<int>(value));
  else if (field == "amplitude") d.amplitude[i] = value;
  else if (field == "omega") d.omega[i] = value;
  else if (field == "phase") d.phase[i] = value;
  else if (field == "stddev") d.stddev[i] = value;
  else if (field == "seed") d.seed = static_cast<std::uint64_t>(value);
  else if (field == "times") grow_and_set(d.times, i, value);
  else if (field == "values") grow_and_set(d.values, i, value);
  else return false;
  return (field == "times" || field == "values" || field == "kind" || field == "seed") || (i >= 0 && i < 6);
}

// One line of a case file into the case; false when the section or field is not known.
bool apply(Case& c, const std::string& section, const std::string& field, int i, double v) {
  SimulationConfig& s = c.sim;
  if (section == "sim") {
    if (field == "reference_start" && i >= 0 && i < 2) return s.reference.start[i] = v, true;
    return set_field(s, field, i, v);
  }
  if (section == "sim.plant") return set_field(s.plant, field, i, v);
  if (section == "sim.initial" && i >= 0 && i < 6) {
    if (field == "q") return s.initial.q[i] = v, true;
    if (field == "qd") return s.initial.qd[i] = v, true;
    return false;
  }
  if (section == "sim.disturbance") return set_disturbance(s.disturbance, field, i, v);
  if (section.rfind("sim.moves.", 0) == 0) {
    const std::size_t k = std::stoul(section.substr(10));
    if (k >= s.reference.moves.size()) s.reference.moves.resize(k + 1);
    return set_field(s.reference.moves[k], field, i, v);
  }
  if (section == "sim.reference_limits") return set_field(s.reference.limits, field, i, v);
  if (section == "sim.sensors") return set_field(s.sensors, field, i, v);
  if (section == "sim.estimator") return set_field(s.estimator, field, i, v);
  if (section == "sim.estimator.nominal") return set_field(s.estimator.nominal, field, i, v);
  if (section == "sim.actuator") return set_field(s.actuator, field, i, v);
  const bool lqr = c.controller == "tde_lqr";
  if (section == "ctrl") return lqr ? set_field(c.lqr, field, i, v) : set_field(c.sliding, field, i, v);
  if (section == "ctrl.nominal") return lqr ? set_field(c.lqr.nominal, field, i, v) : set_field(c.sliding.nominal, field, i, v);
  if (section == "ctrl.limit") return lqr ? set_field(c.lqr.limit, field, i, v) : set_field(c.sliding.limit, field, i, v);
  if (section == "ctrl.faults") return lqr ? set_field(c.lqr.faults, field, i, v) : set_field(c.sliding.faults, field, i, v);
  return false;
}

Case read_case(const fs::path& path) {
  std::ifstream in(path);
  if (!in) fail(path.string(), "cannot be read");
  Case c;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string section, field, value;
    int component = 0;
    const std::string where = path.string() + ":" + std::to_string(n);
    if (line.rfind("controller ", 0) == 0) {
      words >> section >> c.controller;
      continue;
    }
    if (!(words >> section >> field >> component >> value)) fail(where, "expected `section field component value`");
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (end == value.c_str() || *end != '\0') fail(where, "not a number: " + value);
    if (!apply(c, section, field, component, v)) fail(where, "unknown field " + section + " " + field + "[" + std::to_string(component) + "]");
  }
  if (c.controller.empty()) fail(path.string(), "no `controller` line");
  return c;
}

std::unique_ptr<Controller> make_controller(const Case& c) {
  if (c.controller == "asmc_tde") return std::make_unique<AsmcTde>(c.sliding);
  if (c.controller == "smc_sac_model") return std::make_unique<SmcSac>(SmcSacReading::kModel, c.sliding);
  if (c.controller == "smc_sac_plain") return std::make_unique<SmcSac>(SmcSacReading::kPlain, c.sliding);
  if (c.controller == "tde_lqr") return std::make_unique<TdeLqr>(c.lqr);
  fail("controller", "unknown: " + c.controller);
}

// Writes every row of an array, as the binding's log holds them: the rows after a run that
// stopped early were never written and read NaN (doubles) or 0 (status codes) there too.
template <class T>
void write_array(const fs::path& dir, const char* name, std::vector<T>& v, std::int64_t rows, std::int64_t capacity) {
  const std::size_t per_row = v.size() / static_cast<std::size_t>(capacity);
  const T unwritten = std::is_floating_point_v<T> ? static_cast<T>(std::numeric_limits<double>::quiet_NaN()) : T{0};
  std::fill(v.begin() + static_cast<std::ptrdiff_t>(per_row * static_cast<std::size_t>(rows)), v.end(), unwritten);
  std::ofstream out(dir / (std::string(name) + ".bin"), std::ios::binary);
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(sizeof(T) * v.size()));
  if (!out) fail((dir / name).string(), "write failed");
}

// Runs one case and writes its arrays; the arrays of the ideal chain always, the sensing ones
// when the run logs them (as the binding does).
void run_case(const fs::path& case_file, const fs::path& out_root) {
  const Case c = read_case(case_file);
  std::unique_ptr<Controller> ctrl = make_controller(c);
  const std::int64_t n = c.sim.num_samples(ctrl->period());
  SimulationLog log(n);
  LogView view = log.view();
  const bool sensing = c.sim.estimated() || !c.sim.actuator.ideal();
  if (!sensing)
    view.reading = view.q_est = view.qd_est = view.applied = view.applied_report = nullptr, view.estimator_status = nullptr;
  const SimulationSummary sum = simulate(c.sim, *ctrl, view);
  const std::string stem = case_file.stem().string();
  const std::size_t sep = stem.find("__");
  const fs::path dir = out_root / stem.substr(0, sep) / stem.substr(sep + 2);
  fs::create_directories(dir);
  const std::int64_t rows = sum.samples;
  write_array(dir, "t", log.t, rows, n);
  write_array(dir, "q", log.q, rows, n);
  write_array(dir, "qd", log.qd, rows, n);
  write_array(dir, "q_ref", log.q_ref, rows, n);
  write_array(dir, "qd_ref", log.qd_ref, rows, n);
  write_array(dir, "qdd_ref", log.qdd_ref, rows, n);
  write_array(dir, "force", log.force, rows, n);
  write_array(dir, "s", log.s, rows, n);
  write_array(dir, "e", log.e, rows, n);
  write_array(dir, "f_hat", log.f_hat, rows, n);
  write_array(dir, "disturbance", log.disturbance, rows, n);
  write_array(dir, "qdd", log.qdd, rows, n);
  write_array(dir, "status", log.status, rows, n);
  write_array(dir, "fault", log.fault, rows, n);
  if (sensing) {
    write_array(dir, "reading", log.reading, rows, n);
    write_array(dir, "q_est", log.q_est, rows, n);
    write_array(dir, "qd_est", log.qd_est, rows, n);
    write_array(dir, "applied", log.applied, rows, n);
    write_array(dir, "estimator_status", log.estimator_status, rows, n);
    write_array(dir, "applied_report", log.applied_report, rows, n);
  }
  std::cout << stem << ": " << to_string(sum.status) << ", " << rows << " samples" << (sum.reason[0] ? ", " : "") << sum.reason << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: antisway_golden_log CASES_DIR OUT_DIR\n";
    return 2;
  }
  try {
    fs::remove_all(argv[2]);
    std::vector<fs::path> cases;
    for (const auto& e : fs::directory_iterator(argv[1]))
      if (e.path().extension() == ".case") cases.push_back(e.path());
    std::sort(cases.begin(), cases.end());
    if (cases.empty()) fail(argv[1], "no .case files");
    for (const fs::path& p : cases) run_case(p, argv[2]);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "antisway_golden_log: " << e.what() << "\n";
    return 2;
  }
}
