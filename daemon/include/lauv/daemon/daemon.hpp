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

#include "lauv/cli/exit_code.hpp"
#include "lauv/daemon/daemon_config.hpp"

namespace lauv::daemon {

// The daemon's exit codes are those of every program (lauv/cli/exit_code.hpp,
// docs/cli.md): 0 finished, 1 the run failed, 64 usage, 66 a file named on the
// command line missing, 69 DDS or real time unavailable, 73 an output file
// cannot be created, 75 another simulator on the DDS domain, 78 an invalid
// configuration, vehicle or scenario file.
using cli::kExitCantCreate;
using cli::kExitConfig;
using cli::kExitFailed;
using cli::kExitNoInput;
using cli::kExitOk;
using cli::kExitTempFail;
using cli::kExitUnavailable;
using cli::kExitUsage;

/// Command-line overrides of the configuration file.
struct DaemonOptions {
  std::filesystem::path config;
  std::optional<RunMode> mode;
  std::optional<double> speed;
  std::optional<double> duration;
  std::optional<std::uint64_t> seed;
  std::optional<std::filesystem::path> scenario;
  std::optional<std::uint32_t> domain;  // DDS domain id
  dds::SecurityFiles security;          // --security DIR's files; none: the file's
  bool allow_other_publishers = false;  // run even with another simulator on the domain
  std::filesystem::path record;         // MCAP recording; empty: none
  std::filesystem::path trace;          // empty: none
  std::filesystem::path json_summary;   // empty: none
  bool check_config = false;
};

/// Runs the daemon to completion; returns the process exit code.
int run_daemon(const DaemonOptions& options);

}  // namespace lauv::daemon
