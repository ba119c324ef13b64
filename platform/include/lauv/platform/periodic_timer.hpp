// The periodic timer of the real-time loop: absolute deadlines that never
// drift, the wake-up latency of every tick, and a policy for deadlines that
// pass while the loop is still busy.
//
// Deadline k is always exactly start + k * period (k = 1, 2, ...), computed
// from k, never by adding periods to the last wake-up, so lateness never
// accumulates. Sleeping is absolute (clock_nanosleep TIMER_ABSTIME on
// CLOCK_MONOTONIC), and the latency of a tick is, as cyclictest defines it,
// the time it actually woke minus the time it was programmed to wake.
//
// The timer sleeps through a TimeSource, so the same code runs on the real
// monotonic clock or on a SimulatedClock that tests (and lock-step runs) move
// by hand, with injectable lateness.
//
// wait_next() allocates nothing and takes no lock: it may run on the loop thread.
#pragma once

#include <cstdint>
#include <optional>

#include "lauv/platform/clock.hpp"

namespace lauv::platform {

/// Where the timer reads the time and how it sleeps.
class TimeSource {
 public:
  virtual ~TimeSource() = default;
  virtual MonotonicTime now() noexcept = 0;
  /// Returns at or after `t` (immediately if `t` has passed).
  virtual void sleep_until(MonotonicTime t) noexcept = 0;
};

/// CLOCK_MONOTONIC and clock_nanosleep(TIMER_ABSTIME), resumed after signals
/// (an absolute sleep is never restarted by the kernel, even with SA_RESTART).
class MonotonicTimeSource final : public TimeSource {
 public:
  MonotonicTime now() noexcept override { return MonotonicClock::now(); }
  void sleep_until(MonotonicTime t) noexcept override;
};

/// A SimulatedClock as a time source: sleeping moves the clock to the wake-up
/// time, plus a lateness the test chooses, as a loaded machine would.
class SimulatedTimeSource final : public TimeSource {
 public:
  explicit SimulatedTimeSource(SimulatedClock& clock) noexcept : clock_(clock) {}

  MonotonicTime now() noexcept override { return clock_.now(); }
  /// Advances the clock to max(now, t) + wake lateness.
  void sleep_until(MonotonicTime t) noexcept override;

  /// Every later wake-up happens `lateness` after its target (negative: 0).
  void set_wake_lateness(Duration lateness) noexcept;
  /// How many times sleep_until was called (lets tests see that a late tick did not sleep).
  std::int64_t sleeps() const noexcept { return sleeps_; }

 private:
  SimulatedClock& clock_;
  Duration lateness_{0};
  std::int64_t sleeps_ = 0;
};

/// What to do when deadlines have passed before wait_next() is called.
enum class OverrunPolicy {
  /// Drop the passed deadlines and sleep to the next one in the future
  /// (k = smallest index with start + k * period >= now). The schedule keeps
  /// its phase; the skipped ticks never run. For a loop that must stay in time.
  kSkipMissed,
  /// Return the passed ticks at once, one per call, until the loop has caught
  /// up. No tick is lost; they run late, back to back. For simulations whose
  /// tick count must match elapsed time.
  kCatchUp,
};

const char* to_string(OverrunPolicy policy) noexcept;

/// One wake-up of the timer.
struct TickInfo {
  std::int64_t index = 0;  ///< k: deadline == start + k * period
  MonotonicTime deadline;  ///< when this tick was programmed to start
  MonotonicTime woke_at;   ///< when wait_next read the clock after waking (or without sleeping)
  Duration latency{0};     ///< woke_at - deadline
  /// wait_next was entered after this tick's deadline (kCatchUp) or after the
  /// next due deadline (kSkipMissed): the previous tick overran.
  bool overrun = false;
  /// Deadlines missed since the previous tick: under kSkipMissed the skipped
  /// ones, under kCatchUp 1 for a tick that starts late (overrun), else 0.
  std::int64_t missed_deadlines = 0;
  /// Ticks dropped right before this one (kSkipMissed only): index - previous index - 1.
  std::int64_t skipped_periods = 0;
};

class PeriodicTimer {
 public:
  /// A timer whose deadlines are start + k * period, k = 1, 2, ...; `start`
  /// defaults to source.now(). Throws std::invalid_argument if period <= 0.
  PeriodicTimer(TimeSource& source, Duration period,
                OverrunPolicy policy = OverrunPolicy::kSkipMissed,
                std::optional<MonotonicTime> start = std::nullopt);

  /// Sleeps until the next deadline the policy chooses and describes the tick.
  TickInfo wait_next() noexcept;

  /// Begins a new schedule at `start` (index and counters back to 0).
  void restart(MonotonicTime start) noexcept;

  MonotonicTime deadline_of(std::int64_t k) const noexcept { return start_ + period_ * k; }
  MonotonicTime start() const noexcept { return start_; }
  Duration period() const noexcept { return period_; }
  OverrunPolicy policy() const noexcept { return policy_; }
  std::int64_t ticks() const noexcept { return ticks_; }              ///< ticks returned
  std::int64_t missed_deadlines() const noexcept { return missed_; }  ///< sum over ticks
  std::int64_t overruns() const noexcept { return overruns_; }        ///< ticks with overrun

 private:
  TimeSource& source_;
  Duration period_;
  OverrunPolicy policy_;
  MonotonicTime start_;
  std::int64_t next_index_ = 1;
  std::int64_t ticks_ = 0;
  std::int64_t missed_ = 0;
  std::int64_t overruns_ = 0;
};

}  // namespace lauv::platform
