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
#include "antisway/control/estimator.hpp"
#include "antisway/control/input_shaper.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/control/online_reference.hpp"
#include "antisway/model/disturbance.hpp"
#include "antisway/model/integrator.hpp"
#include "antisway/rt/realtime_loop.hpp"
#include "antisway/sim/simulation.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "test_support.hpp"

namespace antisway {
namespace {
using namespace antisway::test;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Case {
  const char* what;
  std::function<ConfigStatus()> check;
  std::vector<const char*> must_mention;  // field name, value, range
};

SimulationConfig sim() {
  SimulationConfig c;
  c.reference.moves = {paper_move()};
  c.duration = 1.0;
  return c;
}

std::vector<Case> cases() {
  std::vector<Case> v;
  auto param = [&v](const char* field, double CraneParams::*m, double bad, const char* range) {
    v.push_back({field, [m, bad] { CraneParams p; p.*m = bad; return p.validate(); }, {field, range}});
  };
  param("m2", &CraneParams::m2, 0.0, "(0, 1e+06]");
  param("l1", &CraneParams::l1, -1.0, "(0, 1000]");
  param("g", &CraneParams::g, kNaN, "(0, 100]");
  param("eps_x", &CraneParams::eps_x, 0.0, "(0, 1000]");
  param("d_3", &CraneParams::d_3, -0.1, "[0, 1e+07]");
  param("k_ry", &CraneParams::k_ry, kInf, "[0, 1e+07]");
  v.push_back({"Gamma", [] { SlidingModeConfig c; c.Gamma[1] = 0.0; return c.validate(); }, {"Gamma[1]", "> 0", "got 0"}});
  v.push_back({"M_const", [] { SlidingModeConfig c; c.M_const[0] = -0.7; return c.validate(); }, {"M_const[0]", "> 0", "-0.7"}});
  v.push_back({"Lambda", [] { SlidingModeConfig c; c.Lambda[0] = kNaN; return c.validate(); }, {"Lambda[0]", "> 0"}});
  v.push_back({"K", [] { SlidingModeConfig c; c.K[1] = kInf; return c.validate(); }, {"K[1]", "finite"}});
  v.push_back({"T", [] { SlidingModeConfig c; c.T = 0.0; return c.validate(); }, {"T", "[1e-05, 1]"}});
  v.push_back({"boundary_layer", [] { SlidingModeConfig c; c.boundary_layer[0] = 0.0; return c.validate(); }, {"boundary_layer[0]", "> 0"}});
  v.push_back({"max_force", [] { SlidingModeConfig c; c.limit.max_force[1] = -5.0; return c.validate(); }, {"max_force[1]", "> 0", "-5"}});
  v.push_back({"max_abs_angle", [] { SlidingModeConfig c; c.faults.max_abs_angle = 2.0; return c.validate(); }, {"max_abs_angle", "(0, 1.5707963267948966)", "2"}});
  v.push_back({"max_hold_samples", [] { SlidingModeConfig c; c.faults.max_hold_samples = -1; return c.validate(); }, {"max_hold_samples", "an integer in [0, 1000000]", "-1"}});
  v.push_back({"reference duration", [] { QuinticReference r; r.duration[0] = 0.0; return r.validate(); }, {"duration[0]", "> 0"}});
  v.push_back({"reference limits", [] { ReferenceLimits l; l.max_jerk[1] = -1.0; return l.validate(); }, {"max_jerk[1]", "> 0", "inf allowed"}});
  v.push_back({"move duration", [] {
                 SimulationConfig c = sim();
                 c.reference.moves = {paper_move()};
                 c.reference.moves[0].duration[0] = 0.0;
                 return c.validate();
               }, {"reference.moves[0].duration[0]", "> 0"}});  v.push_back({"nominal params", [] { SlidingModeConfig c; c.nominal.l2 = 0.0; return c.validate(); }, {"l2", "(0, 1000]"}});
  v.push_back({"TdeLqr Q", [] { TdeLqrConfig c; c.Q[2] = 0.0; return c.validate(); }, {"Q[2]", "> 0"}});
  v.push_back({"TdeLqr R", [] { TdeLqrConfig c; c.R = -1.0; return c.validate(); }, {"R", "> 0", "-1"}});
  v.push_back({"duration", [] { SimulationConfig c = sim(); c.duration = 0.0; return c.validate(); }, {"duration", "> 0"}});
  v.push_back({"substeps", [] { SimulationConfig c = sim(); c.substeps = 0; return c.validate(); }, {"substeps", "[1, 10000]", "0"}});
  v.push_back({"initial state", [] { SimulationConfig c = sim(); c.initial.q[3] = kNaN; return c.validate(); }, {"initial", "finite"}});
  v.push_back({"initial angle", [] { SimulationConfig c = sim(); c.initial.q[2] = 1.6; return c.validate(); }, {"initial.q[th1]", "divergence_angle"}});
  v.push_back({"noise stddev", [] { return Disturbance::white_noise(-Vec6::Ones(), 1).validate(); }, {"stddev[0]", ">= 0"}});
  v.push_back({"harmonic amplitude", [] {
                 Vec6 a = Vec6::Ones();
                 a[4] = kInf;
                 return Disturbance::harmonic(a, Vec6::Ones(), Vec6::Zero()).validate();
               }, {"amplitude[4]", "finite"}});
  v.push_back({"table times", [] { return Disturbance::table({0.0, 0.0}, std::vector<double>(12, 0.0)).validate(); }, {"times", "increasing"}});
  v.push_back({"table values", [] { return Disturbance::table({0.0, 1.0}, std::vector<double>(11, 0.0)).validate(); }, {"values", "6 values per time (12), got 11"}});
  v.push_back({"run length", [] {
                 SimulationConfig c = sim();
                 c.duration = 1e6;
                 AsmcTde a;
                 SimulationLog log(10);
                 return check_simulation(c, a, log.view());
               }, {"duration", "control periods", "1e+06"}});
  v.push_back({"log capacity", [] {
                 SimulationConfig c = sim();
                 AsmcTde a;
                 SimulationLog log(10);
                 return check_simulation(c, a, log.view());
               }, {"capacity", "10"}});
  v.push_back({"rt period", [] { RealtimeLoopConfig c; c.period_s = 0.0; return c.validate(); }, {"period_s"}});
  v.push_back({"rt priority", [] { RealtimeLoopConfig c; c.fifo_priority = 120; return c.validate(); }, {"fifo_priority", "[0, 99]", "120"}});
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

TEST(Validation, ViolationsAreStructured) {
  SlidingModeConfig c;
  c.M_const[1] = -0.5;
  const ConfigStatus st = c.validate();
  EXPECT_EQ(st.owner, "SlidingModeConfig");
  EXPECT_EQ(st.field, "M_const[1]");
  EXPECT_EQ(st.value, -0.5);
  EXPECT_EQ(st.rule, "> 0 and finite");
  EXPECT_EQ(st.message, "SlidingModeConfig.M_const[1] must be > 0 and finite (got -0.5)");
  try {
    AsmcTde a(c);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.status().field, "M_const[1]");
    EXPECT_EQ(std::string(e.what()), st.message);
  }
}

// Every field of every table: its default is valid, a value exactly on a closed finite bound is
// accepted, and a value just outside a finite bound (or NaN, unless NaN means "derive it") is
// refused naming that field.
// Derived from the tables, so a new field cannot be missed.
template <class Owner>
void expect_every_field_checked(Owner defaults) {
  const FieldTable<Owner>& t = fields<Owner>();
  EXPECT_TRUE(check_fields(defaults).ok()) << t.owner;
  for (const Field<Owner>& f : t.fields)
    for (int i = 0; i < f.size; ++i) {
      if (f.kind != FieldKind::kFlag && f.kind != FieldKind::kChoice)
        for (const double edge : {f.range.lo_closed ? f.range.lo : kNaN, f.range.hi_closed ? f.range.hi : kNaN}) {
          if (!std::isfinite(edge)) continue;
          Owner o = defaults;
          f.set(o, i, edge);
          EXPECT_TRUE(check_fields(o).ok()) << t.owner << "." << f.name << "[" << i << "] = " << edge
                                            << " (on its closed bound): " << check_fields(o).message;
        }
      std::vector<double> bad;
      if (f.range.allow_nan) {  // NaN stands for "derive it" (Move.duration): accepted
        Owner o = defaults;
        f.set(o, i, kNaN);
        EXPECT_TRUE(check_fields(o).ok()) << t.owner << "." << f.name << "[" << i << "] = NaN";
      } else {
        bad.push_back(kNaN);
      }
      if (std::isfinite(f.range.lo)) bad.push_back(f.range.lo_closed ? std::nextafter(f.range.lo, -kInf) : f.range.lo);
      if (std::isfinite(f.range.hi)) bad.push_back(f.range.hi_closed ? std::nextafter(f.range.hi, kInf) : f.range.hi);
      if (f.kind == FieldKind::kReal && !f.range.allow_inf) bad.push_back(kInf);
      for (double v : bad) {
        if (f.kind != FieldKind::kReal && !std::isfinite(v)) continue;  // an int cannot hold NaN
        if (f.kind != FieldKind::kReal) v = v < f.range.lo ? f.range.lo - 1 : f.range.hi + 1;
        if (f.kind == FieldKind::kFlag || f.kind == FieldKind::kChoice) continue;  // the type holds only valid values
        Owner o = defaults;
        f.set(o, i, v);
        const ConfigStatus st = check_fields(o);
        ASSERT_FALSE(st.ok()) << t.owner << "." << f.name << "[" << i << "] = " << v;
        EXPECT_EQ(st.owner, t.owner);
        EXPECT_EQ(st.field.rfind(f.name, 0), 0u) << st.field;
      }
    }
}

TEST(Validation, EveryFieldOfEveryTableIsChecked) {
  expect_every_field_checked(CraneParams{});
  expect_every_field_checked(FaultPolicy{});
  expect_every_field_checked(ActuatorLimit{});
  expect_every_field_checked(SlidingModeConfig{});
  expect_every_field_checked(TdeLqrConfig{});
  expect_every_field_checked(ReferenceLimits{});
  expect_every_field_checked(SimulationConfig{});
  expect_every_field_checked(RealtimeLoopConfig{});
  expect_every_field_checked(ShaperConfig{});
  expect_every_field_checked(ShapedPdConfig{});
  expect_every_field_checked(SensorConfig{});
  expect_every_field_checked(ActuatorConfig{});
  expect_every_field_checked(EstimatorConfig{});
  expect_every_field_checked(Move{});
  expect_every_field_checked(State{});
}

TEST(Validation, ConstructorsThrowBeforeAnythingRuns) {
  SlidingModeConfig bad;
  bad.K[0] = -1.0;
  EXPECT_THROW(AsmcTde{bad}, ConfigError);
  EXPECT_THROW(SmcSac(SmcSacReading::kModel, bad), ConfigError);
  TdeLqrConfig bad_lqr;
  bad_lqr.nominal.m1 = 0.0;
  EXPECT_THROW(TdeLqr{bad_lqr}, ConfigError);
  SimulationConfig cfg = sim();
  cfg.duration = -1.0;
  AsmcTde ok;
  SimulationLog log(10);
  EXPECT_THROW(simulate(cfg, ok, log.view()), ConfigError);
  CraneParams p;
  p.M1 = kNaN;
  EXPECT_THROW(Plant(p, State{}), ConfigError);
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
    SimulationLog log(c.num_samples(kPeriod));
    const SimulationSummary s = simulate(c, a, log.view());
    EXPECT_GT(s.samples, 0);
    if (s.status != SimulationStatus::kCompleted) EXPECT_GT(std::string(s.reason).size(), 10u);
    for (std::int64_t k = 0; k < s.samples; ++k) ASSERT_TRUE(std::isfinite(log.force[2 * k]) && std::isfinite(log.q[6 * k]));
  }
}

}  // namespace
}  // namespace antisway
