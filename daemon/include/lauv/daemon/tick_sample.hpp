// What the loop thread measures about each tick, handed to the telemetry
// (supervisor) thread through an SPSC queue. Plain data.
#pragma once

#include <cstdint>

namespace lauv::daemon {

struct TickSample {
  std::int64_t tick = 0;
  std::int64_t wakeup_latency_ns = 0;  // actual − programmed wake-up (paced modes only)
  std::int64_t exec_ns = 0;            // wall time of the step and its bookkeeping
  std::int64_t cpu_ns = 0;             // CPU time of the loop thread in the tick
  std::int64_t missed_deadlines = 0;
  bool overrun = false;
  bool paced = false;  // false in unpaced fast and lockstep runs: no wake-up latency
};

}  // namespace lauv::daemon
