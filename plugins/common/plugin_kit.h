/* Helpers shared by the behaviour plugins shipped with locomod. Plain C, header-only, and it
 * includes nothing but the plugin ABI, so a plugin that uses it still depends on locomod only
 * through core/plugin_api.h. (This folder has no CMakeLists.txt: it is not a plugin.)
 *
 * Reward convention of every shipped plugin: each reward term is its signed contribution
 * (weight x sub-reward, penalties negative) and the reward is their sum. */
#ifndef LOCOMOD_PLUGINS_COMMON_PLUGIN_KIT_H
#define LOCOMOD_PLUGINS_COMMON_PLUGIN_KIT_H

#include "plugin_api.h"

/* The build hides every symbol of a plugin; only the entry point may be seen by the loader. */
#define LK_EXPORT __attribute__((visibility("default")))

#define LK_COUNT(array) (sizeof(array) / sizeof((array)[0]))

/* No libm: a plugin should load into any host without extra link dependencies. */
static inline double lk_abs(double x) { return x < 0.0 ? -x : x; }
static inline double lk_min(double a, double b) { return a < b ? a : b; }
static inline double lk_clip(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }
/* The metrics give angles in degrees; the original's reward weights were tuned for radians. */
static inline double lk_rad(double deg) { return deg * (3.14159265358979323846 / 180.0); }

/* First-order low-pass filter of the original implementation: y <- a y + (1 - a) x. */
static inline double lk_lpf(double y, double x, double a) { return a * y + (1.0 - a) * x; }

static inline double lk_sum(const double* terms, unsigned count) {
  double total = 0.0;
  for (unsigned i = 0; i < count; ++i) total += terms[i];
  return total;
}

/* Body-height error xi of the paper: how far the mean body height stays below the desired one,
 * relative to it (0 at or above it). */
static inline double lk_height_error(double height_mean_m, double desired_height_m) {
  if (!(desired_height_m > 0.0) || height_mean_m >= desired_height_m) return 0.0;
  return 1.0 - height_mean_m / desired_height_m;
}

/* The instability sub-reward gamma, the same shape in every behaviour (as in the original implementation): a
 * weighted sum of body-height spread (m) and mean absolute heading change, roll and pitch (in
 * radians), times w_stability, capped at stability_max. The six parameters are declared with
 * LK_STABILITY_PARAMS, consecutively, in this order. */
enum { LK_STABILITY_PARAM_COUNT = 6 };
#define LK_STABILITY_PARAMS(w_stability, height_std, heading, roll, pitch)                       \
  {"w_stability", (w_stability), "weight of the instability sub-reward gamma"},                   \
  {"stability_height_std", (height_std), "instability per metre of body-height spread"},          \
  {"stability_heading", (heading), "instability per radian of mean |heading change|"},            \
  {"stability_roll", (roll), "instability per radian of mean |roll| (the original's 'tilt')"},    \
  {"stability_pitch", (pitch), "instability per radian of mean |pitch| (the original's 'roll')"}, \
  {"stability_max", 8.0, "cap of the weighted instability (the paper limits it at 8)"}

static inline double lk_stability(const LocomodRolloutMetrics* m, const double* p) {
  const double raw = p[1] * m->height_std_m + p[2] * lk_rad(m->heading_abs_mean_deg) +
                     p[3] * lk_rad(m->roll_abs_mean_deg) + p[4] * lk_rad(m->pitch_abs_mean_deg);
  return lk_min(p[0] * raw, p[5]);
}

/* Filter of every advanced module: its activation command, unchanged, on every leg. */
static inline void lk_activation_step(void* state, const double* params, const LocomodRobot* robot,
                                      const LocomodSensorFrame* frame, double activation,
                                      double* signal) {
  (void)state;
  (void)params;
  (void)frame;
  for (uint32_t leg = 0; leg < robot->leg_count; ++leg) signal[leg] = activation;
}

#endif
