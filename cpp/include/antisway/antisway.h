/* The C ABI of antisway: plain C99 for PLC runtimes, Simulink S-functions, LabVIEW, Rust or Go.
 *
 * Opaque handles for a configuration, a controller, a reference generator and the plant. A
 * configuration is one of the library's field tables (docs/configuration.md): created with its
 * defaults, set field by field by name, validated when a controller or plant is created from it.
 * Every call returns an as_status; those that can fail on a configuration write a message naming
 * the field and its allowed range into a caller-owned buffer (truncated to fit, always
 * NUL-terminated; AS_BUFFER_TOO_SMALL says it was truncated). A create call that fails leaves
 * its out handle NULL (unless the handle's address is itself NULL). Only the create and config
 * calls allocate; update, sample, step, reset and every getter never allocate, lock or block.
 *
 *   as_config* law = as_config_create(AS_CONFIG_SLIDING_MODE);
 *   as_config_set(law, "Gamma", 0, 12.0, msg, sizeof msg);
 *   as_controller* c = NULL;
 *   if (as_controller_create(AS_CONTROLLER_ASMC_TDE, law, NULL, NULL, NULL, &c, msg, sizeof msg) != AS_OK) ...
 *   as_controller_update(c, &measurement, &reference, t, &output);   // each cycle
 *   as_controller_destroy(c); as_config_destroy(law);
 *
 * A handle is used by one thread at a time (a PLC task); distinct handles are independent. */
#ifndef ANTISWAY_ANTISWAY_H
#define ANTISWAY_ANTISWAY_H

#include <stddef.h>
#include <stdint.h>

#include "antisway/export.h"

#define ANTISWAY_C_API ANTISWAY_API

#ifdef __cplusplus
extern "C" {
#endif

/* Incremented on every change that breaks binary compatibility of this header. */
#define ANTISWAY_ABI_VERSION 1
/* Incremented on every addition that keeps binary compatibility (a new call or struct).
 * 1: as_measurement_v2 and as_controller_update_v2 (the drive's applied-force report).
 * 2: the PLCopen motion blocks (as_motion_axis, as_mc_*: the section at the end).
 * 3: the hoist (AS_CONFIG_HOIST*, as_measurement_v3, as_hoist_*: its section at the end).
 * 4: the operator's reference (as_operator_reference_*, as_controller_update_operator) and
 *    as_sway_filter_stop.
 * 5: as_hoist_loop_dropouts (the rope readings the hoist loop held the last command for). */
#define ANTISWAY_ABI_MINOR_VERSION 5

typedef enum as_status {
  AS_OK = 0,
  AS_NULL_ARGUMENT = 1,     /* a handle or pointer argument is NULL */
  AS_CONFIG_ERROR = 2,      /* a value or configuration is out of its range: see the message */
  AS_UNKNOWN_FIELD = 3,     /* no field of that name (or component) in this configuration */
  AS_WRONG_KIND = 4,        /* a configuration of another kind than the call needs */
  AS_BUFFER_TOO_SMALL = 5,  /* the call succeeded, but its message was truncated */
  AS_INTERNAL_ERROR = 6     /* out of memory or an unexpected failure: see the message */
} as_status;

/* The configurations: one per field table of the C++ core. */
typedef enum as_config_kind {
  AS_CONFIG_CRANE = 0,         /* CraneParams: the plant, or a controller's nominal model */
  AS_CONFIG_SLIDING_MODE = 1,  /* SlidingModeConfig with ASMC-TDE's gains (Table 1) */
  AS_CONFIG_SMC_SAC = 2,       /* SlidingModeConfig with SMC-SAC's gains (eq. 25) */
  AS_CONFIG_TDE_LQR = 3,       /* TdeLqrConfig */
  AS_CONFIG_FAULT_POLICY = 4,  /* FaultPolicy */
  AS_CONFIG_ACTUATOR = 5,      /* ActuatorLimit */
  AS_CONFIG_REFERENCE = 6,     /* ReferenceLimits */
  AS_CONFIG_SENSORS = 7,       /* SensorConfig: what is measured, how often, how late, how noisy */
  AS_CONFIG_ESTIMATOR = 8,     /* EstimatorConfig, kind 'kalman' by default (docs/sensing.md) */
  AS_CONFIG_HOIST = 9,         /* HoistParams: drum inertia, hoist friction, the rope range (minor 3) */
  AS_CONFIG_HOIST_LIMITS = 10, /* HoistLimits: the rope-length reference's speed and acceleration */
  AS_CONFIG_HOIST_LOOP = 11    /* HoistLoopConfig: the hoist position loop's bandwidth and damping */
} as_config_kind;

typedef enum as_controller_kind {
  AS_CONTROLLER_ASMC_TDE = 0,       /* law: AS_CONFIG_SLIDING_MODE (or _SMC_SAC) */
  AS_CONTROLLER_SMC_SAC_MODEL = 1,  /* law: a sliding-mode configuration */
  AS_CONTROLLER_SMC_SAC_PLAIN = 2,  /* law: a sliding-mode configuration */
  AS_CONTROLLER_TDE_LQR = 3         /* law: AS_CONFIG_TDE_LQR */
} as_controller_kind;

typedef struct as_config as_config;
typedef struct as_controller as_controller;
typedef struct as_reference as_reference;
typedef struct as_plant as_plant;
typedef struct as_estimator as_estimator;

/* Coordinates q = [x, y, th1, th2, th3, th4] (m, rad) and their rates. */
typedef struct as_measurement {
  double q[6];
  double qd[6];
} as_measurement;

/* as_measurement and the force the drives report they applied: per axis the mean force over
 * the last control period [N], NaN where the drive does not report it (the TDE-based laws then
 * use the force they commanded). For as_controller_update_v2. */
typedef struct as_measurement_v2 {
  double q[6];
  double qd[6];
  double applied_force[2];
} as_measurement_v2;

typedef struct as_reference_sample {
  double pos[2]; /* [m] */
  double vel[2]; /* [m/s] */
  double acc[2]; /* [m/s^2] */
} as_reference_sample;

typedef struct as_output {
  double force[2];     /* the command to apply [N] */
  double unclipped[2]; /* the law's command before the actuator limit [N] */
  double s[2];         /* sliding surface (zero for TDE-LQR) */
  double e_a[2];       /* tracking error q_a - q_r [m] */
  double f_hat[2];     /* lumped-term estimate [N] */
  int32_t status;      /* 0 ok, 1 saturated, 2 holding force, 3 fault (latched until reset) */
  int32_t fault;       /* 0 none, 1 non-finite, 2 out of range, 3 time not increasing, 4 non-finite
                          force, 5 model singular, 6 latched, 7 non-finite reference, 8 time jump
                          (beyond faults.max_time_step) */
} as_output;

/* One estimate of the state estimator (docs/sensing.md). */
typedef struct as_estimate {
  double q[6];      /* NaN while a channel is stale (status 2) */
  double qd[6];
  double force[2];  /* kalman: the unknown force per axis [N]; difference: NaN */
  int32_t status;   /* 0 ok, 1 coasting (an expected sample was missing), 2 fault (a channel stale) */
  int32_t stale;    /* bit i: channel i had no valid sample within max_coast */
} as_estimate;

/* What a field is: from the library's field table. Strings are static. */
typedef struct as_field_info {
  const char* name;
  const char* unit;  /* "" when dimensionless */
  const char* doc;
  int32_t size;      /* components: 1, or the length of a vector */
  int32_t kind;      /* 0 real, 1 integer, 2 choice (index), 3 flag (0 or 1) */
  double lo, hi;     /* the allowed range of every component (see rule for open ends) */
} as_field_info;

/* ---- the library ---- */
ANTISWAY_C_API int32_t as_abi_version(void);
ANTISWAY_C_API int32_t as_abi_minor_version(void); /* ANTISWAY_ABI_MINOR_VERSION */
ANTISWAY_C_API const char* as_version(void);             /* "0.2.0" */
/* Kinds and statuses cross the ABI as int32_t (any value a caller passes is defined behaviour;
 * one outside its enum is refused): the enums name the values. */
ANTISWAY_C_API const char* as_status_string(int32_t status); /* static text; "unknown" if out of range */

/* ---- configurations ---- */
/* NULL for an unknown kind or when out of memory. */
ANTISWAY_C_API as_config* as_config_create(int32_t kind); /* an as_config_kind */
ANTISWAY_C_API void as_config_destroy(as_config* config); /* NULL is allowed */
ANTISWAY_C_API as_status as_config_kind_of(const as_config* config, as_config_kind* kind);
ANTISWAY_C_API as_status as_config_field_count(const as_config* config, int32_t* count);
ANTISWAY_C_API as_status as_config_field(const as_config* config, int32_t index, as_field_info* info);
/* Sets component `component` (0 for a scalar) of field `name`; the value is checked against the
 * field's range at once (AS_CONFIG_ERROR with the rule in `message`; the field is unchanged). */
ANTISWAY_C_API as_status as_config_set(as_config* config, const char* name, int32_t component, double value,
                                       char* message, size_t message_size);
ANTISWAY_C_API as_status as_config_get(const as_config* config, const char* name, int32_t component,
                                       double* value);
/* The whole configuration's check (cross-field rules included), as create does it. */
ANTISWAY_C_API as_status as_config_validate(const as_config* config, char* message, size_t message_size);

/* ---- controllers ---- */
/* `law` as the kind needs; `nominal` (AS_CONFIG_CRANE), `faults` (AS_CONFIG_FAULT_POLICY) and
 * `actuator` (AS_CONFIG_ACTUATOR) may each be NULL for the defaults. */
ANTISWAY_C_API as_status as_controller_create(int32_t kind /* an as_controller_kind */, const as_config* law, const as_config* nominal,
                                              const as_config* faults, const as_config* actuator,
                                              as_controller** controller, char* message, size_t message_size);
ANTISWAY_C_API void as_controller_destroy(as_controller* controller);
/* One control period: the measurement, this cycle's reference and the time [s] (increasing).
 * AS_OK whenever the controller ran; its own status and fault are in `out`. */
ANTISWAY_C_API as_status as_controller_update(as_controller* controller, const as_measurement* measurement,
                                              const as_reference_sample* reference, double time, as_output* out);
/* The same with the drives' applied-force report (ABI minor version 1). */
ANTISWAY_C_API as_status as_controller_update_v2(as_controller* controller, const as_measurement_v2* measurement,
                                                 const as_reference_sample* reference, double time, as_output* out);
ANTISWAY_C_API as_status as_controller_reset(as_controller* controller);
ANTISWAY_C_API as_status as_controller_period(const as_controller* controller, double* period);

/* ---- the reference generator (OnlineReference) ---- */
/* `limits` (AS_CONFIG_REFERENCE) may be NULL (unlimited). At rest at start[2] from time t0;
 * AS_CONFIG_ERROR for a start beyond +-1000 m (the scenarios' range) or a non-finite t0. */
ANTISWAY_C_API as_status as_reference_create(const as_config* limits, const double start[2], double t0,
                                             as_reference** reference, char* message, size_t message_size);
ANTISWAY_C_API void as_reference_destroy(as_reference* reference);
/* A quintic move to goal[2] from the state at time t; duration[2] per axis [s], or NULL (or NaN
 * entries) to derive it from the limits. `result`: 0 ok, 1 limited, 2 non-finite (refused),
 * 3 bad duration (refused), 4 no limits to derive from (refused), 5 out of range (refused: a
 * goal beyond +-1000 m, the scenarios' range). `result` may be NULL. The plan is unchanged
 * when refused. */
ANTISWAY_C_API as_status as_reference_set_goal(as_reference* reference, const double goal[2], double t,
                                               const double duration[2], int32_t* result);
/* Jog at velocity[2] [m/s] within the acceleration and jerk limits; `result` as for set_goal
 * (5: a speed beyond 100 m/s, refused). */
ANTISWAY_C_API as_status as_reference_set_velocity(as_reference* reference, const double velocity[2], double t,
                                                   int32_t* result);
ANTISWAY_C_API as_status as_reference_sample_at(as_reference* reference, double t, as_reference_sample* out);

/* ---- the plant (eq. 1-2, RK4) ---- */
/* `crane` (AS_CONFIG_CRANE) may be NULL for the paper's crane. The initial state is checked as
 * a scenario's (AS_CONFIG_ERROR naming the entry): |x|, |y| <= 1000 m, swing angles below pi/2
 * in magnitude, every rate within +-100, all finite. */
ANTISWAY_C_API as_status as_plant_create(const as_config* crane, const double q0[6], const double qd0[6],
                                         as_plant** plant, char* message, size_t message_size);
ANTISWAY_C_API void as_plant_destroy(as_plant* plant);
/* One RK4 step of dt [s] with force[2] [N] and disturbance[6] (NULL: none) held. AS_CONFIG_ERROR
 * when dt is not in (0, 0.01] (the library's largest plant step); AS_INTERNAL_ERROR (state
 * unchanged) when the step fails. */
ANTISWAY_C_API as_status as_plant_step(as_plant* plant, const double force[2], const double disturbance[6],
                                       double dt);
ANTISWAY_C_API as_status as_plant_state(const as_plant* plant, as_measurement* state, double* time);

/* ---- the state estimator (StateEstimator: Kalman filter or filtered differences) ---- */
/* `config` AS_CONFIG_ESTIMATOR (kind 'kalman' or 'difference'), `sensors` AS_CONFIG_SENSORS
 * (what the host's sensors deliver), `nominal` AS_CONFIG_CRANE (the filter's model; NULL: the
 * paper's crane), T the control period [s]. The Kalman gains are computed here; a sensor
 * schedule that does not fit T or an axis without its channels is AS_CONFIG_ERROR naming the
 * field. */
ANTISWAY_C_API as_status as_estimator_create(const as_config* config, const as_config* sensors,
                                             const as_config* nominal, double T, as_estimator** estimator,
                                             char* message, size_t message_size);
ANTISWAY_C_API void as_estimator_destroy(as_estimator* estimator);
/* One control period: value[6] the held readings [x, y, th1..th4] (NaN: dropped or not
 * measured), fresh the bit mask of the channels with a new sample now (bit i: channel i; 0..63),
 * force[2] the force commanded over the last period [N]. Allocates nothing. AS_CONFIG_ERROR
 * (nothing done) for a mask beyond 63. */
ANTISWAY_C_API as_status as_estimator_update(as_estimator* estimator, const double value[6], int32_t fresh,
                                             const double force[2], as_estimate* out);
ANTISWAY_C_API as_status as_estimator_reset(as_estimator* estimator);

/* ---- PLCopen motion blocks (ABI minor version 2; docs/operator.md) ----
 * One axis of motion (a trolley axis of the reference) and the function blocks MC_MoveAbsolute,
 * MC_MoveVelocity and MC_Stop of PLCopen Part 1, called once per PLC cycle each: a block acts
 * on the rising edge of `execute`; a later block on the same axis takes it over from the current
 * motion (buffer mode aborting) and the earlier one reports command_aborted; done, error and
 * command_aborted stay while execute is TRUE, reset when it is FALSE (one that comes while it
 * is FALSE is shown for one call). While an MC_Stop holds execute TRUE the axis refuses motion
 * (AS_MC_ERR_AXIS_STOPPING). Call the blocks, then as_motion_axis_sample for the cycle's
 * reference. Only the create calls allocate. */
typedef struct as_motion_axis as_motion_axis;
typedef struct as_mc_block as_mc_block;

typedef enum as_mc_kind {
  AS_MC_MOVE_ABSOLUTE = 0,
  AS_MC_MOVE_VELOCITY = 1,
  AS_MC_STOP = 2
} as_mc_kind;

/* ErrorID of a block (McError). */
typedef enum as_mc_error {
  AS_MC_ERR_NONE = 0,
  AS_MC_ERR_INVALID_PARAMETER = 1,  /* non-finite, or a velocity, acceleration or jerk not > 0 */
  AS_MC_ERR_EXCEEDS_AXIS_LIMIT = 2, /* velocity, acceleration or jerk above the axis' limit */
  AS_MC_ERR_OUT_OF_RANGE = 3,       /* a position beyond +-1000 m or a speed beyond 100 m/s */
  AS_MC_ERR_AXIS_STOPPING = 4,      /* an MC_Stop holds the axis */
  AS_MC_ERR_REFUSED = 5             /* the reference generator refused the command */
} as_mc_error;

/* The outputs of a block (PLCopen names); in_velocity is MC_MoveVelocity's, in place of done. */
typedef struct as_mc_status {
  int32_t done;
  int32_t busy;
  int32_t active;
  int32_t command_aborted;
  int32_t error;
  int32_t error_id; /* an as_mc_error */
  int32_t in_velocity;
} as_mc_status;

/* The axis' limits (finite, > 0: AS_CONFIG_ERROR naming the field otherwise) [m/s, m/s^2,
 * m/s^3]; at rest at `start` [m] (within +-1000 m) from t0 [s]. */
ANTISWAY_C_API as_status as_motion_axis_create(double max_velocity, double max_acceleration, double max_jerk,
                                               double start, double t0, as_motion_axis** axis, char* message,
                                               size_t message_size);
ANTISWAY_C_API void as_motion_axis_destroy(as_motion_axis* axis);
/* The axis' reference at t (non-decreasing): position, speed, acceleration (any may be NULL). */
ANTISWAY_C_API as_status as_motion_axis_sample(as_motion_axis* axis, double t, double* position, double* velocity,
                                               double* acceleration);
/* An axis whose MC_MoveVelocity jog is shaped on the swing modes of `crane` (AS_CONFIG_CRANE,
 * NULL: the paper's) over rope_range[2] ([0, 0] or NULL: its l1) at the control period `period`
 * [s], as the simulator shapes a tracking law's jog (ABI minor version 4). Sample it with
 * as_motion_axis_sample_rope and the measured rope length and rate (NaN: the crane's l1). */
ANTISWAY_C_API as_status as_motion_axis_create_shaped(const as_config* crane, double max_velocity,
                                                      double max_acceleration, double max_jerk, double start,
                                                      double t0, double period, const double rope_range[2],
                                                      as_motion_axis** axis, char* message, size_t message_size);
ANTISWAY_C_API as_status as_motion_axis_sample_rope(as_motion_axis* axis, double t, double rope_length,
                                                    double rope_rate, double* position, double* velocity,
                                                    double* acceleration);
/* A block instance of `kind` (an as_mc_kind; AS_CONFIG_ERROR for another value). */
ANTISWAY_C_API as_status as_mc_create(int32_t kind, as_mc_block** block);
ANTISWAY_C_API void as_mc_destroy(as_mc_block* block);
/* One call of the block in this cycle at time t; `out` gets its outputs. AS_WRONG_KIND when the
 * block is of another kind; errors of the command itself are out->error and out->error_id. */
ANTISWAY_C_API as_status as_mc_move_absolute(as_mc_block* block, as_motion_axis* axis, int32_t execute, double position,
                                             double velocity, double acceleration, double jerk, double t,
                                             as_mc_status* out);
ANTISWAY_C_API as_status as_mc_move_velocity(as_mc_block* block, as_motion_axis* axis, int32_t execute,
                                             double velocity, double t, as_mc_status* out);
ANTISWAY_C_API as_status as_mc_stop(as_mc_block* block, as_motion_axis* axis, int32_t execute, double t,
                                    as_mc_status* out);
/* Static text of an as_mc_error ("unknown" if out of range). */
ANTISWAY_C_API const char* as_mc_error_string(int32_t error_id);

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

/* ---- The sway filter (ABI minor version 3; docs/operator.md) ----
 * The operator's speed command in, a sway-free speed reference for the drives out: the speed
 * ramped within the limits, shaped for both swing modes at the current rope length, and closed
 * loop the measured swing fed back. Call as_sway_filter_update once per period, t increasing.
 * Only the create call allocates. */
typedef struct as_sway_filter as_sway_filter;

/* SwayFilterConfig; fill it with as_sway_filter_config_defaults, then change what differs. The
 * ranges are the library's (as_sway_filter_create says which field is out of its range). */
typedef struct as_sway_filter_config {
  double period;            /* [s] */
  int32_t mode;             /* 0 open loop (shaping alone), 1 closed loop (the measured swing fed back) */
  int32_t shaper;           /* 0 zv, 1 zvd, 2 ei, 3 none */
  double ei_tolerance;      /* the EI shaper's residual at the nominal frequency */
  double min_rope_length;   /* the hook rope range served [m]; it must hold the crane's l1 */
  double max_rope_length;
  double feedback_damping;  /* the damping ratio closed loop adds to the slow mode, [0, 0.45] */
  double max_velocity[2];   /* per axis [m/s] */
  double max_acceleration[2]; /* [m/s^2] */
  double max_jerk[2];       /* [m/s^3] */
} as_sway_filter_config;

typedef struct as_sway_filter_input {
  double speed[2];     /* the operator's speed command [m/s] */
  double rope_length;  /* the current hook rope length l1 [m]; NaN: the crane's l1 */
  double angles[4];    /* the measured th1 .. th4 [rad]; NaN where there is no sway sensor */
} as_sway_filter_input;

typedef struct as_sway_filter_output {
  double speed[2];       /* the speed reference for the drives [m/s] */
  double ramped[2];      /* the operator speed after the ramp [m/s] */
  double shaped[2];      /* the ramped speed after the shaper [m/s] */
  double correction[2];  /* the swing feedback [m/s] (zero open loop) */
  double rope_length;    /* the length the filter was timed for [m] */
  double omega[2];       /* the two swing frequencies at that length, slow first [rad/s] */
  int32_t status;        /* 0 ok, 1 speed limited, 2 no angles (closed loop ran open loop), 3 rope
                            out of range (timed for the nearest end), 4 non-finite speed (last kept) */
} as_sway_filter_output;

/* The library's defaults (SwayFilterConfig{}). Does nothing for NULL. */
ANTISWAY_C_API void as_sway_filter_config_defaults(as_sway_filter_config* config);
/* `crane` (AS_CONFIG_CRANE; NULL: the paper's crane) gives the swing modes. AS_CONFIG_ERROR with
 * the field in `message` for a value out of range or a rope range that does not hold l1. */
ANTISWAY_C_API as_status as_sway_filter_create(const as_sway_filter_config* config, const as_config* crane,
                                               as_sway_filter** filter, char* message, size_t message_size);
ANTISWAY_C_API void as_sway_filter_destroy(as_sway_filter* filter);
/* One period at time t; AS_OK whenever the filter ran, its own status in out->status. */
ANTISWAY_C_API as_status as_sway_filter_update(as_sway_filter* filter, const as_sway_filter_input* in, double t,
                                               as_sway_filter_output* out);
/* At rest: the ramp at rest from t, the shaper's buffer at zero speed. */
ANTISWAY_C_API as_status as_sway_filter_reset(as_sway_filter* filter, double t);
/* The shaper's duration at rope length l1 [s]: how long after its ramp the reference still moves. */
ANTISWAY_C_API as_status as_sway_filter_delay(const as_sway_filter* filter, double l1, double* delay);
/* The operator's stop (stop != 0) from the next update on, until called with 0: the output brakes
 * at the limits from its speed, unshaped, then moves back to cancel the slow swing the braking
 * leaves; the input speed is not read meanwhile. With 0 the filter continues from the stop's
 * speed (a new command after the stop). Kept by as_sway_filter_reset. */
ANTISWAY_C_API as_status as_sway_filter_stop(as_sway_filter* filter, int32_t stop);
/* Static text of an as_sway_filter_output status ("unknown" if out of range). */
ANTISWAY_C_API const char* as_sway_filter_status_string(int32_t status);

/* ---- the operator's reference (ABI minor version 4; docs/operator.md, "Interfaces") ----
 * The reference path the simulator gives a law (OperatorReference): automatic moves, the
 * joystick jog with micro-speed, inching and the operator stop. For a law that tracks the
 * reference the jog is shaped on the swing modes at the measured rope length, and every switch
 * is continuous in position, velocity and acceleration; for a law that follows the swing
 * reference (TDE-LQR) an operator stop brakes at the limits and then moves back so that the
 * braking's slow swing cancels, and the sample carries the swing that motion imposes. Call the
 * commands of a cycle, then as_operator_reference_sample, then as_controller_update_operator.
 * Only the create call allocates. Each command's `result` (may be NULL) is as for
 * as_reference_set_goal (0 ok, 1 limited, 2 non-finite, 3 bad duration, 4 no limits, 5 out of
 * range: refused, the plan unchanged). */
typedef struct as_operator_reference as_operator_reference;

/* What the reference does for the law (bits of `options`). */
#define AS_OPERATOR_SHAPE_JOGS 1 /* shape the jog on the swing modes (a law that tracks the reference) */
#define AS_OPERATOR_MOVE_BACK 2  /* an operator stop moves back to cancel the braking's swing */

/* One sample: as_reference_sample with the operator's speed (NaN in automatic mode) and the
 * swing reference in the state's angle order (th1 .. th4; zero but during a stop's move back). */
typedef struct as_operator_sample {
  double pos[2];            /* [m] */
  double vel[2];            /* [m/s] */
  double acc[2];            /* [m/s^2] */
  double operator_speed[2]; /* [m/s] */
  double swing_angle[4];    /* [rad] */
  double swing_rate[4];     /* [rad/s] */
} as_operator_sample;

/* The options a controller's law needs (AS_OPERATOR_SHAPE_JOGS unless it shapes its own
 * reference, AS_OPERATOR_MOVE_BACK when it also follows the swing reference). */
ANTISWAY_C_API as_status as_operator_reference_options(const as_controller* controller, int32_t* options);
/* `crane` (AS_CONFIG_CRANE, NULL: the paper's) gives the swing modes, `limits` (AS_CONFIG_REFERENCE)
 * the ramp's limits (finite acceleration and jerk with either option); `period` [s] is the
 * control period; rope_range[2] the rope lengths the shaper covers ([0, 0] or NULL: the crane's
 * l1). At rest at start[2] from t0, automatic mode. AS_CONFIG_ERROR names the field. */
ANTISWAY_C_API as_status as_operator_reference_create(const as_config* crane, const as_config* limits, double period,
                                                      const double rope_range[2], int32_t options,
                                                      const double start[2], double t0,
                                                      as_operator_reference** reference, char* message,
                                                      size_t message_size);
ANTISWAY_C_API void as_operator_reference_destroy(as_operator_reference* reference);
/* Automatic: a move to goal[2] from the motion the law tracks; duration[2] NULL (or NaN) derives it. */
ANTISWAY_C_API as_status as_operator_reference_set_goal(as_operator_reference* reference, const double goal[2],
                                                        double t, const double duration[2], int32_t* result);
/* Manual: the joystick speed [m/s] times the micro-speed. */
ANTISWAY_C_API as_status as_operator_reference_jog(as_operator_reference* reference, const double velocity[2],
                                                   double t, int32_t* result);
/* Manual: a short move by step[2] [m] from the reference's position. */
ANTISWAY_C_API as_status as_operator_reference_inch(as_operator_reference* reference, const double step[2], double t,
                                                    int32_t* result);
/* The operator stop (with AS_OPERATOR_MOVE_BACK, the move back after it). */
ANTISWAY_C_API as_status as_operator_reference_stop(as_operator_reference* reference, double t, int32_t* result);
/* A stop without a move back (an emergency stop, a fault reaction). */
ANTISWAY_C_API as_status as_operator_reference_brake(as_operator_reference* reference, double t, int32_t* result);
/* The micro-speed scale of later jogs, in (0, 1] (5: outside, refused; the scale stays). */
ANTISWAY_C_API as_status as_operator_reference_set_micro_speed(as_operator_reference* reference, double scale,
                                                               int32_t* result);
/* The law's reference at t with the measured rope length and rate (NaN: the crane's l1). */
ANTISWAY_C_API as_status as_operator_reference_sample(as_operator_reference* reference, double t, double rope_length,
                                                      double rope_rate, as_operator_sample* out);
/* as_controller_update_v3 with an operator sample (its swing reference and operator speed). */
ANTISWAY_C_API as_status as_controller_update_operator(as_controller* controller, const as_measurement_v3* measurement,
                                                       const as_operator_sample* reference, double time,
                                                       as_output* out);

#ifdef __cplusplus
}
#endif

#endif /* ANTISWAY_ANTISWAY_H */
