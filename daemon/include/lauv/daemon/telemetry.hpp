// The daemon's measurements of itself: wake-up latency and execution time per
// tick (min, mean, p99, p99.9, max from platform histograms), CPU load of the
// loop, deadline misses, overruns, ticks, sim time and the real-time factor,
// per reporting interval and over the whole run. Runs on the supervisor
// thread; the loop only pushes TickSamples.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "lauv/daemon/tick_sample.hpp"
#include "lauv/platform/clock.hpp"
#include "lauv/platform/latency_histogram.hpp"

namespace lauv::daemon {

struct LatencyStats {  // µs
  std::uint64_t samples = 0;
  double min = 0, mean = 0, p50 = 0, p99 = 0, p999 = 0, max = 0;
  static LatencyStats of(const platform::LatencyHistogram& h);
  nlohmann::json to_json() const;
};

struct TelemetrySnapshot {
  LatencyStats wakeup;  // only ticks paced by the clock
  LatencyStats exec;
  double cpu_load_pct = 0.0;  // loop CPU time / (ticks × period)
  double max_cpu_load_pct = 0.0;
  std::int64_t deadline_misses = 0;
  std::int64_t overruns = 0;
  std::int64_t ticks = 0;
  double sim_time_s = 0.0;   // sim time covered by this snapshot
  double sim_clock_s = 0.0;  // sim time at the end of it
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;     // sim time / wall time
  std::int64_t samples_dropped = 0;  // telemetry queue overflow (measurements, not state)
  nlohmann::json to_json() const;
  /// One line for STATUS= and the log.
  std::string status_line() const;
};

class Telemetry {
 public:
  /// Histograms up to `range_us` (1 µs bins) plus overflow.
  Telemetry(platform::Duration period, std::size_t range_us = 100'000);

  /// Marks the start of the run (wall clock) and of the first interval.
  void start(platform::MonotonicTime now);
  void record(const TickSample& s);
  void count_dropped(std::int64_t n) { dropped_ += n; }

  /// The interval since the last call (then starts a new one).
  TelemetrySnapshot take_interval(std::int64_t sim_time_ns, platform::MonotonicTime now);
  /// The whole run so far.
  TelemetrySnapshot total(std::int64_t sim_time_ns, platform::MonotonicTime now) const;

  const platform::LatencyHistogram& wakeup_histogram() const { return total_wakeup_; }
  const platform::LatencyHistogram& exec_histogram() const { return total_exec_; }

 private:
  struct Counters {
    std::int64_t ticks = 0, misses = 0, overruns = 0, cpu_ns = 0, max_cpu_ns = 0;
  };
  TelemetrySnapshot snapshot(const platform::LatencyHistogram& wake,
                             const platform::LatencyHistogram& exec, const Counters& c,
                             double sim_s, double wall_s) const;

  platform::Duration period_;
  platform::LatencyHistogram total_wakeup_, total_exec_, interval_wakeup_, interval_exec_;
  Counters total_, interval_;
  std::int64_t dropped_ = 0;
  platform::MonotonicTime start_wall_, interval_wall_;
  std::int64_t interval_sim_ns_ = 0;
  bool started_ = false;
};

}  // namespace lauv::daemon
