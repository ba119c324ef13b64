// lauvsimd's process, in the order it runs: the configuration (read, override,
// validate), the process set-up (logging, signals, systemd, real-time memory),
// the run's resources (RunResources: the simulation and every queue and
// thread the loop talks to), the run under the supervisor, and the summary.
#include "lauv/daemon/daemon.hpp"

#include <spdlog/spdlog.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <thread>

#include "lauv/daemon/dds_interface.hpp"
#include "lauv/daemon/logging.hpp"
#include "lauv/daemon/loop_runner.hpp"
#include "lauv/daemon/output_pump.hpp"
#include "lauv/daemon/realtime_setup.hpp"
#include "lauv/daemon/run_summary.hpp"
#include "lauv/daemon/scenario.hpp"
#include "lauv/daemon/simulation.hpp"
#include "lauv/daemon/supervisor.hpp"
#include "lauv/daemon/telemetry.hpp"
#include "lauv/daemon/trace_writer.hpp"
#include "lauv/drivers/topic_catalogue.hpp"
#include "lauv/model/vehicle_file.hpp"
#include "lauv/platform/systemd_notify.hpp"
#include "lauv/recording/dds_recorder.hpp"

namespace lauv::daemon {
namespace {

using platform::MonotonicClock;

constexpr std::size_t kSampleQueue = 1 << 16;
constexpr std::size_t kTruthQueue = 1 << 16;
constexpr std::size_t kCommandQueue = 1024;
constexpr std::size_t kFaultOrderQueue = 256;  // lauvsim/fault commands waiting for the loop
constexpr std::size_t kOutgoingQueue = 1 << 15;

// --- the configuration -------------------------------------------------------

// Read, override, validate: the command line replaces values of the file
// and the one validation checks them all, naming the option for its own.
DaemonConfig load_configuration(const DaemonOptions& o, Scenario& scenario) {
  model::ConfigOrigin origin;
  DaemonConfig c = read_daemon_config(o.config, origin);
  if (o.mode) {
    c.mode = *o.mode;
    origin.override_key("mode", "--mode");
  }
  if (o.speed) {
    c.speed = *o.speed;
    origin.override_key("speed", "--speed");
  }
  if (o.duration) {
    c.duration = *o.duration;
    origin.override_key("duration", "--duration");
  }
  if (o.seed) {
    c.seed = *o.seed;
    origin.override_key("seed", "--seed");
  }
  if (o.scenario) {
    c.scenario = *o.scenario;
    origin.override_key("scenario", "--scenario");
  }
  if (o.domain) {
    c.dds.domain = *o.domain;
    origin.override_key("dds.domain", "--domain");
  }
  if (o.security.enabled()) {
    c.dds.security = o.security;
    origin.override_key("dds.security", "--security");
  }
  if (o.allow_other_publishers) {
    c.dds.refuse_other_publishers = false;
    origin.override_key("dds.refuse_other_publishers", "--allow-other-publishers");
  }
  validate(c, origin);
  if (!o.record.empty() && !c.dds.enabled) {
    throw model::ConfigFileError(c.source, origin.line("dds.enabled"), "dds.enabled",
                                 "--record records DDS samples: DDS must be enabled");
  }
  if (!c.scenario.empty())
    scenario = Scenario::load(c.scenario, c.vehicles);
  return c;
}

/// The configuration, or the exit code of its error (printed).
std::optional<int> configure(const DaemonOptions& o, DaemonConfig& config, Scenario& scenario) {
  try {
    config = load_configuration(o, scenario);
    return std::nullopt;
  } catch (const model::VehicleFileError& e) {  // before its base, ConfigFileError
    std::fprintf(stderr, "lauvsimd: invalid vehicle file: %s\n", e.what());
    return kExitConfig;
  } catch (const model::ConfigFileError& e) {
    if (e.from_command_line()) {
      std::fprintf(stderr, "lauvsimd: invalid option: %s: %s\n", e.key().c_str(),
                   e.problem().c_str());
      return kExitUsage;
    }
    std::fprintf(stderr, "lauvsimd: invalid configuration: %s\n", e.what());
    return kExitConfig;
  }
}

void print_config_ok(const DaemonConfig& c, const Scenario& scenario) {
  std::string with_scenario;
  if (!c.scenario.empty()) {
    with_scenario = ", scenario " + c.scenario.string() + " (" +
                    std::to_string(scenario.events().size()) + " commands)";
  }
  std::printf("%s: configuration OK: %zu vehicle(s), mode %s, period %.3f ms, seed %llu%s\n",
              c.source.c_str(), c.vehicles.size(), to_string(c.mode),
              static_cast<double>(c.loop.period.count()) * 1e-6,
              static_cast<unsigned long long>(c.seed), with_scenario.c_str());
}

std::int64_t max_ticks_of(const DaemonConfig& c) {
  if (c.duration <= 0)
    return 0;
  return std::llround(c.duration * 1e9 / static_cast<double>(c.loop.period.count()));
}

std::vector<std::string> vehicle_names(const DaemonConfig& c) {
  std::vector<std::string> names;
  for (const VehicleConfig& v : c.vehicles)
    names.push_back(v.name);
  return names;
}

// --- the run's resources -----------------------------------------------------

/// Everything a run holds while it runs, created in this order and destroyed
/// in the reverse one: the simulation, the loop's queues and controls, the
/// DDS side and the recorder.
struct RunResources {
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<TraceWriter> trace;
  platform::SpscQueue<TickSample> samples{kSampleQueue};
  std::unique_ptr<platform::SpscQueue<TruthSample>> truth;  // with --trace
  platform::SpscQueue<ActuatorCommandEvent> commands{kCommandQueue};
  platform::SpscQueue<FaultOrder> fault_orders{kFaultOrderQueue};
  LoopLog loop_log;
  LockstepGate gate;
  LoopControl control;
  std::unique_ptr<platform::SpscQueue<drivers::OutgoingSample>> outgoing;  // with DDS
  std::unique_ptr<QueueSink> outgoing_sink;
  std::unique_ptr<DdsInterface> dds;
  std::unique_ptr<recording::DdsRecorder> recorder;  // with --record
  std::ofstream json_summary;  // with --json-summary: opened at start, written at the end
};

// Every topic of the catalogue, for every vehicle: what is published and what
// is received (commands, acknowledgements) alike.
std::unique_ptr<recording::DdsRecorder> start_recording(const DaemonConfig& c,
                                                        const dds::Participant& p,
                                                        const std::filesystem::path& path) {
  const std::vector<std::string> names = vehicle_names(c);
  const std::vector<recording::RecordedTopic> topics =
      recording::catalogue_topics(drivers::topic_catalogue(), names);
  recording::DdsRecorderOptions o;
  o.profile = recording::kLauvsimProfile;
  return std::make_unique<recording::DdsRecorder>(p, topics, path, o);
}

/// The world and its drivers, or null with the exit code and why: a world
/// that refuses the configuration (ODE included) is a configuration error.
std::unique_ptr<Simulation> build_simulation(const DaemonConfig& config, const Scenario& scenario,
                                             int& exit_code, std::string& why) {
  try {
    return std::make_unique<Simulation>(config, scenario);
  } catch (const std::invalid_argument& e) {
    exit_code = kExitConfig;
    why = std::string("invalid configuration: the world cannot be built: ") + e.what();
  } catch (const model::ConfigFileError& e) {
    exit_code = kExitConfig;
    why = std::string("invalid configuration: the world cannot be built: ") + e.what();
  } catch (const std::exception& e) {  // e.g. out of memory: not the configuration's fault
    exit_code = kExitFailed;
    why = std::string("cannot build the world: ") + e.what();
  }
  return nullptr;
}

/// Builds what the run needs: nullopt when everything is there, else the exit
/// code of the first thing that cannot be had (the reason logged).
std::optional<int> acquire(RunResources& r, const DaemonConfig& config, const Scenario& scenario,
                           const DaemonOptions& options) {
  if (!options.json_summary.empty()) {
    // Opened now, like the trace: a path that cannot be written is found
    // before the run, not after it.
    r.json_summary.open(options.json_summary);
    if (!r.json_summary) {
      spdlog::error("cannot start: cannot write the JSON summary '{}': {}",
                    options.json_summary.string(), std::strerror(errno));
      return kExitCantCreate;
    }
  }
  std::string why;
  int code = kExitOk;
  r.sim = build_simulation(config, scenario, code, why);
  if (!r.sim) {
    spdlog::error("cannot start: {}", why);
    return code;
  }
  if (!options.trace.empty()) {
    try {
      r.trace = std::make_unique<TraceWriter>(options.trace, vehicle_names(config));
      r.truth = std::make_unique<platform::SpscQueue<TruthSample>>(kTruthQueue);
    } catch (const std::exception& e) {
      spdlog::error("cannot start: {}", e.what());
      return kExitCantCreate;
    }
  }
  if (!config.dds.enabled)
    return std::nullopt;
  try {
    r.outgoing = std::make_unique<platform::SpscQueue<drivers::OutgoingSample>>(kOutgoingQueue);
    r.outgoing_sink = std::make_unique<QueueSink>(*r.outgoing, config.mode != RunMode::kRealtime);
    r.dds =
        std::make_unique<DdsInterface>(config, *r.outgoing, r.commands, r.fault_orders, &r.gate);
  } catch (const OtherSimulatorError& e) {
    spdlog::critical("{}", e.what());
    return kExitTempFail;
  } catch (const std::exception& e) {
    spdlog::critical("cannot start the DDS side (domain {}): {}", config.dds.domain, e.what());
    return kExitUnavailable;
  }
  if (!options.record.empty()) {
    try {
      r.recorder = start_recording(config, r.dds->participant(), options.record);
    } catch (const std::exception& e) {
      spdlog::critical("cannot record to '{}': {}", options.record.string(), e.what());
      return kExitCantCreate;
    }
    spdlog::info(
        "recording every DDS sample to {} (valid up to the last chunk, flushed every second, "
        "even if killed)",
        options.record.string());
  }
  spdlog::info("DDS: domain {}, {}; {} vehicle(s), topics '<vehicle>/<device>'; {}",
               config.dds.domain,
               config.dds.profile.empty() ? std::string("loopback profile (lo, no multicast)")
                                          : "profile " + config.dds.profile.string(),
               config.vehicles.size(),
               config.dds.security.enabled()
                   ? "DDS Security on (identity " + config.dds.security.certificate.string() + ")"
                   : std::string("DDS Security off: any participant on the domain may command"));
  return std::nullopt;
}

// --- the summary -------------------------------------------------------------

/// What ODE said during the run (ode_error.hpp), read after the loop joined.
void report_ode(const model::World& world) {
  if (!world.ode_error().empty())
    spdlog::critical("the world stopped at tick {}: {}", world.tick() + 1, world.ode_error());
  if (world.ode_message_count() > 0) {
    spdlog::warn("ODE raised {} message(s) during the run; the last: {}", world.ode_message_count(),
                 world.last_ode_message());
  }
}

RunSummary summarise(const DaemonConfig& c, const RunResources& r, const TelemetrySnapshot& total,
                     const RealtimeReport& rt) {
  const Simulation& sim = *r.sim;
  RunSummary s;
  s.config = c.source;
  s.mode = c.mode;
  s.seed = c.seed;
  s.period_ns = c.loop.period.count();
  s.ticks = sim.tick();
  s.sim_time_ns = sim.sim_time_ns();
  s.state_hash = sim.state_hash().hex();
  s.commands_applied = sim.commands_applied();
  s.telemetry = total;
  s.realtime = rt;
  s.loop_after_warmup = r.control.steady_rusage;
  s.trace_dropped = r.control.trace_dropped.load();
  if (r.trace)
    s.trace = TraceSummary{r.trace->rows(), s.trace_dropped, r.trace->failed_rows()};
  if (r.dds) {
    const PublisherStats& p = r.dds->publisher_stats();
    DdsSummary d;
    d.domain = c.dds.domain;
    for (auto n : p.written)
      d.samples_written += n;
    d.write_errors = p.write_errors;
    d.max_backlog = p.max_backlog;
    d.ros2 = c.dds.ros2;
    d.ros2_written = p.ros2_written;
    d.ros2_write_errors = p.ros2_write_errors;
    d.samples_refused_by_queue = sim.samples_refused();
    d.commands_accepted = r.dds->commands_accepted();
    d.commands_rejected = r.dds->commands_rejected();
    d.commands_dropped = r.dds->commands_dropped();
    d.other_publishers = r.dds->other_publishers();
    s.dds = d;
  }
  for (int v = 0; v < sim.vehicle_count(); ++v)
    s.vehicles.push_back({c.vehicles[static_cast<std::size_t>(v)].name, sim.truth(v)});
  return s;
}

bool write_json_summary(const RunSummary& s, std::ofstream& f, const std::filesystem::path& path) {
  f << s.to_json().dump(2) << "\n";
  f.close();  // errors of the final flush show only here
  if (!f)
    spdlog::error("cannot write the JSON summary '{}'", path.string());
  return static_cast<bool>(f);
}

// --- the run -------------------------------------------------------------------

/// Starts the threads, supervises the run until the loop has finished, and
/// joins them. Returns the exit code.
int run(const DaemonConfig& config, const DaemonOptions& options, RunResources& r,
        RealtimeReport& rt, const platform::SystemdNotifier& notifier, const sigset_t& signals) {
  const bool required =
      config.mode == RunMode::kRealtime && config.loop.realtime == RealtimeRequirement::kRequired;
  LoopRunner runner(config, *r.sim, r.control,
                    LoopChannels{&r.samples, r.truth.get(), &r.commands, &r.loop_log, &r.gate,
                                 r.outgoing_sink.get(), &r.fault_orders},
                    max_ticks_of(config));
  OutputPump pump(r.loop_log, r.truth.get(), r.trace.get(), r.control, config);
  std::thread output([&pump] {
    pthread_setname_np(pthread_self(), "lauvsim-output");
    pump.run();
  });

  Telemetry telemetry(config.loop.period);
  telemetry.start(MonotonicClock::now());
  if (r.dds)
    r.dds->start(r.control.finished, *r.outgoing_sink);
  platform::RtThread loop = start_loop_thread(
      config, [&runner] { runner.run(); }, rt, required);
  for (const std::string& line : rt.describe()) {
    if (line.starts_with("refused:"))
      spdlog::warn("{}", line);
    else
      spdlog::info("{}", line);
  }
  if (!loop.joinable()) {
    spdlog::critical("cannot start the loop thread; refusing to start");
    r.control.finished.store(true);
    output.join();
    if (r.dds)
      r.dds->join();
    return kExitUnavailable;
  }
  if (config.mode == RunMode::kRealtime && rt.degraded()) {
    spdlog::warn(
        "running DEGRADED: real-time was refused (see above); timing figures will not be those "
        "of the vehicle. Set loop.realtime: required to refuse instead.");
  } else if (config.mode != RunMode::kRealtime) {
    spdlog::info("mode {}: the loop runs SCHED_OTHER; real-time scheduling is for mode realtime",
                 to_string(config.mode));
  }
  if (config.mode == RunMode::kLockstep && !r.dds) {
    spdlog::warn(
        "mode lockstep with dds.enabled false: nothing grants ticks, the loop waits at tick 0");
  }

  while (!r.control.running.load(std::memory_order_acquire))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  warn_if_failed(notifier.ready(), "READY");
  spdlog::info("ready: world with {} vehicle(s), loop running, period {:.3f} ms",
               r.sim->vehicle_count(), static_cast<double>(config.loop.period.count()) * 1e-6);

  Supervisor supervisor(config, r.control, r.gate, r.samples, telemetry, notifier, r.dds.get(), rt,
                        signals);
  supervisor.run();
  loop.join();
  report_ode(r.sim->world());
  output.join();
  if (r.dds)
    r.dds->join();
  bool recording_failed = false;
  if (r.recorder) {
    recording_failed = !r.recorder->stop();
    if (recording_failed)
      spdlog::error("recording {}: {}", options.record.string(), r.recorder->error());
    else
      spdlog::info("recording {}: {} samples", options.record.string(),
                   r.recorder->total_recorded());
  }
  supervisor.drain_samples();
  telemetry.count_dropped(r.control.samples_dropped.exchange(0));
  const TelemetrySnapshot total = telemetry.total(r.sim->sim_time_ns(), MonotonicClock::now());
  spdlog::info("finished: {}", total.status_line());

  const RunSummary summary = summarise(config, r, total, rt);
  summary.write_text(stdout);
  if (!options.json_summary.empty() &&
      !write_json_summary(summary, r.json_summary, options.json_summary))
    return kExitCantCreate;
  spdlog::info("state-hash: {}", summary.state_hash);
  if (r.loop_log.dropped() > 0)
    spdlog::warn("{} loop log event(s) dropped (log queue full)", r.loop_log.dropped());
  const bool lockstep_failed = r.dds && r.dds->lockstep_failed();
  return pump.failed() || r.control.failed.load() || lockstep_failed || recording_failed
             ? kExitFailed
             : kExitOk;
}

}  // namespace

int run_daemon(const DaemonOptions& options) {
  Scenario scenario;
  DaemonConfig config;
  if (const std::optional<int> code = configure(options, config, scenario))
    return *code;
  if (options.check_config) {
    // The world is built too (ODE's bodies, the drivers): what this calls OK
    // is what the daemon would run, not only what the readers accept.
    std::string why;
    int code = kExitOk;
    if (!build_simulation(config, scenario, code, why)) {
      std::fprintf(stderr, "lauvsimd: %s\n", why.c_str());
      return code;
    }
    print_config_ok(config, scenario);
    return kExitOk;
  }

  try {
    const std::string sink = setup_logging(config.logging);
    spdlog::info("lauvsimd {} starting: {} ({} vehicle(s), mode {}, seed {}), logging to {}",
                 LAUVSIM_VERSION, config.source, config.vehicles.size(), to_string(config.mode),
                 config.seed, sink);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lauvsimd: cannot set up logging: %s\n", e.what());
    return kExitConfig;
  }
  // Signals are taken synchronously by the supervisor: blocked before any
  // thread exists, so every thread inherits the mask.
  const sigset_t signals = block_supervised_signals();
  auto notifier = platform::SystemdNotifier::from_environment();
  if (!notifier.ok()) {
    spdlog::error("{}", notifier.error().message);
    return kExitConfig;
  }

  RealtimeReport rt;
  rt.kernel = platform::detect_kernel_preemption();
  prepare_memory(config, rt);
  if (config.mode == RunMode::kRealtime && config.loop.realtime == RealtimeRequirement::kRequired &&
      rt.degraded()) {
    for (const auto& refusal : rt.refusals)
      spdlog::critical("real-time refused: {}", refusal);
    spdlog::critical("loop.realtime is 'required': refusing to start");
    return kExitUnavailable;
  }

  RunResources resources;
  if (const std::optional<int> code = acquire(resources, config, scenario, options))
    return *code;
  return run(config, options, resources, rt, *notifier, signals);
}

}  // namespace lauv::daemon
