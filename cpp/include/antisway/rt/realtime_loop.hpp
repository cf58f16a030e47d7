// A fixed-rate host for the controllers: wakes at absolute deadlines t0 + k T on CLOCK_MONOTONIC
// (clock_nanosleep with TIMER_ABSTIME, so the phase never drifts), optionally with SCHED_FIFO
// priority, locked memory and a pinned CPU, and measures itself: wake-up latency, body time and
// overruns, into histograms allocated at construction, so the loop itself allocates nothing.
//
//   RealtimeLoopConfig cfg;  cfg.period_s = 0.002;  cfg.max_cycles = 2500;
//   RealtimeLoop loop(cfg);                  // throws ConfigError naming the field
//   const SetupReport report = loop.setup(); // never throws for a refused privilege
//   const LoopStats stats = loop.run([&](std::int64_t cycle, double t) { ...; return true; });
//
// Linux only for the privileges; elsewhere setup() reports them refused and run() paces itself
// with std::chrono::steady_clock.
#pragma once

#include "antisway/export.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "antisway/core/config.hpp"
#include "antisway/core/fields.hpp"

namespace antisway {

// Fixed-size histogram of durations: `bins` linear bins of `bin_us` each, plus an overflow count
// and the exact minimum, maximum and mean. Storage is allocated by the constructor only.
class ANTISWAY_API LatencyHistogram {
 public:
  // Throws ConfigError unless bins in [1, 1e7] and bin_us > 0 and finite.
  LatencyHistogram(std::size_t bins, double bin_us);

  void clear() noexcept;
  // Negative durations are counted as zero.
  void record_ns(std::int64_t ns) noexcept;

  std::int64_t count() const noexcept { return count_; }
  std::int64_t overflow() const noexcept { return overflow_; }  // samples beyond bins * bin_us
  // The q-quantile (q in [0, 1]) as the upper edge of the bin that holds it, capped at max_us(),
  // so percentile_us(0.5) <= percentile_us(0.99) <= max_us(). A quantile that falls in the
  // overflow is reported as max_us(). 0 when empty. O(bins), allocates nothing.
  double percentile_us(double q) const noexcept;
  double min_us() const noexcept;
  double max_us() const noexcept;
  double mean_us() const noexcept;
  double bin_us() const noexcept { return bin_ns_ * 1e-3; }
  std::size_t bins() const noexcept { return counts_.size(); }

  // The statistics LoopStats reports of a histogram: the median and the 0.99 quantile as
  // percentile_us gives them, with the exact minimum, mean and maximum.
  struct Summary {
    double min_us = 0.0, mean_us = 0.0, p50_us = 0.0, p99_us = 0.0, max_us = 0.0;
    std::int64_t count = 0, overflow = 0;
  };
  Summary summary() const noexcept;

 private:
  std::vector<std::int64_t> counts_;
  double bin_ns_;
  std::int64_t count_ = 0, overflow_ = 0;
  std::int64_t min_ns_ = 0, max_ns_ = 0;
  double sum_ns_ = 0.0;
};

/// The configuration of the fixed-rate host loop (rt/realtime_loop.hpp).
struct ANTISWAY_API RealtimeLoopConfig {
  double period_s = 0.002;        // [1e-5, 10] s
  int fifo_priority = 0;          // 0 = do not ask; otherwise SCHED_FIFO priority in [1, 99]
  int cpu = -1;                   // -1 = do not pin; otherwise the CPU index in [0, 1023]
  bool lock_memory = false;       // mlockall(MCL_CURRENT | MCL_FUTURE) and prefault the stack
  std::int64_t max_cycles = 0;    // body calls before run() returns; 0 = until the body returns false
  std::size_t latency_histogram_bins = 20000;  // [1, 1e7] bins each for latency and body time
  double latency_bin_us = 1.0;    // bin width (0, 1e6] us; default range 0 .. 20 ms

  // Every field within its range (fields<RealtimeLoopConfig>()).
  ConfigStatus validate() const;
  void throw_if_invalid() const;
};
template <>
ANTISWAY_API const FieldTable<RealtimeLoopConfig>& fields<RealtimeLoopConfig>();

// What setup() obtained, one entry per privilege (requested or not).
enum class SetupOutcome : int { kNotRequested = 0, kGranted = 1, kRefused = 2 };
ANTISWAY_API const char* to_string(SetupOutcome o) noexcept;

struct ANTISWAY_API SetupItem {
  std::string feature;   // "mlockall", "SCHED_FIFO", "cpu affinity"
  SetupOutcome outcome = SetupOutcome::kNotRequested;
  std::string detail;    // what was asked, and for a refusal the errno text and a hint
};

struct ANTISWAY_API SetupReport {
  std::vector<SetupItem> items;  // always the three features, in the order above
  // True when nothing requested was refused.
  bool all_granted() const noexcept;
  const SetupItem* find(const std::string& feature) const noexcept;
  // One line per item: "  SCHED_FIFO    granted   priority 80".
  std::string to_string() const;
};

struct ANTISWAY_API LoopStats {
  std::int64_t cycles = 0;             // body calls
  std::int64_t overruns = 0;           // calls whose body ended after the next deadline
  std::int64_t missed_deadlines = 0;   // deadlines skipped to re-phase after the overruns
  double elapsed_s = 0.0;              // first deadline to the end of the last body
  // Wake-up latency: actual wake time - deadline.
  double latency_min_us = 0.0, latency_mean_us = 0.0;
  double latency_p50_us = 0.0, latency_p99_us = 0.0, latency_max_us = 0.0;
  std::int64_t latency_overflow = 0;   // samples beyond the histogram (max stays exact)
  // Body time: wake-up to return of the body.
  double body_time_mean_us = 0.0;
  double body_time_p50_us = 0.0, body_time_p99_us = 0.0, body_time_max_us = 0.0;
};

// The phases of RealtimeLoop::run(), each usable and tested on its own. Times are nanoseconds of
// CLOCK_MONOTONIC (steady_clock off Linux).
ANTISWAY_API std::int64_t monotonic_now_ns() noexcept;
// Sleeps until the absolute deadline, records the wake-up latency (wake - deadline) and returns
// the wake-up time.
ANTISWAY_API std::int64_t wait_for_deadline(std::int64_t deadline_ns, LatencyHistogram& latency) noexcept;
// Where the next cycle goes after a body that ended at end_ns: one slot on, or, when it ended
// after the next deadline (an overrun), past every deadline already gone, on the same grid.
struct ANTISWAY_API LoopPacing {
  std::int64_t advance = 1;  // slots to the next deadline
  std::int64_t skipped = 0;  // deadlines missed
  bool overrun = false;
};
ANTISWAY_API LoopPacing pace_after(std::int64_t deadline_ns, std::int64_t end_ns, std::int64_t period_ns) noexcept;
// The latency and body-time statistics of `stats` from the two histograms.
ANTISWAY_API void fill_stats(const LatencyHistogram& latency, const LatencyHistogram& body_time,
                             LoopStats& stats) noexcept;

class ANTISWAY_API RealtimeLoop {
 public:
  // Throws ConfigError with validate()'s message. Allocates the histograms.
  explicit RealtimeLoop(const RealtimeLoopConfig& config);
  // Undoes what setup() was granted (see restore()).
  ~RealtimeLoop();
  RealtimeLoop(const RealtimeLoop&) = delete;
  RealtimeLoop& operator=(const RealtimeLoop&) = delete;

  // Asks for what the configuration requests, for the calling thread (the one that must call
  // run()): mlockall, SCHED_FIFO, CPU affinity. Each is granted or refused with the errno text;
  // a refusal never throws and run() still works. A second call returns the first report.
  SetupReport setup();
  // Gives back what setup() obtained: munlockall, the previous scheduling policy and affinity
  // of the thread that called setup(). Call it on that thread, or while it is alive.
  void restore() noexcept;

  // Calls body(cycle_index, scheduled_time_s) -> bool at each deadline, scheduled_time_s =
  // slot * period_s counted from the first deadline (one period after the call). It returns
  // when the body returns false or after max_cycles calls. When a body ends after the next
  // deadline, that call is an overrun and the missed deadlines are skipped (the loop re-phases
  // onto the same grid), so scheduled times then advance by a multiple of the period.
  // Allocates nothing itself; exceptions from the body propagate.
  template <class Body>
  LoopStats run(Body&& body) {
    using B = std::remove_reference_t<Body>;
    static_assert(std::is_invocable_r_v<bool, B&, std::int64_t, double>,
                  "body must be callable as bool(std::int64_t cycle, double scheduled_time_s)");
    void* obj = const_cast<void*>(static_cast<const void*>(std::addressof(body)));
    return run_erased(obj, [](void* o, std::int64_t cycle, double t) -> bool {
      return static_cast<bool>((*static_cast<B*>(o))(cycle, t));
    });
  }

  const RealtimeLoopConfig& config() const noexcept { return config_; }
  // Histograms of the last run().
  const LatencyHistogram& latency() const noexcept { return latency_; }
  const LatencyHistogram& body_time() const noexcept { return body_time_; }

 private:
  using BodyFn = bool (*)(void*, std::int64_t, double);
  LoopStats run_erased(void* body, BodyFn call);
  // setup()'s three requests, each granted, refused or not requested.
  SetupItem setup_memory();
  SetupItem setup_fifo();
  SetupItem setup_affinity();

  struct SavedState;
  RealtimeLoopConfig config_;
  LatencyHistogram latency_;
  LatencyHistogram body_time_;
  bool setup_done_ = false;
  SetupReport report_;
  std::unique_ptr<SavedState> saved_;
};

}  // namespace antisway
