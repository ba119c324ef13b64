// Time for the whole project: int64 nanosecond durations and time points on
// named clocks, so that a monotonic instant can never be mixed up with a
// wall-clock one or with simulated time.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <ctime>

namespace lauv::platform {

/// A span of time in integer nanoseconds (±292 years).
using Duration = std::chrono::duration<std::int64_t, std::nano>;

/// CLOCK_MONOTONIC: never jumps, the base of every deadline and latency.
struct MonotonicClock {
  using rep = std::int64_t;
  using period = std::nano;
  using duration = Duration;
  using time_point = std::chrono::time_point<MonotonicClock, Duration>;
  static constexpr bool is_steady = true;
  static constexpr clockid_t kClockId = CLOCK_MONOTONIC;
  static time_point now() noexcept;
};

/// CLOCK_REALTIME: wall-clock time (UTC since the Unix epoch), for stamps only.
struct RealtimeClock {
  using rep = std::int64_t;
  using period = std::nano;
  using duration = Duration;
  using time_point = std::chrono::time_point<RealtimeClock, Duration>;
  static constexpr bool is_steady = false;
  static constexpr clockid_t kClockId = CLOCK_REALTIME;
  static time_point now() noexcept;
};

using MonotonicTime = MonotonicClock::time_point;
using RealtimeTime = RealtimeClock::time_point;

/// A clock that moves only when told, for tests and for lock-step runs. It
/// reads in the monotonic time line so it can stand in for MonotonicClock.
/// Thread-safe: one thread may advance it while others read it.
class SimulatedClock {
 public:
  explicit SimulatedClock(MonotonicTime start = MonotonicTime{}) noexcept
      : now_ns_(start.time_since_epoch().count()) {}

  MonotonicTime now() const noexcept {
    return MonotonicTime{Duration{now_ns_.load(std::memory_order_acquire)}};
  }
  /// Moves the clock forward by `d` (a negative `d` is ignored: time never goes back).
  void advance(Duration d) noexcept;
  /// Sets the clock to `t` if `t` is not earlier than now.
  void advance_to(MonotonicTime t) noexcept;

 private:
  std::atomic<std::int64_t> now_ns_;
};

/// Conversions to and from the POSIX timespec.
timespec to_timespec(Duration since_epoch) noexcept;
Duration from_timespec(const timespec& ts) noexcept;

/// Reads any POSIX clock (e.g. CLOCK_THREAD_CPUTIME_ID) as a Duration since its epoch.
Duration read_clock(clockid_t id) noexcept;

/// Floating-point views for reports (never for arithmetic on time).
inline double to_seconds(Duration d) {
  return static_cast<double>(d.count()) * 1e-9;
}
inline double to_microseconds(Duration d) {
  return static_cast<double>(d.count()) * 1e-3;
}

}  // namespace lauv::platform
