/* locomod behaviour plugin ABI.
 *
 * A behaviour is a folder: manifest.json (its data: name, kind, training defaults, parameters,
 * reward terms as formulas over the rollout metrics below) and, only where it needs code, a
 * shared library exporting one C entry point, LOCOMOD_PLUGIN_ENTRY, that returns a pointer to a
 * static LocomodPlugin (MuJoCo's mjpPlugin idea: a plain, versioned struct of callbacks). Code
 * sees read-only sensor data and returns numbers; it never reaches into the simulator (Gazebo's
 * narrow system interfaces). This header is plain C so that a plugin needs nothing else.
 *
 * The descriptor can grow: it records its own size (LOCOMOD_PLUGIN_HEADER fills abi_version and
 * struct_size), new callbacks are only ever appended, and the host reads every field past a
 * plugin's struct_size as zero (NULL), so a plugin built before a callback existed keeps loading.
 * Bump LOCOMOD_PLUGIN_ABI_VERSION only when an existing field changes meaning. ABI 3 made plugins
 * robot-independent (the robot is passed to every callback, signals are one per leg, legs are
 * known by their tags); ABI 4 moved every number and name into the manifest, so the descriptor
 * holds code only and parameters are read by name; ABI 5 added struct_size and lets filter_reset
 * refuse a robot. The host still loads ABI 4 libraries (their filter_reset cannot refuse). */
#ifndef LOCOMOD_CORE_PLUGIN_API_H
#define LOCOMOD_CORE_PLUGIN_API_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define LOCOMOD_PLUGIN_ABI_VERSION 5u
#define LOCOMOD_PLUGIN_ENTRY locomod_plugin_entry
#define LOCOMOD_PLUGIN_ENTRY_NAME "locomod_plugin_entry"
/* The most legs a robot may have: the capacity of the sensor frame's per-leg arrays, so that a
 * frame stays a plain value. A robot uses the first LocomodRobot::leg_count entries. */
#define LOCOMOD_MAX_LEGS 16

/* Where a leg sits along the body, from the robot file's tags. */
typedef enum LocomodLegPosition {
  LOCOMOD_LEG_FRONT = 0,
  LOCOMOD_LEG_MIDDLE = 1,
  LOCOMOD_LEG_HIND = 2
} LocomodLegPosition;

/* One leg as a plugin sees it: its tags and its place in the gait. A plugin addresses legs by
 * these ("the front legs", "the left side"), never by index, so that it runs on any robot. */
typedef struct LocomodLeg {
  int32_t side;      /* +1 left of the body's x axis, -1 right */
  int32_t position;  /* a LocomodLegPosition */
  double hip_x_m;    /* the leg's first joint along the body's x axis (+ forward) */
  double phase;      /* how far the leg lags in the gait, fraction of the CPG period, [0, 1) */
} LocomodLeg;

/* The robot a plugin runs on: its legs in controller order and the sizes that rewards measure
 * against, so that a default means the same on a robot twice MORF's size. Fixed for a rollout. */
typedef struct LocomodRobot {
  uint32_t leg_count;
  const LocomodLeg* legs;
  double walk_height_m;  /* desired body-centre height above the ground while walking */
  double width_m;        /* reference lateral extent of the walking robot */
  double height_m;       /* reference vertical extent of the walking robot */
  double leg_length_m;   /* hip to foot along the leg's links, fully stretched */
} LocomodRobot;

/* What the robot senses at one control step (60 Hz), filled by the simulator (or a real robot).
 * Angles in radians, lengths in metres, world frame z up; the body frame has x forward. */
typedef struct LocomodSensorFrame {
  double time_s;           /* time since the rollout started */
  double roll;             /* rotation about the body's long axis (lateral tilt), + = left side up */
  double pitch;            /* rotation about the body's lateral axis, + = nose down */
  double yaw;              /* heading, unwrapped across +-pi */
  double position[3];      /* body centre, world frame */
  double velocity[3];      /* body centre velocity, world frame */
  int32_t has_target;      /* 1 when a heading target (waypoint) is active */
  double heading_error;    /* yaw minus the direction to the target, wrapped to (-pi, pi]; 0 without target */
  double optic_distance;   /* range of the head's optic distance sensor; the cut-off when nothing is seen */
  int32_t optic_hit;       /* 1 when the optic sensor sees something within its cut-off */
  uint32_t leg_count;                        /* legs of the robot, entries used below */
  int32_t foot_contact[LOCOMOD_MAX_LEGS];    /* 1 when the foot touches anything */
  double foot_slip_speed[LOCOMOD_MAX_LEGS];  /* horizontal foot speed while in contact, else 0 */
} LocomodSensorFrame;

/* What a whole rollout measured: every term the rewards of the paper use. Angles in degrees.
 * Means and spreads are taken over the steps after the settling time of the rollout. */
typedef struct LocomodRolloutMetrics {
  double duration_s;
  int32_t steps;
  double distance_m;              /* displacement along the initial heading */
  double distance_before_drop_m;  /* the largest distance_m reached before the body centre first
                                   * dropped more than 0.25 m below the ground under the start
                                   * (into a pit or off a ledge); how far a crossing got */
  double lateral_m;               /* displacement perpendicular to it, + = left */
  double heading_change_deg;      /* final yaw minus initial yaw */
  double heading_abs_mean_deg;    /* mean |yaw - initial yaw| */
  double heading_std_deg;         /* spread of yaw */
  double heading_error_deg;       /* |heading error to the target| at the end (0 without target) */
  double heading_error_abs_mean_deg;
  double height_mean_m;           /* body centre height above the ground plane */
  double height_std_m;
  double height_final_m;
  double height_gained_m;         /* final minus initial body height */
  double tilt_abs_mean_deg;       /* mean angle between body z and world z */
  double tilt_std_deg;
  double roll_abs_mean_deg;
  double roll_std_deg;
  double pitch_abs_mean_deg;
  double pitch_std_deg;
  double slip;                    /* fraction of steps in which the worst foot slips while in contact, 0..1 */
  double width_mean_m;            /* lateral extent of the robot's links, body frame */
  double width_max_m;
  double height_box_mean_m;       /* vertical extent of the robot's links, body frame */
  double height_max_m;
  double obstacle_touch;          /* fraction of steps a leg touches a scene obstacle */
  double optic_hit_fraction;      /* fraction of steps the optic sensor fired */
  double final_position[3];
  int32_t reached_goal;           /* 1 when the body reached the scene's goal region */
  int32_t fell;                   /* 1 when the body ended upside down or on its back */
  int32_t failed;                 /* 1 when the rollout ended early: physics blew up (NaN, body
                                   * flung) or the robot fell off the scene; metrics then invalid */
  double tilt_max_deg;            /* largest angle between body z and world z after settling: a
                                   * rollover shows here even when the robot rights itself.
                                   * Appended last, so that plugins built before it read the
                                   * fields before it unchanged */
} LocomodRolloutMetrics;

/* A behaviour's parameter values for one rollout: its manifest's defaults with a job file's
 * overrides applied. Read them by name with locomod_param(), once in filter_reset (keep what you
 * need in the state): the host checks at load time that every name the code reads is declared. */
typedef struct LocomodParams {
  const void* host;
  double (*value)(const struct LocomodParams* params, const char* name);
} LocomodParams;

static inline double locomod_param(const LocomodParams* params, const char* name) {
  return params->value(params, name);
}

/* Where filter_reset writes why it refuses a robot: a NUL-terminated sentence of at most
 * `size` bytes, the terminator included (the host passes 256), such as "needs a middle leg on
 * each side". The host shows it naming the behaviour and the robot. */
typedef struct LocomodMessage {
  char* text;
  uint32_t size;
} LocomodMessage;

/* Writes `text` (cut to fit) into `message` and returns 1: `return locomod_refuse(why, "...");`. */
static inline int locomod_refuse(LocomodMessage* message, const char* text) {
  uint32_t i = 0;
  for (; message->size > 0 && i + 1 < message->size && text[i] != '\0'; ++i) message->text[i] = text[i];
  if (message->size > 0) message->text[i] = '\0';
  return 1;
}

/* The code half of a behaviour. The manifest beside the library (manifest.json: name, kind,
 * training defaults, inhibits, parameters, reward terms) says everything else; a behaviour whose
 * filter and reward the host provides has no library at all. Fill it by field name, starting
 * with LOCOMOD_PLUGIN_HEADER; a callback left out is NULL. */
typedef struct LocomodPlugin {
  uint32_t abi_version;  /* LOCOMOD_PLUGIN_ABI_VERSION */
  uint32_t struct_size;  /* sizeof(LocomodPlugin) as the plugin was compiled */
  const char* name;      /* the manifest's name */
  /* Signal filter, used when the manifest's "filter" is "code". The host allocates
   * filter_state_size zeroed bytes per rollout, calls filter_reset (may be NULL) once, then
   * filter_step every control step. filter_reset returns 0 to accept the robot, or non-zero to
   * refuse it (a filter that cannot drive it) after writing why into `refusal`
   * (locomod_refuse). activation is the module's high-level command (advanced modules: 0 or 1
   * from the schedule; others: 1). The filter writes one signal S_n per leg,
   * robot->leg_count of them, which the host passes zeroed. */
  uint32_t filter_state_size;
  int (*filter_reset)(void* state, const LocomodParams* params, const LocomodRobot* robot,
                      LocomodMessage* refusal);
  void (*filter_step)(void* state, const LocomodRobot* robot, const LocomodSensorFrame* frame,
                      double activation, double* signal);
  /* Reward terms the manifest marks "code": the signed contribution of `term` to the reward of
   * one rollout on `robot`. May be NULL when the manifest writes every term as a formula. */
  double (*reward_term)(const char* term, const LocomodRolloutMetrics* metrics,
                        const LocomodParams* params, const LocomodRobot* robot);
  /* New callbacks go here, after every existing one. */
} LocomodPlugin;

/* The first two fields of every descriptor: `{LOCOMOD_PLUGIN_HEADER, .name = "...", ...}`. */
#define LOCOMOD_PLUGIN_HEADER .abi_version = LOCOMOD_PLUGIN_ABI_VERSION, .struct_size = sizeof(LocomodPlugin)

typedef const LocomodPlugin* (*LocomodPluginEntryFn)(void);

#ifdef __cplusplus
}
#endif

#endif
