// Every configuration entry point of the C++ layer refuses bad input before anything runs, with a
// message that names the field, the value and the allowed range. One table, one row per case;
// docs/reliability.md lists the same cases.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/model/disturbance.hpp"
#include "antisway/model/integrator.hpp"
#include "antisway/rt/realtime_loop.hpp"
#include "antisway/sim/simulation.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"

namespace antisway {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Case {
  const char* what;
  std::function<ConfigStatus()> check;
  std::vector<const char*> must_mention;  // field name, value, range
};

SimulationConfig sim() {
  SimulationConfig c;
  c.duration = 1.0;
  return c;
}

std::vector<Case> cases() {
  std::vector<Case> v;
  auto param = [&v](const char* field, double CraneParams::*m, double bad, const char* range) {
    v.push_back({field, [m, bad] { CraneParams p; p.*m = bad; return p.validate(); }, {field, range}});
  };
  param("m2", &CraneParams::m2, 0.0, "> 0");
  param("l1", &CraneParams::l1, -1.0, "> 0");
  param("g", &CraneParams::g, kNaN, "> 0");
  param("eps_x", &CraneParams::eps_x, 0.0, "> 0");
  param("d_3", &CraneParams::d_3, -0.1, ">= 0");
  param("k_ry", &CraneParams::k_ry, kInf, ">= 0");
  v.push_back({"Gamma", [] { SlidingModeConfig c; c.Gamma[1] = 0.0; return c.validate(); }, {"Gamma[1]", "> 0", "got 0"}});
  v.push_back({"M_const", [] { SlidingModeConfig c; c.M_const[0] = -0.7; return c.validate(); }, {"M_const[0]", "> 0", "-0.7"}});
  v.push_back({"Lambda", [] { SlidingModeConfig c; c.Lambda[0] = kNaN; return c.validate(); }, {"Lambda[0]", "> 0"}});
  v.push_back({"K", [] { SlidingModeConfig c; c.K[1] = kInf; return c.validate(); }, {"K[1]", "finite"}});
  v.push_back({"T", [] { SlidingModeConfig c; c.T = 0.0; return c.validate(); }, {"T", "> 0"}});
  v.push_back({"boundary_layer", [] { SlidingModeConfig c; c.boundary_layer[0] = 0.0; return c.validate(); }, {"boundary_layer[0]", "> 0"}});
  v.push_back({"max_force", [] { SlidingModeConfig c; c.limit.max_force[1] = -5.0; return c.validate(); }, {"max_force[1]", "> 0", "-5"}});
  v.push_back({"max_abs_angle", [] { SlidingModeConfig c; c.faults.max_abs_angle = 2.0; return c.validate(); }, {"max_abs_angle", "pi/2", "2"}});
  v.push_back({"max_hold_samples", [] { SlidingModeConfig c; c.faults.max_hold_samples = -1; return c.validate(); }, {"max_hold_samples", "[0, 1000000]", "-1"}});
  v.push_back({"reference duration", [] { SlidingModeConfig c; c.reference.duration[0] = 0.0; return c.validate(); }, {"T_x", "> 0"}});
  v.push_back({"nominal params", [] { SlidingModeConfig c; c.nominal.l2 = 0.0; return c.validate(); }, {"l2", "> 0"}});
  v.push_back({"TdeLqr Q", [] { TdeLqrConfig c; c.Q[2] = 0.0; return c.validate(); }, {"Q[2]", "> 0"}});
  v.push_back({"TdeLqr R", [] { TdeLqrConfig c; c.R = -1.0; return c.validate(); }, {"R", "> 0", "-1"}});
  v.push_back({"duration", [] { SimulationConfig c = sim(); c.duration = 0.0; return c.validate(); }, {"duration", "> 0"}});
  v.push_back({"sim T", [] { SimulationConfig c = sim(); c.T = -0.002; return c.validate(); }, {"T", "> 0"}});
  v.push_back({"substeps", [] { SimulationConfig c = sim(); c.substeps = 0; return c.validate(); }, {"substeps", "[1, 100000]", "0"}});
  v.push_back({"initial state", [] { SimulationConfig c = sim(); c.initial.q[3] = kNaN; return c.validate(); }, {"initial", "finite"}});
  v.push_back({"initial angle", [] { SimulationConfig c = sim(); c.initial.q[2] = 1.6; return c.validate(); }, {"initial angles", "divergence_angle"}});
  v.push_back({"noise hold", [] {
                 SimulationConfig c = sim();
                 c.disturbance = Disturbance::white_noise(Vec6::Ones(), 1, 0.001);
                 return c.validate();
               }, {"hold_period", "T"}});
  v.push_back({"noise stddev", [] { return Disturbance::white_noise(-Vec6::Ones(), 1, 0.002).validate(); }, {"stddev[0]", ">= 0"}});
  v.push_back({"harmonic amplitude", [] {
                 Vec6 a = Vec6::Ones();
                 a[4] = kInf;
                 return Disturbance::harmonic(a, Vec6::Ones(), Vec6::Zero()).validate();
               }, {"amplitude[4]", "finite"}});
  v.push_back({"table times", [] { return Disturbance::table({0.0, 0.0}, std::vector<double>(12, 0.0)).validate(); }, {"times", "increasing"}});
  v.push_back({"table values", [] { return Disturbance::table({0.0, 1.0}, std::vector<double>(11, 0.0)).validate(); }, {"values", "6 values", "11"}});
  v.push_back({"controller period", [] {
                 SimulationConfig c = sim();
                 c.T = 0.001;
                 AsmcTde a;
                 SimulationLog log(c.num_samples());
                 return check_simulation(c, a, log.view());
               }, {"T", "controller's period"}});
  v.push_back({"log capacity", [] {
                 SimulationConfig c = sim();
                 AsmcTde a;
                 SimulationLog log(10);
                 return check_simulation(c, a, log.view());
               }, {"capacity", "10"}});
  v.push_back({"rt period", [] { RealtimeLoopConfig c; c.period_s = 0.0; return c.validate(); }, {"period_s"}});
  v.push_back({"rt priority", [] { RealtimeLoopConfig c; c.fifo_priority = 120; return c.validate(); }, {"fifo_priority", "[1, 99]", "120"}});
  return v;
}

TEST(Validation, EveryEntryPointNamesFieldValueAndRange) {
  for (const Case& c : cases()) {
    const ConfigStatus st = c.check();
    ASSERT_FALSE(st.ok()) << c.what << " was accepted";
    for (const char* needle : c.must_mention)
      EXPECT_NE(st.message.find(needle), std::string::npos) << c.what << ": '" << st.message << "' lacks '" << needle << "'";
  }
}

TEST(Validation, ConstructorsThrowBeforeAnythingRuns) {
  SlidingModeConfig bad;
  bad.K[0] = -1.0;
  EXPECT_THROW(AsmcTde{bad}, std::invalid_argument);
  EXPECT_THROW(SmcSac(SmcSacReading::kModel, bad), std::invalid_argument);
  TdeLqrConfig bad_lqr;
  bad_lqr.nominal.m1 = 0.0;
  EXPECT_THROW(TdeLqr{bad_lqr}, std::invalid_argument);
  SimulationConfig cfg = sim();
  cfg.duration = -1.0;
  AsmcTde ok;
  SimulationLog log(10);
  EXPECT_THROW(simulate(cfg, ok, log.view()), std::invalid_argument);
  CraneParams p;
  p.M1 = kNaN;
  EXPECT_THROW(Plant(p, State{}), std::invalid_argument);
}

TEST(Validation, AbsurdButValidParametersRunOrStopWithAReason) {
  // A 1e-6 kg hook and a 100 m cable are valid parameters: the run must end (complete or stop
  // with a reason), never hang or produce a silent NaN.
  for (const auto& tweak : std::vector<std::function<void(CraneParams&)>>{
           [](CraneParams& p) { p.m1 = 1e-6; }, [](CraneParams& p) { p.l1 = 100.0; },
           [](CraneParams& p) { p.m2 = 1e4; }, [](CraneParams& p) { p.l2 = 1e-4; }}) {
    SimulationConfig c = sim();
    c.duration = 5.0;
    tweak(c.plant);
    c.initial.q << 0, 0, 0.052, 0.052, 0.052, 0.052;
    AsmcTde a;
    SimulationLog log(c.num_samples());
    const SimulationSummary s = simulate(c, a, log.view());
    EXPECT_GT(s.samples, 0);
    if (s.status != SimulationStatus::kCompleted) EXPECT_GT(std::string(s.reason).size(), 10u);
    for (std::int64_t k = 0; k < s.samples; ++k) ASSERT_TRUE(std::isfinite(log.force[2 * k]) && std::isfinite(log.q[6 * k]));
  }
}

}  // namespace
}  // namespace antisway
