/* base: the open-loop tripod walk (paper, "Learning the base controller"). No sensory signal;
 * the reward favours fast, straight, steady walking at the intended body height. */
#include "plugin_api.h"
#include "../common/plugin_kit.h"

enum {
  P_W_DISTANCE,
  P_STABILITY,
  P_W_HEIGHT_ERROR = P_STABILITY + LK_STABILITY_PARAM_COUNT,
  P_DESIRED_HEIGHT,
  P_W_SLIP,
  P_COUNT
};

static const LocomodParam params[] = {
    {"w_distance", 3.0, "reward per metre walked along the initial heading"},
    LK_STABILITY_PARAMS(1.0, 120.0, 3.0, 4.0, 4.0),
    {"w_height_error", 3.0, "weight of the body-height error xi"},
    /* The original's 0.025 m was measured in another frame: as a body-centre
     * height it means the belly on the floor. 0.07 m sits below the 0.094 m this model stands
     * at (docs/simulation.md), so the term only fires when a gait sinks toward the belly. */
    {"desired_height", 1.0, "desired body-centre height, a fraction of the robot's walk height"},
    {"w_slip", 0.75, "weight of the slip fraction"},
};
_Static_assert(LK_COUNT(params) == P_COUNT, "params out of step with their indices");

enum { T_DISTANCE, T_STABILITY, T_HEIGHT_ERROR, T_SLIP, T_COUNT };
static const char* const terms[] = {"distance", "stability", "height_error", "slip"};
_Static_assert(LK_COUNT(terms) == T_COUNT, "terms out of step with their indices");

static double reward(const LocomodRolloutMetrics* m, const double* p, const LocomodRobot* robot,
                     double* t) {
  t[T_DISTANCE] = p[P_W_DISTANCE] * m->distance_m;
  t[T_STABILITY] = -lk_stability(m, p + P_STABILITY);
  t[T_HEIGHT_ERROR] = -p[P_W_HEIGHT_ERROR] * lk_height_error(m->height_mean_m, p[P_DESIRED_HEIGHT] * robot->walk_height_m);
  t[T_SLIP] = -p[P_W_SLIP] * m->slip;
  return lk_sum(t, T_COUNT);
}

static const LocomodPlugin plugin = {
    .abi_version = LOCOMOD_PLUGIN_ABI_VERSION,
    .name = "base",
    .kind = "base",
    .description = "Open-loop tripod walking straight ahead on flat ground.",
    .scene = "base.json",
    .rollout_seconds = 6.0,
    .noise_sigma = 0.02,
    .inhibits = "",
    .params = params,
    .param_count = P_COUNT,
    .reward_terms = terms,
    .reward_term_count = T_COUNT,
    .filter_state_size = 0,
    .filter_reset = 0,
    .filter_step = 0,
    .reward = reward,
};

LK_EXPORT const LocomodPlugin* LOCOMOD_PLUGIN_ENTRY(void) { return &plugin; }
