// lauvsim-autopilot: the example controller. Flies a mission file against the
// simulator (or the vehicle) from the sensor topics alone; see
// docs/autopilot.md. Exit codes: 0 mission complete, 1 failure, 64 usage,
// 78 bad mission, controller or vehicle file.
#include <signal.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cctype>
#include <iostream>

#include "autopilot_node.hpp"
#include "lauv/autopilot/controller_file.hpp"
#include "lauv/autopilot/mission.hpp"

namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_signal(int) {
  g_stop.store(true);
}

std::string check_vehicle_name(const std::string& s) {
  if (s.empty() || s.size() > 31)
    return "must be 1 to 31 characters";
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
      return "letters, digits and '_' only (it prefixes DDS topic names)";
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lauv::autopilot;
  CLI::App app{
      "lauvsim-autopilot: example controller flying a mission from the simulated sensors.\n"
      "Exit codes: 0 mission complete, 1 failure, 64 usage error, 78 bad mission, controller or "
      "vehicle file."};
  NodeOptions o;
  std::string mission, profile, controller, vehicle_file, summary;
  app.add_option("--domain", o.domain.domain_id, "DDS domain id")
      ->check(CLI::Range(0u, 232u))
      ->capture_default_str();
  app.add_option("--dds-profile", profile,
                 "Cyclone DDS XML profile (default: the built-in loopback profile)")
      ->check(CLI::ExistingFile);
  app.add_option("--vehicle", o.vehicle, "Vehicle name (topic prefix)")
      ->check(check_vehicle_name)
      ->capture_default_str();
  app.add_option("--mission", mission, "Mission file (YAML)")->required();
  app.add_option("--name", o.controller, "Controller name for the lock-step protocol")
      ->check(check_vehicle_name)
      ->capture_default_str();
  app.add_flag("--lockstep", o.lockstep, "Follow the daemon's lock-step protocol");
  app.add_option("--control-rate", o.control_rate, "Control steps per second of sim time")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  app.add_option("--data-timeout", o.data_timeout,
                 "Wall seconds without sensor data before giving up")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  app.add_option("--controller", controller,
                 "Controller file (YAML): the gains and plant numbers. Wins over the mission's "
                 "controller key; with neither, the LAUV's compiled-in defaults");
  app.add_option("--vehicle-file", vehicle_file,
                 "Vehicle file whose surge damping, thrust, rpm and fin limit replace the "
                 "controller file's plant section");
  app.add_option("--json-summary", summary, "Write the summary to this JSON file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitComplete : kExitUsage;
  }
  o.domain.profile = profile;
  o.json_summary = summary;
  try {
    o.mission = load_mission(mission);
    const ControllerChoice c = choose_controller(o.mission, controller, vehicle_file);
    o.gains = c.config.gains;
    o.plant = c.config.plant;
    std::cerr << "lauvsim-autopilot: controller '" << c.config.name << "': gains from "
              << c.gains_from << ", plant from " << c.plant_from << "\n";
  } catch (const lauv::model::ConfigFileError& e) {
    std::cerr << "lauvsim-autopilot: " << e.what() << "\n";
    return kExitBadMission;
  }
  if (o.mission.name.empty())
    o.mission.name = std::filesystem::path(mission).stem().string();

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  return run_node(o, g_stop);
}
