// rt_host: the ASMC-TDE controller at 500 Hz against the simulated crane with a hoist, paced in
// real time, with goals sent by an operator thread while the crane moves and the rope lowers.
//
//   rt_host [--duration S] [--second-goal-at S] [--jog-at S] [--stop-at S] [--fifo PRIORITY] [--cpu N]
//           [--mlock] [--sensors ideal|lab|industrial]
//
// An operator thread sends a first goal, (1.5, 1.0) m with the rope lowered from 1.0 m to 1.5 m,
// at once and a second one, (0.5, 2.0) m with the rope lifted to 0.8 m, at --second-goal-at
// seconds, in the middle of the first move, through a lock-free single-producer/single-consumer
// mailbox. Every 2 ms deadline the RT thread takes what arrived (no lock, no allocation), hands
// the trolley goal to the online reference generator and the rope length to the rope-length
// reference (each re-plans from its current position, velocity and acceleration), reads the
// plant state, controller.update() with this cycle's reference sample and the rope length and
// rate, the hoist position loop (force mode) with the rope's reference, then integrates the
// 7-DOF plant (the rope length a coordinate) over the next period (4 RK4 steps of 0.5 ms, the
// trolley and hoist forces held, the paper's harmonic disturbance). With --jog-at S the operator
// takes over at S seconds as with a joystick: a jog of (0.2, -0.1) m/s with the rope lowering at
// 0.05 m/s, sent through the same mailbox, and 2 s later a jog of zero that stops both (the
// reference generators take each from the current motion, within their limits). The trolley's
// reference is the simulator's operator reference (OperatorReference): the jog is shaped on the
// swing modes at the measured rope length for the controller, a tracking law, and every switch
// is continuous. With --stop-at S the operator stops at S seconds (to rest within the limits,
// the rope too). Prints what the host
// granted, the wake-up latency, the controller's update time, the goals and the tracking
// result. With --sensors lab or industrial the controller is given the estimate of the Kalman
// state estimator (StateEstimator) from that sensor preset's readings (SensorChain) instead of
// the exact state, as a real host would: sensors and estimator run in the same RT cycle; the
// rope length is then the preset's hoist encoder reading and its rate is not measured (NaN: the
// hoist loop takes the reference's rate, the controller a zero rate).
// Exit status: 0 on success, 1 if the plant diverged, 2 on bad arguments.
#include <antisway/antisway.hpp>
#include <antisway/control/hoist_loop.hpp>
#include <antisway/control/hoist_reference.hpp>
#include <antisway/control/operator_reference.hpp>
#include <antisway/model/hoist_integrator.hpp>
#include <antisway/rt/mailbox.hpp>

#include <algorithm>
#include <chrono>
#include <atomic>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <thread>

namespace {

struct Options {
  double duration = 12.0;        // [s]
  double second_goal_at = 4.0;   // [s] after the start
  double jog_at = 0.0;           // [s] after the start; 0: no jog
  double stop_at = 0.0;          // [s] after the start; 0: no operator stop
  int fifo = 0;           // SCHED_FIFO priority, 0 = normal scheduling
  int cpu = -1;           // CPU to pin to, -1 = any
  bool mlock = false;
  const char* sensors = "ideal";  // a SensorConfig preset
};

void usage() {
  std::printf("usage: rt_host [--duration S] [--second-goal-at S] [--jog-at S] [--stop-at S] [--fifo PRIORITY]\n"
              "               [--cpu N] [--mlock] [--sensors ideal|lab|industrial]\n"
              "  --duration S        run for S seconds of real time (default 12)\n"
              "  --second-goal-at S  when the operator sends the second goal (default 4)\n"
              "  --jog-at S          when the operator jogs for 2 s, then stops (default: no jog)\n"
              "  --stop-at S         when the operator presses stop (default: no stop)\n"
              "  --fifo PRIORITY  ask for SCHED_FIFO at PRIORITY in 1..99 (default 0: do not ask)\n"
              "  --cpu N          pin the loop to CPU N (default -1: do not pin)\n"
              "  --mlock          lock all memory (mlockall)\n"
              "  --sensors NAME   feed the controller the Kalman estimate from this sensor preset (default ideal)\n");
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const char* arg = argv[i];
    if (std::strcmp(arg, "--help") == 0 || std::strcmp(arg, "-h") == 0) return usage(), false;
    if (std::strcmp(arg, "--mlock") == 0) {
      o.mlock = true;
      continue;
    }
    if (std::strcmp(arg, "--sensors") == 0) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "rt_host: --sensors needs a value\n");
        return false;
      }
      o.sensors = argv[++i];  // checked by sensor_preset() at set-up
      continue;
    }
    const bool is_second = std::strcmp(arg, "--second-goal-at") == 0;
    const bool is_jog = std::strcmp(arg, "--jog-at") == 0;
    const bool is_stop = std::strcmp(arg, "--stop-at") == 0;
    const bool is_duration = std::strcmp(arg, "--duration") == 0 || is_second || is_jog || is_stop;
    if (!is_duration && std::strcmp(arg, "--fifo") != 0 && std::strcmp(arg, "--cpu") != 0) {
      std::fprintf(stderr, "rt_host: unknown argument '%s'\n", arg);
      return usage(), false;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "rt_host: %s needs a value\n", arg);
      return false;
    }
    const char* value = argv[++i];
    char* end = nullptr;
    const double v = std::strtod(value, &end);
    if (end == value || *end != '\0' || !std::isfinite(v) || (!is_duration && v != std::floor(v))) {
      std::fprintf(stderr, "rt_host: bad value '%s' for %s\n", value, arg);
      return false;
    }
    if (is_duration) {
      if (!(v > 0.0 && v <= 86400.0)) {
        std::fprintf(stderr, "rt_host: %s must be in (0, 86400] s\n", arg);
        return false;
      }
      (is_stop ? o.stop_at : is_jog ? o.jog_at : is_second ? o.second_goal_at : o.duration) = v;
    } else if (std::strcmp(arg, "--fifo") == 0) {
      o.fifo = static_cast<int>(std::clamp(v, -1e6, 1e6));  // range checked by RealtimeLoopConfig
    } else {
      o.cpu = static_cast<int>(std::clamp(v, -1e6, 1e6));
    }
  }
  return true;
}

double deg(double rad) { return rad * 57.29577951308232; }

// One operator command: a trolley goal or jog, and the hook rope length at the goal's end or the
// rope's jog speed (NaN: no command for the rope); or the operator stop (trolley and rope).
struct HostCommand {
  antisway::ReferenceCommand trolley;
  bool stop = false;
  double rope_length = std::numeric_limits<double>::quiet_NaN();
  double rope_rate = std::numeric_limits<double>::quiet_NaN();  // [m/s], positive lowers
};

// Sleeps until `at` in short steps, so that a stop request does not wait; false when stopped.
bool sleep_until(std::chrono::steady_clock::time_point at, const std::atomic<bool>& stop) {
  while (!stop.load(std::memory_order_relaxed) && std::chrono::steady_clock::now() < at)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return !stop.load(std::memory_order_relaxed);
}

}  // namespace

// SIGINT / SIGTERM end the loop at the next cycle; the statistics are printed as after a full run.
// A lock-free atomic is what a signal handler may touch.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the stop flag must be lock-free for the signal handler");
extern "C" void request_stop(int) { g_stop.store(true, std::memory_order_relaxed); }

int main(int argc, char** argv) {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  Options opt;
  if (!parse(argc, argv, opt)) return 2;
  using namespace antisway;
  try {
    // ---- set-up: everything that allocates or may throw happens here ----
    const CraneParams params;  // Table 1
    params.throw_if_invalid();
    const Disturbance disturbance = Disturbance::paper_harmonic();
    const HoistParams hoist;  // the rope range [0.2, 2] m, the drum's inertia, the hoist's friction
    hoist::HoistState state;  // q = [x, y, th1..th4, l1]
    for (int i = kTh1; i <= kTh4; ++i) state.q[i] = 0.052;  // initial swing [rad]
    state.q[hoist::kL1] = params.l1;                          // the rope at rest at 1 m

    AsmcTde controller;  // Table 1 gains, T = 2 ms
    const double T = controller.period();
    const SensorConfig sensor_config = sensor_preset(opt.sensors);  // throws ConfigError naming the preset
    const bool sensed = !sensor_config.ideal();
    SensorChain sensors(sensor_config, T);
    sensors.reset(state.q.head<6>());
    sensors.reset_rope(params.l1);
    EstimatorConfig estimator_config;
    estimator_config.kind = EstimatorKind::kKalman;
    StateEstimator estimator(estimator_config, sensor_config, T);  // gains computed here
    SensorReading reading;
    Estimate estimate;
    std::int64_t sensed_until = 0;  // control samples the sensors and the estimator have seen
    ReferenceLimits limits;  // move durations derived from these
    limits.max_velocity = Vec2(0.4, 0.4);
    limits.max_acceleration = Vec2(0.3, 0.3);
    limits.max_jerk = Vec2(1.0, 1.0);  // a jog's (a goal's quintic is timed by speed and acceleration)
    HoistLimits hoist_limits;
    hoist_limits.max_hoist_velocity = 0.1;
    hoist_limits.max_hoist_acceleration = 0.1;
    // The jog shaped for a law that tracks the reference, over the hoist's rope range; no move back
    // after a stop (it is planned on a fixed rope).
    const OperatorReferenceOptions operator_options = operator_reference_options(controller, true, false, false);
    OperatorReference reference(params, limits, T, Vec2(hoist.min_rope_length, hoist.max_rope_length), operator_options);
    reference.reset(Vec2::Zero(), 0.0);
    HoistReference rope_reference(hoist, hoist_limits);
    rope_reference.reset(params.l1, 0.0);
    HoistLoop hoist_loop(HoistLoopConfig{}, params, hoist, DriveMode::kForce, T);  // no brake: always open
    rt::SpscMailbox<HostCommand, 16> mailbox;  // operator thread -> RT thread
    constexpr int kSubsteps = 4;
    const double h = T / kSubsteps;

    RealtimeLoopConfig rc;
    rc.period_s = T;
    rc.fifo_priority = opt.fifo;
    rc.cpu = opt.cpu;
    rc.lock_memory = opt.mlock;
    rc.max_cycles = std::max<std::int64_t>(1, std::llround(opt.duration / T));
    RealtimeLoop loop(rc);  // throws ConfigError naming a bad field
    std::printf("rt_host: %s at %.0f Hz for %.3f s (%lld cycles), sensors '%s'%s\nsetup:\n%s", controller.name(),
                1.0 / T, opt.duration, static_cast<long long>(rc.max_cycles), opt.sensors,
                sensed ? " through the Kalman estimator" : " (the exact state)", loop.setup().to_string().c_str());

    LatencyHistogram update_time(20000, 0.05);  // 50 ns bins up to 1 ms
    struct Received {
      double t = 0.0;
      ReferenceResult result = ReferenceResult::kOk;
      double goal[2] = {0.0, 0.0};
      double ends = 0.0;  // when the move it started ends [s]
      bool jog = false;   // a jog: goal[] holds its speed [m/s]
      double rope = 0.0;  // its rope length [m] (a jog: rope speed [m/s]), NaN: none
      HoistReferenceResult rope_result = HoistReferenceResult::kOk;
      double rope_ends = 0.0;  // when the rope's move ends [s]
      bool stop = false;       // the operator stop (a jog to rest)
    };
    Received received[8];
    int num_received = 0;
    std::int64_t refused_or_extra = 0;
    ControlOutput out;
    Vec2 force = Vec2::Zero();        // zero-order hold between samples
    double hoist_force = -(params.m1 + params.m2) * params.g;  // holds the load until the first update
    double max_hoist_force = 0.0;
    double rope_ref = params.l1;
    MeasurementFault first_fault = MeasurementFault::kNone;  // the cause of a latched fault
    double first_fault_t = 0.0;
    std::int64_t plant_periods = 0;   // periods the plant has been integrated over
    DynamicsStatus plant_status = DynamicsStatus::kOk;
    double max_swing[4] = {0, 0, 0, 0};
    double last_t = 0.0;
    hoist::Vec7 last_q = state.q;  // the plant's state at the last sample
    bool diverged = false;

    // Integrates the plant up to the start of period `k` with the held force.
    auto advance_plant_to = [&](std::int64_t k) {
      for (; plant_periods < k; ++plant_periods) {
        const double t0 = static_cast<double>(plant_periods) * T;
        const std::int64_t interval = plant_periods;
        for (int j = 0; j < kSubsteps && plant_status == DynamicsStatus::kOk; ++j)
          plant_status = hoist::rk4_step(params, hoist, state, t0 + j * h, h, hoist::Vec3(force[0], force[1], hoist_force),
                                         [&](double tau) { return disturbance.at(tau, interval); });
        if (plant_status != DynamicsStatus::kOk) return false;
      }
      return true;
    };

    // The operator: two goals, the second in the middle of the first move; the first lowers the
    // rope during its travel, the second lifts it; with --jog-at a jog of trolley and rope, and
    // 2 s later a jog of zero that stops them.
    struct Timed {
      double at;  // [s] after the start
      HostCommand command;
    };
    Timed plan[5];
    int planned = 0;
    auto goal = [](double x, double y, double rope) {
      HostCommand c;
      c.trolley.value[0] = x;
      c.trolley.value[1] = y;
      c.rope_length = rope;
      return c;
    };
    auto jog = [](double vx, double vy, double rope_rate) {
      HostCommand c;
      c.trolley.kind = ReferenceCommand::Kind::kVelocity;
      c.trolley.value[0] = vx;
      c.trolley.value[1] = vy;
      c.rope_rate = rope_rate;
      return c;
    };
    plan[planned++] = {0.0, goal(1.5, 1.0, 1.5)};
    plan[planned++] = {opt.second_goal_at, goal(0.5, 2.0, 0.8)};
    if (opt.jog_at > 0.0) {
      plan[planned++] = {opt.jog_at, jog(0.2, -0.1, 0.05)};
      plan[planned++] = {opt.jog_at + 2.0, jog(0.0, 0.0, 0.0)};
    }
    if (opt.stop_at > 0.0) {
      HostCommand stop;
      stop.stop = true;
      plan[planned++] = {opt.stop_at, stop};
    }
    std::stable_sort(plan, plan + planned, [](const Timed& a, const Timed& b) { return a.at < b.at; });
    const auto t_start = std::chrono::steady_clock::now();
    std::thread operator_thread([&] {
      for (int i = 0; i < planned; ++i) {
        const auto at = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(plan[i].at));
        if (!sleep_until(t_start + at, g_stop)) return;
        mailbox.push(plan[i].command);  // a full mailbox is counted in dropped()
      }
    });

    // ---- the real-time part: no allocation, no lock, no exception ----
    const LoopStats stats = loop.run([&](std::int64_t, double t) {
      if (g_stop.load(std::memory_order_relaxed)) return false;
      const std::int64_t k = std::llround(t / T);
      // The plant keeps moving during missed deadlines (after an overrun): catch up first.
      if (!advance_plant_to(k)) return false;
      HostCommand command;
      while (mailbox.pop(command)) {  // bounded: at most the mailbox's capacity
        const bool is_jog = command.trolley.kind == ReferenceCommand::Kind::kVelocity || command.stop;
        const Vec2 value(command.trolley.value[0], command.trolley.value[1]);
        const ReferenceResult res = command.stop ? reference.stop(t, out.reference)
                                    : is_jog     ? reference.jog(value, t)
                                                 : reference.set_goal(value, t, Vec2(command.trolley.duration[0],
                                                                                     command.trolley.duration[1]));
        const double rope = command.stop ? 0.0 : is_jog ? command.rope_rate : command.rope_length;
        const HoistReferenceResult rope_res = std::isnan(rope) ? HoistReferenceResult::kOk
                                              : is_jog         ? rope_reference.set_velocity(rope, t)
                                                               : rope_reference.set_goal(rope, t);
        if (num_received < 8)
          received[num_received++] = {t,
                                      res,
                                      {command.trolley.value[0], command.trolley.value[1]},
                                      std::max(reference.ramp().move_end(0), reference.ramp().move_end(1)),
                                      is_jog,
                                      rope,
                                      rope_res,
                                      rope_reference.move_end(),
                                      command.stop};
        else ++refused_or_extra;
      }
      const HoistSample rope_r = rope_reference.sample(t);
      Measurement m;
      m.q = state.q.head<6>();
      m.qd = state.qd.head<6>();
      m.rope_length = state.q[hoist::kL1];  // the hoist encoder
      m.rope_rate = state.qd[hoist::kL1];
      if (sensed) {  // the sensors sampled every period, missed deadlines included
        for (; sensed_until <= k; ++sensed_until) {
          sensors.sample(sensed_until, state.q.head<6>(), reading);
          sensors.sample_rope(sensed_until, state.q[hoist::kL1], reading);
          estimator.update(reading, force, estimate);
        }
        m.q = estimate.q;
        m.qd = estimate.qd;
        m.rope_length = reading.rope_length;  // NaN while the encoder drops out: the loop holds
        m.rope_rate = std::numeric_limits<double>::quiet_NaN();
      }
      const ReferenceSample r = reference.sample(t, m.rope_length, m.rope_rate);
      const auto start = std::chrono::steady_clock::now();
      controller.update(m, r, t, out);
      update_time.record_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                std::chrono::steady_clock::now() - start).count());
      if (first_fault == MeasurementFault::kNone && out.fault != MeasurementFault::kNone) {
        first_fault = out.fault;
        first_fault_t = t;
      }
      force = out.force;
      hoist_force = hoist_loop.update(rope_r, m.rope_length, m.rope_rate, true).value;
      max_hoist_force = std::max(max_hoist_force, std::abs(hoist_force));
      rope_ref = rope_r.length;
      last_t = t;
      last_q = state.q;  // the true state, whatever the controller was given
      for (int i = 0; i < 4; ++i) max_swing[i] = std::max(max_swing[i], std::abs(state.q[kTh1 + i]));
      diverged = !state.q.allFinite() || state.q.segment<4>(kTh1).cwiseAbs().maxCoeff() > 1.5 ||
                 state.q[hoist::kL1] < hoist.min_rope_length || state.q[hoist::kL1] > hoist.max_rope_length;
      return !diverged && advance_plant_to(k + 1);
    });
    loop.restore();
    operator_thread.join();

    // ---- report ----
    if (g_stop.load(std::memory_order_relaxed)) std::printf("rt_host: stopped by a signal; statistics so far\n");
    std::printf("loop: %lld cycles in %.3f s, %lld overruns, %lld missed deadlines\n",
                static_cast<long long>(stats.cycles), stats.elapsed_s, static_cast<long long>(stats.overruns),
                static_cast<long long>(stats.missed_deadlines));
    std::printf("wake-up latency [us]: p50 %.1f  p99 %.1f  max %.1f  (mean %.1f, min %.1f)\n", stats.latency_p50_us,
                stats.latency_p99_us, stats.latency_max_us, stats.latency_mean_us, stats.latency_min_us);
    std::printf("loop body [us]:       p50 %.1f  p99 %.1f  max %.1f  (controller + 4 RK4 steps)\n",
                stats.body_time_p50_us, stats.body_time_p99_us, stats.body_time_max_us);
    std::printf("controller update [us]: p50 %.2f  p99 %.2f  max %.2f\n", update_time.percentile_us(0.5),
                update_time.percentile_us(0.99), update_time.max_us());
    for (int i = 0; i < num_received; ++i) {
      const Received& c = received[i];
      if (c.jog && c.stop) {
        std::printf("command %d: stop received at t = %.3f s: %s\n", i + 1, c.t, to_string(c.result));
        continue;
      }
      if (c.jog) {
        std::printf("command %d: jog (%.2f, %.2f) m/s received at t = %.3f s: %s\n", i + 1, c.goal[0], c.goal[1], c.t,
                    to_string(c.result));
        if (!std::isnan(c.rope)) std::printf("  rope jog %+.3f m/s: %s\n", c.rope, to_string(c.rope_result));
        continue;
      }
      std::printf("command %d: goal (%.2f, %.2f) m received at t = %.3f s: %s; planned to arrive at t = %.3f s\n",
                  i + 1, c.goal[0], c.goal[1], c.t, to_string(c.result), c.ends);
      if (!std::isnan(c.rope))
        std::printf("  rope to %.2f m: %s; planned to arrive at t = %.3f s\n", c.rope, to_string(c.rope_result),
                    c.rope_ends);
    }
    std::printf("mailbox: %d commands received, %lld more, %zu dropped (full)\n", num_received,
                static_cast<long long>(refused_or_extra), mailbox.dropped());
    std::printf("at t = %.3f s: trolley (%.4f, %.4f) m, reference (%.4f, %.4f) m, tracking error (%+.2e, %+.2e) m\n",
                last_t, last_q[kX], last_q[kY], out.reference.pos[0], out.reference.pos[1], out.e_a[0], out.e_a[1]);
    std::printf("rope: %.4f m, reference %.4f m (error %+.2e m); largest hoist force %.1f N (the load's weight %.1f N)\n",
                last_q[hoist::kL1], rope_ref, last_q[hoist::kL1] - rope_ref, max_hoist_force,
                (params.m1 + params.m2) * params.g);
    std::printf("max swing [deg]:   th1 %.3f  th2 %.3f  th3 %.3f  th4 %.3f  (initial %.3f each)\n",
                deg(max_swing[0]), deg(max_swing[1]), deg(max_swing[2]), deg(max_swing[3]), deg(0.052));
    std::printf("final swing [deg]: th1 %+.3f  th2 %+.3f  th3 %+.3f  th4 %+.3f\n", deg(last_q[kTh1]),
                deg(last_q[kTh2]), deg(last_q[kTh3]), deg(last_q[kTh4]));
    std::printf("controller status at the end: %s\n", to_string(out.status));
    if (first_fault != MeasurementFault::kNone)
      std::printf("first fault sample at t = %.3f s: %s\n", first_fault_t, to_string(first_fault));
    if (plant_status != DynamicsStatus::kOk || diverged) {
      std::fprintf(stderr, "rt_host: the plant %s\n", diverged ? "diverged" : to_string(plant_status));
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rt_host: %s\n", e.what());
    return 2;
  }
}
