// Wake-up latency of RealtimeLoop under the conditions of docs/performance.md ("Latency under
// load"): the loop at --rate Hz for --seconds, each cycle one TDE-LQR update() and one control
// period of the simulated plant (4 RK4 steps, the paper's harmonic disturbance), as rt_host does.
// The timer slack of the thread is lowered to --slack-ns (PR_SET_TIMERSLACK; Linux's default is
// 50 us, which the kernel may add to every clock_nanosleep) before the loop starts.
//
//   antisway_rt_load --rate 500 --seconds 60 [--fifo 80] [--cpu 1] [--slack-ns 1] [--label L]
//
// Prints one JSON object: the setup outcome, latency p50 / p99 / p99.9 / max, overruns, missed
// deadlines and body time. A stressor, if any, runs outside (benchmarks/rt_load.sh).
#include <antisway/antisway.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#if defined(__linux__)
#include <sys/prctl.h>
#endif

int main(int argc, char** argv) {
  using namespace antisway;
  double rate = 500.0, seconds = 60.0;
  int fifo = 0, cpu = -1;
  long slack_ns = 1;
  std::string label = "run", load = "?";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    const char* v = argv[i + 1];
    if (a == "--rate") rate = std::atof(v);
    else if (a == "--seconds") seconds = std::atof(v);
    else if (a == "--fifo") fifo = std::atoi(v);
    else if (a == "--cpu") cpu = std::atoi(v);
    else if (a == "--slack-ns") slack_ns = std::atol(v);
    else if (a == "--label") label = v;
    else if (a == "--load") load = v;  // the load average before the run, recorded as given
    else {
      std::fprintf(stderr, "antisway_rt_load: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if (!(rate > 0.0 && rate <= 10000.0) || !(seconds > 0.0) || slack_ns < 1) {
    std::fprintf(stderr, "antisway_rt_load: --rate in (0, 10000], --seconds > 0, --slack-ns >= 1\n");
    return 2;
  }
  long slack_before = -1, slack_after = -1;
#if defined(__linux__)
  slack_before = prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0);
  prctl(PR_SET_TIMERSLACK, static_cast<unsigned long>(slack_ns), 0, 0, 0);
  slack_after = prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0);
#endif
  const double T = 1.0 / rate;
  TdeLqrConfig cc;
  cc.T = T;
  TdeLqr controller(cc);
  const CraneParams params;
  const Disturbance disturbance = Disturbance::paper_harmonic();
  State state;
  for (int i = kTh1; i <= kTh4; ++i) state.q[i] = 0.052;
  OnlineReference reference{ReferenceLimits{}};
  reference.reset(Vec2::Zero(), 0.0);
  reference.set_goal(Vec2(1.0, 1.0), 0.0, Vec2(10.0, 10.0));

  RealtimeLoopConfig rc;
  rc.period_s = T;
  rc.fifo_priority = fifo;
  rc.cpu = cpu;
  rc.lock_memory = true;
  rc.max_cycles = std::llround(seconds * rate);
  RealtimeLoop loop(rc);
  const SetupReport setup = loop.setup();
  const SetupItem* fifo_item = setup.find("SCHED_FIFO");
  ControlOutput out;
  constexpr int kSubsteps = 4;
  const double h = T / kSubsteps;
  bool ok = true;
  const LoopStats st = loop.run([&](std::int64_t cycle, double t) {
    Measurement m;
    m.q = state.q;
    m.qd = state.qd;
    controller.update(m, reference.sample(t), t, out);
    for (int j = 0; j < kSubsteps && ok; ++j)
      ok = rk4_step(params, state, t + j * h, h, out.force,
                    [&](double tau) { return disturbance.at(tau, cycle); }) == DynamicsStatus::kOk;
    return true;
  });
  loop.restore();
  const LatencyHistogram& lat = loop.latency();
  std::printf("{\"label\": \"%s\", \"load_before\": \"%s\", \"rate_hz\": %.0f, \"seconds\": %.1f, \"fifo_requested\": %d, "
              "\"fifo\": \"%s\", \"timer_slack_ns_before\": %ld, \"timer_slack_ns\": %ld, "
              "\"cycles\": %lld, \"overruns\": %lld, \"missed_deadlines\": %lld, "
              "\"latency_us\": {\"p50\": %.1f, \"p99\": %.1f, \"p999\": %.1f, \"max\": %.1f, \"mean\": %.2f}, "
              "\"body_us\": {\"p50\": %.1f, \"p99\": %.1f, \"max\": %.1f}, \"plant_ok\": %s}\n",
              label.c_str(), load.c_str(), rate, seconds, fifo, fifo_item ? to_string(fifo_item->outcome) : "?", slack_before,
              slack_after, static_cast<long long>(st.cycles), static_cast<long long>(st.overruns),
              static_cast<long long>(st.missed_deadlines), st.latency_p50_us, st.latency_p99_us,
              lat.percentile_us(0.999), st.latency_max_us, st.latency_mean_us, st.body_time_p50_us,
              st.body_time_p99_us, st.body_time_max_us, ok ? "true" : "false");
  return 0;
}
