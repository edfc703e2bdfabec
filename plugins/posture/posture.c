/* posture: the IMU's lateral tilt, low-pass filtered, drives the legs of the side that is down
 * (paper, "Learning the body posture controller"). The tilt has the original's sign (positive
 * when the left side goes down, i.e. minus our roll), so that its published posture weights mean
 * here what they meant there. counter_gain 0 is the paper's filter. A trot stands on diagonal
 * pairs, so extending only the low side's leg of a pair tips the body about the diagonal: roll
 * turns into pitch; driving the high side the other way as well levels it about its long axis. */
#include "plugin_api.h"
#include "../common/plugin_kit.h"

typedef struct {
  double roll_gain, lpf_a, counter_gain;
  double y;
} State;

static int filter_reset(void* state, const LocomodParams* p, const LocomodRobot* robot, LocomodMessage* refusal) {
  (void)robot;
  (void)refusal;
  State* s = (State*)state;
  LK_READ(s, p, roll_gain);
  LK_READ(s, p, lpf_a);
  LK_READ(s, p, counter_gain);
  return 0;
}

static void filter_step(void* state, const LocomodRobot* robot, const LocomodSensorFrame* frame,
                        double activation, double* signal) {
  State* s = (State*)state;
  s->y = lk_lpf(s->y, s->roll_gain * -frame->roll, s->lpf_a);
  const double down_left = s->y > 0.0 ? s->y : 0.0;
  const double down_right = s->y < 0.0 ? -s->y : 0.0;
  const double left = down_left - s->counter_gain * down_right;
  const double right = down_right - s->counter_gain * down_left;
  for (uint32_t leg = 0; leg < robot->leg_count; ++leg)
    signal[leg] = activation * (robot->legs[leg].side > 0 ? left : right);
}

static const LocomodPlugin plugin = {LOCOMOD_PLUGIN_HEADER, .name = "posture", .filter_state_size = sizeof(State),
                                     .filter_reset = filter_reset, .filter_step = filter_step};

LK_EXPORT const LocomodPlugin* LOCOMOD_PLUGIN_ENTRY(void) { return &plugin; }
