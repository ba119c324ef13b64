// lauvsim-autopilot: the example controller. Flies a mission file against the
// simulator (or the vehicle) from the sensor topics alone; see
// docs/autopilot.md; its exit codes are every program's (docs/cli.md).
#include <signal.h>

#include <atomic>
#include <iostream>

#include "autopilot_node.hpp"
#include "lauv/autopilot/controller_file.hpp"
#include "lauv/autopilot/mission.hpp"
#include "lauv/cli/command_line.hpp"
#include "lauv/drivers/topic_catalogue.hpp"

namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_signal(int) {
  g_stop.store(true);
}

std::string check_controller_name(const std::string& s) {
  // The daemon's lockstep.controllers takes 1..31 characters; the
  // vehicle-name rule keeps the name printable in its logs.
  return lauv::drivers::vehicle_name_problem(s).empty()
             ? ""
             : "controller name '" + s + "' " + lauv::drivers::vehicle_name_problem(s);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lauv::autopilot;
  namespace cli = lauv::cli;
  CLI::App app{"lauvsim-autopilot: example controller flying a mission from the simulated sensors.",
               "lauvsim-autopilot"};
  cli::use_conventions(app,
                       "0 mission complete, 1 the mission failed, 64 usage, 66 no such input file, "
                       "69 DDS unavailable, 73 cannot create an output file, 78 invalid mission, "
                       "controller or vehicle file");
  NodeOptions o;
  std::string mission, profile, controller, vehicle_file, summary;
  app.add_option("--domain", o.domain.domain_id, "DDS domain id")->check(cli::domain_id());
  app.add_option("--dds-profile", profile,
                 "Cyclone DDS XML profile (default: the built-in loopback profile)")
      ->check(cli::input_file("--dds-profile"));
  cli::add_security_option(app, o.domain.security);
  app.add_option("--vehicle", o.vehicle, "Vehicle name (topic prefix)")->check(cli::vehicle_name());
  app.add_option("--mission", mission, "Mission file (YAML)")
      ->required()
      ->check(cli::input_file("--mission"));
  app.add_option("--name", o.controller, "Controller name for the lock-step protocol")
      ->check(check_controller_name);
  app.add_flag("--lockstep", o.lockstep, "Follow the daemon's lock-step protocol");
  app.add_option("--control-rate", o.control_rate, "Control steps per second of sim time")
      ->check(CLI::Range(0.1, 1000.0));
  app.add_option("--data-timeout", o.data_timeout,
                 "Wall seconds without sensor data before giving up")
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--controller", controller,
                 "Controller file (YAML): the gains and plant numbers. Wins over the mission's "
                 "controller key; with neither, the LAUV's compiled-in defaults")
      ->check(cli::input_file("--controller"));
  app.add_option("--vehicle-file", vehicle_file,
                 "Vehicle file whose surge damping, thrust, rpm and fin limit replace the "
                 "controller file's plant section")
      ->check(cli::input_file("--vehicle-file"));
  app.add_option("--json-summary", summary, "Write the summary to this JSON file")
      ->check(cli::output_file("--json-summary"));
  if (const std::optional<int> code = cli::parse(app, argc, argv))
    return *code;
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
