/* pipe_balance: on a pipe, a body that drifts off the axis sits on the pipe's flank and tilts
 * towards that side, so the posture filter (common/tilt_filter.h), learned on the pipe, pushes it
 * back to the top. */
#include "plugin_api.h"
#include "../common/tilt_filter.h"

static const LocomodPlugin plugin = {LOCOMOD_PLUGIN_HEADER, .name = "pipe_balance",
                                     .filter_state_size = sizeof(LkTiltFilter),
                                     .filter_reset = lk_tilt_filter_reset, .filter_step = lk_tilt_filter_step};

LK_EXPORT const LocomodPlugin* LOCOMOD_PLUGIN_ENTRY(void) { return &plugin; }
