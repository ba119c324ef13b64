// The subcommands of the lauvsim tool. Each lives in its own file and adds
// itself to the application; main.cpp only parses and maps errors to exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>

#include "lauv/cli/exit_code.hpp"

namespace lauv::tools {

// Exit codes: those of every program (lauv/cli/exit_code.hpp, docs/cli.md);
// kExitFailed when the analysis ran but cannot answer (e.g. no equilibrium).
using cli::kExitConfig;
using cli::kExitFailed;
using cli::kExitOk;

/// Thrown by a command whose analysis cannot give the answer asked for, after
/// it has printed what it found. main() prints the message and exits kExitFailed.
class CommandFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `lauvsim trim`: vertical-plane equilibria and their poles over a list of δs.
void add_trim_command(CLI::App& app);

/// `lauvsim stability`: the closed pitch loop (paper eq. 7) and the gain search.
void add_stability_command(CLI::App& app);

/// `lauvsim simulate`: an open-loop run of one vehicle, no daemon and no DDS.
void add_simulate_command(CLI::App& app);

/// `lauvsim record-info`: channels and counts of an MCAP recording, closed or truncated.
void add_record_info_command(CLI::App& app);

/// `lauvsim record`: a subscriber-only recorder of a DDS domain's vehicle topics (the real
/// drivers).
void add_record_command(CLI::App& app);

/// `lauvsim fit-timing`: a recording's stream timing as the device file's timing: sections.
void add_fit_timing_command(CLI::App& app);

/// `lauvsim fit-noise`: the Allan deviation of a static IMU recording, as noise keys.
void add_fit_noise_command(CLI::App& app);

/// `lauvsim fault`: a fault injected into a running lauvsimd, over DDS.
void add_fault_command(CLI::App& app);

/// `lauvsim campaign`: many reproducible runs, locally or on Slurm.
void add_campaign_command(CLI::App& app);

}  // namespace lauv::tools
