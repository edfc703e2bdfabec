/* narrow: walking with the legs close to the body (paper, "The narrow locomotion controller"),
 * to pass through narrow gaps. Its leg configuration is too far from the base's for posture
 * and the obstacle reflex, so it inhibits both. It lets direction steer, as the paper's S2
 * does: the narrow gait alone wanders by +-14 deg in 20 s (docs/results-advanced.md). */
#include "plugin_api.h"
#include "../common/plugin_kit.h"

enum {
  P_W_DISTANCE,
  P_STABILITY,
  P_W_WIDTH = P_STABILITY + LK_STABILITY_PARAM_COUNT,
  P_WIDTH_REF,
  P_W_SLIP,
  P_COUNT
};

static const LocomodParam params[] = {
    {"w_distance", 3.0, "reward per metre walked along the initial heading"},
    LK_STABILITY_PARAMS(10.0, 10.0, 3.0, 4.0, 4.0),
    {"w_width", 60.0, "weight of the largest lateral extent beyond the reference width (lambda_y, m)"},
    {"width_ref", 1.0, "reference width, a fraction of the robot's width; shifts the reward, keeps rankings"},
    {"w_slip", 1.0, "weight of the slip fraction"},
};
_Static_assert(LK_COUNT(params) == P_COUNT, "params out of step with their indices");

enum { T_DISTANCE, T_STABILITY, T_WIDTH, T_SLIP, T_COUNT };
static const char* const terms[] = {"distance", "stability", "width", "slip"};
_Static_assert(LK_COUNT(terms) == T_COUNT, "terms out of step with their indices");

static double reward(const LocomodRolloutMetrics* m, const double* p, const LocomodRobot* robot,
                     double* t) {
  t[T_DISTANCE] = p[P_W_DISTANCE] * m->distance_m;
  t[T_STABILITY] = -lk_stability(m, p + P_STABILITY);
  t[T_WIDTH] = -p[P_W_WIDTH] * (m->width_max_m - p[P_WIDTH_REF] * robot->width_m);
  t[T_SLIP] = -p[P_W_SLIP] * m->slip;
  return lk_sum(t, T_COUNT);
}

static const LocomodPlugin plugin = {
    .abi_version = LOCOMOD_PLUGIN_ABI_VERSION,
    .name = "narrow",
    .kind = "advanced",
    .description = "Narrow walking: the legs close to the body to pass through narrow gaps.",
    .scene = "narrow.json",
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
