// The loop thread's body: calls Simulation::step() when the run mode says so
// and measures every tick. After start-up it does not allocate, log, lock or
// block except in clock_nanosleep(TIMER_ABSTIME) (realtime and paced fast
// modes) or in the lock-step gate (lockstep mode, idle by design). What it
// produces leaves through SPSC queues: TickSamples for the telemetry, ground
// truth for the trace, events for the log.
#pragma once

#include <atomic>
#include <cstdint>

#include "lauv/daemon/daemon_config.hpp"
#include "lauv/daemon/fault_request.hpp"
#include "lauv/daemon/lockstep_gate.hpp"
#include "lauv/daemon/loop_log.hpp"
#include "lauv/daemon/simulation.hpp"
#include "lauv/daemon/tick_sample.hpp"
#include "lauv/drivers/actuator_command_event.hpp"
#include "lauv/platform/memory_lock.hpp"
#include "lauv/platform/spsc_queue.hpp"

namespace lauv::daemon {

/// The loop's end of the queue to the DDS publisher. In realtime mode a full
/// queue refuses the sample (the loop never waits; the caller counts it); in
/// fast and lock-step modes the loop waits for room instead, losing nothing
/// (the publisher drains until the loop has finished, so the wait ends).
class QueueSink final : public drivers::SampleSink {
 public:
  QueueSink(platform::SpscQueue<drivers::OutgoingSample>& queue, bool backpressure)
      : queue_(queue), backpressure_(backpressure) {}
  bool push(const drivers::OutgoingSample& s) noexcept override;

  /// Counts the clock marks pushed (and full-queue waits): in fast and
  /// lock-step modes the publisher sleeps on it (futex) instead of polling,
  /// and each change wakes it. The realtime loop only counts (no syscall);
  /// there the publisher sleeps until the next mark is due on the wall clock.
  const std::atomic<std::uint64_t>& marks() const noexcept { return marks_; }
  /// Any thread: wakes the publisher (e.g. to see that the loop finished).
  void wake() noexcept;

 private:
  void signal() noexcept;
  platform::SpscQueue<drivers::OutgoingSample>& queue_;
  bool backpressure_;
  std::atomic<std::uint64_t> marks_{0};
};

/// What the loop and the other threads share: flags and counters only.
struct LoopControl {
  std::atomic<bool> stop{false};     // finish at the next tick boundary
  std::atomic<bool> stall{false};    // fault injection: hold the loop (watchdog tests)
  std::atomic<bool> running{false};  // the first tick is about to run
  std::atomic<bool> finished{false};
  std::atomic<bool> failed{false};     // the state became non-finite: stopped, exit 1
  std::atomic<std::int64_t> ticks{0};  // heartbeat: ticks completed
  std::atomic<std::int64_t> trace_dropped{0};
  std::atomic<std::int64_t> samples_dropped{0};
  std::atomic<int> faults_active{0};  // fault injection: faults active after the last tick
  /// Page faults and context switches of the loop thread after its first
  /// 100 ticks (warm-up) until the end; written once when the loop finishes.
  platform::ThreadRusage steady_rusage;
};

struct LoopChannels {
  platform::SpscQueue<TickSample>* samples = nullptr;             // required
  platform::SpscQueue<TruthSample>* truth = nullptr;              // null: no trace
  platform::SpscQueue<ActuatorCommandEvent>* commands = nullptr;  // null: none from outside
  LoopLog* log = nullptr;                                         // required
  LockstepGate* gate = nullptr;                                   // lockstep mode
  drivers::SampleSink* outgoing = nullptr;            // driver samples for DDS; null: discarded
  platform::SpscQueue<FaultOrder>* faults = nullptr;  // commanded faults; null: none
};

class LoopRunner {
 public:
  /// `max_ticks` 0: until stopped.
  LoopRunner(const DaemonConfig& config, Simulation& sim, LoopControl& control,
             LoopChannels channels, std::int64_t max_ticks);
  /// Runs until stopped or max_ticks; call on the loop thread.
  void run() noexcept;

 private:
  void run_tick(const TickSample& pacing) noexcept;
  void publish_truth() noexcept;
  void log_driver_events() noexcept;

  const DaemonConfig& config_;
  Simulation& sim_;
  LoopControl& control_;
  LoopChannels ch_;
  std::int64_t max_ticks_;
  bool backpressure_;  // fast/lockstep: wait for the trace writer instead of dropping
  std::int64_t refused_logged_ = 0;
};

}  // namespace lauv::daemon
