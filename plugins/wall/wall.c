/* wall: climbing forwards between two walls without ground contact (paper, "The wall
 * locomotion controller"). Steering and the obstacle reflex cannot work between the walls, so it
 * inhibits both. Body posture stays on, as in the paper's S2: with it the body sinks less along
 * the walls (a 1.2 m gap crossed in 7 of 10 seeds instead of 2, and three times the clearing
 * distance with both walls at friction 0.8; docs/results-advanced.md, "Wall + posture"). */
#include "plugin_api.h"
#include "../common/plugin_kit.h"

enum {
  P_W_DISTANCE,
  P_W_CLIMB,
  P_STABILITY,
  P_W_SLIP = P_STABILITY + LK_STABILITY_PARAM_COUNT,
  P_COUNT
};

static const LocomodParam params[] = {
    {"w_distance", 0.6, "reward per metre moved along the initial heading"},
    /* Negative: the paper's w_dz = -6 rewards climbing. */
    {"w_climb", -6.0, "weight of the height gained over the rollout (d_z, m)"},
    LK_STABILITY_PARAMS(1.0, 0.0, 0.0, 4.0, 4.0),
    {"w_slip", 0.75, "weight of the slip fraction"},
};
_Static_assert(LK_COUNT(params) == P_COUNT, "params out of step with their indices");

enum { T_DISTANCE, T_CLIMB, T_STABILITY, T_SLIP, T_COUNT };
static const char* const terms[] = {"distance", "climb", "stability", "slip"};
_Static_assert(LK_COUNT(terms) == T_COUNT, "terms out of step with their indices");

static double reward(const LocomodRolloutMetrics* m, const double* p, const LocomodRobot* robot,
                     double* t) {
  (void)robot;
  t[T_DISTANCE] = p[P_W_DISTANCE] * m->distance_m;
  t[T_CLIMB] = -p[P_W_CLIMB] * m->height_gained_m;
  t[T_STABILITY] = -lk_stability(m, p + P_STABILITY);
  t[T_SLIP] = -p[P_W_SLIP] * m->slip;
  return lk_sum(t, T_COUNT);
}

static const LocomodPlugin plugin = {
    .abi_version = LOCOMOD_PLUGIN_ABI_VERSION,
    .name = "wall",
    .kind = "advanced",
    .description = "Wall climbing: climbing forwards between two walls over a gap.",
    .scene = "wall.json",
    .rollout_seconds = 12.0,
    .noise_sigma = 0.06,
    .inhibits = "direction,obstacle",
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
