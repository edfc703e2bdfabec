/* pipe: climbing along the top of a pipe (paper, "The pipe climb controller"). Steering and the
 * obstacle reflex destabilise the robot on the pipe, so it inhibits both. It also inhibits
 * posture: the paper combines the two, but here posture with pipe fell off the 0.7 m pipe in
 * 9 of 10 seeds where pipe alone stayed on in 9 of 10 (docs/results-advanced.md). */
#include "plugin_api.h"
#include "../common/plugin_kit.h"

enum {
  P_W_DISTANCE,
  P_STABILITY,
  P_W_SLIP = P_STABILITY + LK_STABILITY_PARAM_COUNT,
  P_COUNT
};

/* The paper lists a width term for pipe without a weight; the original gave it none. */
static const LocomodParam params[] = {
    {"w_distance", 5.0, "reward per metre walked along the initial heading (along the pipe)"},
    LK_STABILITY_PARAMS(1.0, 10.0, 3.0, 16.0, 4.0),
    {"w_slip", 0.75, "weight of the slip fraction"},
};
_Static_assert(LK_COUNT(params) == P_COUNT, "params out of step with their indices");

enum { T_DISTANCE, T_STABILITY, T_SLIP, T_COUNT };
static const char* const terms[] = {"distance", "stability", "slip"};
_Static_assert(LK_COUNT(terms) == T_COUNT, "terms out of step with their indices");

static double reward(const LocomodRolloutMetrics* m, const double* p, const LocomodRobot* robot,
                     double* t) {
  (void)robot;
  t[T_DISTANCE] = p[P_W_DISTANCE] * m->distance_m;
  t[T_STABILITY] = -lk_stability(m, p + P_STABILITY);
  t[T_SLIP] = -p[P_W_SLIP] * m->slip;
  return lk_sum(t, T_COUNT);
}

static const LocomodPlugin plugin = {
    .abi_version = LOCOMOD_PLUGIN_ABI_VERSION,
    .name = "pipe",
    .kind = "advanced",
    .description = "Pipe climbing: walking along the top of a pipe.",
    .scene = "pipe.json",
    .rollout_seconds = 14.0,
    .noise_sigma = 0.06,
    .inhibits = "direction,obstacle,posture",
    .params = params,
    .param_count = P_COUNT,
    .reward_terms = terms,
    .reward_term_count = T_COUNT,
    .filter_state_size = 0,
    .filter_reset = 0,
    .filter_step = lk_activation_step,
    .reward = reward,
};

LK_EXPORT const LocomodPlugin* LOCOMOD_PLUGIN_ENTRY(void) { return &plugin; }
