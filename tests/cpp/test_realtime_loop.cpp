// Fixed-rate host: configuration checks, pacing on the deadline grid, overrun accounting,
// histogram statistics, and polite refusal of privileges. No timing thresholds: the machine
// running the tests is shared, so only properties that hold however late the wake-ups are.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "antisway/control/online_reference.hpp"
#include "antisway/rt/mailbox.hpp"
#include "antisway/rt/realtime_loop.hpp"

namespace antisway {
namespace {

void expect_rejected(const RealtimeLoopConfig& c, const std::string& field) {
  const ConfigStatus st = c.validate();
  ASSERT_FALSE(st.ok()) << field;
  EXPECT_NE(st.message.find("RealtimeLoopConfig." + field), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("must be"), std::string::npos) << st.message;
  try {
    RealtimeLoop loop(c);
    ADD_FAILURE() << "constructor accepted an invalid " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), st.message);
  }
}

// The calling thread's scheduling policy, priority and CPU set.
struct ThreadState {
  int policy = -1, priority = -1;
  cpu_set_t cpus;
  bool same_scheduling(int p, int prio) const { return policy == p && priority == prio; }
  std::string scheduling() const { return "policy " + std::to_string(policy) + " priority " + std::to_string(priority); }
};
ThreadState this_thread_state() {
  ThreadState s;
  sched_param param{};
  pthread_getschedparam(pthread_self(), &s.policy, &param);
  s.priority = param.sched_priority;
  CPU_ZERO(&s.cpus);
  pthread_getaffinity_np(pthread_self(), sizeof s.cpus, &s.cpus);
  return s;
}

// VmLck of this process [KiB] (from /proc/self/status; -1 if unreadable).
long locked_kib() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return -1;
  char line[256];
  long kib = -1;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "VmLck: %ld kB", &kib) == 1) break;
  std::fclose(f);
  return kib;
}

void expect_ordered(const LoopStats& s) {
  for (double v : {s.latency_min_us, s.latency_mean_us, s.latency_p50_us, s.latency_p99_us, s.latency_max_us,
                   s.body_time_mean_us, s.body_time_p50_us, s.body_time_p99_us, s.body_time_max_us, s.elapsed_s}) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GE(v, 0.0);
  }
  EXPECT_LE(s.latency_min_us, s.latency_p50_us);
  EXPECT_LE(s.latency_p50_us, s.latency_p99_us);
  EXPECT_LE(s.latency_p99_us, s.latency_max_us);
  EXPECT_LE(s.latency_min_us, s.latency_mean_us);
  EXPECT_LE(s.latency_mean_us, s.latency_max_us);
  EXPECT_LE(s.body_time_p50_us, s.body_time_p99_us);
  EXPECT_LE(s.body_time_p99_us, s.body_time_max_us);
  EXPECT_LE(s.overruns, s.cycles);
  EXPECT_GE(s.missed_deadlines, s.overruns);
  // Every wake-up and every body lie between the first deadline and the end of the last body,
  // the span elapsed_s measures (1e-12: the two unit conversions' rounding).
  EXPECT_LE(s.latency_max_us, s.elapsed_s * 1e6 * (1.0 + 1e-12));
  EXPECT_LE(s.body_time_max_us, s.elapsed_s * 1e6 * (1.0 + 1e-12));
}

TEST(RealtimeLoop, DefaultConfigIsValid) {
  EXPECT_TRUE(RealtimeLoopConfig{}.validate().ok()) << RealtimeLoopConfig{}.validate().message;
}

TEST(RealtimeLoop, InvalidConfigNamesTheFieldAndRange) {
  RealtimeLoopConfig c;
  c.period_s = 0.0;
  expect_rejected(c, "period_s");
  c.period_s = std::nan("");
  expect_rejected(c, "period_s");
  c.period_s = 100.0;
  expect_rejected(c, "period_s");
  EXPECT_NE(c.validate().message.find("[1e-05, 10]"), std::string::npos) << c.validate().message;

  c = {};
  c.fifo_priority = 100;
  expect_rejected(c, "fifo_priority");
  EXPECT_NE(c.validate().message.find("[0, 99]"), std::string::npos);
  c.fifo_priority = -1;
  expect_rejected(c, "fifo_priority");

  c = {};
  c.cpu = -2;
  expect_rejected(c, "cpu");
  c.cpu = 4096;
  expect_rejected(c, "cpu");

  c = {};
  c.max_cycles = -1;
  expect_rejected(c, "max_cycles");

  c = {};
  c.latency_histogram_bins = 0;
  expect_rejected(c, "latency_histogram_bins");

  c = {};
  c.latency_bin_us = -1.0;
  expect_rejected(c, "latency_bin_us");
  c.latency_bin_us = std::numeric_limits<double>::infinity();
  expect_rejected(c, "latency_bin_us");
}

TEST(RealtimeLoop, RunsMaxCyclesOnTheDeadlineGrid) {
  RealtimeLoopConfig c;
  c.period_s = 0.001;
  c.max_cycles = 50;
  RealtimeLoop loop(c);
  std::vector<std::int64_t> cycles;
  std::vector<double> times;
  cycles.reserve(64);
  times.reserve(64);
  const auto called = std::chrono::steady_clock::now();
  const LoopStats s = loop.run([&](std::int64_t k, double t) {
    cycles.push_back(k);
    times.push_back(t);
    return true;
  });
  ASSERT_EQ(s.cycles, 50);
  ASSERT_EQ(cycles.size(), 50u);
  EXPECT_EQ(times.front(), 0.0);
  std::int64_t extra_slots = 0;
  for (std::size_t i = 0; i < cycles.size(); ++i) EXPECT_EQ(cycles[i], static_cast<std::int64_t>(i));
  for (std::size_t i = 1; i < times.size(); ++i) {
    // Every step is a whole number of periods; more than one only after an overrun.
    const double steps = (times[i] - times[i - 1]) / c.period_s;
    const double whole = std::round(steps);
    EXPECT_NEAR(steps, whole, 1e-9);
    EXPECT_GE(whole, 1.0);
    extra_slots += static_cast<std::int64_t>(whole) - 1;
    if (s.overruns == 0) EXPECT_NEAR(times[i] - times[i - 1], c.period_s, 1e-12);
  }
  // The last call's skipped deadlines are counted but never scheduled.
  EXPECT_LE(extra_slots, s.missed_deadlines);
  EXPECT_EQ(loop.latency().count(), 50);
  EXPECT_EQ(loop.body_time().count(), 50);
  expect_ordered(s);
  // The stats are the summaries of the two histograms, field by field.
  const LatencyHistogram::Summary lat = loop.latency().summary(), body = loop.body_time().summary();
  EXPECT_EQ(s.latency_min_us, lat.min_us);
  EXPECT_EQ(s.latency_mean_us, lat.mean_us);
  EXPECT_EQ(s.latency_p50_us, lat.p50_us);
  EXPECT_EQ(s.latency_p99_us, lat.p99_us);
  EXPECT_EQ(s.latency_max_us, lat.max_us);
  EXPECT_EQ(s.latency_overflow, lat.overflow);
  EXPECT_EQ(s.body_time_mean_us, body.mean_us);
  EXPECT_EQ(s.body_time_p50_us, body.p50_us);
  EXPECT_EQ(s.body_time_p99_us, body.p99_us);
  EXPECT_EQ(s.body_time_max_us, body.max_us);
  // The run lasted at least the 49 periods between the first and the last deadline, and no
  // longer than run() took on the same clock.
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - called;
  EXPECT_GE(s.elapsed_s, 49 * c.period_s);
  EXPECT_LE(s.elapsed_s, wall.count());
}

// The first deadline is one period after run() is called, never in the past: the first body
// starts no sooner than a period after the call (an absolute sleep never returns early).
TEST(RealtimeLoop, TheFirstBodyWaitsOnePeriod) {
  RealtimeLoopConfig c;
  c.period_s = 0.05;
  c.max_cycles = 1;
  RealtimeLoop loop(c);
  const auto called = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point first{};
  loop.run([&](std::int64_t, double) {
    first = std::chrono::steady_clock::now();
    return true;
  });
  EXPECT_GE(first - called, std::chrono::milliseconds(50));
}

TEST(RealtimeLoop, BodyReturningFalseStops) {
  RealtimeLoopConfig c;
  c.period_s = 0.001;  // max_cycles = 0: until the body says stop
  RealtimeLoop loop(c);
  int calls = 0;
  const LoopStats s = loop.run([&](std::int64_t k, double) {
    ++calls;
    return k < 9;
  });
  EXPECT_EQ(calls, 10);
  EXPECT_EQ(s.cycles, 10);
  expect_ordered(s);
}

TEST(RealtimeLoop, SlowBodyCountsOverrunsAndRephases) {
  RealtimeLoopConfig c;
  c.period_s = 0.001;
  c.max_cycles = 6;
  RealtimeLoop loop(c);
  std::vector<double> times;
  times.reserve(8);
  // Every body lasts 2.5 periods, so it always ends after the next deadline (sleeps never end early).
  const LoopStats s = loop.run([&](std::int64_t, double t) {
    times.push_back(t);
    std::this_thread::sleep_for(std::chrono::microseconds(2500));
    return true;
  });
  EXPECT_EQ(s.cycles, 6);
  EXPECT_EQ(s.overruns, 6);
  EXPECT_GE(s.missed_deadlines, 2 * 6);  // at least two deadlines pass during each body
  ASSERT_EQ(times.size(), 6u);
  for (std::size_t i = 1; i < times.size(); ++i) {
    const double steps = (times[i] - times[i - 1]) / c.period_s;
    EXPECT_NEAR(steps, std::round(steps), 1e-9);  // still on the grid
    EXPECT_GE(std::round(steps), 3.0);            // the missed deadlines were skipped
  }
  expect_ordered(s);
  EXPECT_GE(s.body_time_max_us, 2500.0);
}

// The body-time percentiles are those of the body times: 7 of every 10 bodies return at once,
// 3 sleep 3 ms, so the median is a fast body and the 99th percentile a slow one.
TEST(RealtimeLoop, BodyTimePercentilesSplitFastAndSlowBodies) {
  RealtimeLoopConfig c;
  c.period_s = 0.005;
  c.max_cycles = 20;
  RealtimeLoop loop(c);
  const LoopStats s = loop.run([&](std::int64_t n, double) {
    if (n % 10 >= 7) std::this_thread::sleep_for(std::chrono::microseconds(3000));
    return true;
  });
  ASSERT_EQ(s.cycles, 20);
  EXPECT_LT(s.body_time_p50_us, 1000.0);  // a body that returns at once (75th percentile: a slow one)
  EXPECT_GE(s.body_time_p99_us, 3000.0);
  EXPECT_GE(s.body_time_max_us, 3000.0);
  expect_ordered(s);
}

TEST(RealtimeLoop, RunCanBeRepeated) {
  RealtimeLoopConfig c;
  c.period_s = 0.0005;
  c.max_cycles = 5;
  RealtimeLoop loop(c);
  for (int rep = 0; rep < 2; ++rep) {
    int calls = 0;
    const LoopStats s = loop.run([&](std::int64_t, double) { return ++calls > 0; });
    EXPECT_EQ(calls, 5);
    EXPECT_EQ(loop.latency().count(), 5);  // the histograms restart with each run
    expect_ordered(s);
  }
}

TEST(RealtimeLoop, HistogramPercentiles) {
  LatencyHistogram h(100, 1.0);  // 0 .. 100 us
  // Empty (a loop stopped before its first cycle): every statistic is 0, none a placeholder.
  EXPECT_EQ(h.count(), 0);
  for (const double v : {h.percentile_us(0.5), h.percentile_us(1.0), h.mean_us(), h.min_us(), h.max_us()}) EXPECT_EQ(v, 0.0);
  for (int i = 1; i <= 100; ++i) h.record_ns(i * 1000 - 500);  // 0.5, 1.5, ..., 99.5 us
  EXPECT_EQ(h.count(), 100);
  EXPECT_EQ(h.overflow(), 0);
  EXPECT_DOUBLE_EQ(h.percentile_us(0.5), 50.0);  // upper edge of the bin holding the 50th sample
  EXPECT_DOUBLE_EQ(h.percentile_us(0.99), 99.0);
  EXPECT_DOUBLE_EQ(h.percentile_us(1.0), 99.5);  // capped at the exact maximum
  EXPECT_DOUBLE_EQ(h.max_us(), 99.5);
  EXPECT_DOUBLE_EQ(h.min_us(), 0.5);
  EXPECT_DOUBLE_EQ(h.mean_us(), 50.0);
  // The summary LoopStats reports: the median and the 0.99 quantile, not the maximum.
  const LatencyHistogram::Summary sum = h.summary();
  EXPECT_EQ(sum.count, 100);
  EXPECT_EQ(sum.overflow, 0);
  EXPECT_EQ(sum.min_us, 0.5);
  EXPECT_EQ(sum.mean_us, 50.0);
  EXPECT_EQ(sum.p50_us, 50.0);
  EXPECT_EQ(sum.p99_us, 99.0);
  EXPECT_EQ(sum.max_us, 99.5);
  h.record_ns(5'000'000);  // 5 ms: beyond the range
  EXPECT_EQ(h.overflow(), 1);
  EXPECT_DOUBLE_EQ(h.max_us(), 5000.0);
  EXPECT_DOUBLE_EQ(h.percentile_us(1.0), 5000.0);
  EXPECT_EQ(h.summary().overflow, 1);
  EXPECT_EQ(h.summary().max_us, 5000.0);
  EXPECT_EQ(h.summary().p99_us, 100.0);  // rank ceil(0.99 * 101) = 100: the last in range, bin [99, 100) us
  h.record_ns(-10);  // counted as zero
  EXPECT_DOUBLE_EQ(h.min_us(), 0.0);
  h.clear();
  EXPECT_EQ(h.count(), 0);
  EXPECT_EQ(h.mean_us(), 0.0);
  h.record_ns(2000);  // after clear() the statistics are those of the new samples alone
  EXPECT_EQ(h.mean_us(), 2.0);
  EXPECT_EQ(h.min_us(), 2.0);
  EXPECT_EQ(h.max_us(), 2.0);
  EXPECT_EQ(h.overflow(), 0);
  EXPECT_THROW(LatencyHistogram(0, 1.0), std::invalid_argument);
  EXPECT_THROW(LatencyHistogram(10, 0.0), std::invalid_argument);
}

// The bin count's range [1, 1e7] is closed at both ends, and a duration of exactly bins x bin_us
// is the first beyond the last bin (bin k holds [k, k + 1) bin widths).
TEST(RealtimeLoop, HistogramRangeEdges) {
  EXPECT_NO_THROW(LatencyHistogram(1, 1.0));
  EXPECT_NO_THROW(LatencyHistogram(10000000, 1.0));
  EXPECT_THROW(LatencyHistogram(10000001, 1.0), std::invalid_argument);
  LatencyHistogram h(100, 1.0);
  h.record_ns(99'999);  // the last nanosecond of the last bin
  EXPECT_EQ(h.overflow(), 0);
  EXPECT_DOUBLE_EQ(h.percentile_us(1.0), 99.999);  // bin 99's upper edge, capped at the maximum
  h.record_ns(100'000);  // exactly 100 us: the overflow
  EXPECT_EQ(h.overflow(), 1);
  EXPECT_EQ(h.count(), 2);
  EXPECT_EQ(h.percentile_us(0.5), 100.0);  // the first sample's bin, 99, up to 100 us
}

TEST(RealtimeLoop, NothingRequestedNothingChanged) {
  RealtimeLoop loop(RealtimeLoopConfig{});
  const SetupReport r = loop.setup();
  ASSERT_EQ(r.items.size(), 3u);
  for (const SetupItem& i : r.items) EXPECT_EQ(i.outcome, SetupOutcome::kNotRequested) << i.feature;
  EXPECT_TRUE(r.all_granted());
  // One line per feature: the name padded to 13 columns, the outcome to 14, then the detail.
  EXPECT_EQ(r.to_string(),
            "  mlockall      not requested  lock_memory = false\n"
            "  SCHED_FIFO    not requested  fifo_priority = 0\n"
            "  cpu affinity  not requested  cpu = -1\n");
  SetupReport longer;
  longer.items = {{"a feature named at length", SetupOutcome::kGranted, "x"}};
  EXPECT_EQ(longer.to_string(), "  a feature named at length granted        x\n");  // never cut
}

// What the configuration does not request, setup() and the destructor leave as they found it:
// a thread that already runs SCHED_FIFO (set by its application) keeps its policy and priority
// through a loop with fifo_priority = 0. Needs the privilege to set SCHED_FIFO (skipped without).
TEST(RealtimeLoop, AFifoThreadStaysFifoThroughALoopThatDidNotAskForIt) {
  std::string skipped, failure;
  std::thread worker([&] {
    sched_param p{};
    p.sched_priority = 5;
    if (const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p); err != 0) {
      skipped = "SCHED_FIFO refused (errno " + std::to_string(err) + ")";
      return;
    }
    {
      RealtimeLoopConfig c;
      c.period_s = 0.001;
      c.max_cycles = 3;
      RealtimeLoop loop(c);
      loop.setup();
      loop.run([](std::int64_t, double) { return true; });
    }
    if (const ThreadState now = this_thread_state(); !now.same_scheduling(SCHED_FIFO, 5)) failure = now.scheduling();
  });
  worker.join();
  if (!skipped.empty()) GTEST_SKIP() << skipped;
  EXPECT_EQ(failure, "");
}

// A loop destroyed on another thread than the one that called setup() gives nothing back to the
// setup thread (its pthread_t may name an exited thread by then): that thread keeps the
// SCHED_FIFO priority it was granted. Needs the privilege (skipped without).
TEST(RealtimeLoop, DestroyedOnAnotherThreadTheSetupThreadKeepsItsPriority) {
  auto loop = std::make_unique<RealtimeLoop>([] {
    RealtimeLoopConfig c;
    c.fifo_priority = 7;
    return c;
  }());
  std::atomic<int> stage{0};
  std::string skipped, failure;
  std::thread worker([&] {
    const SetupReport r = loop->setup();
    if (r.find("SCHED_FIFO")->outcome != SetupOutcome::kGranted) {
      skipped = "SCHED_FIFO refused: " + r.find("SCHED_FIFO")->detail;
    }
    stage = 1;
    while (stage.load() != 2) std::this_thread::sleep_for(std::chrono::milliseconds(1));  // (FIFO: never spin)
    if (const ThreadState now = this_thread_state(); skipped.empty() && !now.same_scheduling(SCHED_FIFO, 7))
      failure = now.scheduling();
    sched_param normal{};
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
  });
  while (stage.load() != 1) std::this_thread::yield();
  loop.reset();
  stage = 2;
  worker.join();
  if (!skipped.empty()) GTEST_SKIP() << skipped;
  EXPECT_EQ(failure, "");
}

// restore() gives back what setup() was granted once: what the application sets on the thread
// after it (here SCHED_FIFO at another priority, and one CPU) the destructor leaves alone.
// Needs the privileges (skipped without).
TEST(RealtimeLoop, AfterRestoreTheDestructorGivesNothingBackAgain) {
  std::string skipped, failure;
  std::thread worker([&] {
    RealtimeLoopConfig c;
    c.fifo_priority = 9;
    c.cpu = 0;
    c.lock_memory = true;
    auto loop = std::make_unique<RealtimeLoop>(c);
    const SetupReport r = loop->setup();
    if (!r.all_granted()) {
      skipped = "privileges refused:\n" + r.to_string();
      return;
    }
    loop->restore();
    sched_param p{};
    p.sched_priority = 3;
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(0, &one);
    if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) != 0 ||
        pthread_setaffinity_np(pthread_self(), sizeof one, &one) != 0) {
      skipped = "the thread's own SCHED_FIFO or affinity was refused";
      return;
    }
    static char page[4096];
    if (mlock(page, sizeof page) != 0) {
      skipped = "mlock refused";
      return;
    }
    // The sanitizers intercept mlock and mlockall and do nothing: there no memory is locked,
    // and only the scheduling and the affinity can be checked.
    const bool locks = locked_kib() > 0;
    loop.reset();
    if (locks && locked_kib() == 0) failure += "memory the application locked after restore() was unlocked; ";
    munlock(page, sizeof page);
    const ThreadState now = this_thread_state();
    if (!now.same_scheduling(SCHED_FIFO, 3)) failure += now.scheduling() + "; ";
    if (!CPU_EQUAL(&now.cpus, &one)) failure += "the affinity was changed again; ";
    sched_param normal{};
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
  });
  worker.join();
  if (!skipped.empty()) GTEST_SKIP() << skipped;
  EXPECT_EQ(failure, "");
}

// The privileges may be granted (root) or refused (container, user): either way there is an
// entry per requested feature, nothing throws, and the loop runs. On a thread of its own, so
// that whatever is granted is given back before the other tests run.
TEST(RealtimeLoop, PrivilegesAreReportedNotThrown) {
  bool ran = false;
  std::string failure;
  std::thread worker([&] {
    const ThreadState before = this_thread_state();
    try {
      RealtimeLoopConfig c;
      c.period_s = 0.001;
      c.max_cycles = 20;
      c.fifo_priority = 10;
      c.cpu = 0;
      c.lock_memory = true;
      RealtimeLoop loop(c);
      const SetupReport r = loop.setup();
      for (const char* feature : {"mlockall", "SCHED_FIFO", "cpu affinity"}) {
        const SetupItem* item = r.find(feature);
        if (!item) {
          failure += std::string("no entry for ") + feature + "; ";
          continue;
        }
        if (item->outcome == SetupOutcome::kNotRequested) failure += std::string(feature) + " not attempted; ";
        if (item->outcome == SetupOutcome::kRefused && item->detail.empty())
          failure += std::string(feature) + " refused without a reason; ";
      }
      // The report says what the thread now has: SCHED_FIFO at priority 10 exactly when granted.
      int policy = -1;
      sched_param param{};
      if (const SetupItem* fifo = r.find("SCHED_FIFO"); fifo && pthread_getschedparam(pthread_self(), &policy, &param) == 0) {
        if (fifo->outcome == SetupOutcome::kGranted && !(policy == SCHED_FIFO && param.sched_priority == 10))
          failure += "SCHED_FIFO reported granted, but the thread's policy is " + std::to_string(policy) + "; ";
        if (fifo->outcome != SetupOutcome::kGranted && policy == SCHED_FIFO)
          failure += "SCHED_FIFO reported not granted, but the thread runs under it; ";
      }
      EXPECT_EQ(loop.setup().items.size(), r.items.size());  // a second call: same report
      const LoopStats s = loop.run([](std::int64_t, double) { return true; });
      ran = s.cycles == 20;
      std::printf("%s", r.to_string().c_str());
    } catch (const std::exception& e) {
      failure += std::string("threw: ") + e.what();
    }
    // Destroyed by the thread that called setup(): what was granted is given back.
    const ThreadState after = this_thread_state();
    if (!after.same_scheduling(before.policy, before.priority))
      failure += "the scheduling was not given back (" + after.scheduling() + "); ";
    if (!CPU_EQUAL(&after.cpus, &before.cpus)) failure += "the CPU affinity was not given back; ";
  });
  worker.join();
  EXPECT_TRUE(failure.empty()) << failure;
  EXPECT_TRUE(ran);
}

TEST(RealtimeLoop, ImpossibleCpuIsRefusedPolitely) {
  std::string failure;
  std::thread worker([&] {
    RealtimeLoopConfig c;
    c.cpu = 1023;  // valid index, but no machine running these tests has it
    c.max_cycles = 3;
    c.period_s = 0.001;
    RealtimeLoop loop(c);
    const SetupReport r = loop.setup();
    const SetupItem* pin = r.find("cpu affinity");
    if (!pin || pin->outcome != SetupOutcome::kRefused || pin->detail.empty())
      failure = "expected a refusal with the errno text, got: " + r.to_string();
    else if (pin->detail.find("that CPU is absent or not allowed") == std::string::npos)  // EINVAL's hint
      failure = "expected the hint for an absent CPU, got: " + pin->detail;
    if (r.all_granted()) failure += " (all_granted despite a refusal)";
    if (loop.run([](std::int64_t, double) { return true; }).cycles != 3) failure += " (loop did not run)";
  });
  worker.join();
  EXPECT_TRUE(failure.empty()) << failure;
}

// Goals from another thread while the loop runs (rt_host's pattern, and the case the TSan build
// checks): the producer sends a first goal at once and a second while the first move is under
// way; the loop takes them through the mailbox without a lock, and the reference it samples
// stays continuous across the switch.
TEST(RealtimeLoop, GoalsFromAnotherThreadReachTheReferenceMidMove) {
  RealtimeLoopConfig cfg;
  cfg.period_s = 0.001;
  cfg.max_cycles = 400;
  RealtimeLoop loop(cfg);
  ReferenceLimits limits;
  limits.max_velocity = Vec2(2.0, 2.0);
  limits.max_acceleration = Vec2(5.0, 5.0);
  OnlineReference reference(limits);
  reference.reset(Vec2::Zero(), 0.0);
  rt::SpscMailbox<ReferenceCommand, 8> mailbox;
  std::atomic<bool> first_applied{false};
  std::thread producer([&] {
    ReferenceCommand c;
    c.value[0] = 0.2;
    c.value[1] = -0.1;
    mailbox.push(c);
    // The second goal once the first is being followed (bounded wait: 5 s).
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!first_applied.load(std::memory_order_acquire) && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    c.value[0] = -0.1;
    c.value[1] = 0.3;
    mailbox.push(c);
  });
  int applied = 0;
  double t_second = -1.0, max_jump = 0.0;
  bool second_mid_move = false;
  const LoopStats stats = loop.run([&](std::int64_t, double t) {
    ReferenceCommand c;
    while (mailbox.pop(c)) {
      // The reference at t just before and just after the new goal: continuity across the
      // switch, independent of how many cycles a loaded machine makes the loop skip.
      const ReferenceSample before = reference.sample(t);
      if (applied == 1) second_mid_move = reference.mode(0) == ReferenceMode::kMove;
      EXPECT_EQ(reference.apply(c, t), ReferenceResult::kOk);
      const ReferenceSample after = reference.sample(t);
      max_jump = std::max({max_jump, (after.pos - before.pos).cwiseAbs().maxCoeff(),
                           (after.vel - before.vel).cwiseAbs().maxCoeff(),
                           (after.acc - before.acc).cwiseAbs().maxCoeff()});
      if (++applied == 1) first_applied.store(true, std::memory_order_release);
      else t_second = t;
    }
    reference.sample(t);
    return true;
  });
  producer.join();
  std::printf("[ mailbox ] %lld cycles, second goal at t = %.3f s, largest jump at a switch %.3g\n",
              static_cast<long long>(stats.cycles), t_second, max_jump);
  EXPECT_EQ(applied, 2);
  EXPECT_GT(t_second, 0.0);
  EXPECT_EQ(mailbox.dropped(), 0u);
  // Position, velocity and acceleration continuous at both switches (to rounding); a new plan
  // from rest would jump the velocity by the first move's speed and the acceleration by up to
  // its 5 m/s^2 limit.
  EXPECT_LT(max_jump, 1e-9);
  EXPECT_TRUE(second_mid_move);  // the second goal came while the first move was under way
}

// ---------------------------------------------------------------- the loop's phases

TEST(RealtimeLoopPhases, PaceAfterAnOnTimeBodyIsOneSlot) {
  const LoopPacing early = pace_after(1000, 1200, 500);
  EXPECT_EQ(early.advance, 1);
  EXPECT_EQ(early.skipped, 0);
  EXPECT_FALSE(early.overrun);
  const LoopPacing at_next = pace_after(1000, 1500, 500);  // ending on the next deadline is on time
  EXPECT_EQ(at_next.advance, 1);
  EXPECT_FALSE(at_next.overrun);
}

TEST(RealtimeLoopPhases, PaceAfterAnOverrunSkipsTheDeadlinesAlreadyPast) {
  const LoopPacing one = pace_after(1000, 1501, 500);  // just past the next deadline
  EXPECT_TRUE(one.overrun);
  EXPECT_EQ(one.skipped, 1);
  EXPECT_EQ(one.advance, 2);
  const LoopPacing three = pace_after(1000, 2750, 500);  // 1500, 2000 and 2500 gone; 3000 next
  EXPECT_TRUE(three.overrun);
  EXPECT_EQ(three.skipped, 3);
  EXPECT_EQ(three.advance, 4);
  EXPECT_EQ(1000 + three.advance * 500, 3000);
}

TEST(RealtimeLoopPhases, WaitForDeadlineRecordsOneLatencyFromTheDeadline) {
  LatencyHistogram h(100, 1.0);
  const std::int64_t deadline = monotonic_now_ns() + 100000;  // 0.1 ms ahead
  const std::int64_t wake = wait_for_deadline(deadline, h);
  EXPECT_GE(wake, deadline);
  EXPECT_EQ(h.count(), 1);
  EXPECT_DOUBLE_EQ(h.max_us(), static_cast<double>(wake - deadline) * 1e-3);
  const std::int64_t past = monotonic_now_ns() - 1000000;  // a deadline already gone: no sleep
  EXPECT_GE(wait_for_deadline(past, h), past + 1000000);
  EXPECT_EQ(h.count(), 2);
}

TEST(RealtimeLoopPhases, FillStatsCopiesBothHistogramsSummaries) {
  LatencyHistogram latency(10, 1.0), body(10, 2.0);
  for (std::int64_t ns : {1000, 3000, 5000, 50000}) latency.record_ns(ns);
  for (std::int64_t ns : {2000, 4000}) body.record_ns(ns);
  LoopStats stats;
  fill_stats(latency, body, stats);
  const LatencyHistogram::Summary l = latency.summary(), b = body.summary();
  EXPECT_EQ(stats.latency_min_us, l.min_us);
  EXPECT_EQ(stats.latency_mean_us, l.mean_us);
  EXPECT_EQ(stats.latency_p50_us, l.p50_us);
  EXPECT_EQ(stats.latency_p99_us, l.p99_us);
  EXPECT_EQ(stats.latency_max_us, 50.0);
  EXPECT_EQ(stats.latency_overflow, 1);
  EXPECT_EQ(stats.body_time_mean_us, b.mean_us);
  EXPECT_EQ(stats.body_time_p50_us, b.p50_us);
  EXPECT_EQ(stats.body_time_p99_us, b.p99_us);
  EXPECT_EQ(stats.body_time_max_us, 4.0);
}

}  // namespace
}  // namespace antisway

#include <fstream>

namespace antisway {
namespace {

// The 0-quantile is the bin of the smallest sample (a rank clamped to [2, n] survived: no test
// asked for q = 0 with the two smallest samples in different bins).
TEST(RealtimeLoop, ZeroQuantileIsTheBinOfTheSmallestSample) {
  LatencyHistogram h(10, 1.0);
  for (std::int64_t ns : {7200, 500, 3500}) h.record_ns(ns);
  EXPECT_DOUBLE_EQ(h.percentile_us(0.0), 1.0);
  EXPECT_DOUBLE_EQ(h.percentile_us(std::nan("")), 1.0);
  EXPECT_DOUBLE_EQ(h.percentile_us(1.0 / 3.0), 1.0);
  EXPECT_DOUBLE_EQ(h.percentile_us(0.34), 4.0);
  EXPECT_DOUBLE_EQ(h.percentile_us(2.0), 7.2);
}

// Wall-clock timing of the loop, as bounds that load cannot break (a loaded machine only wakes
// later): the first call comes at least one period after run() starts (the first deadline),
// and call k ends before deadline k+1 (an overrun skips the deadlines already past), so
// w_k - w_0 < t_{k+1} for the scheduled times t_k the body receives. A period paced 1.5x
// longer than scheduled, or a first deadline in the past, breaks one of them (both survived).
TEST(RealtimeLoop, LoopWakesOnTheScheduledGrid) {
  RealtimeLoopConfig c;
  c.period_s = 0.005;
  c.max_cycles = 40;
  RealtimeLoop loop(c);
  std::vector<std::int64_t> wall;
  std::vector<double> sched;
  wall.reserve(64);
  sched.reserve(64);
  auto now = [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  const std::int64_t before = now();
  loop.run([&](std::int64_t, double t) {
    wall.push_back(now());
    sched.push_back(t);
    return true;
  });
  ASSERT_EQ(wall.size(), 40u);
  EXPECT_GE(wall[0] - before, 5'000'000);
  for (std::size_t k = 0; k + 1 < wall.size(); ++k)
    EXPECT_LT(static_cast<double>(wall[k] - wall[0]), sched[k + 1] * 1e9 + 1.0) << k;
}

// A loop that asked for nothing gives nothing back: its restore() leaves another loop's memory
// lock in place (a "locked" default in the saved state survived: the mlockall test restores a
// lock it took itself). Needs the right to lock memory; skipped where it is refused.
TEST(RealtimeLoop, RestoreUndoesOnlyWhatThisLoopObtained) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // The sanitizers' runtimes intercept mlockall as a no-op that returns 0: "granted" with
  // nothing locked, so VmLck cannot tell the report's truth under them.
  GTEST_SKIP() << "mlockall is a no-op under AddressSanitizer / ThreadSanitizer";
#endif
  auto locked_kb = [] {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
      if (line.rfind("VmLck:", 0) == 0) return std::stol(line.substr(6));
    return -1L;
  };
  RealtimeLoopConfig with_lock;
  with_lock.lock_memory = true;
  RealtimeLoop a(with_lock);
  const SetupReport report = a.setup();  // find() points into the report: keep it alive
  const SetupItem* item = report.find("mlockall");
  ASSERT_NE(item, nullptr);
  // The report says what happened: granted exactly when memory is locked now (an inverted test
  // of mlockall's result, reporting a lock as refused, only skipped here before).
  EXPECT_EQ(item->outcome == SetupOutcome::kGranted, locked_kb() > 0) << to_string(item->outcome);
  if (item->outcome != SetupOutcome::kGranted || locked_kb() <= 0) GTEST_SKIP() << "mlockall refused here";
  {
    RealtimeLoop b{RealtimeLoopConfig{}};
    b.setup();
    b.restore();
  }  // and b's destructor
  EXPECT_GT(locked_kb(), 0) << "another loop's restore() unlocked memory it never locked";
  a.restore();
  EXPECT_EQ(locked_kb(), 0);
}

// restore() gives the thread back the CPU set it had (pinning without remembering it
// survived: the mlockall test above needs no affinity, and no test read the set back).
TEST(RealtimeLoop, RestoreGivesBackTheCpuSet) {
  cpu_set_t before;
  CPU_ZERO(&before);
  ASSERT_EQ(pthread_getaffinity_np(pthread_self(), sizeof before, &before), 0);
  int cpu = -1;
  for (int c = 0; c < CPU_SETSIZE && cpu < 0; ++c)
    if (CPU_ISSET(c, &before)) cpu = c;
  ASSERT_GE(cpu, 0);
  if (CPU_COUNT(&before) < 2) GTEST_SKIP() << "one CPU allowed: pinning cannot be told from restoring";
  RealtimeLoopConfig pinned;
  pinned.cpu = cpu;
  RealtimeLoop loop(pinned);
  const SetupReport report = loop.setup();
  const SetupItem* item = report.find("cpu affinity");
  ASSERT_NE(item, nullptr);
  ASSERT_EQ(item->outcome, SetupOutcome::kGranted) << item->detail;
  loop.setup();  // a second call is a no-op: it must not save the pinned set as the one to restore
  cpu_set_t during;
  CPU_ZERO(&during);
  ASSERT_EQ(pthread_getaffinity_np(pthread_self(), sizeof during, &during), 0);
  EXPECT_EQ(CPU_COUNT(&during), 1);
  loop.restore();
  cpu_set_t after;
  CPU_ZERO(&after);
  ASSERT_EQ(pthread_getaffinity_np(pthread_self(), sizeof after, &after), 0);
  EXPECT_TRUE(CPU_EQUAL(&after, &before)) << CPU_COUNT(&after) << " CPUs after restore, " << CPU_COUNT(&before) << " before";
}

// restore() gives back only what setup() obtained: before any setup(), and after one that pinned
// nothing, it leaves the thread's CPU set as it is (and does not touch a thread it never saw).
TEST(RealtimeLoop, RestoreWithoutPinningLeavesTheCpuSet) {
  cpu_set_t before, after;
  CPU_ZERO(&before);
  ASSERT_EQ(pthread_getaffinity_np(pthread_self(), sizeof before, &before), 0);
  RealtimeLoop never_set_up{RealtimeLoopConfig{}};
  never_set_up.restore();
  RealtimeLoop unpinned{RealtimeLoopConfig{}};
  unpinned.setup();
  unpinned.restore();
  CPU_ZERO(&after);
  ASSERT_EQ(pthread_getaffinity_np(pthread_self(), sizeof after, &after), 0);
  EXPECT_TRUE(CPU_EQUAL(&after, &before));
}

// Overruns are the calls that end after the next deadline. A body that returns at once
// overruns only when its thread is held off the CPU for a whole period after waking; that all
// 30 wakes of a 20 ms loop are held that long does not happen, so some scheduled times are one
// period apart (counting every call as an overrun, `deadline + period` -> `deadline - period`,
// survived: the loop tests check the steps only when no overrun was counted).
TEST(RealtimeLoop, AQuickBodyDoesNotOverrunEveryCycle) {
  RealtimeLoopConfig c;
  c.period_s = 0.02;
  c.max_cycles = 30;
  RealtimeLoop loop(c);
  std::vector<double> sched;
  sched.reserve(32);
  const LoopStats s = loop.run([&](std::int64_t, double t) {
    sched.push_back(t);
    return true;
  });
  int single_steps = 0;
  for (std::size_t k = 1; k < sched.size(); ++k) single_steps += std::abs(sched[k] - sched[k - 1] - c.period_s) < 1e-9;
  EXPECT_GT(single_steps, 0);
  EXPECT_LT(s.overruns, s.cycles);
  // every longer step follows an overrun; the last call's overrun schedules nothing
  const std::int64_t longer = static_cast<std::int64_t>(sched.size()) - 1 - single_steps;
  EXPECT_LE(longer, s.overruns);
  EXPECT_LE(s.overruns, longer + 1);
}

}  // namespace
}  // namespace antisway
