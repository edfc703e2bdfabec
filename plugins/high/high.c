/* high: walking with the body lifted high (paper, "The high locomotion controller"), to
 * straddle obstacles. An advanced module: its signal is the activation command on all legs. */
#include "plugin_api.h"
#include "../common/plugin_kit.h"

enum {
  P_W_DISTANCE,
  P_STABILITY,
  P_W_HEIGHT = P_STABILITY + LK_STABILITY_PARAM_COUNT,
  P_W_WIDTH,
  P_WIDTH_REF,
  P_W_SLIP,
  P_COUNT
};

/* Negative weights reward: the paper's w_lambda_z = -15 and w_lambda_y = -2 favour a tall body
 * and a wide stance, the room a straddled obstacle needs. */
static const LocomodParam params[] = {
    {"w_distance", 3.0, "reward per metre walked along the initial heading"},
    LK_STABILITY_PARAMS(10.0, 10.0, 3.0, 4.0, 4.0),
    {"w_height", -15.0, "weight of the mean vertical extent of the robot (lambda_z, m)"},
    {"w_width", -2.0, "weight of the mean lateral extent beyond the reference width (lambda_y, m)"},
    {"width_ref", 1.0, "reference width, a fraction of the robot's width; shifts the reward, keeps rankings"},
    {"w_slip", 1.0, "weight of the slip fraction"},
};
_Static_assert(LK_COUNT(params) == P_COUNT, "params out of step with their indices");

enum { T_DISTANCE, T_STABILITY, T_HEIGHT, T_WIDTH, T_SLIP, T_COUNT };
static const char* const terms[] = {"distance", "stability", "height", "width", "slip"};
_Static_assert(LK_COUNT(terms) == T_COUNT, "terms out of step with their indices");

static double reward(const LocomodRolloutMetrics* m, const double* p, const LocomodRobot* robot,
                     double* t) {
  t[T_DISTANCE] = p[P_W_DISTANCE] * m->distance_m;
  t[T_STABILITY] = -lk_stability(m, p + P_STABILITY);
  t[T_HEIGHT] = -p[P_W_HEIGHT] * m->height_box_mean_m;
  t[T_WIDTH] = -p[P_W_WIDTH] * (m->width_mean_m - p[P_WIDTH_REF] * robot->width_m);
  t[T_SLIP] = -p[P_W_SLIP] * m->slip;
  return lk_sum(t, T_COUNT);
}

static const LocomodPlugin plugin = {
    .abi_version = LOCOMOD_PLUGIN_ABI_VERSION,
    .name = "high",
    .kind = "advanced",
    .description = "High walking: the body lifted to straddle obstacles.",
    .scene = "high.json",
    .rollout_seconds = 6.0,
    .noise_sigma = 0.06,
    .inhibits = "",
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
