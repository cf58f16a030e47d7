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
 * 2: the PLCopen motion blocks (as_motion_axis, as_mc_*: antisway_operator.h).
 * 3: the hoist (AS_CONFIG_HOIST*, as_measurement_v3, as_hoist_*: antisway_hoist.h).
 * 4: the operator's reference (as_operator_reference_*, as_controller_update_operator) and
 *    as_sway_filter_stop (antisway_operator.h).
 * 5: as_hoist_loop_dropouts (the rope readings the hoist loop held the last command for;
 *    antisway_hoist.h). */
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

#ifdef __cplusplus
}
#endif

/* The later sections, one file each, included here: a host includes antisway.h only. */
#include "antisway/antisway_hoist.h"    /* ABI minor version 3 */
#include "antisway/antisway_operator.h" /* minor versions 2 and 4, and the sway filter of 3 */

#endif /* ANTISWAY_ANTISWAY_H */
