#include "antisway/rt/realtime_loop.hpp"

#include "antisway/core/fp_mode.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <system_error>

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>
#define ANTISWAY_RT_LINUX 1
#else
#include <chrono>
#include <thread>
#define ANTISWAY_RT_LINUX 0
#endif

namespace antisway {
namespace {

constexpr std::size_t kMaxBins = 10000000;
constexpr std::size_t kPrefaultStackBytes = 64 * 1024;

[[maybe_unused]] std::string errno_text(int err) {
  return std::system_category().message(err) + " (errno " + std::to_string(err) + ")";
}

#if ANTISWAY_RT_LINUX
std::int64_t now_ns() noexcept {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

void sleep_until_ns(std::int64_t deadline) noexcept {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(deadline / 1000000000LL);
  ts.tv_nsec = static_cast<long>(deadline % 1000000000LL);
  // Absolute deadline: an interrupted sleep is simply resumed with the same deadline.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// Touch a stack region once so that the loop does not take page faults on it later.
__attribute__((noinline)) void prefault_stack() noexcept {
  // volatile: the writes must happen. Indexed as an array, not through a pointer, so that
  // -fsanitize=bounds checks every write.
  [[maybe_unused]] volatile unsigned char buffer[kPrefaultStackBytes];
  for (std::size_t i = 0; i < kPrefaultStackBytes; i += 4096) buffer[i] = 0;
}
#else
std::int64_t now_ns() noexcept {
  using namespace std::chrono;
  return duration_cast<nanoseconds>(steady_clock::now().time_since_epoch()).count();
}

void sleep_until_ns(std::int64_t deadline) noexcept {
  using namespace std::chrono;
  std::this_thread::sleep_until(steady_clock::time_point(duration_cast<steady_clock::duration>(nanoseconds(deadline))));
}
#endif

}  // namespace

// ---------------------------------------------------------------- LatencyHistogram

LatencyHistogram::LatencyHistogram(std::size_t bins, double bin_us) : bin_ns_(bin_us * 1e3) {
  if (bins < 1 || bins > kMaxBins)
    throw ConfigError(ConfigStatus::violation("LatencyHistogram", "bins", static_cast<double>(bins), "in [1, 10000000]"));
  if (!(bin_us > 0.0) || !std::isfinite(bin_us))
    throw ConfigError(ConfigStatus::violation("LatencyHistogram", "bin_us", bin_us, Range::positive().describe()));
  counts_.assign(bins, 0);
}

void LatencyHistogram::clear() noexcept {
  std::fill(counts_.begin(), counts_.end(), 0);
  count_ = overflow_ = 0;
  min_ns_ = max_ns_ = 0;
  sum_ns_ = 0.0;
}

void LatencyHistogram::record_ns(std::int64_t ns) noexcept {
  if (ns < 0) ns = 0;
  if (count_ == 0) {
    min_ns_ = max_ns_ = ns;
  } else {
    min_ns_ = std::min(min_ns_, ns);
    max_ns_ = std::max(max_ns_, ns);
  }
  ++count_;
  sum_ns_ += static_cast<double>(ns);
  const double index = std::floor(static_cast<double>(ns) / bin_ns_);
  if (index < static_cast<double>(counts_.size()))
    ++counts_[static_cast<std::size_t>(index)];
  else
    ++overflow_;
}

double LatencyHistogram::percentile_us(double q) const noexcept {
  if (count_ == 0) return 0.0;
  if (!(q >= 0.0)) q = 0.0;  // also NaN
  if (q > 1.0) q = 1.0;
  // The rank of the q-quantile among count_ samples, 1-based.
  auto rank = static_cast<std::int64_t>(std::ceil(q * static_cast<double>(count_)));
  rank = std::clamp<std::int64_t>(rank, 1, count_);
  std::int64_t seen = 0;
  for (std::size_t b = 0; b < counts_.size(); ++b) {
    seen += counts_[b];
    if (seen >= rank) return std::min(static_cast<double>(b + 1) * bin_ns_ * 1e-3, max_us());
  }
  return max_us();  // in the overflow
}

LatencyHistogram::Summary LatencyHistogram::summary() const noexcept {
  Summary s;
  s.min_us = min_us();
  s.mean_us = mean_us();
  s.p50_us = percentile_us(0.50);
  s.p99_us = percentile_us(0.99);
  s.max_us = max_us();
  s.count = count_;
  s.overflow = overflow_;
  return s;
}

double LatencyHistogram::min_us() const noexcept { return static_cast<double>(min_ns_) * 1e-3; }
double LatencyHistogram::max_us() const noexcept { return static_cast<double>(max_ns_) * 1e-3; }
double LatencyHistogram::mean_us() const noexcept {
  return count_ == 0 ? 0.0 : sum_ns_ / static_cast<double>(count_) * 1e-3;
}

// ---------------------------------------------------------------- configuration

template <>
const FieldTable<RealtimeLoopConfig>& fields<RealtimeLoopConfig>() {
  using C = RealtimeLoopConfig;
  static const FieldTable<RealtimeLoopConfig> table{
      "RealtimeLoopConfig",
      "The fixed-rate host loop: period, privileges asked for, and its latency histograms.",
      {
          real_field<&C::period_s>("period_s", "s", Range::closed(1e-5, 10.0), "period of the loop"),
          integer_field<&C::fifo_priority>("fifo_priority", "", Range::closed(0.0, 99.0),
                                           "SCHED_FIFO priority; 0 = do not ask"),
          integer_field<&C::cpu>("cpu", "", Range::closed(-1.0, 1023.0), "CPU to pin the loop to; -1 = do not pin"),
          flag_field<&C::lock_memory>("lock_memory", "mlockall(MCL_CURRENT | MCL_FUTURE) and prefault the stack"),
          integer_field<&C::max_cycles>("max_cycles", "", Range::closed(0.0, 9.0e15),
                                        "body calls before run() returns; 0 = until the body returns false"),
          integer_field<&C::latency_histogram_bins>("latency_histogram_bins", "", Range::closed(1.0, double(kMaxBins)),
                                                    "bins of the latency and body-time histograms"),
          real_field<&C::latency_bin_us>("latency_bin_us", "us", Range::open_closed(0.0, 1e6),
                                         "width of one histogram bin"),
      }};
  return table;
}

ConfigStatus RealtimeLoopConfig::validate() const { return check_fields(*this); }

void RealtimeLoopConfig::throw_if_invalid() const { throw_if(validate()); }

// ---------------------------------------------------------------- setup report

const char* to_string(SetupOutcome o) noexcept {
  switch (o) {
    case SetupOutcome::kNotRequested: return "not requested";
    case SetupOutcome::kGranted: return "granted";
    case SetupOutcome::kRefused: return "refused";
  }
  return "unknown";
}

bool SetupReport::all_granted() const noexcept {
  return std::none_of(items.begin(), items.end(), [](const SetupItem& i) { return i.outcome == SetupOutcome::kRefused; });
}

const SetupItem* SetupReport::find(const std::string& feature) const noexcept {
  for (const SetupItem& i : items)
    if (i.feature == feature) return &i;
  return nullptr;
}

std::string SetupReport::to_string() const {
  std::ostringstream os;
  for (const SetupItem& i : items) {
    std::string name = i.feature, outcome = antisway::to_string(i.outcome);
    name.resize(std::max<std::size_t>(name.size(), 13), ' ');
    outcome.resize(std::max<std::size_t>(outcome.size(), 14), ' ');
    os << "  " << name << ' ' << outcome << ' ' << i.detail << '\n';
  }
  return os.str();
}

// ---------------------------------------------------------------- the loop

struct RealtimeLoop::SavedState {
  bool memory_locked = false;
#if ANTISWAY_RT_LINUX
  pthread_t thread{};
  bool sched_changed = false;
  int policy = SCHED_OTHER;
  sched_param param{};
  bool affinity_changed = false;
  cpu_set_t affinity{};
#endif
};

RealtimeLoop::RealtimeLoop(const RealtimeLoopConfig& config)
    : config_((config.throw_if_invalid(), config)),
      latency_(config.latency_histogram_bins, config.latency_bin_us),
      body_time_(config.latency_histogram_bins, config.latency_bin_us),
      saved_(std::make_unique<SavedState>()) {}

RealtimeLoop::~RealtimeLoop() {
#if ANTISWAY_RT_LINUX
  // The saved pthread_t may name a thread that has exited by now: only the thread that called
  // setup() gives its scheduling and affinity back here (memory is unlocked either way).
  if (saved_ && !pthread_equal(pthread_self(), saved_->thread)) {
    saved_->affinity_changed = false;
    saved_->sched_changed = false;
  }
#endif
  restore();
}

SetupReport RealtimeLoop::setup() {
  if (setup_done_) return report_;
  setup_done_ = true;
#if ANTISWAY_RT_LINUX
  saved_->thread = pthread_self();
#endif
  report_.items = {setup_memory(), setup_fifo(), setup_affinity()};
  return report_;
}

#if ANTISWAY_RT_LINUX
SetupItem RealtimeLoop::setup_memory() {
  if (!config_.lock_memory) return {"mlockall", SetupOutcome::kNotRequested, "lock_memory = false"};
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    const int err = errno;
    return {"mlockall", SetupOutcome::kRefused,
            errno_text(err) + "; needs CAP_IPC_LOCK or a larger RLIMIT_MEMLOCK (ulimit -l)"};
  }
  saved_->memory_locked = true;
  prefault_stack();
  return {"mlockall", SetupOutcome::kGranted, "MCL_CURRENT | MCL_FUTURE, stack prefaulted"};
}

SetupItem RealtimeLoop::setup_fifo() {
  if (config_.fifo_priority <= 0) return {"SCHED_FIFO", SetupOutcome::kNotRequested, "fifo_priority = 0"};
  const std::string asked = "priority " + std::to_string(config_.fifo_priority);
  int old_policy = SCHED_OTHER;
  sched_param old_param{};
  int err = pthread_getschedparam(saved_->thread, &old_policy, &old_param);
  if (err == 0) {
    sched_param p{};
    p.sched_priority = config_.fifo_priority;
    err = pthread_setschedparam(saved_->thread, SCHED_FIFO, &p);
  }
  if (err != 0)
    return {"SCHED_FIFO", SetupOutcome::kRefused,
            asked + ": " + errno_text(err) + "; needs CAP_SYS_NICE or RLIMIT_RTPRIO >= the priority (ulimit -r)"};
  saved_->sched_changed = true;
  saved_->policy = old_policy;
  saved_->param = old_param;
  return {"SCHED_FIFO", SetupOutcome::kGranted, asked};
}

SetupItem RealtimeLoop::setup_affinity() {
  if (config_.cpu < 0) return {"cpu affinity", SetupOutcome::kNotRequested, "cpu = -1"};
  const std::string asked = "cpu " + std::to_string(config_.cpu);
  cpu_set_t old_set;
  CPU_ZERO(&old_set);
  int err = pthread_getaffinity_np(saved_->thread, sizeof old_set, &old_set);
  if (err == 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<std::size_t>(config_.cpu), &set);
    err = pthread_setaffinity_np(saved_->thread, sizeof set, &set);
  }
  if (err != 0)
    return {"cpu affinity", SetupOutcome::kRefused,
            asked + ": " + errno_text(err) + (err == EINVAL ? "; that CPU is absent or not allowed for this process" : "")};
  saved_->affinity_changed = true;
  saved_->affinity = old_set;
  return {"cpu affinity", SetupOutcome::kGranted, asked};
}
#else
namespace {
const char* const kUnsupported = "not supported on this platform (Linux only)";
}  // namespace

SetupItem RealtimeLoop::setup_memory() {
  if (!config_.lock_memory) return {"mlockall", SetupOutcome::kNotRequested, "lock_memory = false"};
  return {"mlockall", SetupOutcome::kRefused, kUnsupported};
}

SetupItem RealtimeLoop::setup_fifo() {
  if (config_.fifo_priority <= 0) return {"SCHED_FIFO", SetupOutcome::kNotRequested, "fifo_priority = 0"};
  return {"SCHED_FIFO", SetupOutcome::kRefused, kUnsupported};
}

SetupItem RealtimeLoop::setup_affinity() {
  if (config_.cpu < 0) return {"cpu affinity", SetupOutcome::kNotRequested, "cpu = -1"};
  return {"cpu affinity", SetupOutcome::kRefused, kUnsupported};
}
#endif

void RealtimeLoop::restore() noexcept {
  if (!saved_) return;
#if ANTISWAY_RT_LINUX
  if (saved_->affinity_changed) {
    pthread_setaffinity_np(saved_->thread, sizeof saved_->affinity, &saved_->affinity);
    saved_->affinity_changed = false;
  }
  if (saved_->sched_changed) {
    pthread_setschedparam(saved_->thread, saved_->policy, &saved_->param);
    saved_->sched_changed = false;
  }
  if (saved_->memory_locked) {
    munlockall();
    saved_->memory_locked = false;
  }
#endif
}

std::int64_t monotonic_now_ns() noexcept { return now_ns(); }

std::int64_t wait_for_deadline(std::int64_t deadline_ns, LatencyHistogram& latency) noexcept {
  sleep_until_ns(deadline_ns);
  const std::int64_t wake = now_ns();
  latency.record_ns(wake - deadline_ns);
  return wake;
}

LoopPacing pace_after(std::int64_t deadline_ns, std::int64_t end_ns, std::int64_t period_ns) noexcept {
  LoopPacing p;
  const std::int64_t next = deadline_ns + period_ns;
  if (end_ns > next) {  // overrun: skip the deadlines already past and stay on the grid
    p.overrun = true;
    p.skipped = (end_ns - next) / period_ns + 1;
    p.advance += p.skipped;
  }
  return p;
}

void fill_stats(const LatencyHistogram& latency_histogram, const LatencyHistogram& body_histogram,
                LoopStats& stats) noexcept {
  const LatencyHistogram::Summary latency = latency_histogram.summary(), body_time = body_histogram.summary();
  stats.latency_min_us = latency.min_us;
  stats.latency_mean_us = latency.mean_us;
  stats.latency_p50_us = latency.p50_us;
  stats.latency_p99_us = latency.p99_us;
  stats.latency_max_us = latency.max_us;
  stats.latency_overflow = latency.overflow;
  stats.body_time_mean_us = body_time.mean_us;
  stats.body_time_p50_us = body_time.p50_us;
  stats.body_time_p99_us = body_time.p99_us;
  stats.body_time_max_us = body_time.max_us;
}

// Per cycle: wait for the deadline, run the body, account for an overrun, stop or go on.
LoopStats RealtimeLoop::run_erased(void* body, BodyFn call) {
  latency_.clear();
  body_time_.clear();
  LoopStats stats;
  const double period_s = config_.period_s;
  const auto period_ns = static_cast<std::int64_t>(std::llround(period_s * 1e9));

  // ---- from here on: no allocation; subnormals flushed (the caller's mode comes back) ----
  const ScopedFlushToZero ftz;
  const std::int64_t t0 = now_ns() + period_ns;  // first deadline, one period ahead
  std::int64_t slot = 0;
  std::int64_t end = t0;
  for (std::int64_t cycle = 0;; ++cycle) {
    const std::int64_t deadline = t0 + slot * period_ns;  // on the grid: no drift
    const std::int64_t wake = wait_for_deadline(deadline, latency_);
    const bool go_on = call(body, cycle, static_cast<double>(slot) * period_s);
    end = now_ns();
    body_time_.record_ns(end - wake);
    ++stats.cycles;
    const LoopPacing pacing = pace_after(deadline, end, period_ns);
    stats.overruns += pacing.overrun ? 1 : 0;
    stats.missed_deadlines += pacing.skipped;
    if (!go_on || (config_.max_cycles > 0 && stats.cycles >= config_.max_cycles)) break;
    slot += pacing.advance;
  }
  stats.elapsed_s = static_cast<double>(end - t0) * 1e-9;
  fill_stats(latency_, body_time_, stats);
  return stats;
}

}  // namespace antisway
