#include "server/cli/progress_line.h"

#include <cstdio>
#include <string>

namespace locomod::cli {

void print_iteration(const std::string& label, const IterationRecord& r, int iterations, double seconds_left) {
  std::string held;
  if (r.holdout) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "held-out mean %8.4f (goal %d/%d%s)  ", r.holdout->mean, r.holdout->successes,
                  r.holdout->rollouts,
                  r.holdout->failures ? (", " + std::to_string(r.holdout->failures) + " failed").c_str() : "");
    held = buf;
  }
  std::fprintf(stderr, "%s iteration %3d/%d  reward mean %8.4f  max %8.4f  sigma %.4f  %s%s%5.0f s left\n",
               label.c_str(), r.iteration + 1, iterations, r.mean, r.max, r.sigma,
               r.failures ? ("failed rollouts " + std::to_string(r.failures) + "  ").c_str() : "", held.c_str(),
               seconds_left);
}

}  // namespace locomod::cli
