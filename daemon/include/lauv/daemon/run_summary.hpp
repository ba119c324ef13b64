// What a run of lauvsimd did, gathered once at its end: the run, the timing
// figures, what real time was granted, the loop thread's faults, the trace,
// the DDS side and where each vehicle ended. Rendered as the text summary on
// stdout and as the --json-summary file, from the same struct, so the two
// always say the same thing.
#pragma once

#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lauv/daemon/daemon_config.hpp"
#include "lauv/daemon/realtime_setup.hpp"
#include "lauv/daemon/simulation.hpp"
#include "lauv/daemon/telemetry.hpp"
#include "lauv/platform/memory_lock.hpp"

namespace lauv::daemon {

struct TraceSummary {
  std::int64_t rows = 0;
  std::int64_t dropped = 0;  // the loop's queue to the writer was full (realtime mode)
  std::int64_t failed_rows = 0;
};

struct DdsSummary {
  std::uint32_t domain = 0;
  std::uint64_t samples_written = 0;
  std::uint64_t write_errors = 0;
  std::int64_t max_backlog = 0;
  std::int64_t samples_refused_by_queue = 0;
  std::uint32_t other_publishers = 0;  // other participants seen writing our topics
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_rejected = 0;
  std::uint64_t commands_dropped = 0;
  bool ros2 = false;  // dds.ros2: the ROS 2 topics too
  std::uint64_t ros2_written = 0, ros2_write_errors = 0;
};

struct VehicleEnd {
  std::string name;
  TruthSample truth;
};

struct RunSummary {
  std::string config;
  RunMode mode = RunMode::kRealtime;
  std::uint64_t seed = 0;
  std::int64_t period_ns = 0;
  std::int64_t ticks = 0;
  std::int64_t sim_time_ns = 0;
  std::string state_hash;
  std::int64_t commands_applied = 0;
  TelemetrySnapshot telemetry;
  RealtimeReport realtime;
  platform::ThreadRusage loop_after_warmup;
  std::int64_t trace_dropped = 0;
  std::optional<TraceSummary> trace;  // with --trace
  std::optional<DdsSummary> dds;      // with dds.enabled
  std::vector<VehicleEnd> vehicles;

  /// The summary lines lauvsimd prints at its end (the last is "state-hash: <hex>").
  void write_text(std::FILE* out) const;
  nlohmann::json to_json() const;
};

}  // namespace lauv::daemon
