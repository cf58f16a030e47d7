// Latency distribution of the controllers' update(): N calls (default 1e6) with the inputs of a
// recorded Scenario 1 run, each timed on its own with std::chrono::steady_clock
// (clock_gettime(CLOCK_MONOTONIC) through the vDSO). Prints p50, p90, p99, p99.9, p99.99 and max,
// and the same for an empty timed region (the cost of reading the clock twice), which is
// included in every sample and is not subtracted.
//
//   antisway_latency [--calls N] [--json FILE]
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "antisway/control/asmc_tde.hpp"
#include "antisway/control/smc_sac.hpp"
#include "recorded.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using antisway::Controller;
using antisway::ControlOutput;

struct Percentiles {
  std::string name;
  double mean, p50, p90, p99, p999, p9999, max;
};

Percentiles summarise(const std::string& name, std::vector<std::int64_t>& ns) {
  std::sort(ns.begin(), ns.end());
  auto at = [&](double q) {
    const std::size_t i = std::min(ns.size() - 1, static_cast<std::size_t>(q * static_cast<double>(ns.size())));
    return static_cast<double>(ns[i]);
  };
  double sum = 0.0;
  for (auto v : ns) sum += static_cast<double>(v);
  return {name, sum / static_cast<double>(ns.size()), at(0.5), at(0.9), at(0.99), at(0.999), at(0.9999),
          static_cast<double>(ns.back())};
}

// Times `calls` updates; the recorded run is replayed (with reset()) as often as needed.
Percentiles time_updates(const char* name, Controller& ctrl, std::int64_t calls, volatile double& sink) {
  const auto& rec = antisway::bench::recorded_scenario1();
  const std::int64_t n = rec.size();
  std::vector<std::int64_t> ns(static_cast<std::size_t>(calls));
  ControlOutput out;
  // Warm-up: one replay untimed.
  for (std::int64_t k = 0; k < n; ++k) ctrl.update(rec.m[static_cast<std::size_t>(k)], rec.reference[static_cast<std::size_t>(k)], static_cast<double>(k) * rec.T, out);
  ctrl.reset();
  std::int64_t k = 0;
  for (std::int64_t i = 0; i < calls; ++i) {
    if (k == n) {
      ctrl.reset();
      k = 0;
    }
    const auto& m = rec.m[static_cast<std::size_t>(k)];
    const double t = static_cast<double>(k) * rec.T;
    const auto t0 = Clock::now();
    ctrl.update(m, rec.reference[static_cast<std::size_t>(k)], t, out);
    const auto t1 = Clock::now();
    sink = sink + out.force[0];
    ns[static_cast<std::size_t>(i)] = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
    ++k;
  }
  return summarise(name, ns);
}

Percentiles time_clock(std::int64_t calls) {
  std::vector<std::int64_t> ns(static_cast<std::size_t>(calls));
  for (std::int64_t i = 0; i < calls; ++i) {
    const auto t0 = Clock::now();
    const auto t1 = Clock::now();
    ns[static_cast<std::size_t>(i)] = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
  }
  return summarise("clock_overhead", ns);
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t calls = 1000000;
  const char* json = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--calls") && i + 1 < argc) calls = std::atoll(argv[++i]);
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc) json = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--calls N] [--json FILE]\n", argv[0]);
      return 2;
    }
  }
  if (calls < 1) calls = 1;
  volatile double sink = 0.0;
  antisway::AsmcTde asmc;
  antisway::SmcSac sac_model(antisway::SmcSacReading::kModel);
  std::vector<Percentiles> rows;
  rows.push_back(time_clock(calls));
  rows.push_back(time_updates("asmc_tde", asmc, calls, sink));
  rows.push_back(time_updates("smc_sac_model", sac_model, calls, sink));

  std::printf("update() latency, %lld calls each, recorded Scenario 1 inputs [ns]\n", static_cast<long long>(calls));
  std::printf("%-16s %9s %9s %9s %9s %9s %9s %9s\n", "", "mean", "p50", "p90", "p99", "p99.9", "p99.99", "max");
  for (const auto& r : rows)
    std::printf("%-16s %9.1f %9.0f %9.0f %9.0f %9.0f %9.0f %9.0f\n", r.name.c_str(), r.mean, r.p50, r.p90, r.p99,
                r.p999, r.p9999, r.max);
  std::printf("(each sample includes one clock_overhead; nothing is subtracted)\n");
  if (json) {
    FILE* f = std::fopen(json, "w");
    if (!f) {
      std::perror(json);
      return 1;
    }
    std::fprintf(f, "{\"calls\": %lld, \"unit\": \"ns\", \"rows\": [", static_cast<long long>(calls));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      std::fprintf(f,
                   "%s{\"name\": \"%s\", \"mean\": %.3f, \"p50\": %.0f, \"p90\": %.0f, \"p99\": %.0f, \"p99.9\": %.0f, "
                   "\"p99.99\": %.0f, \"max\": %.0f}",
                   i ? ", " : "", r.name.c_str(), r.mean, r.p50, r.p90, r.p99, r.p999, r.p9999, r.max);
    }
    std::fprintf(f, "]}\n");
    std::fclose(f);
  }
  return sink == 12345.678 ? 3 : 0;  // keep the sink alive
}
