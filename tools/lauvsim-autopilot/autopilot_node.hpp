// The DDS side of lauvsim-autopilot: subscribes the vehicle's sensor topics
// and the sim clock, runs the Autopilot on the control schedule (free-running
// or lock-step, docs/autopilot.md) and publishes the thruster and fin
// commands. Everything that decides (lauv::autopilot) is DDS-free; this file
// only moves samples in and commands out, and keeps the protocol.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>

#include "lauv/autopilot/control_laws.hpp"
#include "lauv/autopilot/mission.hpp"
#include "lauv/autopilot/plant_model.hpp"
#include "lauv/cli/exit_code.hpp"
#include "lauv/dds/domain.hpp"

namespace lauv::autopilot {

// Exit codes (every program's, docs/cli.md).
inline constexpr int kExitComplete = cli::kExitOk;
inline constexpr int kExitFailure = cli::kExitFailed;
inline constexpr int kExitBadMission = cli::kExitConfig;

struct NodeOptions {
  dds::DomainConfig domain;
  std::string vehicle = "lauv_1";
  std::string controller = "autopilot";  // the lock-step controller name
  bool lockstep = false;
  double control_rate = 10.0;  // Hz of sim time
  double data_timeout = 10.0;  // s of wall time without the data it needs: exit 1
  std::filesystem::path json_summary;
  Mission mission;
  PlantModel plant;
  ControlGains gains;
};

/// Runs until the mission is over, `stop` becomes true, or the data stops.
/// Returns the process exit code; prints the summary on stdout, progress and
/// errors on stderr.
int run_node(const NodeOptions& options, const std::atomic<bool>& stop);

}  // namespace lauv::autopilot
