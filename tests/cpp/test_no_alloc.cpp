// Allocation-free proof of the real-time path.
//
// The counter of tests/cpp/alloc_counter.hpp (operator new / delete replaced and, on glibc without
// a sanitizer, the C allocation functions interposed: alloc_counter.cpp) counts heap allocations around
// 10^5 update() calls of each controller (realistic inputs replayed from a closed-loop run,
// with invalid samples and actuator saturation mixed in) and around the simulation loop.
//
// Observed in this build (printed by the tests as "[ alloc ]" lines): 0 allocations in every
// controller loop, 0 between the first and the last update() of a simulation, and the same
// count for a 1 s and a 10 s simulate() call (0 with the default disturbance).
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "alloc_counter.hpp"
#include "antisway/control/asmc_tde.hpp"
#include "antisway/model/disturbance.hpp"
#include "antisway/model/dynamics.hpp"
#include "antisway/model/integrator.hpp"
#include "antisway/model/noise.hpp"
#include "antisway/sim/simulation.hpp"
#include "antisway/control/smc_sac.hpp"
#include "antisway/control/tde_lqr.hpp"
#include "antisway/control/shaped.hpp"
#include "antisway/control/tde.hpp"
#include "antisway/control/reference.hpp"
#include "test_support.hpp"


// ---------------------------------------------------------------- the tests

namespace antisway {
namespace {

using test_support::AllocationCounter;
using namespace antisway::test;

// Keeps results observable so that nothing under test is optimised away.
volatile double g_sink = 0.0;

struct alignas(64) OverAligned {
  double v[8];
};

TEST(AllocationCounter, CountsEveryOperatorNewVariant) {
  AllocationCounter count;
  {
    std::vector<int> v(100, 1);
    g_sink = v[50];
  }
  EXPECT_EQ(count.new_calls(), 1u);
  count.restart();
  int* a = new int[17];
  a[3] = 4;
  g_sink = a[3];
  delete[] a;
  EXPECT_EQ(count.new_calls(), 1u);
  count.restart();
  double* b = new (std::nothrow) double(2.5);
  g_sink = *b;
  delete b;
  EXPECT_EQ(count.new_calls(), 1u);
  count.restart();
  auto* c = new OverAligned();  // aligned new (alignment 64 > the default 16)
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(c) % 64u, 0u);
  c->v[0] = 1.0;
  g_sink = c->v[0];
  delete c;
  auto* d = new (std::nothrow) OverAligned[3];
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(d) % 64u, 0u);
  d[2].v[7] = 3.0;
  g_sink = d[2].v[7];
  delete[] d;
  EXPECT_EQ(count.new_calls(), 2u);
  count.restart();
  {
    std::string s(200, 'x');  // beyond the small-string buffer
    g_sink = s[100];
  }
  EXPECT_GE(count.count(), 1u);
}

TEST(AllocationCounter, CountsMallocAndEigenDynamicMatrices) {
  if (!test_support::malloc_counting_enabled())
    GTEST_SKIP() << "C allocation functions are not interposed here (sanitizer or non-glibc build)";
  AllocationCounter count;
  void* volatile p = std::malloc(64);
  std::free(p);
  EXPECT_EQ(count.c_calls(), 1u);
  count.restart();
  {
    Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(100, 0.0, 1.0);  // Eigen allocates via std::malloc
    g_sink = v.sum();
  }
  EXPECT_GE(count.c_calls(), 1u);
  EXPECT_EQ(count.new_calls(), 0u);
}

// A closed-loop recording (ASMC-TDE, Table 1 harmonic disturbance, 3 deg initial swing) whose
// measurements are replayed to the controllers under test.
struct Recording {
  std::vector<Measurement> samples;
};

const Recording& recording() {
  static const Recording rec = [] {
    SimulationConfig cfg;
    cfg.reference.moves = {paper_move()};
    cfg.duration = 10.0;
    cfg.initial.q << 0.0, 0.0, 0.052, 0.052, 0.052, 0.052;
    cfg.disturbance = Disturbance::paper_harmonic();
    SimulationLog log(cfg.num_samples(kPeriod));
    AsmcTde asmc;
    const SimulationSummary sum = simulate(cfg, asmc, log.view());
    Recording r;
    r.samples.resize(static_cast<std::size_t>(sum.samples));
    for (std::int64_t k = 0; k < sum.samples; ++k)
      for (int i = 0; i < 6; ++i) {
        r.samples[static_cast<std::size_t>(k)].q[i] = log.q[static_cast<std::size_t>(6 * k + i)];
        r.samples[static_cast<std::size_t>(k)].qd[i] = log.qd[static_cast<std::size_t>(6 * k + i)];
      }
    return r;
  }();
  return rec;
}

constexpr int kUpdates = 100000;

// Runs kUpdates updates: the recording replayed (time keeps increasing), with an invalid sample
// of every kind now and then (NaN, Inf, 1e300, time going back, repeated time), a run of
// invalid samples long enough to latch the fault followed by reset(), so that every branch of
// the fault policy is exercised inside the counted region. Returns the allocations counted.
std::uint64_t count_update_allocations(Controller& c, std::int64_t* status_histogram) {
  const Recording& rec = recording();
  const std::size_t n = rec.samples.size();
  const double T = c.period();
  ControlOutput out;
  double acc = 0.0;
  double last_valid_t = -1.0;
  c.reset();
  AllocationCounter count;
  for (int k = 0; k < kUpdates; ++k) {
    Measurement m = rec.samples[static_cast<std::size_t>(k) % n];
    double t = T * k;
    switch (k % 997) {
      case 100: m.q[kTh2] = std::numeric_limits<double>::quiet_NaN(); break;
      case 200: m.qd[kX] = std::numeric_limits<double>::infinity(); break;
      case 300: m.q[kY] = 1e300; break;
      case 400: t = last_valid_t - T; break;   // time going backwards
      case 500: t = last_valid_t; break;       // repeated time
      case 600: t = std::numeric_limits<double>::quiet_NaN(); break;
      default: break;
    }
    // A burst of 8 invalid samples latches the fault (max_hold_samples = 5); then reset().
    if (k % 20011 >= 1000 && k % 20011 < 1008) m.qd[kTh1] = std::numeric_limits<double>::quiet_NaN();
    if (k % 20011 == 1008) c.reset();
    const ControlStatus st = c.update(m, paper_ref(t), t, out);
    ++status_histogram[static_cast<int>(st)];
    if (st == ControlStatus::kOk || st == ControlStatus::kSaturated) last_valid_t = t;
    acc += out.force[0] + out.force[1];
  }
  const std::uint64_t allocations = count.count();
  g_sink = acc;
  return allocations;
}

void expect_update_allocation_free(Controller& c) {
  std::int64_t hist[4] = {0, 0, 0, 0};
  const std::uint64_t allocations = count_update_allocations(c, hist);
  std::printf("[ alloc ] %s: %d update() calls (ok %lld, saturated %lld, holding %lld, fault %lld): %llu allocations\n",
              c.name(), kUpdates, static_cast<long long>(hist[0]), static_cast<long long>(hist[1]),
              static_cast<long long>(hist[2]), static_cast<long long>(hist[3]),
              static_cast<unsigned long long>(allocations));
  EXPECT_EQ(allocations, 0u) << c.name();
  // The mix really visited the fault branches.
  EXPECT_GT(hist[static_cast<int>(ControlStatus::kHoldingForce)], 100);
  EXPECT_GT(hist[static_cast<int>(ControlStatus::kFault)], 5);
}

SlidingModeConfig with_limit(SlidingModeConfig c) {
  c.limit.max_force = Vec2(15.0, 15.0);  // low enough to saturate now and then
  return c;
}

TEST(NoAlloc, AsmcTdeUpdate) {
  AsmcTde c(with_limit(asmc_tde_defaults()));
  expect_update_allocation_free(c);
  SlidingModeConfig sat = asmc_tde_defaults();
  sat.switching = Switching::kSaturation;
  sat.acceleration = AccelerationEstimate::kPositionSecondDifference;
  AsmcTde c2(sat);
  expect_update_allocation_free(c2);
}

TEST(NoAlloc, SmcSacModelUpdate) {
  SmcSac c(SmcSacReading::kModel, with_limit(smc_sac_defaults()));
  expect_update_allocation_free(c);
}

TEST(NoAlloc, SmcSacPlainUpdate) {
  SmcSac c(SmcSacReading::kPlain, with_limit(smc_sac_defaults()));
  expect_update_allocation_free(c);
}

TEST(NoAlloc, TdeLqrUpdate) {
  // The gains are computed (with allocation) in the constructor; update() must not allocate.
  TdeLqr c;
  expect_update_allocation_free(c);
}

TEST(NoAlloc, ShapedControllersUpdate) {
  // The shaper's ring buffer is sized in the constructor; update() only writes into it.
  for (ShaperKind k : {ShaperKind::kZv, ShaperKind::kZvd, ShaperKind::kEi}) {
    ShapedPdConfig cfg;
    cfg.shaper.kind = k;
    cfg.limit.max_force = Vec2(40.0, 40.0);
    ShapedPd pd(cfg);
    expect_update_allocation_free(pd);
    ShaperConfig sh;
    sh.kind = k;
    ShapedAsmcTde tde(with_limit(asmc_tde_defaults()), sh);
    expect_update_allocation_free(tde);
  }
}

TEST(NoAlloc, BuildingBlocksOfTheLoop) {
  const CraneParams p;
  const QuinticReference ref;
  const Disturbance dist[] = {Disturbance::none(), Disturbance::paper_harmonic(),
                              Disturbance::white_noise(Vec6::Constant(0.3), 7),
                              Disturbance::table({0.0, 1.0, 2.0}, std::vector<double>(18, 0.5))};
  TdeBuffer tde(0.002, AccelerationEstimate::kPositionSecondDifference);
  const Recording& rec = recording();
  State s;
  s.q[kTh1] = 0.1;
  double acc = 0.0;
  AllocationCounter count;
  for (int k = 0; k < 20000; ++k) {
    const double t = 0.002 * k;
    const Measurement& m = rec.samples[static_cast<std::size_t>(k) % rec.samples.size()];
    const ReferenceSample r = ref.sample(t);
    Vec6 d = Vec6::Zero();
    for (const Disturbance& di : dist) d += di.at(t, k);
    const Vec6 qdd = tde.estimate(m);
    if (k % 50 == 7) tde.skip();
    else tde.commit(m, Vec2(1.0, -1.0));
    DynamicsTerms terms;
    compute_terms(p, m.q, m.qd, terms);
    Vec6 a;
    forward_dynamics(p, m.q, m.qd, Vec2(1.0, 2.0), d, a);
    rk4_step(p, s, 5e-4, Vec2(0.5, 0.5), d);
    acc += r.pos[0] + qdd[0] + terms.M(0, 0) + a[0] + s.q[0] + noise::gaussian(3, static_cast<std::uint64_t>(k)) +
           noise::portable_log(1.0 + k);
  }
  const std::uint64_t allocations = count.count();
  g_sink = acc;
  std::printf("[ alloc ] reference, 4 disturbances, TDE buffer, dynamics, RK4, noise x 20000: %llu allocations\n",
              static_cast<unsigned long long>(allocations));
  EXPECT_EQ(allocations, 0u);
}

// Wraps a controller and counts every allocation made between its first and its last update():
// in simulate() that is the whole loop body (logging, disturbance, RK4 substeps and the wrapped
// controller), k = 0 .. n-1.
class CountingController final : public Controller {
 public:
  explicit CountingController(Controller& inner) : inner_(inner) {}
  ControlStatus update(const Measurement& m, const ReferenceSample& r, double time, ControlOutput& out) noexcept override {
    if (!started_) {
      counter_.restart();
      started_ = true;
    }
    const ControlStatus st = inner_.update(m, r, time, out);
    last_ = counter_.count();  // read after the update, so the last update is included too
    ++updates_;
    return st;
  }
  void reset() noexcept override {
    inner_.reset();
    started_ = false;
    last_ = 0;
    updates_ = 0;
  }
  double period() const noexcept override { return inner_.period(); }
  const char* name() const noexcept override { return inner_.name(); }
  std::uint64_t allocations() const noexcept { return last_; }
  std::int64_t updates() const noexcept { return updates_; }

 private:
  Controller& inner_;
  AllocationCounter counter_;
  bool started_ = false;
  std::uint64_t last_ = 0;
  std::int64_t updates_ = 0;
};

SimulationConfig loop_config(double duration, const Disturbance& d) {
  SimulationConfig cfg;
  cfg.reference.moves = {paper_move()};
  cfg.duration = duration;
  cfg.initial.q << 0.0, 0.0, 0.052, 0.052, 0.052, 0.052;
  cfg.disturbance = d;
  return cfg;
}

TEST(NoAlloc, SimulationInnerLoopAllocatesNothing) {
  const Disturbance dists[] = {Disturbance::none(), Disturbance::paper_harmonic(),
                               Disturbance::white_noise(Vec6::Constant(0.5), 11)};
  for (const Disturbance& d : dists) {
    AsmcTde asmc;
    SmcSac model(SmcSacReading::kModel), plain(SmcSacReading::kPlain);
    Controller* inner[] = {&asmc, &model, &plain};
    for (Controller* c : inner) {
      const SimulationConfig cfg = loop_config(5.0, d);
      SimulationLog log(cfg.num_samples(kPeriod));
      CountingController counting(*c);
      const SimulationSummary sum = simulate(cfg, counting, log.view());
      ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
      EXPECT_EQ(counting.updates(), cfg.num_samples(kPeriod));
      std::printf("[ alloc ] simulate() 5 s, %s, disturbance kind %d: %llu allocations in the loop (%lld samples)\n",
                  c->name(), static_cast<int>(d.kind), static_cast<unsigned long long>(counting.allocations()),
                  static_cast<long long>(counting.updates()));
      EXPECT_EQ(counting.allocations(), 0u) << c->name();
    }
  }
}

TEST(NoAlloc, SimulateAllocationCountIndependentOfDuration) {
  // simulate() validates the configuration before its loop (std::string messages are only built
  // on failure); whatever that costs, it does not grow with the number of samples. The field
  // tables are built once per process on first use: that happens here, before counting.
  ASSERT_TRUE(loop_config(1.0, Disturbance::none()).validate().ok());
  const Disturbance dists[] = {Disturbance::none(), Disturbance::paper_harmonic(),
                               Disturbance::white_noise(Vec6::Constant(0.5), 11)};
  for (const Disturbance& d : dists) {
    std::uint64_t counts[2] = {0, 0};
    const double durations[2] = {1.0, 10.0};
    for (int i = 0; i < 2; ++i) {
      const SimulationConfig cfg = loop_config(durations[i], d);
      SimulationLog log(cfg.num_samples(kPeriod));
      AsmcTde asmc;
      AllocationCounter count;
      const SimulationSummary sum = simulate(cfg, asmc, log.view());
      counts[i] = count.count();
      ASSERT_EQ(sum.status, SimulationStatus::kCompleted) << sum.reason;
    }
    std::printf("[ alloc ] simulate() whole call, disturbance kind %d: 1 s -> %llu, 10 s -> %llu allocations\n",
                static_cast<int>(d.kind), static_cast<unsigned long long>(counts[0]),
                static_cast<unsigned long long>(counts[1]));
    EXPECT_EQ(counts[0], counts[1]);
  }
}

}  // namespace
}  // namespace antisway
