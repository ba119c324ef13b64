// lauvsimd's process: the configuration and command line in, exit code out.
//
// Threads (docs/architecture.md):
//   main (supervisor)  signals (sigtimedwait), telemetry from the TickSample
//                      queue, STATUS=, WATCHDOG=1 only while the loop advances,
//                      READY=1 and STOPPING=1
//   lauvsim-loop       the real-time loop (LoopRunner): Simulation::step()
//   lauvsim-output     drains the loop's log events into spdlog and the ground
//                      truth into the trace file
//   DDS publisher      driver samples, ground truth and the sim clock to DDS at
//                      their release times (SamplePublisher)
//   DDS receiver       commands (checked) to the loop, lock-step acknowledgements
//                      (CommandReceiver); plus the recorder's thread with --record
// Signals: SIGTERM/SIGINT stop at a tick boundary, flush and exit 0; SIGUSR1
// logs the statistics so far; SIGUSR2 holds or releases the loop (fault
// injection, to test the watchdog).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "lauv/daemon/daemon_config.hpp"

namespace lauv::daemon {

/// sysexits.h codes the daemon uses.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // could not start (e.g. real-time required and refused)
inline constexpr int kExitUsage = 64;   // EX_USAGE: bad command line
inline constexpr int kExitConfig = 78;  // EX_CONFIG: bad configuration, vehicle or scenario file

/// Command-line overrides of the configuration file.
struct DaemonOptions {
  std::filesystem::path config;
  std::optional<RunMode> mode;
  std::optional<double> speed;
  std::optional<double> duration;
  std::optional<std::uint64_t> seed;
  std::optional<std::filesystem::path> scenario;
  std::optional<std::uint32_t> domain;  // DDS domain id
  std::filesystem::path record;         // MCAP recording; empty: none
  std::filesystem::path trace;          // empty: none
  std::filesystem::path json_summary;   // empty: none
  bool check_config = false;
};

/// Runs the daemon to completion; returns the process exit code.
int run_daemon(const DaemonOptions& options);

}  // namespace lauv::daemon
