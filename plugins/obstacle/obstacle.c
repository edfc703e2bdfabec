/* obstacle: the obstacle reflex (paper, "Learning the obstacle reflex controller"). The binary
 * optic distance sensor on the head drives the front legs through three low-pass filters in
 * series, which keep the reflex going for a while after the obstacle leaves the sensor's view. */
#include "plugin_api.h"
#include "../common/plugin_kit.h"

enum {
  P_HIT_VALUE,
  P_LPF_A1,
  P_LPF_A2,
  P_LPF_A3,
  P_W_DISTANCE,
  P_STABILITY,
  P_W_COLLISION = P_STABILITY + LK_STABILITY_PARAM_COUNT,
  P_W_SLIP,
  P_COUNT
};

static const LocomodParam params[] = {
    {"hit_value", 10.0, "filter input while the optic sensor sees something (else 0)"},
    {"lpf_a1", 0.5, "coefficient a of the first low-pass filter"},
    {"lpf_a2", 0.5, "coefficient a of the second low-pass filter"},
    {"lpf_a3", 0.95, "coefficient a of the third low-pass filter"},
    {"w_distance", 0.5, "reward per metre walked along the initial heading"},
    LK_STABILITY_PARAMS(1.0, 1.0, 1.0, 1.0, 1.0),
    /* The original's collision term ("legTouch") counted the steps in which the head's optic
     * sensor saw the obstacle: the time spent stuck in front of it. */
    {"w_collision", 1.0, "weight of the fraction of steps the optic sensor fired"},
    {"w_slip", 0.5, "weight of the slip fraction"},
};
_Static_assert(LK_COUNT(params) == P_COUNT, "params out of step with their indices");

enum { T_DISTANCE, T_STABILITY, T_COLLISION, T_SLIP, T_COUNT };
static const char* const terms[] = {"distance", "stability", "collision", "slip"};
_Static_assert(LK_COUNT(terms) == T_COUNT, "terms out of step with their indices");

typedef struct {
  double y[3];
} State;

static void filter_step(void* state, const double* p, const LocomodRobot* robot,
                        const LocomodSensorFrame* frame, double activation, double* signal) {
  State* s = (State*)state;
  const double x = frame->optic_hit ? p[P_HIT_VALUE] : 0.0;
  s->y[0] = lk_lpf(s->y[0], x, p[P_LPF_A1]);
  s->y[1] = lk_lpf(s->y[1], s->y[0], p[P_LPF_A2]);
  s->y[2] = lk_lpf(s->y[2], s->y[1], p[P_LPF_A3]);
  for (uint32_t leg = 0; leg < robot->leg_count; ++leg)
    signal[leg] = robot->legs[leg].position == LOCOMOD_LEG_FRONT ? activation * s->y[2] : 0.0;
}

static double reward(const LocomodRolloutMetrics* m, const double* p, const LocomodRobot* robot,
                     double* t) {
  (void)robot;
  t[T_DISTANCE] = p[P_W_DISTANCE] * m->distance_m;
  t[T_STABILITY] = -lk_stability(m, p + P_STABILITY);
  t[T_COLLISION] = -p[P_W_COLLISION] * m->optic_hit_fraction;
  t[T_SLIP] = -p[P_W_SLIP] * m->slip;
  return lk_sum(t, T_COUNT);
}

static const LocomodPlugin plugin = {
    .abi_version = LOCOMOD_PLUGIN_ABI_VERSION,
    .name = "obstacle",
    .kind = "primitive",
    .description = "Obstacle reflex: the head's optic sensor lifts the front legs over obstacles.",
    .scene = "obstacle.json",
    .rollout_seconds = 14.0,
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
