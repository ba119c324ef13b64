// CPU accounting of threads: how much processor time a thread used
// (CLOCK_THREAD_CPUTIME_ID), per tick of the loop, and the load that makes:
// execution time / period. Wake-up latency says when a tick started; this says
// how much of its period the tick's work consumed, i.e. how close the loop is
// to overrunning.
#pragma once

#include <pthread.h>

#include <cstdint>

#include "lauv/platform/clock.hpp"
#include "lauv/platform/result.hpp"

namespace lauv::platform {

/// CPU time the calling thread has used since it started.
Duration thread_cpu_time() noexcept;

/// CPU time another live thread of this process has used (pthread_getcpuclockid).
Result<Duration> thread_cpu_time(pthread_t thread);

/// execution / period as a fraction (0.25 = a quarter of the period); 0 when
/// period <= 0, so a report never shows NaN or infinity.
double cpu_load(Duration execution, Duration period) noexcept;

/// CPU time and load of one tick.
struct TickCpuUsage {
  Duration cpu_time{0};
  double load = 0.0;  ///< cpu_time / period
};

/// Per-tick accounting on the loop thread: begin() when the tick wakes, end()
/// when its work is done. Two clock reads per tick, no allocation.
class TickCpuMeter {
 public:
  /// Throws std::invalid_argument if period <= 0.
  explicit TickCpuMeter(Duration period);

  void begin() noexcept;
  /// Usage since begin(), also added to the totals.
  TickCpuUsage end() noexcept;

  Duration period() const noexcept { return period_; }
  std::int64_t ticks() const noexcept { return ticks_; }
  Duration total_cpu_time() const noexcept { return total_; }
  Duration max_cpu_time() const noexcept { return max_; }
  /// total / (ticks * period): the average load over all measured ticks.
  double mean_load() const noexcept;
  double max_load() const noexcept { return cpu_load(max_, period_); }

 private:
  Duration period_;
  Duration began_{0};
  Duration total_{0};
  Duration max_{0};
  std::int64_t ticks_ = 0;
};

}  // namespace lauv::platform
