/* obstacle: the binary optic distance sensor on the head drives the front legs through three
 * low-pass filters in series, which keep the reflex going for a while after the obstacle leaves
 * the sensor's view (paper, "Learning the obstacle reflex controller"). */
#include "plugin_api.h"
#include "../common/plugin_kit.h"

typedef struct {
  double hit_value, lpf_a1, lpf_a2, lpf_a3;
  double y[3];
} State;

static int filter_reset(void* state, const LocomodParams* p, const LocomodRobot* robot, LocomodMessage* refusal) {
  (void)robot;
  (void)refusal;
  State* s = (State*)state;
  LK_READ(s, p, hit_value);
  LK_READ(s, p, lpf_a1);
  LK_READ(s, p, lpf_a2);
  LK_READ(s, p, lpf_a3);
  return 0;
}

static void filter_step(void* state, const LocomodRobot* robot, const LocomodSensorFrame* frame,
                        double activation, double* signal) {
  State* s = (State*)state;
  s->y[0] = lk_lpf(s->y[0], frame->optic_hit ? s->hit_value : 0.0, s->lpf_a1);
  s->y[1] = lk_lpf(s->y[1], s->y[0], s->lpf_a2);
  s->y[2] = lk_lpf(s->y[2], s->y[1], s->lpf_a3);
  for (uint32_t leg = 0; leg < robot->leg_count; ++leg)
    signal[leg] = robot->legs[leg].position == LOCOMOD_LEG_FRONT ? activation * s->y[2] : 0.0;
}

static const LocomodPlugin plugin = {LOCOMOD_PLUGIN_HEADER, .name = "obstacle", .filter_state_size = sizeof(State),
                                     .filter_reset = filter_reset, .filter_step = filter_step};

LK_EXPORT const LocomodPlugin* LOCOMOD_PLUGIN_ENTRY(void) { return &plugin; }
