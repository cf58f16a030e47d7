/* The hoist of the C ABI (ABI minor version 3).
 * Part of the C ABI: a host includes antisway/antisway.h, which includes this file (the ABI
 * version and the rules every call follows are there). */
#include "antisway/antisway.h" /* first: it includes this file after its own types */

#ifndef ANTISWAY_ANTISWAY_HOIST_H
#define ANTISWAY_ANTISWAY_HOIST_H

#ifdef __cplusplus
extern "C" {
#endif

/* ---- the hoist (ABI minor version 3; docs/hoisting.md, docs/c_api.md) ----
 * The crane with a variable hook rope length l1 (the plant's seventh coordinate): the hoist
 * encoder's length and rate in the controller's measurement, the rope-length reference
 * (HoistReference, independent of the trolley's), the hoist position loop (HoistLoop) that
 * turns them into the hoist drive's command, and the 7-DOF plant. Signs: a positive rope rate
 * pays the rope out (lowers the load); the hoist force Fh is positive when it lengthens the
 * rope, so the force that holds the load is negative. Only the create calls allocate. */
typedef struct as_hoist_reference as_hoist_reference;
typedef struct as_hoist_loop as_hoist_loop;
typedef struct as_hoist_plant as_hoist_plant;

/* as_measurement_v2 and the hoist encoder's reading, for as_controller_update_v3. */
typedef struct as_measurement_v3 {
  double q[6];
  double qd[6];
  double applied_force[2]; /* NaN: not reported (as in as_measurement_v2) */
  double rope_length;      /* hook rope length l1 [m]; NaN: no hoist encoder (a fixed rope) */
  double rope_rate;        /* its rate [m/s], positive lowers; NaN: not measured */
} as_measurement_v3;

/* One sample of the rope-length reference. */
typedef struct as_hoist_sample {
  double length; /* [m] */
  double rate;   /* [m/s], positive lowers */
  double acc;    /* [m/s^2] */
} as_hoist_sample;

/* The command of the hoist drive for one control period. */
typedef struct as_hoist_command {
  double value;          /* force mode: Fh [N]; speed mode: the rope speed reference [m/s] */
  double intended_speed; /* the rope speed the command intends [m/s] (a brake reads it) */
} as_hoist_command;

typedef enum as_hoist_mode {
  AS_HOIST_FORCE = 0, /* the drive takes a force */
  AS_HOIST_SPEED = 1  /* the drive takes a rope speed and closes its own speed loop */
} as_hoist_mode;

/* One control period with the rope length and rate (the laws that schedule on the length read
 * them); otherwise as as_controller_update_v2. */
ANTISWAY_C_API as_status as_controller_update_v3(as_controller* controller, const as_measurement_v3* measurement,
                                                 const as_reference_sample* reference, double time, as_output* out);

/* `hoist` (AS_CONFIG_HOIST) may be NULL for the defaults, `limits` (AS_CONFIG_HOIST_LIMITS) NULL
 * for unlimited. At rest at `length` [m] from t0; AS_CONFIG_ERROR for a length outside the rope
 * range [min_rope_length, max_rope_length] or a non-finite t0. */
ANTISWAY_C_API as_status as_hoist_reference_create(const as_config* hoist, const as_config* limits, double length,
                                                   double t0, as_hoist_reference** reference, char* message,
                                                   size_t message_size);
ANTISWAY_C_API void as_hoist_reference_destroy(as_hoist_reference* reference);
/* A quintic from the state at t to rest at rope_length [m] in `duration` s (NaN: the shortest
 * within the limits). `result` (may be NULL): 0 ok, 1 limited, 2 non-finite, 3 bad duration,
 * 4 no limits to derive from, 5 out of the rope range, 6 the plan would leave the rope range on
 * its way; 2 .. 6 are refused and leave the plan unchanged. */
ANTISWAY_C_API as_status as_hoist_reference_set_goal(as_hoist_reference* reference, double rope_length, double t,
                                                     double duration, int32_t* result);
/* Jog the rope at `rate` [m/s] within max_hoist_acceleration, braking to rest at the rope limit
 * ahead; `result` as for set_goal. */
ANTISWAY_C_API as_status as_hoist_reference_set_velocity(as_hoist_reference* reference, double rate, double t,
                                                         int32_t* result);
/* The reference at t (non-decreasing: an earlier t gives the latest state). */
ANTISWAY_C_API as_status as_hoist_reference_sample_at(as_hoist_reference* reference, double t, as_hoist_sample* out);

/* The hoist position loop for a drive of `mode` (an as_hoist_mode) at control period T [s].
 * `loop` (AS_CONFIG_HOIST_LOOP), `crane` (AS_CONFIG_CRANE: the hoisted masses) and `hoist`
 * (AS_CONFIG_HOIST) may each be NULL for the defaults. */
ANTISWAY_C_API as_status as_hoist_loop_create(const as_config* loop, const as_config* crane, const as_config* hoist,
                                              int32_t mode, double T, as_hoist_loop** out_loop, char* message,
                                              size_t message_size);
ANTISWAY_C_API void as_hoist_loop_destroy(as_hoist_loop* loop);
/* One control period: this cycle's reference, the encoder's rope length and rate (a NaN length
 * or one outside (0, 1000] m, an encoder dropout, holds the last command; a NaN rate or one
 * beyond +-100 m/s is taken as the reference's) and whether the hoist's brake is open (no
 * brake: 1). */
ANTISWAY_C_API as_status as_hoist_loop_update(as_hoist_loop* loop, const as_hoist_sample* reference, double length,
                                              double rate, int32_t brake_open, as_hoist_command* out);
ANTISWAY_C_API as_status as_hoist_loop_reset(as_hoist_loop* loop);
/* The updates since create or reset whose length was a dropout and held the last command (ABI
 * minor version 5): a count that grows across an update says that update's force is held. */
ANTISWAY_C_API as_status as_hoist_loop_dropouts(const as_hoist_loop* loop, uint64_t* count);

/* The 7-DOF plant, q = [x, y, th1..th4, l1] (RK4). `crane` (AS_CONFIG_CRANE; its l1 is not
 * read: the length is q0[6]) and `hoist` (AS_CONFIG_HOIST) may be NULL for the defaults. The
 * initial state is checked as as_plant_create's, and q0[6] within the rope range, qd0[6]
 * within +-100 m/s (AS_CONFIG_ERROR naming the entry). */
ANTISWAY_C_API as_status as_hoist_plant_create(const as_config* crane, const as_config* hoist, const double q0[7],
                                               const double qd0[7], as_hoist_plant** plant, char* message,
                                               size_t message_size);
ANTISWAY_C_API void as_hoist_plant_destroy(as_hoist_plant* plant);
/* One RK4 step of dt [s] in (0, 0.01] with force[3] = [Fx, Fy, Fh] [N] and disturbance[6] on
 * the six fixed-length rows (NULL: none) held. AS_CONFIG_ERROR for a dt out of range;
 * AS_INTERNAL_ERROR (state unchanged) when the step fails (a singular state, l1 <= 0). */
ANTISWAY_C_API as_status as_hoist_plant_step(as_hoist_plant* plant, const double force[3], const double disturbance[6],
                                             double dt);
/* q[7], qd[7] (either may be NULL) and the time (may be NULL). */
ANTISWAY_C_API as_status as_hoist_plant_state(const as_hoist_plant* plant, double q[7], double qd[7], double* time);

#ifdef __cplusplus
}
#endif

#endif /* ANTISWAY_ANTISWAY_HOIST_H */
