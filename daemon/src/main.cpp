// lauvsimd: the simulator daemon. See lauv/daemon/daemon.hpp and docs/.
#include <CLI/CLI.hpp>

#include "lauv/daemon/daemon.hpp"

int main(int argc, char** argv) {
  using namespace lauv::daemon;
  CLI::App app{
      "lauvsimd: deterministic real-time simulator of LAUV-class AUVs.\n"
      "Exit codes: 0 ok, 1 could not start, 64 usage error, 78 invalid configuration."};
  DaemonOptions o;
  std::string mode, config, scenario, trace, summary;
  app.add_option("--config", config, "Daemon configuration (YAML)")->required();
  app.add_option("--mode", mode, "Run mode, overrides the file")
      ->check(CLI::IsMember({"realtime", "fast", "lockstep"}));
  // Values are checked with the file's by the configuration's rules (daemon_config.hpp).
  auto* speed = app.add_option("--speed", o.speed.emplace(),
                               "fast mode: times real time (0: as fast as possible)");
  auto* duration =
      app.add_option("--duration", o.duration.emplace(), "Sim time to run, s (0: until stopped)");
  auto* seed = app.add_option("--seed", o.seed.emplace(), "Master seed, overrides the file");
  app.add_option("--scenario", scenario, "Scenario file of timed actuator commands");
  auto* domain =
      app.add_option("--domain", o.domain.emplace(), "DDS domain id (0..232), overrides the file");
  std::string record;
  app.add_option("--record", record,
                 "Record every published and received DDS sample to this MCAP file");
  app.add_option("--trace", trace, "Write the ground-truth trajectory to this CSV file");
  app.add_option("--json-summary", summary, "Write the exit summary to this JSON file");
  app.add_flag("--check-config", o.check_config, "Validate the configuration and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  o.config = config;
  if (!mode.empty())
    o.mode = parse_run_mode(mode);
  if (speed->count() == 0)
    o.speed.reset();
  if (duration->count() == 0)
    o.duration.reset();
  if (seed->count() == 0)
    o.seed.reset();
  if (domain->count() == 0)
    o.domain.reset();
  o.record = record;
  if (!scenario.empty())
    o.scenario = scenario;
  o.trace = trace;
  o.json_summary = summary;
  return run_daemon(o);
}
