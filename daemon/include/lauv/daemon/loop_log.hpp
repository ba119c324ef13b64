// Logging from the loop thread, which must never format, allocate or block:
// it pushes small plain LoopLogEvents into an SPSC queue and the output thread
// turns them into spdlog messages. A full queue drops the event and counts it.
#pragma once

#include <atomic>
#include <cstdint>

#include "lauv/platform/spsc_queue.hpp"

namespace lauv::daemon {

enum class LoopLogKind : std::uint8_t {
  kOverrun,         // a = tick, b = deadlines missed, c = latency ns
  kTraceDropped,    // a = tick, b = trace samples dropped so far (realtime mode)
  kStalled,         // a = tick: fault injection held the loop
  kResumed,         // a = tick
  kNonFiniteState,  // a = tick: the physics produced NaN/inf; the loop stopped
  kFailsafe,        // a = tick, b = vehicle: its actuator commands stopped, failsafe engaged
  kSamplesDropped,  // a = tick, b = driver samples dropped so far (publisher queue full)
  kFault,           // a = tick, b = vehicle, c = fault id × 64 + kind × 2 + (1: started)
  kFaultRefused,    // a = tick, b = vehicle, c = the id to end, or −1 (no room for a new one)
};

struct LoopLogEvent {
  LoopLogKind kind = LoopLogKind::kOverrun;
  std::int64_t a = 0, b = 0, c = 0;
};

class LoopLog {
 public:
  explicit LoopLog(std::size_t capacity = 4096) : queue_(capacity) {}
  /// Loop thread.
  void push(const LoopLogEvent& e) noexcept {
    if (!queue_.try_push(e))
      dropped_.fetch_add(1, std::memory_order_relaxed);
  }
  /// Output thread.
  bool pop(LoopLogEvent& e) noexcept { return queue_.try_pop(e); }
  std::int64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  platform::SpscQueue<LoopLogEvent> queue_;
  std::atomic<std::int64_t> dropped_{0};
};

}  // namespace lauv::daemon
