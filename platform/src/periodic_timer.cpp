#include "lauv/platform/periodic_timer.hpp"

#include <cerrno>
#include <stdexcept>
#include <string>

namespace lauv::platform {

void MonotonicTimeSource::sleep_until(MonotonicTime t) noexcept {
  const timespec ts = to_timespec(t.time_since_epoch());
  // Returns the error number (not -1/errno). EINTR: a signal handler ran; the
  // absolute deadline is unchanged, so sleeping again is exact.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

void SimulatedTimeSource::sleep_until(MonotonicTime t) noexcept {
  ++sleeps_;
  const MonotonicTime now = clock_.now();
  clock_.advance_to((t > now ? t : now) + lateness_);
}

void SimulatedTimeSource::set_wake_lateness(Duration lateness) noexcept {
  lateness_ = lateness.count() > 0 ? lateness : Duration{0};
}

const char* to_string(OverrunPolicy policy) noexcept {
  return policy == OverrunPolicy::kCatchUp ? "catch-up" : "skip-missed";
}

PeriodicTimer::PeriodicTimer(TimeSource& source, Duration period, OverrunPolicy policy,
                             std::optional<MonotonicTime> start)
    : source_(source), period_(period), policy_(policy), start_(start.value_or(source.now())) {
  if (period.count() <= 0) {
    throw std::invalid_argument("PeriodicTimer: the period must be positive, got " +
                                std::to_string(period.count()) + " ns");
  }
}

void PeriodicTimer::restart(MonotonicTime start) noexcept {
  start_ = start;
  next_index_ = 1;
  ticks_ = 0;
  missed_ = 0;
  overruns_ = 0;
}

TickInfo PeriodicTimer::wait_next() noexcept {
  TickInfo tick;
  const MonotonicTime entered = source_.now();
  std::int64_t k = next_index_;
  tick.overrun = entered > deadline_of(k);  // a deadline equal to now is still met

  if (tick.overrun && policy_ == OverrunPolicy::kCatchUp) {
    // Run this tick now, late; the next call looks at the next deadline.
    tick.index = k;
    tick.deadline = deadline_of(k);
    tick.woke_at = entered;
    tick.missed_deadlines = 1;
  } else {
    if (tick.overrun) {
      // First deadline not in the past: k = ceil((entered - start) / period).
      const std::int64_t elapsed = (entered - start_).count();
      k = (elapsed + period_.count() - 1) / period_.count();
      tick.skipped_periods = k - next_index_;
      tick.missed_deadlines = tick.skipped_periods;
    }
    tick.index = k;
    tick.deadline = deadline_of(k);
    source_.sleep_until(tick.deadline);
    tick.woke_at = source_.now();
  }
  tick.latency = tick.woke_at - tick.deadline;

  next_index_ = tick.index + 1;
  ++ticks_;
  missed_ += tick.missed_deadlines;
  if (tick.overrun)
    ++overruns_;
  return tick;
}

}  // namespace lauv::platform
