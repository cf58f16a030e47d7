/* A PLC task in C that lowers the load while the trolley travels, through the C ABI only
 * (antisway/antisway.h, ABI minor version 3): TDE-LQR on the trolley, the rope-length reference
 * and the hoist position loop on the hoist, the 7-DOF crane simulated. Each cycle of T = 2 ms:
 * read the measurement with the hoist encoder's rope length and rate, sample both references,
 * update the controller and the hoist loop, write the trolley and hoist forces. The paper's
 * crane moves to (1, 0.5) m in 10 s while the rope pays out from 0.6 m to 1.4 m (0.08 m/s,
 * 0.1 m/s^2). Exits non-zero when a call fails, the rope misses its goal by more than 1 mm or
 * the trolley its goal by more than 1 cm.
 *   c_host_hoist [duration_s] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "antisway/antisway.h"

#define CHECK(call)                                                                       \
  do {                                                                                    \
    as_status s_ = (call);                                                                \
    if (s_ != AS_OK) {                                                                    \
      fprintf(stderr, "c_host_hoist: %s failed: %s: %s\n", #call, as_status_string(s_), msg); \
      return 1;                                                                           \
    }                                                                                     \
  } while (0)

int main(int argc, char** argv) {
  char msg[256] = "";
  const double duration = argc > 1 ? atof(argv[1]) : 30.0;
  const double T = 0.002, nan = NAN;
  const int substeps = 4;
  const double q0[7] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.6}, qd0[7] = {0};
  const double start[2] = {0.0, 0.0}, goal[2] = {1.0, 0.5}, move[2] = {10.0, 10.0};
  as_config *law, *limits, *hoist_limits, *nominal;
  as_controller* controller = NULL;
  as_reference* reference = NULL;
  as_hoist_reference* rope_reference = NULL;
  as_hoist_loop* loop = NULL;
  as_hoist_plant* plant = NULL;
  as_measurement_v3 m;
  as_reference_sample r;
  as_hoist_sample rope;
  as_hoist_command hoist;
  as_output out;
  double q[7], qd[7], force[3], max_hoist_force = 0.0;
  long k, n = (long)(duration / T + 0.5);
  int j, i, result = 0;

  printf("antisway %s, C ABI version %d.%d\n", as_version(), (int)as_abi_version(), (int)as_abi_minor_version());
  law = as_config_create(AS_CONFIG_TDE_LQR);
  limits = as_config_create(AS_CONFIG_REFERENCE);
  hoist_limits = as_config_create(AS_CONFIG_HOIST_LIMITS);
  nominal = as_config_create(AS_CONFIG_CRANE);
  if (!law || !limits || !hoist_limits || !nominal) return 1;
  CHECK(as_config_set(nominal, "l1", 0, 0.6, msg, sizeof msg)); /* the rope length at the start */
  CHECK(as_config_set(hoist_limits, "max_hoist_velocity", 0, 0.08, msg, sizeof msg));
  CHECK(as_config_set(hoist_limits, "max_hoist_acceleration", 0, 0.1, msg, sizeof msg));
  CHECK(as_controller_create(AS_CONTROLLER_TDE_LQR, law, nominal, NULL, NULL, &controller, msg, sizeof msg));
  CHECK(as_reference_create(limits, start, 0.0, &reference, msg, sizeof msg));
  CHECK(as_hoist_reference_create(NULL, hoist_limits, q0[6], 0.0, &rope_reference, msg, sizeof msg));
  CHECK(as_hoist_loop_create(NULL, NULL, NULL, AS_HOIST_FORCE, T, &loop, msg, sizeof msg));
  CHECK(as_hoist_plant_create(NULL, NULL, q0, qd0, &plant, msg, sizeof msg));
  /* A rope goal beyond the hoist's range is refused, the plan unchanged: */
  CHECK(as_hoist_reference_set_goal(rope_reference, 2.5, 0.0, nan, &result));
  printf("rope goal 2.5 m: result %d (5: outside the rope range [0.2, 2] m, refused)\n", (int)result);
  CHECK(as_reference_set_goal(reference, goal, 0.0, move, &result));
  CHECK(as_hoist_reference_set_goal(rope_reference, 1.4, 0.0, nan, &result));
  if (result != 0) return 1;

  /* ---- the cyclic task: no allocation from here on ---- */
  for (k = 0; k < n; ++k) {
    const double t = (double)k * T;
    CHECK(as_hoist_plant_state(plant, q, qd, NULL));
    for (i = 0; i < 6; ++i) {
      m.q[i] = q[i];
      m.qd[i] = qd[i];
    }
    m.applied_force[0] = m.applied_force[1] = nan; /* the drives report no force */
    m.rope_length = q[6];                          /* the hoist encoder */
    m.rope_rate = qd[6];
    CHECK(as_reference_sample_at(reference, t, &r));
    CHECK(as_hoist_reference_sample_at(rope_reference, t, &rope));
    CHECK(as_controller_update_v3(controller, &m, &r, t, &out));
    if (out.status == 3) {
      fprintf(stderr, "c_host_hoist: controller fault %d at t = %.3f s\n", (int)out.fault, t);
      return 1;
    }
    CHECK(as_hoist_loop_update(loop, &rope, m.rope_length, m.rope_rate, 1, &hoist)); /* no brake: open */
    force[0] = out.force[0];
    force[1] = out.force[1];
    force[2] = hoist.value;
    max_hoist_force = fmax(max_hoist_force, fabs(hoist.value));
    for (j = 0; j < substeps; ++j) CHECK(as_hoist_plant_step(plant, force, NULL, T / substeps));
  }
  CHECK(as_hoist_plant_state(plant, q, qd, NULL));
  printf("%ld cycles: trolley at (%.4f, %.4f) m (goal %.1f, %.1f), rope %.5f m (goal 1.4), "
         "largest hoist force %.1f N, payload swing %.1e %.1e rad\n",
         n, q[0], q[1], goal[0], goal[1], q[6], max_hoist_force, q[4], q[5]);
  as_hoist_plant_destroy(plant);
  as_hoist_loop_destroy(loop);
  as_hoist_reference_destroy(rope_reference);
  as_reference_destroy(reference);
  as_controller_destroy(controller);
  as_config_destroy(nominal);
  as_config_destroy(hoist_limits);
  as_config_destroy(limits);
  as_config_destroy(law);
  if (fabs(q[6] - 1.4) > 1e-3) {
    fprintf(stderr, "c_host_hoist: the rope is not within 1 mm of 1.4 m\n");
    return 1;
  }
  if (fabs(q[0] - goal[0]) > 0.01 || fabs(q[1] - goal[1]) > 0.01) {
    fprintf(stderr, "c_host_hoist: the trolley is not within 1 cm of the goal\n");
    return 1;
  }
  return 0;
}
