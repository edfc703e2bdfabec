/* posture: body posture control (paper, "Learning the body posture controller"). The IMU's
 * lateral tilt, low-pass filtered, drives the legs of the side that is down. The tilt is the
 * original's sign (positive when the left side goes down, i.e. minus our roll), so that its
 * published posture weights mean here what they meant there: positive tilt drives the left legs,
 * negative tilt the right legs, as the paper states. */
#include "plugin_api.h"
#include "../common/plugin_kit.h"

enum {
  P_ROLL_GAIN,
  P_LPF_A,
  P_W_DISTANCE,
  P_STABILITY,
  P_W_TILT_MEAN = P_STABILITY + LK_STABILITY_PARAM_COUNT,
  P_W_TILT_STD,
  P_W_SLIP,
  P_COUNTER_GAIN,
  P_COUNT
};

static const LocomodParam params[] = {
    {"roll_gain", 5.0, "filter input per radian of tilt"},
    {"lpf_a", 0.96, "coefficient a of the low-pass filter"},
    {"w_distance", 2.0, "reward per metre walked along the initial heading"},
    /* No roll inside the instability: the tilt terms below weigh it far more. */
    LK_STABILITY_PARAMS(1.0, 1.0, 8.0, 0.0, 1.0),
    {"w_tilt_mean", 40.0, "weight of the mean |roll| in radians (tau_mu)"},
    {"w_tilt_std", 10.0, "weight of the roll spread in radians (tau_sigma)"},
    {"w_slip", 0.5, "weight of the slip fraction"},
    /* 0 is the paper's filter. A trot stands on diagonal pairs, so extending only the low side's
     * leg of a pair tips the body about the diagonal: roll turns into pitch. Driving the high side
     * the other way as well levels it about its long axis. */
    {"counter_gain", 0.0, "the high side's legs get minus this times the low side's signal"},
};
_Static_assert(LK_COUNT(params) == P_COUNT, "params out of step with their indices");

enum { T_DISTANCE, T_STABILITY, T_TILT_MEAN, T_TILT_STD, T_SLIP, T_COUNT };
static const char* const terms[] = {"distance", "stability", "tilt_mean", "tilt_std", "slip"};
_Static_assert(LK_COUNT(terms) == T_COUNT, "terms out of step with their indices");

typedef struct {
  double y;
} State;

static void filter_step(void* state, const double* p, const LocomodRobot* robot,
                        const LocomodSensorFrame* frame, double activation, double* signal) {
  State* s = (State*)state;
  const double tilt = -frame->roll;
  s->y = lk_lpf(s->y, p[P_ROLL_GAIN] * tilt, p[P_LPF_A]);
  const double down_left = s->y > 0.0 ? s->y : 0.0;
  const double down_right = s->y < 0.0 ? -s->y : 0.0;
  const double left = down_left - p[P_COUNTER_GAIN] * down_right;
  const double right = down_right - p[P_COUNTER_GAIN] * down_left;
  for (uint32_t leg = 0; leg < robot->leg_count; ++leg)
    signal[leg] = activation * (robot->legs[leg].side > 0 ? left : right);
}

static double reward(const LocomodRolloutMetrics* m, const double* p, const LocomodRobot* robot,
                     double* t) {
  (void)robot;
  t[T_DISTANCE] = p[P_W_DISTANCE] * m->distance_m;
  t[T_STABILITY] = -lk_stability(m, p + P_STABILITY);
  t[T_TILT_MEAN] = -p[P_W_TILT_MEAN] * lk_rad(m->roll_abs_mean_deg);
  t[T_TILT_STD] = -p[P_W_TILT_STD] * lk_rad(m->roll_std_deg);
  t[T_SLIP] = -p[P_W_SLIP] * m->slip;
  return lk_sum(t, T_COUNT);
}

static const LocomodPlugin plugin = {
    .abi_version = LOCOMOD_PLUGIN_ABI_VERSION,
    .name = "posture",
    .kind = "primitive",
    .description = "Body posture: lateral tilt from the IMU levels the body on uneven ground.",
    .scene = "posture.json",
    .rollout_seconds = 6.0,
    .noise_sigma = 0.1,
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
