#pragma once

// Real-time scheduling of the vehicle's control thread: SCHED_FIFO priority,
// CPU affinity and memory locking, from the command line to the kernel.
// Everything here runs once at start-up; each failure is an exception that
// names the system call, the value asked for and what to change (capability,
// rlimit or systemd setting), so the operator can fix the deployment.

#include <string>
#include <vector>

namespace uvms::apps {

/// How the control thread is scheduled; the default changes nothing.
struct RealtimePolicy {
  int fifo_priority = 0;     ///< SCHED_FIFO priority (1-99 on Linux); 0 = stay SCHED_OTHER
  std::vector<int> cpus;     ///< CPUs the thread may run on; empty = no affinity
  bool lock_memory = false;  ///< mlockall(MCL_CURRENT | MCL_FUTURE) for the whole process
};

/// Applies `policy` to the calling thread (affinity, then memory locking,
/// then the priority). Scheduling and affinity are per thread, and threads
/// the caller creates afterwards inherit them: call it from the control
/// thread once the worker threads exist. Memory locking is process-wide (and
/// prefaults 256 KiB of the caller's stack). Throws std::runtime_error
/// naming the failing call, the value and the cause.
void applyRealtimePolicy(const RealtimePolicy& policy);

/// Reads the command-line forms: `fifo` an integer priority ("80"; "" or "0"
/// = SCHED_OTHER), `cpus` a list of CPUs and ranges ("2,3", "0-1,4"; "" =
/// no affinity). Throws UsageError (apps/common/cli.hpp) for malformed text,
/// a priority outside sched_get_priority_min/max(SCHED_FIFO), a CPU outside
/// [0, CPU_SETSIZE) or listed twice.
RealtimePolicy parseRealtimePolicy(const std::string& fifo, const std::string& cpus, bool lock);

/// One line for the start-up log, e.g. "SCHED_FIFO 80, CPUs 2,3, memory locked".
std::string toString(const RealtimePolicy& policy);

}  // namespace uvms::apps
