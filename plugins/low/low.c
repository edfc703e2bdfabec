/* low: walking with the body close to the ground (paper, "The low locomotion controller"), to
 * squeeze under obstacles. Inhibits posture (no leg may be on the ground to level the body) and
 * obstacle (the lowered head's optic sensor sees the floor). */
#include "plugin_api.h"
#include "../common/plugin_kit.h"

enum {
  P_W_DISTANCE,
  P_STABILITY,
  P_W_HEIGHT = P_STABILITY + LK_STABILITY_PARAM_COUNT,
  P_HEIGHT_REF,
  P_W_SLIP,
  P_COUNT
};

static const LocomodParam params[] = {
    {"w_distance", 3.0, "reward per metre walked along the initial heading"},
    LK_STABILITY_PARAMS(10.0, 10.0, 3.0, 4.0, 4.0),
    {"w_height", 60.0, "weight of the largest vertical extent beyond the reference height (lambda_z, m)"},
    {"height_ref", 1.0, "reference height, a fraction of the robot's height; shifts the reward, keeps rankings"},
    {"w_slip", 1.0, "weight of the slip fraction"},
};
_Static_assert(LK_COUNT(params) == P_COUNT, "params out of step with their indices");

enum { T_DISTANCE, T_STABILITY, T_HEIGHT, T_SLIP, T_COUNT };
static const char* const terms[] = {"distance", "stability", "height", "slip"};
_Static_assert(LK_COUNT(terms) == T_COUNT, "terms out of step with their indices");

static double reward(const LocomodRolloutMetrics* m, const double* p, const LocomodRobot* robot,
                     double* t) {
  t[T_DISTANCE] = p[P_W_DISTANCE] * m->distance_m;
  t[T_STABILITY] = -lk_stability(m, p + P_STABILITY);
  t[T_HEIGHT] = -p[P_W_HEIGHT] * (m->height_max_m - p[P_HEIGHT_REF] * robot->height_m);
  t[T_SLIP] = -p[P_W_SLIP] * m->slip;
  return lk_sum(t, T_COUNT);
}

static const LocomodPlugin plugin = {
    .abi_version = LOCOMOD_PLUGIN_ABI_VERSION,
    .name = "low",
    .kind = "advanced",
    .description = "Low walking: the body close to the ground to crawl under obstacles.",
    .scene = "low.json",
    .rollout_seconds = 6.0,
    .noise_sigma = 0.06,
    .inhibits = "posture,obstacle",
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
