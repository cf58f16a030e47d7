/* The operator's pieces of the C ABI: the PLCopen motion blocks (ABI minor version 2), the
 * sway filter (3) and the operator's reference (4).
 * Part of the C ABI: a host includes antisway/antisway.h, which includes this file (the ABI
 * version and the rules every call follows are there). */
#include "antisway/antisway.h" /* first: it includes this file after its own types */

#ifndef ANTISWAY_ANTISWAY_OPERATOR_H
#define ANTISWAY_ANTISWAY_OPERATOR_H

#ifdef __cplusplus
extern "C" {
#endif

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

#endif /* ANTISWAY_ANTISWAY_OPERATOR_H */
