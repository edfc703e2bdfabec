/* direction: the heading error to the current target, low-pass filtered, steers by driving the
 * two sides with opposite signs (paper, "Learning the directional locomotion controller"). */
#include "plugin_api.h"
#include "../common/plugin_kit.h"

typedef struct {
  double error_gain, lpf_a, signal_limit, start_time_s;
  double y;
} State;

static int filter_reset(void* state, const LocomodParams* p, const LocomodRobot* robot, LocomodMessage* refusal) {
  (void)robot;
  (void)refusal;
  State* s = (State*)state;
  LK_READ(s, p, error_gain);
  LK_READ(s, p, lpf_a);
  LK_READ(s, p, signal_limit);
  LK_READ(s, p, start_time_s);
  return 0;
}

static void filter_step(void* state, const LocomodRobot* robot, const LocomodSensorFrame* frame,
                        double activation, double* signal) {
  State* s = (State*)state;
  if (frame->time_s < s->start_time_s) return; /* the host passes the signals zeroed */
  s->y = lk_lpf(s->y, s->error_gain * (frame->has_target ? frame->heading_error : 0.0), s->lpf_a);
  for (uint32_t leg = 0; leg < robot->leg_count; ++leg)
    signal[leg] = activation * lk_clip(robot->legs[leg].side > 0 ? -s->y : s->y, -s->signal_limit, s->signal_limit);
}

static const LocomodPlugin plugin = {LOCOMOD_PLUGIN_HEADER, .name = "direction", .filter_state_size = sizeof(State),
                                     .filter_reset = filter_reset, .filter_step = filter_step};

LK_EXPORT const LocomodPlugin* LOCOMOD_PLUGIN_ENTRY(void) { return &plugin; }
