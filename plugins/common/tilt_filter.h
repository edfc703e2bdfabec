/* The body-posture filter (paper, "Learning the body posture controller"), shared by the modules
 * that level the body from the IMU's lateral tilt: posture on the ground, pipe_balance on a pipe.
 * The tilt, low-pass filtered, drives the legs of the side that is down. It has the original's
 * sign (positive when the left side goes down, i.e. minus our roll), so that its published posture
 * weights mean here what they meant there. counter_gain 0 is the paper's filter. A trot stands on
 * diagonal pairs, so extending only the low side's leg of a pair tips the body about the diagonal:
 * roll turns into pitch; driving the high side the other way as well levels it about its long
 * axis. A plugin uses it as its filter_reset and filter_step, with sizeof(LkTiltFilter) state. */
#ifndef LOCOMOD_PLUGINS_COMMON_TILT_FILTER_H
#define LOCOMOD_PLUGINS_COMMON_TILT_FILTER_H

#include "plugin_kit.h"

typedef struct {
  double roll_gain, lpf_a, counter_gain;
  double y;
} LkTiltFilter;

static int lk_tilt_filter_reset(void* state, const LocomodParams* p, const LocomodRobot* robot,
                                LocomodMessage* refusal) {
  (void)robot;
  (void)refusal;
  LkTiltFilter* s = (LkTiltFilter*)state;
  LK_READ(s, p, roll_gain);
  LK_READ(s, p, lpf_a);
  LK_READ(s, p, counter_gain);
  return 0;
}

static void lk_tilt_filter_step(void* state, const LocomodRobot* robot, const LocomodSensorFrame* frame,
                                double activation, double* signal) {
  LkTiltFilter* s = (LkTiltFilter*)state;
  s->y = lk_lpf(s->y, s->roll_gain * -frame->roll, s->lpf_a);
  const double down_left = s->y > 0.0 ? s->y : 0.0;
  const double down_right = s->y < 0.0 ? -s->y : 0.0;
  const double left = down_left - s->counter_gain * down_right;
  const double right = down_right - s->counter_gain * down_left;
  for (uint32_t leg = 0; leg < robot->leg_count; ++leg)
    signal[leg] = activation * (robot->legs[leg].side > 0 ? left : right);
}

#endif
