// The lauvsim-output thread: turns the loop's log events into spdlog lines
// and writes its ground truth to the trace file, off the real-time thread,
// until the loop has finished and everything it produced is written.
#pragma once

#include <cstdint>
#include <vector>

#include "lauv/daemon/daemon_config.hpp"
#include "lauv/daemon/loop_log.hpp"
#include "lauv/daemon/loop_runner.hpp"
#include "lauv/daemon/simulation.hpp"
#include "lauv/daemon/trace_writer.hpp"
#include "lauv/platform/spsc_queue.hpp"

namespace lauv::daemon {

/// The log line of one loop event (`period_ns` turns ticks into seconds).
void log_loop_event(const LoopLogEvent& e, std::int64_t period_ns,
                    const std::vector<VehicleConfig>& vehicles);

class OutputPump {
 public:
  /// `truth` and `trace` are both null (no --trace) or both set.
  OutputPump(LoopLog& log, platform::SpscQueue<TruthSample>* truth, TraceWriter* trace,
             const LoopControl& control, const DaemonConfig& config);

  /// Thread body.
  void run();
  /// After run(): a trace row or the final flush failed.
  bool failed() const { return failed_; }

 private:
  bool drain();

  LoopLog& log_;
  platform::SpscQueue<TruthSample>* truth_;
  TraceWriter* trace_;
  const LoopControl& control_;
  std::int64_t period_ns_;
  const std::vector<VehicleConfig>& vehicles_;
  bool failed_ = false;
  bool write_error_reported_ = false;
};

}  // namespace lauv::daemon
