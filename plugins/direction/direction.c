/* direction: directional locomotion (paper, "Learning the directional locomotion controller").
 * The heading error to the current target, low-pass filtered, steers by driving the two sides
 * with opposite signs. */
#include "plugin_api.h"
#include "../common/plugin_kit.h"

enum {
  P_ERROR_GAIN,
  P_LPF_A,
  P_SIGNAL_LIMIT,
  P_START_TIME,
  P_W_DISTANCE,
  P_STABILITY,
  P_W_HEADING = P_STABILITY + LK_STABILITY_PARAM_COUNT,
  P_W_HEIGHT_ERROR,
  P_DESIRED_HEIGHT,
  P_W_SLIP,
  P_COUNT
};

static const LocomodParam params[] = {
    {"error_gain", 1.2, "filter input per radian of heading error"},
    {"lpf_a", 0.375, "coefficient a of the low-pass filter"},
    {"signal_limit", 0.5, "each leg's signal is clipped to [-limit, limit]"},
    /* The original trained with the filter held until 1.5 s and ran it from the start when all
     * modules were combined: set 0 there. */
    {"start_time_s", 1.5, "before this rollout time the signal is 0 and the filter frozen"},
    {"w_distance", 0.1, "reward per metre walked along the initial heading"},
    /* No heading term inside the instability: turning is the point. */
    LK_STABILITY_PARAMS(1.0, 30.0, 0.0, 10.0, 10.0),
    {"w_heading", 6.0, "weight of the final |heading error| to the target in radians (delta)"},
    {"w_height_error", 3.0, "weight of the body-height error xi"},
    {"desired_height", 1.0, "desired body-centre height, a fraction of the robot's walk height (as in base)"},
    {"w_slip", 1.0, "weight of the slip fraction"},
};
_Static_assert(LK_COUNT(params) == P_COUNT, "params out of step with their indices");

enum { T_DISTANCE, T_STABILITY, T_HEADING, T_HEIGHT_ERROR, T_SLIP, T_COUNT };
static const char* const terms[] = {"distance", "stability", "heading", "height_error", "slip"};
_Static_assert(LK_COUNT(terms) == T_COUNT, "terms out of step with their indices");

typedef struct {
  double y;
} State;

static void filter_step(void* state, const double* p, const LocomodRobot* robot,
                        const LocomodSensorFrame* frame, double activation, double* signal) {
  State* s = (State*)state;
  if (frame->time_s < p[P_START_TIME]) {
    for (uint32_t leg = 0; leg < robot->leg_count; ++leg) signal[leg] = 0.0;
    return;
  }
  const double error = frame->has_target ? frame->heading_error : 0.0;
  s->y = lk_lpf(s->y, p[P_ERROR_GAIN] * error, p[P_LPF_A]);
  const double limit = p[P_SIGNAL_LIMIT];
  for (uint32_t leg = 0; leg < robot->leg_count; ++leg)
    signal[leg] = activation * lk_clip(robot->legs[leg].side > 0 ? -s->y : s->y, -limit, limit);
}

static double reward(const LocomodRolloutMetrics* m, const double* p, const LocomodRobot* robot,
                     double* t) {
  t[T_DISTANCE] = p[P_W_DISTANCE] * m->distance_m;
  t[T_STABILITY] = -lk_stability(m, p + P_STABILITY);
  t[T_HEADING] = -p[P_W_HEADING] * lk_rad(m->heading_error_deg);
  t[T_HEIGHT_ERROR] = -p[P_W_HEIGHT_ERROR] * lk_height_error(m->height_mean_m, p[P_DESIRED_HEIGHT] * robot->walk_height_m);
  t[T_SLIP] = -p[P_W_SLIP] * m->slip;
  return lk_sum(t, T_COUNT);
}

static const LocomodPlugin plugin = {
    .abi_version = LOCOMOD_PLUGIN_ABI_VERSION,
    .name = "direction",
    .kind = "primitive",
    .description = "Directional locomotion: the heading error to a target steers the walk.",
    .scene = "direction.json",
    .rollout_seconds = 10.0,
    .noise_sigma = 0.02,
    .inhibits = "",
    .params = params,
    .param_count = P_COUNT,
    .reward_terms = terms,
    .reward_term_count = T_COUNT,
    .filter_state_size = sizeof(State),
    .filter_reset = 0,
    .filter_step = filter_step,
    .reward = reward,
};

LK_EXPORT const LocomodPlugin* LOCOMOD_PLUGIN_ENTRY(void) { return &plugin; }
