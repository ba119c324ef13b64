// Counts of the commands each vehicle's actuator drivers accepted and
// rejected. Written by the command receiver, read by the publisher (they go
// into the thruster and fin feedback) and by the telemetry. Atomics only.
#pragma once

#include <atomic>
#include <cstdint>

namespace lauv::daemon {

struct CommandCounters {
  std::atomic<std::uint64_t> thruster_accepted{0}, thruster_rejected{0};
  std::atomic<std::uint64_t> fin_accepted{0}, fin_rejected{0};
  std::atomic<std::uint64_t> dropped{0};  // accepted but the loop's queue was full
};

}  // namespace lauv::daemon
