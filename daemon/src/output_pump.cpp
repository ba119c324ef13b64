#include "lauv/daemon/output_pump.hpp"

#include <spdlog/spdlog.h>

#include <thread>

#include "lauv/drivers/vehicle_faults.hpp"

namespace lauv::daemon {

namespace {

std::string vehicle_name(const std::vector<VehicleConfig>& vehicles, std::int64_t index) {
  return index >= 0 && static_cast<std::size_t>(index) < vehicles.size()
             ? vehicles[static_cast<std::size_t>(index)].name
             : std::to_string(index);
}

}  // namespace

void log_loop_event(const LoopLogEvent& e, std::int64_t period_ns,
                    const std::vector<VehicleConfig>& vehicles) {
  const double t = static_cast<double>(e.a * period_ns) * 1e-9;
  switch (e.kind) {
    case LoopLogKind::kOverrun:
      spdlog::warn("tick {} (t={:.2f}s) overran: woke {:.0f} us late, {} deadline(s) missed", e.a,
                   t, static_cast<double>(e.c) * 1e-3, e.b);
      break;
    case LoopLogKind::kTraceDropped:
      spdlog::error("trace queue full at tick {}: {} ground-truth sample(s) dropped so far", e.a,
                    e.b);
      break;
    case LoopLogKind::kStalled:
      spdlog::warn("loop held at tick {} (SIGUSR2 fault injection): the watchdog will not be fed",
                   e.a);
      break;
    case LoopLogKind::kResumed:
      spdlog::warn("loop released at tick {}", e.a);
      break;
    case LoopLogKind::kFailsafe:
      spdlog::warn(
          "{}: actuator commands stopped at t={:.2f}s: failsafe engaged (thrust 0, fins "
          "neutral) until the next command",
          vehicle_name(vehicles, e.b), t);
      break;
    case LoopLogKind::kFault: {
      const auto kind = static_cast<drivers::FaultKind>((e.c % 64) / 2);
      spdlog::warn("{}: fault {} ({}) {} at t={:.2f}s", vehicle_name(vehicles, e.b), e.c / 64,
                   drivers::fault_kind_name(kind), e.c % 2 ? "started" : "ended", t);
      break;
    }
    case LoopLogKind::kFaultRefused:
      if (e.c >= 0)
        spdlog::warn("{}: fault command refused at t={:.2f}s: no fault {} acting or to come",
                     vehicle_name(vehicles, e.b), t, e.c);
      else
        spdlog::warn("{}: fault command refused at t={:.2f}s: {} commanded faults already",
                     vehicle_name(vehicles, e.b), t, drivers::VehicleFaults::kCommandedCapacity);
      break;
    case LoopLogKind::kSamplesDropped:
      spdlog::error("tick {}: the DDS publisher queue is full: {} driver sample(s) dropped so far",
                    e.a, e.b);
      break;
    case LoopLogKind::kNonFiniteState:
      spdlog::critical(
          "tick {} (t={:.2f}s) produced a non-finite vehicle state; stopped before running on "
          "NaN (check the initial state, the current and the vehicle file)",
          e.a, t);
      break;
  }
}

OutputPump::OutputPump(LoopLog& log, platform::SpscQueue<TruthSample>* truth, TraceWriter* trace,
                       const LoopControl& control, const DaemonConfig& config)
    : log_(log),
      truth_(truth),
      trace_(trace),
      control_(control),
      period_ns_(config.loop.period.count()),
      vehicles_(config.vehicles) {}

void OutputPump::run() {
  for (;;) {
    const bool finished = control_.finished.load(std::memory_order_acquire);
    const bool busy = drain();
    if (finished && !busy)
      break;
    // Idle: 20 ms holds at most 2 ticks of truth per vehicle in real time
    // (the queue takes 65536), and a log line 20 ms late is no loss. At
    // 2 ms this thread cost 1.2 % of a core in 475 wake-ups/s, measured.
    if (!busy)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (trace_) {
    try {
      trace_->flush();
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      failed_ = true;
    }
  }
}

bool OutputPump::drain() {
  bool any = false;
  LoopLogEvent e;
  while (log_.pop(e)) {
    log_loop_event(e, period_ns_, vehicles_);
    any = true;
  }
  if (truth_) {
    TruthSample s;
    for (int i = 0; i < 4096 && truth_->try_pop(s); ++i) {
      trace_->write(s);
      any = true;
    }
    if (trace_->failed_rows() > 0 && !write_error_reported_) {
      spdlog::error("cannot write the trace: {} row(s) lost so far (disk full?)",
                    trace_->failed_rows());
      write_error_reported_ = true;
      failed_ = true;
    }
  }
  return any;
}

}  // namespace lauv::daemon
