#include "lauv/daemon/loop_runner.hpp"

#include <sched.h>
#include <time.h>

#include <array>
#include <optional>

#include "lauv/drivers/device_catalogue.hpp"
#include "lauv/platform/clock.hpp"
#include "lauv/platform/cpu_time.hpp"
#include "lauv/platform/periodic_timer.hpp"

namespace lauv::daemon {
namespace {

constexpr std::size_t kMaxCommandsPerTick = 64;
constexpr int kMaxFaultOrdersPerTick = 8;  // the rest wait for the next tick
constexpr std::int64_t kWarmupTicks = 100;

void sleep_briefly() noexcept {
  timespec ts{0, 1'000'000};  // 1 ms
  clock_nanosleep(CLOCK_MONOTONIC, 0, &ts, nullptr);
}

}  // namespace

void QueueSink::signal() noexcept {
  marks_.fetch_add(1, std::memory_order_release);
  if (backpressure_)
    marks_.notify_one();
}

void QueueSink::wake() noexcept {
  marks_.fetch_add(1, std::memory_order_release);
  marks_.notify_all();
}

bool QueueSink::push(const drivers::OutgoingSample& s) noexcept {
  while (!queue_.try_push(s)) {
    if (!backpressure_)
      return false;
    signal();       // the publisher may be asleep waiting for a mark: let it drain
    sched_yield();  // not real-time: the publisher is draining
  }
  if (s.stream == drivers::stream_id<lauv_msg_SimClock>)
    signal();
  return true;
}

LoopRunner::LoopRunner(const DaemonConfig& config, Simulation& sim, LoopControl& control,
                       LoopChannels channels, std::int64_t max_ticks)
    : config_(config),
      sim_(sim),
      control_(control),
      ch_(channels),
      max_ticks_(max_ticks),
      backpressure_(config.mode != RunMode::kRealtime) {}

void LoopRunner::publish_truth() noexcept {
  if (!ch_.truth)
    return;
  for (int v = 0; v < sim_.vehicle_count(); ++v) {
    const TruthSample t = sim_.truth(v);
    while (!ch_.truth->try_push(t)) {
      // A stop does not end the wait: the writer drains until the loop has
      // finished, and the stop's promise is a trace complete to the last tick.
      if (!backpressure_) {
        const auto n = control_.trace_dropped.fetch_add(1, std::memory_order_relaxed) + 1;
        if (n == 1 || n % 1000 == 0)
          ch_.log->push({LoopLogKind::kTraceDropped, sim_.tick(), n, 0});
        break;
      }
      sched_yield();  // not real-time: let the writer catch up, lose nothing
    }
  }
}

void LoopRunner::log_driver_events() noexcept {
  for (int v : sim_.failsafes_engaged())
    ch_.log->push({LoopLogKind::kFailsafe, sim_.tick(), v, 0});
  for (const Simulation::FaultEvent& f : sim_.fault_events()) {
    const std::int64_t c = static_cast<std::int64_t>(f.change.id) * 64 +
                           static_cast<std::int64_t>(f.change.kind) * 2 + (f.change.active ? 1 : 0);
    ch_.log->push({LoopLogKind::kFault, sim_.tick(), f.vehicle, c});
  }
  control_.faults_active.store(sim_.faults_active(), std::memory_order_relaxed);
  const std::int64_t refused = sim_.samples_refused();
  if (refused != refused_logged_ && (refused_logged_ == 0 || refused - refused_logged_ >= 1000)) {
    ch_.log->push({LoopLogKind::kSamplesDropped, sim_.tick(), refused, 0});
    refused_logged_ = refused;
  }
}

void LoopRunner::run_tick(const TickSample& pacing) noexcept {
  if (control_.stall.load(std::memory_order_acquire)) {
    ch_.log->push({LoopLogKind::kStalled, sim_.tick(), 0, 0});
    while (control_.stall.load(std::memory_order_acquire) &&
           !control_.stop.load(std::memory_order_acquire)) {
      sleep_briefly();
    }
    ch_.log->push({LoopLogKind::kResumed, sim_.tick(), 0, 0});
  }
  const platform::MonotonicTime t0 = platform::MonotonicClock::now();
  const platform::Duration cpu0 = platform::thread_cpu_time();

  std::array<ActuatorCommandEvent, kMaxCommandsPerTick> external;
  std::size_t n = 0;
  if (ch_.commands) {
    while (n < external.size() && ch_.commands->try_pop(external[n]))
      ++n;
  }
  if (ch_.faults) {
    FaultOrder order;
    for (int k = 0; k < kMaxFaultOrdersPerTick && ch_.faults->try_pop(order); ++k) {
      if (!sim_.order_fault(order))
        ch_.log->push({LoopLogKind::kFaultRefused, sim_.tick(), order.spec.vehicle,
                       order.clear ? static_cast<std::int64_t>(order.clear_id) : -1});
    }
  }
  sim_.step({external.data(), n}, ch_.outgoing);
  publish_truth();
  log_driver_events();

  TickSample s = pacing;
  s.tick = sim_.tick();
  s.exec_ns = (platform::MonotonicClock::now() - t0).count();
  s.cpu_ns = (platform::thread_cpu_time() - cpu0).count();
  if (!ch_.samples->try_push(s))
    control_.samples_dropped.fetch_add(1, std::memory_order_relaxed);
  control_.ticks.store(sim_.tick(), std::memory_order_release);
}

void LoopRunner::run() noexcept {
  const platform::Duration period = config_.loop.period;
  platform::MonotonicTimeSource clock;
  std::optional<platform::PeriodicTimer> timer;
  if (config_.mode == RunMode::kRealtime) {
    timer.emplace(clock, period, config_.loop.overrun);
  } else if (config_.mode == RunMode::kFast && config_.speed > 0) {
    const auto paced = platform::Duration{
        static_cast<std::int64_t>(static_cast<double>(period.count()) / config_.speed)};
    timer.emplace(clock, paced > platform::Duration{0} ? paced : platform::Duration{1},
                  platform::OverrunPolicy::kCatchUp);
  }
  if (ch_.outgoing)
    sim_.mark_clock(*ch_.outgoing);  // announce tick 0 (lock-step controllers answer it)
  control_.running.store(true, std::memory_order_release);
  platform::ThreadRusage warm{};
  std::int64_t last_overrun_log_tick = -1'000'000;
  const std::int64_t ticks_per_second = std::max<std::int64_t>(1, 1'000'000'000 / period.count());

  while (!control_.stop.load(std::memory_order_acquire) &&
         (max_ticks_ == 0 || sim_.tick() < max_ticks_)) {
    TickSample pacing;
    if (timer) {
      const platform::TickInfo t = timer->wait_next();
      pacing.paced = true;
      pacing.wakeup_latency_ns = t.latency.count();
      pacing.missed_deadlines = t.missed_deadlines;
      pacing.overrun = t.overrun;
      if (t.overrun && sim_.tick() - last_overrun_log_tick >= ticks_per_second) {
        ch_.log->push({LoopLogKind::kOverrun, sim_.tick(), t.missed_deadlines, t.latency.count()});
        last_overrun_log_tick = sim_.tick();
      }
    } else if (config_.mode == RunMode::kLockstep) {
      if (!ch_.gate->acquire(control_.stop))
        break;
    }
    run_tick(pacing);
    if (sim_.failed()) {
      ch_.log->push({LoopLogKind::kNonFiniteState, sim_.tick(), 0, 0});
      control_.failed.store(true, std::memory_order_release);
      break;
    }
    if (sim_.tick() == kWarmupTicks)
      warm = platform::read_thread_rusage();
  }
  control_.steady_rusage =
      sim_.tick() > kWarmupTicks ? platform::read_thread_rusage() - warm : platform::ThreadRusage{};
  control_.finished.store(true, std::memory_order_release);
}

}  // namespace lauv::daemon
