#include "lauv/daemon/realtime_setup.hpp"

#include "lauv/platform/memory_lock.hpp"

namespace lauv::daemon {

std::vector<std::string> RealtimeReport::describe() const {
  std::vector<std::string> lines;
  std::string cpu_text = "any";
  if (!cpus.empty()) {
    cpu_text.clear();
    for (int c : cpus)
      cpu_text += (cpu_text.empty() ? "" : ",") + std::to_string(c);
  }
  lines.push_back(std::string("loop thread: ") + platform::to_string(policy) + " priority " +
                  std::to_string(priority) + ", CPUs " + cpu_text);
  lines.push_back(std::string("memory: ") + (memory_locked ? "locked (mlockall)" : "not locked") +
                  ", heap reserve " + std::to_string(heap_reserved >> 20) + " MiB");
  lines.push_back("kernel: " + kernel.summary());
  for (const std::string& r : refusals)
    lines.push_back("refused: " + r);
  return lines;
}

void prepare_memory(const DaemonConfig& config, RealtimeReport& report) {
  if (config.mode != RunMode::kRealtime || !config.loop.lock_memory)
    return;
  if (const platform::Status s = platform::lock_all_memory(); s.ok()) {
    report.memory_locked = true;
  } else {
    report.refusals.push_back(s.error().message);
  }
  if (config.loop.heap_reserve_bytes > 0) {
    if (const platform::Status s = platform::reserve_heap(config.loop.heap_reserve_bytes); s.ok()) {
      report.heap_reserved = config.loop.heap_reserve_bytes;
    } else {
      report.refusals.push_back(s.error().message);
    }
  }
}

platform::RtThread start_loop_thread(const DaemonConfig& config, std::function<void()> body,
                                     RealtimeReport& report, bool refuse_on_error) {
  platform::ThreadConfig tc;
  tc.name = "lauvsim-loop";
  tc.stack_size = config.loop.stack_size;
  tc.cpus = config.loop.cpus;
  tc.prefault_stack = true;
  if (config.mode == RunMode::kRealtime) {
    tc.policy = config.loop.policy;
    tc.priority = config.loop.thread_priority();
  }
  auto started = platform::RtThread::start(tc, body);
  if (started.ok()) {
    report.policy = tc.policy;
    report.priority = tc.priority;
    report.cpus = tc.cpus;
    return std::move(started).value();
  }
  report.refusals.push_back(started.error().message);
  if (refuse_on_error)
    return {};
  tc.policy = platform::SchedPolicy::kOther;
  tc.priority = 0;
  auto fallback = platform::RtThread::start(tc, body);
  if (!fallback.ok()) {  // e.g. the CPU set: try without pinning
    report.refusals.push_back(fallback.error().message);
    tc.cpus.clear();
    fallback = platform::RtThread::start(tc, body);
    if (!fallback.ok()) {
      report.refusals.push_back(fallback.error().message);
      return {};
    }
  }
  report.policy = tc.policy;
  report.priority = tc.priority;
  report.cpus = tc.cpus;
  return std::move(fallback).value();
}

}  // namespace lauv::daemon
