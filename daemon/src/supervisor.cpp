#include "lauv/daemon/supervisor.hpp"

#include <spdlog/spdlog.h>

namespace lauv::daemon {
namespace {

using platform::MonotonicClock;

constexpr auto kSupervisorPeriod = std::chrono::milliseconds(20);

}  // namespace

sigset_t block_supervised_signals() {
  sigset_t signals;
  sigemptyset(&signals);
  for (int s : {SIGTERM, SIGINT, SIGUSR1, SIGUSR2})
    sigaddset(&signals, s);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

void warn_if_failed(const platform::Status& s, const char* what) {
  if (!s.ok())
    spdlog::warn("sd_notify {}: {}", what, s.error().message);
}

Supervisor::Supervisor(const DaemonConfig& config, LoopControl& control, LockstepGate& gate,
                       platform::SpscQueue<TickSample>& samples, Telemetry& telemetry,
                       const platform::SystemdNotifier& notifier, DdsInterface* dds,
                       const RealtimeReport& realtime, const sigset_t& signals)
    : config_(config),
      control_(control),
      gate_(gate),
      samples_(samples),
      telemetry_(telemetry),
      notifier_(notifier),
      dds_(dds),
      realtime_(realtime),
      signals_(signals),
      ping_(notifier.watchdog_ping_interval().value_or(platform::Duration{0})) {}

void Supervisor::drain_samples() {
  TickSample s;
  while (samples_.try_pop(s))
    telemetry_.record(s);
}

void Supervisor::on_signal(int sig) {
  if (sig == SIGTERM || sig == SIGINT) {
    spdlog::info("{}: stopping at the next tick boundary", sig == SIGTERM ? "SIGTERM" : "SIGINT");
    warn_if_failed(notifier_.stopping(), "STOPPING");
    control_.stop.store(true, std::memory_order_release);
    gate_.wake();
  } else if (sig == SIGUSR1) {
    drain_samples();
    spdlog::info(
        "statistics so far: {}",
        telemetry_.total(control_.ticks.load() * config_.loop.period.count(), MonotonicClock::now())
            .status_line());
  } else if (sig == SIGUSR2) {
    const bool stall = !control_.stall.load();
    control_.stall.store(stall, std::memory_order_release);
    spdlog::warn("SIGUSR2: loop {} (fault injection)", stall ? "held" : "released");
  }
}

void Supervisor::report_telemetry(platform::MonotonicTime now, std::int64_t ticks) {
  if (now < next_telemetry_)
    return;
  telemetry_.count_dropped(control_.samples_dropped.exchange(0));
  const std::int64_t sim_ns = ticks * config_.loop.period.count();
  const TelemetrySnapshot t = telemetry_.take_interval(sim_ns, now);
  spdlog::info("telemetry: {}", t.status_line());
  warn_if_failed(notifier_.status(t.status_line()), "STATUS");
  if (dds_)
    dds_->publish_telemetry(t, ticks, control_.faults_active.load(std::memory_order_relaxed),
                            sim_ns, realtime_.degraded());
  next_telemetry_ += config_.telemetry.period;
  if (next_telemetry_ < now)
    next_telemetry_ = now + config_.telemetry.period;
}

void Supervisor::feed_watchdog(platform::MonotonicTime now, std::int64_t ticks) {
  if (ping_.count() <= 0 || now < next_ping_)
    return;
  // Feed the watchdog only if the loop advanced (or waits for a lock-step
  // permit by design): a stalled loop gets the unit restarted.
  if (ticks != ticks_at_last_ping_ || gate_.waiting()) {
    warn_if_failed(notifier_.watchdog(), "WATCHDOG");
    ticks_at_last_ping_ = ticks;
    stall_reported_ = false;
  } else if (!stall_reported_) {
    spdlog::error("loop stalled at tick {}: not feeding the watchdog", ticks);
    stall_reported_ = true;
  }
  next_ping_ = now + ping_;
}

void Supervisor::run() {
  next_telemetry_ = MonotonicClock::now() + config_.telemetry.period;
  next_ping_ = MonotonicClock::now();
  const timespec wait{
      0, std::chrono::duration_cast<std::chrono::nanoseconds>(kSupervisorPeriod).count()};
  while (!control_.finished.load(std::memory_order_acquire)) {
    siginfo_t info;
    on_signal(sigtimedwait(&signals_, &info, &wait));
    if (dds_ && dds_->stop_requested() && !control_.stop.load()) {
      control_.stop.store(true, std::memory_order_release);
      gate_.wake();
    }
    drain_samples();
    const auto now = MonotonicClock::now();
    const std::int64_t ticks = control_.ticks.load(std::memory_order_acquire);
    report_telemetry(now, ticks);
    feed_watchdog(now, ticks);
  }
  if (!control_.stop.load())
    warn_if_failed(notifier_.stopping(), "STOPPING");
}

}  // namespace lauv::daemon
