#include "lauv/platform/clock.hpp"

namespace lauv::platform {

timespec to_timespec(Duration since_epoch) noexcept {
  const std::int64_t ns = since_epoch.count();
  std::int64_t sec = ns / 1'000'000'000;
  std::int64_t rem = ns % 1'000'000'000;
  if (rem < 0) {  // timespec wants 0 <= tv_nsec < 1e9
    rem += 1'000'000'000;
    sec -= 1;
  }
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(sec);
  ts.tv_nsec = static_cast<long>(rem);
  return ts;
}

Duration from_timespec(const timespec& ts) noexcept {
  return Duration{static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 +
                  static_cast<std::int64_t>(ts.tv_nsec)};
}

Duration read_clock(clockid_t id) noexcept {
  timespec ts{};
  clock_gettime(id, &ts);  // cannot fail for the clock ids this project uses
  return from_timespec(ts);
}

MonotonicClock::time_point MonotonicClock::now() noexcept {
  return time_point{read_clock(kClockId)};
}

RealtimeClock::time_point RealtimeClock::now() noexcept {
  return time_point{read_clock(kClockId)};
}

void SimulatedClock::advance(Duration d) noexcept {
  if (d.count() > 0)
    now_ns_.fetch_add(d.count(), std::memory_order_acq_rel);
}

void SimulatedClock::advance_to(MonotonicTime t) noexcept {
  const std::int64_t target = t.time_since_epoch().count();
  std::int64_t cur = now_ns_.load(std::memory_order_acquire);
  while (cur < target && !now_ns_.compare_exchange_weak(cur, target, std::memory_order_acq_rel)) {
  }
}

}  // namespace lauv::platform
