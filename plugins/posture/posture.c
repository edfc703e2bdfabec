/* posture: the IMU's lateral tilt levels the body on uneven ground (common/tilt_filter.h). */
#include "plugin_api.h"
#include "../common/tilt_filter.h"

static const LocomodPlugin plugin = {LOCOMOD_PLUGIN_HEADER, .name = "posture",
                                     .filter_state_size = sizeof(LkTiltFilter),
                                     .filter_reset = lk_tilt_filter_reset, .filter_step = lk_tilt_filter_step};

LK_EXPORT const LocomodPlugin* LOCOMOD_PLUGIN_ENTRY(void) { return &plugin; }
