// Getting (or failing to get) what the real-time loop needs, and saying so:
// locked memory, a prefaulted heap reserve and a SCHED_FIFO thread with its
// priority and CPUs. Each refusal is kept with the platform's explanation, so
// the daemon can refuse to start (loop.realtime: required) or run degraded
// (loop.realtime: degrade) and tell the operator exactly what it got.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "lauv/daemon/daemon_config.hpp"
#include "lauv/platform/kernel_preemption.hpp"
#include "lauv/platform/rt_thread.hpp"

namespace lauv::daemon {

struct RealtimeReport {
  platform::SchedPolicy policy = platform::SchedPolicy::kOther;
  int priority = 0;
  std::vector<int> cpus;  // empty: any
  bool memory_locked = false;
  std::size_t heap_reserved = 0;
  platform::KernelPreemption kernel;
  std::vector<std::string> refusals;  // what the system refused, with what to do
  bool degraded() const { return !refusals.empty(); }
  /// Lines for the start-up log.
  std::vector<std::string> describe() const;
};

/// Locks memory and reserves the heap as configured (realtime mode only).
/// Refusals are added to `report`.
void prepare_memory(const DaemonConfig& config, RealtimeReport& report);

/// Starts the loop thread with the configured scheduling (realtime mode) or
/// SCHED_OTHER (fast, lockstep). If the system refuses the real-time policy,
/// the refusal is added to `report` and, unless `refuse_on_error`, the thread
/// is started with SCHED_OTHER instead. Returns a non-joinable thread when it
/// refuses.
platform::RtThread start_loop_thread(const DaemonConfig& config, std::function<void()> body,
                                     RealtimeReport& report, bool refuse_on_error);

}  // namespace lauv::daemon
