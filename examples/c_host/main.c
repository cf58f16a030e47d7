/* A PLC task in C: the controller, its reference generator and a simulated crane, all through
 * the C ABI (antisway/antisway.h). Each cycle of T = 2 ms: read the measurement, sample the
 * reference, update the controller, write the force; a second goal arrives mid-move, as an
 * operator's would. Exits non-zero when any call fails or the crane does not arrive.
 *   c_host [asmc_tde|tde_lqr] [duration_s] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "antisway/antisway.h"

#define CHECK(call)                                                                       \
  do {                                                                                    \
    as_status s_ = (call);                                                                \
    if (s_ != AS_OK) {                                                                    \
      fprintf(stderr, "c_host: %s failed: %s: %s\n", #call, as_status_string(s_), msg);  \
      return 1;                                                                           \
    }                                                                                     \
  } while (0)

int main(int argc, char** argv) {
  char msg[256] = "";
  const int lqr = argc > 1 && strcmp(argv[1], "tde_lqr") == 0;
  const double duration = argc > 2 ? atof(argv[2]) : 40.0;
  const double T = 0.002;
  const int substeps = 4;
  const double q0[6] = {0.0, 0.0, 0.052, 0.052, 0.052, 0.052}, qd0[6] = {0};
  const double start[2] = {0.0, 0.0}, goal1[2] = {2.0, 1.0}, goal2[2] = {1.0, 2.0};
  const double move1[2] = {12.0, 10.0}, move2[2] = {10.0, 10.0};
  as_config *law, *actuator;
  as_controller* controller = NULL;
  as_reference* reference = NULL;
  as_plant* plant = NULL;
  as_measurement m;
  as_reference_sample r;
  as_output out;
  double t = 0.0, max_force = 0.0, max_swing_end = 0.0, tolerance;
  long k, n = (long)(duration / T + 0.5);
  int j, result = 0;

  printf("antisway %s, C ABI version %d\n", as_version(), (int)as_abi_version());
  law = as_config_create(lqr ? AS_CONFIG_TDE_LQR : AS_CONFIG_SLIDING_MODE);
  actuator = as_config_create(AS_CONFIG_ACTUATOR);
  if (!law || !actuator) return 1;
  /* A configuration error names the field and its range: */
  if (as_config_set(actuator, "max_force", 0, -5.0, msg, sizeof msg) != AS_CONFIG_ERROR) return 1;
  printf("refused as it should be: %s\n", msg);
  CHECK(as_config_set(actuator, "max_force", 0, 200.0, msg, sizeof msg));
  CHECK(as_config_set(actuator, "max_force", 1, 200.0, msg, sizeof msg));
  CHECK(as_controller_create(lqr ? AS_CONTROLLER_TDE_LQR : AS_CONTROLLER_ASMC_TDE, law, NULL, NULL, actuator,
                             &controller, msg, sizeof msg));
  CHECK(as_reference_create(NULL, start, 0.0, &reference, msg, sizeof msg));
  CHECK(as_plant_create(NULL, q0, qd0, &plant, msg, sizeof msg));
  CHECK(as_reference_set_goal(reference, goal1, 0.0, move1, &result));

  /* ---- the cyclic task: no allocation from here on ---- */
  for (k = 0; k < n; ++k) {
    t = (double)k * T;
    if (k == (long)(6.0 / T)) CHECK(as_reference_set_goal(reference, goal2, t, move2, &result));
    CHECK(as_plant_state(plant, &m, NULL));
    CHECK(as_reference_sample_at(reference, t, &r));
    CHECK(as_controller_update(controller, &m, &r, t, &out));
    if (out.status == 3) {
      fprintf(stderr, "c_host: controller fault %d at t = %.3f s\n", (int)out.fault, t);
      return 1;
    }
    max_force = fmax(max_force, fmax(fabs(out.force[0]), fabs(out.force[1])));
    for (j = 0; j < substeps; ++j) CHECK(as_plant_step(plant, out.force, NULL, T / substeps));
    if (t > duration - 5.0)
      max_swing_end = fmax(max_swing_end, fmax(fabs(m.q[4]), fabs(m.q[5])));
  }
  CHECK(as_plant_state(plant, &m, NULL));
  printf("%s: %ld cycles, trolley at (%.4f, %.4f) m (goal %.1f, %.1f), max |F| %.1f N, "
         "payload swing over the last 5 s %.2e rad\n",
         lqr ? "tde_lqr" : "asmc_tde", n, m.q[0], m.q[1], goal2[0], goal2[1], max_force, max_swing_end);
  as_controller_destroy(controller);
  as_reference_destroy(reference);
  as_plant_destroy(plant);
  as_config_destroy(law);
  as_config_destroy(actuator);
  /* ASMC-TDE with the paper's gains keeps a swing of about 0.03 rad (docs/reproduction.md) and the
   * trolley moves with it: it is held to 5 cm; TDE-LQR, which damps the swing, to 1 cm. */
  tolerance = lqr ? 0.01 : 0.05;
  if (fabs(m.q[0] - goal2[0]) > tolerance || fabs(m.q[1] - goal2[1]) > tolerance) {
    fprintf(stderr, "c_host: the trolley is not within %.2f m of the goal\n", tolerance);
    return 1;
  }
  return 0;
}
