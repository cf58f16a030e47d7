/* A PLC program in C, as an IEC 61131-3 program would drive the crane with PLCopen motion blocks
 * (antisway/antisway.h, ABI minor version 2; docs/operator.md): two axes (trolley x, bridge y),
 * one MC_MoveAbsolute, MC_MoveVelocity and MC_Stop instance per axis, a step sequence that calls
 * every block once per cycle, and TDE-LQR with the simulated crane behind the reference:
 *   step 0  MoveAbsolute x -> 1.0 m, y -> 0.5 m; on both Done:
 *   step 1  MoveVelocity x at 0.2 m/s (manual assist) for 7 s (InVelocity after 6 s), then:
 *   step 2  MoveAbsolute x -> 0.6 m (takes over: the jog reports CommandAborted); 3 s later:
 *   step 3  MC_Stop on x (takes over: CommandAborted), held 2 s after Done, then released:
 *   step 4  MoveAbsolute x -> 0, y -> 0; on both Done the cycle ends.
 * Every output edge is printed with its time. Exits non-zero when a call fails, a block reports
 * an error, or the crane does not end at the origin within 1 cm.
 *   c_host_motion */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "antisway/antisway.h"

#define CHECK(call)                                                                             \
  do {                                                                                          \
    as_status s_ = (call);                                                                      \
    if (s_ != AS_OK) {                                                                          \
      fprintf(stderr, "c_host_motion: %s failed: %s: %s\n", #call, as_status_string(s_), msg); \
      return 1;                                                                                 \
    }                                                                                           \
  } while (0)

/* The lab crane's reference limits (docs/cranes.md). */
#define VMAX 0.3
#define AMAX 0.05
#define JMAX 0.025

typedef struct axis_blocks {
  const char* name;
  as_motion_axis* axis;
  as_mc_block *move, *jog, *stop;
  as_mc_status move_out, jog_out, stop_out, last_move, last_jog, last_stop;
} axis_blocks;

static void report(double t, const char* axis, const char* block, const as_mc_status* now, const as_mc_status* was) {
  if (now->busy && !was->busy) printf("t = %7.3f s  %s %-14s Busy\n", t, axis, block);
  if (now->done && !was->done) printf("t = %7.3f s  %s %-14s Done\n", t, axis, block);
  if (now->in_velocity && !was->in_velocity) printf("t = %7.3f s  %s %-14s InVelocity\n", t, axis, block);
  if (now->command_aborted && !was->command_aborted) printf("t = %7.3f s  %s %-14s CommandAborted\n", t, axis, block);
  if (now->error && !was->error)
    printf("t = %7.3f s  %s %-14s Error %s\n", t, axis, block, as_mc_error_string(now->error_id));
}

static int errors(const axis_blocks* a) { return a->move_out.error || a->jog_out.error || a->stop_out.error; }

int main(void) {
  char msg[256] = "";
  const double T = 0.002;
  const double q0[6] = {0}, qd0[6] = {0};
  axis_blocks ax[2];
  as_config* law = as_config_create(AS_CONFIG_TDE_LQR);
  as_controller* controller = NULL;
  as_plant* plant = NULL;
  as_measurement m;
  as_reference_sample r;
  as_output out;
  int i, j, step = 0;
  long k, n;
  double t = 0.0, step_start = 0.0;
  /* The program's inputs to the blocks this cycle (the Execute of each instance). */
  int move_exec[2] = {1, 1}, jog_exec = 0, stop_exec = 0;
  double move_goal[2] = {1.0, 0.5};

  memset(ax, 0, sizeof ax);
  ax[0].name = "x";
  ax[1].name = "y";
  printf("antisway %s, C ABI %d.%d: PLCopen motion blocks\n", as_version(), (int)as_abi_version(),
         (int)as_abi_minor_version());
  if (!law) return 1;
  CHECK(as_controller_create(AS_CONTROLLER_TDE_LQR, law, NULL, NULL, NULL, &controller, msg, sizeof msg));
  CHECK(as_plant_create(NULL, q0, qd0, &plant, msg, sizeof msg));
  for (i = 0; i < 2; ++i) {
    CHECK(as_motion_axis_create(VMAX, AMAX, JMAX, 0.0, 0.0, &ax[i].axis, msg, sizeof msg));
    CHECK(as_mc_create(AS_MC_MOVE_ABSOLUTE, &ax[i].move));
    CHECK(as_mc_create(AS_MC_MOVE_VELOCITY, &ax[i].jog));
    CHECK(as_mc_create(AS_MC_STOP, &ax[i].stop));
  }

  /* ---- the cyclic task: no allocation from here on ---- */
  for (k = 0; step < 5 && k < (long)(200.0 / T); ++k) {
    t = (double)k * T;
    for (i = 0; i < 2; ++i) {
      axis_blocks* a = &ax[i];
      a->last_move = a->move_out;
      a->last_jog = a->jog_out;
      a->last_stop = a->stop_out;
      CHECK(as_mc_move_absolute(a->move, a->axis, move_exec[i], move_goal[i], VMAX, AMAX, JMAX, t, &a->move_out));
      CHECK(as_mc_move_velocity(a->jog, a->axis, i == 0 && jog_exec, 0.2, t, &a->jog_out));
      CHECK(as_mc_stop(a->stop, a->axis, i == 0 && stop_exec, t, &a->stop_out));
      report(t, a->name, "MC_MoveAbsolute", &a->move_out, &a->last_move);
      report(t, a->name, "MC_MoveVelocity", &a->jog_out, &a->last_jog);
      report(t, a->name, "MC_Stop", &a->stop_out, &a->last_stop);
      if (errors(a)) return 1;
    }
    /* The step sequence (an SFC's transitions), evaluated on this cycle's outputs. */
    switch (step) {
      case 0:
        if (ax[0].move_out.done && ax[1].move_out.done) {
          move_exec[0] = move_exec[1] = 0;
          jog_exec = 1;
          step = 1, step_start = t;
        }
        break;
      case 1:
        if (t - step_start >= 7.0) {
          move_goal[0] = 0.6, move_exec[0] = 1;
          step = 2, step_start = t;
        }
        break;
      case 2:
        jog_exec = 0;
        if (t - step_start >= 3.0) {
          move_exec[0] = 0, stop_exec = 1;
          step = 3, step_start = t;
        }
        break;
      case 3:
        if (ax[0].stop_out.done && t - step_start >= 2.0) {
          stop_exec = 0;
          move_goal[0] = move_goal[1] = 0.0;
          step = 4;
        }
        break;
      case 4:
        move_exec[0] = move_exec[1] = 1;
        if (ax[0].move_out.done && ax[1].move_out.done && t > step_start) step = 5;
        break;
    }
    /* The controller tracks the axes' reference on the simulated crane. */
    for (i = 0; i < 2; ++i) CHECK(as_motion_axis_sample(ax[i].axis, t, &r.pos[i], &r.vel[i], &r.acc[i]));
    CHECK(as_plant_state(plant, &m, NULL));
    CHECK(as_controller_update(controller, &m, &r, t, &out));
    if (out.status == 3) return 1;
    for (j = 0; j < 4; ++j) CHECK(as_plant_step(plant, out.force, NULL, T / 4));
  }
  /* Settle 10 s at rest, then the crane must be at the origin. */
  for (n = k + (long)(10.0 / T); k < n; ++k) {
    t = (double)k * T;
    for (i = 0; i < 2; ++i) CHECK(as_motion_axis_sample(ax[i].axis, t, &r.pos[i], &r.vel[i], &r.acc[i]));
    CHECK(as_plant_state(plant, &m, NULL));
    CHECK(as_controller_update(controller, &m, &r, t, &out));
    for (j = 0; j < 4; ++j) CHECK(as_plant_step(plant, out.force, NULL, T / 4));
  }
  CHECK(as_plant_state(plant, &m, NULL));
  printf("cycle %s at t = %.3f s; trolley at (%.4f, %.4f) m, payload swing %.1e rad\n", step == 5 ? "done" : "NOT done",
         t, m.q[0], m.q[1], fmax(fabs(m.q[4]), fabs(m.q[5])));
  for (i = 0; i < 2; ++i) {
    as_mc_destroy(ax[i].move);
    as_mc_destroy(ax[i].jog);
    as_mc_destroy(ax[i].stop);
    as_motion_axis_destroy(ax[i].axis);
  }
  as_controller_destroy(controller);
  as_plant_destroy(plant);
  as_config_destroy(law);
  return step == 5 && fabs(m.q[0]) < 0.01 && fabs(m.q[1]) < 0.01 ? 0 : 1;
}
