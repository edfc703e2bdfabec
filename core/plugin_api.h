/* locomod behaviour plugin ABI.
 *
 * A behaviour is a folder: manifest.json (its data: name, kind, training defaults, parameters,
 * reward terms as formulas over the rollout metrics below) and, only where it needs code, a
 * shared library exporting one C entry point, LOCOMOD_PLUGIN_ENTRY, that returns a pointer to a
 * static LocomodPlugin (MuJoCo's mjpPlugin idea: a plain, versioned struct of callbacks). Code
 * sees read-only sensor data and returns numbers; it never reaches into the simulator (Gazebo's
 * narrow system interfaces). This header is plain C so that a plugin needs nothing else.
 *
 * Bump LOCOMOD_PLUGIN_ABI_VERSION on any change of a struct below; the loader rejects a plugin
 * built against another version. ABI 3 made plugins robot-independent (the robot is passed to
 * every callback, signals are one per leg, legs are known by their tags); ABI 4 moved every
 * number and name into the manifest, so the descriptor holds code only and parameters are read
 * by name. */
#ifndef LOCOMOD_CORE_PLUGIN_API_H
#define LOCOMOD_CORE_PLUGIN_API_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define LOCOMOD_PLUGIN_ABI_VERSION 4u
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

/* The code half of a behaviour. The manifest beside the library (manifest.json: name, kind,
 * training defaults, inhibits, parameters, reward terms) says everything else; a behaviour whose
 * filter and reward the host provides has no library at all. */
typedef struct LocomodPlugin {
  uint32_t abi_version;  /* LOCOMOD_PLUGIN_ABI_VERSION */
  const char* name;      /* the manifest's name */
  /* Signal filter, used when the manifest's "filter" is "code". The host allocates
   * filter_state_size zeroed bytes per rollout, calls filter_reset (may be NULL) once, then
   * filter_step every control step. activation is the module's high-level command (advanced
   * modules: 0 or 1 from the schedule; others: 1). The filter writes one signal S_n per leg,
   * robot->leg_count of them, which the host passes zeroed. */
  uint32_t filter_state_size;
  void (*filter_reset)(void* state, const LocomodParams* params, const LocomodRobot* robot);
  void (*filter_step)(void* state, const LocomodRobot* robot, const LocomodSensorFrame* frame,
                      double activation, double* signal);
  /* Reward terms the manifest marks "code": the signed contribution of `term` to the reward of
   * one rollout on `robot`. May be NULL when the manifest writes every term as a formula. */
  double (*reward_term)(const char* term, const LocomodRolloutMetrics* metrics,
                        const LocomodParams* params, const LocomodRobot* robot);
} LocomodPlugin;

typedef const LocomodPlugin* (*LocomodPluginEntryFn)(void);

#ifdef __cplusplus
}
#endif

#endif
