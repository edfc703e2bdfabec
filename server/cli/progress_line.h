// The line a long-running command prints after each PI^BB iteration (train, campaign).
#pragma once

#include <string>

#include "server/execution/iteration_record.h"

namespace locomod::cli {

/// Prints "LABEL iteration  3/100  reward mean ... max ... sigma ... [failed rollouts N]
/// [held-out mean ... (goal S/H)]  T s left" to stderr.
void print_iteration(const std::string& label, const IterationRecord& record, int iterations, double seconds_left);

}  // namespace locomod::cli
