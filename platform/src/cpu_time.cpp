#include "lauv/platform/cpu_time.hpp"

#include <cerrno>
#include <stdexcept>
#include <string>

#include "privileges.hpp"

namespace lauv::platform {

Duration thread_cpu_time() noexcept {
  return read_clock(CLOCK_THREAD_CPUTIME_ID);
}

Result<Duration> thread_cpu_time(pthread_t thread) {
  clockid_t id{};
  if (int rc = pthread_getcpuclockid(thread, &id); rc != 0) {
    return Error{
        ErrorCode::kSystemError, rc,
        "cannot read the thread's CPU clock (pthread_getcpuclockid): " + detail::errno_text(rc)};
  }
  timespec ts{};
  if (clock_gettime(id, &ts) != 0) {
    const int err = errno;
    return Error{ErrorCode::kSystemError, err,
                 "cannot read the thread's CPU clock (clock_gettime): " + detail::errno_text(err)};
  }
  return from_timespec(ts);
}

double cpu_load(Duration execution, Duration period) noexcept {
  if (period.count() <= 0)
    return 0.0;
  return static_cast<double>(execution.count()) / static_cast<double>(period.count());
}

TickCpuMeter::TickCpuMeter(Duration period) : period_(period) {
  if (period.count() <= 0) {
    throw std::invalid_argument("TickCpuMeter: the period must be positive, got " +
                                std::to_string(period.count()) + " ns");
  }
}

void TickCpuMeter::begin() noexcept {
  began_ = thread_cpu_time();
}

TickCpuUsage TickCpuMeter::end() noexcept {
  TickCpuUsage u;
  u.cpu_time = thread_cpu_time() - began_;
  u.load = cpu_load(u.cpu_time, period_);
  total_ += u.cpu_time;
  if (u.cpu_time > max_)
    max_ = u.cpu_time;
  ++ticks_;
  return u;
}

double TickCpuMeter::mean_load() const noexcept {
  if (ticks_ == 0)
    return 0.0;
  return static_cast<double>(total_.count()) /
         (static_cast<double>(period_.count()) * static_cast<double>(ticks_));
}

}  // namespace lauv::platform
