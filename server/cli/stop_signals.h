// SIGINT and SIGTERM for the long-running commands (serve, worker).
#pragma once

#include <signal.h>

namespace locomod::cli {

/// Blocks SIGINT and SIGTERM in the calling thread, and so in every thread it starts afterwards,
/// so that wait() alone receives them (no handler runs inside a worker thread).
class StopSignals {
 public:
  StopSignals();
  /// Blocks until one of them arrives; returns its number.
  int wait() const;

 private:
  sigset_t set_;
};

}  // namespace locomod::cli
