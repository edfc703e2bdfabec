// Real-time scheduling for the deployment's processes: SCHED_FIFO priorities that put the
// control loop above the threads that feed it (one priority shared by both would let a busy
// callback thread delay the loop's wake-up until it yields), and locked, pre-faulted memory.
#pragma once

#include <string>

namespace locomod::deploy {

/// The runtime's control loop; above everything else of both processes.
inline constexpr int kLoopPriority = 80;
/// The bridge's threads (sensor callbacks, the clock, roscpp's sockets): above any non-real-time
/// work, below the loop.
inline constexpr int kBridgePriority = 60;
/// `sim-robot --realtime`: the simulator, below the runtime's bridge (it plays hardware, which
/// does not compete for the runtime's core).
inline constexpr int kSimulatorPriority = 50;

/// Locks the process's memory (now and future) and puts the calling thread, and the threads it
/// starts from now on, at SCHED_FIFO `priority`. Returns an empty string or why it was refused
/// (the process then goes on at normal priority).
std::string go_realtime(int priority);

/// Moves the calling thread alone to SCHED_FIFO `priority` and touches a stack's worth of pages
/// so that its first deep call does not fault. Returns an empty string or why it was refused.
std::string raise_this_thread(int priority);

}  // namespace locomod::deploy
