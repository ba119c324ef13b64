// lauvsimd: the simulator daemon. See lauv/daemon/daemon.hpp and docs/.
#include "lauv/cli/command_line.hpp"
#include "lauv/daemon/daemon.hpp"
#include "lauv/dds/domain.hpp"

int main(int argc, char** argv) {
  using namespace lauv::daemon;
  namespace cli = lauv::cli;
  CLI::App app{"lauvsimd: deterministic real-time simulator of LAUV-class AUVs.", "lauvsimd"};
  cli::use_conventions(app,
                       "0 finished, 1 the run failed, 64 usage, 66 no such input file, 69 DDS or "
                       "real time unavailable, 73 cannot create an output file, 75 another "
                       "simulator on the DDS domain, 78 invalid configuration");
  // Every value's default is the configuration file's: there is none to show here.
  app.option_defaults()->always_capture_default(false);
  DaemonOptions o;
  std::string mode, config, scenario, trace, summary;
  app.add_option("--config", config, "Daemon configuration (YAML)")
      ->required()
      ->check(cli::input_file("--config"));
  app.add_option("--mode", mode, "Run mode, overrides the file")
      ->check(CLI::IsMember({"realtime", "fast", "lockstep"}));
  // Values are checked with the file's by the configuration's rules (daemon_config.hpp).
  auto* speed = app.add_option("--speed", o.speed.emplace(),
                               "fast mode: times real time (0: as fast as possible)");
  auto* duration =
      app.add_option("--duration", o.duration.emplace(), "Sim time to run, s (0: until stopped)");
  auto* seed = app.add_option("--seed", o.seed.emplace(), "Master seed, overrides the file");
  app.add_option("--scenario", scenario, "Scenario file of timed actuator commands")
      ->check(cli::input_file("--scenario"));
  auto* domain = app.add_option(
      "--domain", o.domain.emplace(),
      "DDS domain id (0.." + std::to_string(lauv::dds::kMaxDomainId) + "), overrides the file");
  cli::add_security_option(app, o.security);
  app.add_flag("--allow-other-publishers", o.allow_other_publishers,
               "Run even if another simulator writes this daemon's topics on the domain");
  std::string record;
  app.add_option("--record", record,
                 "Record every published and received DDS sample to this MCAP file");
  app.add_option("--trace", trace, "Write the ground-truth trajectory to this CSV file");
  app.add_option("--json-summary", summary, "Write the exit summary to this JSON file");
  app.add_flag("--check-config", o.check_config, "Validate the configuration and exit");
  if (const std::optional<int> code = cli::parse(app, argc, argv))
    return *code;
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
