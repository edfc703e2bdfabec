/* Helpers shared by the behaviour plugins shipped with locomod. Plain C, header-only, and it
 * includes nothing but the plugin ABI, so a plugin that uses it still depends on locomod only
 * through core/plugin_api.h. (This folder has no manifest.json: it is not a behaviour.) */
#ifndef LOCOMOD_PLUGINS_COMMON_PLUGIN_KIT_H
#define LOCOMOD_PLUGINS_COMMON_PLUGIN_KIT_H

#include "plugin_api.h"

/* The build hides every symbol of a plugin; only the entry point may be seen by the loader. */
#define LK_EXPORT __attribute__((visibility("default")))

/* Reads the parameter named like the state's field into it: one name, no index to keep in step. */
#define LK_READ(state, params, field) ((state)->field = locomod_param((params), #field))

/* No libm: a plugin should load into any host without extra link dependencies. */
static inline double lk_clip(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

/* First-order low-pass filter of the original implementation: y <- a y + (1 - a) x. */
static inline double lk_lpf(double y, double x, double a) { return a * y + (1.0 - a) * x; }

#endif
